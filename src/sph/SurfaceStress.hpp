#pragma once
// surfaceStress: the surface tension of a single fluid in void as the divergence of a
// capillary stress, in a pairwise form that conserves linear momentum to round-off.
//
// The capillary stress of Lafaurie, Nardone, Scardovelli, Zaleski & Zanetti (1994, J.
// Comput. Phys. 113:134, eq. 8), T = sigma (I |grad c| - grad c grad c / |grad c|), whose
// divergence is the CSF force sigma kappa grad c (Brackbill et al. 1992) with no curvature
// to estimate, discretised as the surface stress of Hu & Adams (2006, J. Comput. Phys.
// 213:844, eq. 11 and the momentum equation eq. 7):
//   F_i = sum_j (V_i^2 Pi_i + V_j^2 Pi_j) . grad_i W_ij,     V = m / rho,
// antisymmetric in i, j, so that the pair forces cancel and momentum is conserved.
// Hu & Adams subtract the isotropic part (Pi = sigma (I/d |grad c| - ...)), which two phases
// absorb into their pressure; in void it would be a normal traction sigma (1 - 1/d) |grad c|
// on a flat surface, so the single-phase form keeps Lafaurie's T, whose normal-normal
// component is zero: a flat surface feels no force, and Pi_i . grad c_i = 0 exactly.
// Fluid in void: the colour gradient exists only on the fluid side, which holds half of
// the integral of |grad c| across the interface (the colour of a flat surface is
// antisymmetric about it for a symmetric kernel: doc/surface-tension.md), so
//   Pi_i = 2 sigma (I |g_i| - g_i g_i^T / |g_i|),    g_i = sum_j V_j grad_i W_ij (fluid j),
// a tension 2 sigma |g| along the surface layer whose integral across it is sigma.
// Pi is continuous where g -> 0 (both terms are O(|g|)): no threshold, no normal to switch
// on in the bulk. Measured (session 5): the oscillating drop at R/dx 20 loses 297 particles
// (most likely the tensile instability of the tension along the surface layer), so the
// tutorials keep csf. Derivation: doc/surface-tension.md; checks: testSurfaceEnergy.

#include "core/Real.hpp"
#include "particles/ParticleSet.hpp"
#include "search/NeighbourList.hpp"
#include "sph/SurfaceTension.hpp"  // colourGradients

#include <Eigen/Core>

#include <cmath>
#include <vector>

namespace meniscus {

template <int Dim>
struct SurfaceStressTension {
    using Vector = Eigen::Matrix<Real, Dim, 1>;
    using Matrix = Eigen::Matrix<Real, Dim, Dim>;

    explicit SurfaceStressTension(Real sigma) : sigma(sigma) {}

    // The colour gradients and V_i^2 Pi_i at the positions of the step.
    void prepare(const ParticleSet<Dim>& particles, const NeighbourList& neighbours) {
        colourGradients(particles, neighbours, gradient);
        const std::size_t n = particles.size();
        weightedStress.resize(n);
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            const Real length = gradient[i].norm();
            if (!particles.isFluid[i] || !(length > Real(0))) {
                weightedStress[i].setZero();
                continue;
            }
            const Real volume = particles.mass[i] / particles.density[i];
            weightedStress[i] =
                (Real(2) * sigma * volume * volume) * (Matrix(Matrix::Identity() * length) -
                                                   gradient[i] * gradient[i].transpose() / length);
        }
    }

    // sum_j (V_i^2 Pi_i + V_j^2 Pi_j) grad_i W_ij over the fluid neighbours, with the list's
    // weight F_ij = grad_i W_ij / r_ij (the same for i, j and j, i: F_ji = -F_ij).
    Vector forceOn(const ParticleSet<Dim>& p, std::size_t i,
                   const NeighbourList::Neighbours& list) const {
        Vector force = Vector::Zero();
        const Vector xi = p.position[i];
        for (std::uint32_t k = 0; k < list.count; ++k) {
            const std::uint32_t j = list.index[k];
            if (!p.isFluid[j]) continue;
            force +=
                list.weight[k] * ((weightedStress[i] + weightedStress[j]) * (xi - p.position[j]));
        }
        return force;
    }

    Real sigma;
    std::vector<Vector> gradient;
    std::vector<Matrix> weightedStress;  // V_i^2 Pi_i
};

}  // namespace meniscus

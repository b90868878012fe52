#pragma once
// surfaceEnergy: the surface tension of a single fluid in void as minus the gradient of the
// discrete surface energy, so that the pair forces cancel (momentum and, E depending only
// on the distances, angular momentum conserved) and kinetic + surface + elastic energy is
// conserved by the semi-discrete equations.
//
// The energy is sigma times the area of the colour-gradient estimate (the `energies`
// function object's A; Brackbill, Kothe & Zemach 1992: |grad c| is the smoothed surface
// delta, and a fluid in void holds half of its integral, doc/surface-tension.md):
//   E = 2 sigma sum_i V_i phi(g_i),   g_i = sum_j V_j grad_i W_ij   (fluid j, V = m / rho),
// with phi(g) = sqrt(|g|^2 + eps^2) - eps, eps = 0.05 / h, in place of |g|: |g| has no
// derivative at g = 0, and the bulk's g, the lattice's noise, would get unit normals (the
// threshold of csf); phi's derivative n_i = g_i / sqrt(|g_i|^2 + eps^2) goes smoothly to 0
// in the bulk and is the unit normal to 0.8% at a surface (|g| h about 0.4).
// E depends on the positions through the g_i, d g_i / d x_k = delta_ik sum_j V_j H_ij -
// V_k H_ik, H_ij = grad grad W(r_ij) = F I + (F' / r) r_ij r_ij^T, F = W'(r) / r, and through
// the volumes V_i = m_i / rho_i, rho_i = m_i W(0) + sum_j m_j W_ij, the model's own summation
// density (the solver's continuity density is not a function of the positions). Without
// the volumes' term the area of a dilated disc falls (A ~ (V / V_true)^2 A_true) and the
// net force on a disc is outward (-1.9 sigma / R at R/dx = 10). With Q_i = dE/dV_i =
// 2 sigma (phi_i + sum_l V_l n_l . grad_l W_li):
//   F_k = -dE/dx_k = -2 sigma V_k sum_j V_j H_kj (n_k - n_j)
//                    + m_k sum_j m_j (Q_k / rho_k^2 + Q_j / rho_j^2) grad_k W_kj,
// both antisymmetric in k, j (H is even in r_ij); the second is an SPH pressure term with
// the pressure -Q. This is the variational counterpart of the capillary stress
// sigma (I |grad c| - grad c grad c / |grad c|) (Lafaurie et al. 1994), without the pair
// tension along the surface, with which the pairwise form of Hu & Adams (2006) broke the
// drops (most likely the tensile instability; doc/validation.md, surfaceStress). Measured
// (session 5): it holds oscillatingDroplet2D at R/dx 20 and 40, but its period is 43% and
// about 18% short, so the tutorials keep csf. Derivation and checks: doc/surface-tension.md,
// testSurfaceEnergy.

#include "core/Real.hpp"
#include "particles/ParticleSet.hpp"
#include "search/NeighbourList.hpp"
#include "sph/Kernels.hpp"  // gradientWeight

#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

namespace meniscus {

template <int Dim, class Kernel>
struct SurfaceEnergyTension {
    using Vector = Eigen::Matrix<Real, Dim, 1>;
    static constexpr Real bulkGradient = 0.05;  // eps h: the smoothing of |g| at g = 0

    SurfaceEnergyTension(Real sigma, const Kernel& kernel)
        : sigma(sigma), kernel(kernel), epsilon(bulkGradient / kernel.h) {}

    // phi(g) = sqrt(|g|^2 + eps^2) - eps: the particle's share of the area over 2 V_i.
    Real areaDensity(const Vector& g) const {
        return std::sqrt(g.squaredNorm() + epsilon * epsilon) - epsilon;
    }

    // At the positions of the step: the model's own summation density rho_i = m_i W(0) +
    // sum_j m_j W_ij (fluid j; not the solver's density, which the continuity equation
    // carries: E must be a function of the positions), the colour gradients with V = m / rho,
    // the normals n = dphi/dg and Q_i / rho_i^2.
    // F_ij = W'(r) / r is computed in Real from the distance here and in forceOn, not read
    // from the list, whose weights are rounded to single precision (search/NeighbourList.hpp,
    // PairWeight): this model's force is the gradient of its energy only with the same F in
    // both, and a rounded F makes the energy a step function of the positions at 1e-8
    // relative (its finite-difference test, testSurfaceEnergy, resolves 1e-6 of the force).
    void prepare(const ParticleSet<Dim>& particles, const NeighbourList& neighbours) {
        const std::size_t n = particles.size();
        density.assign(n, 0.0);
        volume.assign(n, 0.0);
        gradient.assign(n, Vector::Zero());
        normal.assign(n, Vector::Zero());
        volumeDerivative.assign(n, 0.0);
        const Real selfWeight = kernel.value(0.0);
#pragma omp parallel for schedule(dynamic, NeighbourList::blockSize)
        for (std::size_t i = 0; i < n; ++i) {
            if (!particles.isFluid[i]) continue;
            const NeighbourList::Neighbours list = neighbours.of(i);
            Real rho = particles.mass[i] * selfWeight;
            for (std::uint32_t k = 0; k < list.count; ++k) {
                const std::uint32_t j = list.index[k];
                if (particles.isFluid[j])
                    rho += particles.mass[j] *
                           kernel.value((particles.position[i] - particles.position[j]).norm());
            }
            density[i] = rho;
            volume[i] = particles.mass[i] / rho;
        }
#pragma omp parallel for schedule(dynamic, NeighbourList::blockSize)
        for (std::size_t i = 0; i < n; ++i) {
            if (!particles.isFluid[i]) continue;
            const NeighbourList::Neighbours list = neighbours.of(i);
            Vector g = Vector::Zero();
            for (std::uint32_t k = 0; k < list.count; ++k) {
                const std::uint32_t j = list.index[k];
                if (particles.isFluid[j]) {
                    const Vector rij = particles.position[i] - particles.position[j];
                    g += (volume[j] * weightOf(rij.norm())) * rij;
                }
            }
            gradient[i] = g;
            normal[i] = g / std::sqrt(g.squaredNorm() + epsilon * epsilon);
        }
        // Q_i = dE/dV_i = 2 sigma (phi_i + sum_l V_l n_l . grad_l W_li), over rho_i^2.
#pragma omp parallel for schedule(dynamic, NeighbourList::blockSize)
        for (std::size_t i = 0; i < n; ++i) {
            if (!particles.isFluid[i]) continue;
            const NeighbourList::Neighbours list = neighbours.of(i);
            Real divergence = 0.0;  // sum_l V_l n_l . grad_i W_il = -sum_l V_l n_l . grad_l W_li
            for (std::uint32_t k = 0; k < list.count; ++k) {
                const std::uint32_t l = list.index[k];
                if (particles.isFluid[l]) {
                    const Vector ril = particles.position[i] - particles.position[l];
                    divergence += volume[l] * weightOf(ril.norm()) * normal[l].dot(ril);
                }
            }
            volumeDerivative[i] =
                Real(2) * sigma * (areaDensity(gradient[i]) - divergence) / (density[i] * density[i]);
        }
    }

    // E_s = 2 sigma sum_i V_i phi(g_i) of the prepared state.
    Real energy() const {
        Real sum = 0.0;
        for (std::size_t i = 0; i < volume.size(); ++i) sum += volume[i] * areaDensity(gradient[i]);
        return 2.0 * sigma * sum;
    }

    // F(r) from the distance (gradientWeight, sph/Kernels.hpp), 0 for coincident particles:
    // their pair has no direction, and W'(0) / 0 would be NaN.
    Real weightOf(Real r) const { return r > Real(0) ? gradientWeight(kernel)(r) : Real(0); }

    // F' (r) = (W''(r) - F(r)) / r, W'' by a central difference of the kernel's derivative
    // (step 1e-5 h: relative error about 1e-10, and the same value for i, j and j, i). In
    // float that step is 170 ulps of r and the difference keeps 2 of float's 7 digits
    // (testSurfaceEnergy: the force 2e-3 of its largest value off minus the energy's
    // gradient), so there the step is eps^(1/3) h, which balances truncation and round-off,
    // over the step as rounded (benchmarks/results/singlePrecision.md, session 11).
    Real weightDerivative(Real r, Real F) const {
        if constexpr (std::is_same_v<Real, float>) {
            const Real step = std::cbrt(std::numeric_limits<Real>::epsilon()) * kernel.h;
            const Real above = r + step, below = r - step;
            return ((kernel.derivative(above) - kernel.derivative(below)) / (above - below) - F) / r;
        } else {
            const Real step = Real(1e-5) * kernel.h;
            const Real second =
                (kernel.derivative(r + step) - kernel.derivative(r - step)) / (Real(2) * step);
            return (second - F) / r;
        }
    }

    // -2 sigma V_i sum_j V_j H_ij (n_i - n_j) + m_i sum_j m_j (Q_i / rho_i^2 + Q_j / rho_j^2)
    // grad_i W_ij over the fluid neighbours, with F_ij = W'(r_ij) / r_ij from the distance
    // (prepare says why).
    Vector forceOn(const ParticleSet<Dim>& p, std::size_t i,
                   const NeighbourList::Neighbours& list) const {
        Vector sum = Vector::Zero(), volumeTerm = Vector::Zero();
        const Vector xi = p.position[i];
        for (std::uint32_t k = 0; k < list.count; ++k) {
            const std::uint32_t j = list.index[k];
            if (!p.isFluid[j]) continue;
            const Vector rij = xi - p.position[j];
            const Real r = rij.norm();
            if (!(r > Real(0))) continue;
            const Real F = weightOf(r);
            const Vector difference = normal[i] - normal[j];
            const Vector hessianTimes =
                F * difference + (weightDerivative(r, F) / r * rij.dot(difference)) * rij;
            sum += volume[j] * hessianTimes;
            volumeTerm += (p.mass[j] * F * (volumeDerivative[i] + volumeDerivative[j])) * rij;
        }
        return (Real(-2) * sigma * volume[i]) * sum + p.mass[i] * volumeTerm;
    }

    Real sigma;
    Kernel kernel;
    Real epsilon;
    std::vector<Real> density, volume;  // the model's summation density and m / rho
    std::vector<Vector> gradient, normal;
    std::vector<Real> volumeDerivative;  // Q_i / rho_i^2
};

}  // namespace meniscus

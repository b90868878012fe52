#pragma once
// Adhesion of the fluid to the walls (wetting), Akinci, Akinci & Teschner (2013, ACM Trans.
// Graph. 32(6):182, eq. 6-7): the force on fluid particle i from wall particle k
//   F_ik = -beta_g m_i Psi_k A(|x_i - x_k|) (x_i - x_k) / |x_i - x_k|,   Psi_k = rho0 V_k,
// A the adhesion kernel over the support h_c (sph/SurfaceTension.hpp, AkinciAdhesionKernel),
// beta_g the coefficient of k's wall group (constant/surfaceProperties, wetting; 0 for a
// group without an entry) and V_k = m_k / rho0 the wall particle's volume (meniscusGen gives
// it m_k = rho0 dx^Dim). Akinci write Psi with the volume 1 / sum_l W_kl of their boundary
// sampling; Meniscus' walls are lattice layers, where the two agree inside the wall.
// A force, not an acceleration (the seed's bug): a_i = F_i / m_i in the sweep.
// Newton's third law: -F_ik acts on the wall, whose particles are fixed or move as
// prescribed (constant/boundaryProperties), so only the fluid side is applied; the reaction
// is what the wallForce function object would have to add to measure it.

#include "core/Real.hpp"
#include "particles/ParticleSet.hpp"
#include "search/NeighbourList.hpp"
#include "search/PairSums.hpp"
#include "sph/SurfaceTension.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace meniscus {

template <int Dim>
struct AkinciAdhesion {
    using Vector = Eigen::Matrix<Real, Dim, 1>;

    // betaOfGroup: beta per group index of constant/domain (0 for no adhesion).
    AkinciAdhesion(std::vector<Real> betaOfGroup, Real support)
        : betaOfGroup(std::move(betaOfGroup)), kernel(support) {}

    Vector forceOn(const ParticleSet<Dim>& p, std::size_t i,
                   const NeighbourList::Neighbours& list) const {
        Vector force = Vector::Zero();
        for (std::uint32_t n = 0; n < list.count; ++n) {
            const std::uint32_t k = list.index[n];
            if (!p.isFluid[k]) force += wallForce(p, i, k, p.position[i] - p.position[k]);
        }
        return force;
    }

    // The pair (i, j) of a pair sweep (search/PairSums.hpp): F_ik on the one of them that is
    // fluid when the other is a wall particle; nothing on the wall (see above) and nothing
    // between two fluid or two wall particles.
    PairTerms<Vector> pairTerms(const ParticleSet<Dim>& p, std::size_t i, std::size_t j, const Vector& rij) const {
        PairTerms<Vector> terms{Vector::Zero(), Vector::Zero()};
        if (p.isFluid[i] && !p.isFluid[j]) terms.toI = wallForce(p, i, j, rij);
        else if (!p.isFluid[i] && p.isFluid[j]) terms.toJ = wallForce(p, j, i, Vector(-rij));
        return terms;
    }

    // F_ik of wall particle k on fluid particle i, r_ik = x_i - x_k.
    Vector wallForce(const ParticleSet<Dim>& p, std::size_t i, std::size_t k, const Vector& rik) const {
        const Real beta = betaOfGroup[static_cast<std::size_t>(p.group[k])];
        if (beta == Real(0)) return Vector::Zero();
        const Real r = rik.norm();
        const Real A = kernel.value(r);
        if (A == Real(0)) return Vector::Zero();
        const Real psi = p.mass[k];  // Psi_k = rho0 V_k, V_k = m_k / rho0
        return (-beta * p.mass[i] * psi * A / r) * rik;
    }

    std::vector<Real> betaOfGroup;
    AkinciAdhesionKernel<Dim> kernel;
};

// A case with adhesion and no surface-tension model: the sweep's cohesion part is empty.
template <int Dim>
struct NoCohesion {
    void prepare(const ParticleSet<Dim>&, const NeighbourList&) {}
    Eigen::Matrix<Real, Dim, 1> forceOn(const ParticleSet<Dim>&, std::size_t,
                                          const NeighbourList::Neighbours&) const {
        return Eigen::Matrix<Real, Dim, 1>::Zero();
    }
    PairTerms<Eigen::Matrix<Real, Dim, 1>> pairTerms(const ParticleSet<Dim>&, std::size_t, std::size_t,
                                                       const Eigen::Matrix<Real, Dim, 1>&) const {
        return {Eigen::Matrix<Real, Dim, 1>::Zero(), Eigen::Matrix<Real, Dim, 1>::Zero()};
    }
};

// addSurfaceForces (sph/SurfaceTension.hpp) with the adhesion in the same sweep: a_i += (F_i
// + F_i^adhesion) / m_i for every fluid particle; returns the fluid's largest |a_i| after.
// Only a case with a wetting entry instantiates it (SurfaceForces.hpp). A pair model
// (PairSurfaceModel) takes the fluid pairs and the adhesion the wall pairs of one pair sweep,
// over either storage of the list; another model gathers, with the adhesion, from both sides.
template <int Dim, class Model>
Real addSurfaceAndAdhesionForces(ParticleSet<Dim>& particles, const NeighbourList& neighbours,
                                   Model& model, const AkinciAdhesion<Dim>& adhesion) {
    model.prepare(particles, neighbours);
    if constexpr (PairSurfaceModel<Model, Dim>) {
        const std::uint8_t* isFluid = particles.isFluid.data();
        return addFluidPairForces(particles, neighbours, [&](std::size_t i, std::uint32_t j, const auto& rij) {
            return isFluid[i] && isFluid[j] ? model.pairTerms(particles, i, j, rij)
                                            : adhesion.pairTerms(particles, i, j, rij);
        });
    } else {
        return addFluidForces(particles, neighbours, [&](std::size_t i, const NeighbourList::Neighbours& list) {
            return Eigen::Matrix<Real, Dim, 1>(model.forceOn(particles, i, list) + adhesion.forceOn(particles, i, list));
        });
    }
}

}  // namespace meniscus

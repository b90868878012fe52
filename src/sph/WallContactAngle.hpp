#pragma once
// The contact-angle condition of the continuum surface force (csf) at the walls: wetting
// { <wallGroup> { contactAngle 60; } } with surfaceTension { model csf; } (with akinci the
// same keyword selects Akinci's adhesion instead, sph/Adhesion.hpp; doc/design-decisions.md).
//
// Brackbill, Kothe & Zemach (1992, J. Comput. Phys. 100:335, sec. "wall adhesion") impose
// the static contact angle theta through the interface normal at the wall,
//   n = n_w cos(theta) + t_w sin(theta),
// n_w the wall's unit normal and t_w the unit vector in the wall's plane along the
// interface's own normal; the curvature computed from the corrected normals then bends the
// surface until it meets the wall at theta. Breinlinger, Polfer, Hashibon & Kraft (2013,
// J. Comput. Phys. 243:14) carry the condition into SPH for a free surface, with the wall
// particles taking part in the colour so that the wetted wall is no surface.
//
// Conventions here (sph/SurfaceTension.hpp, ContinuumSurfaceForce): the colour gradient
// points INTO the fluid, so n_w is taken pointing into the wall (out of the fluid) and t_w
// along the wall-tangential part of the fluid's own normal (into the drop). theta is the
// angle inside the liquid: theta = 0 turns the normal into the wall (a film), 90 along it
// (a vertical surface at the contact line), 180 away from it.
//
// What it does (ContinuumSurfaceForce::prepare calls it through its normal-correction
// hook, after the fluid's colour gradient and normals, before the curvature):
//  1. The wall particles of the groups with a contact angle join the colour sum,
//     grad c_i += sum_k V_k grad_i W_ik (V_k = m_k / rho_k): the wetted wall is not a free
//     surface, so the drop's bottom layer has no normal and no csf force, and the colour's
//     surface meets the wall. This grad c is the one the force F_i = 2 sigma kappa_i grad c_i
//     V_i uses, as in Brackbill's CSF, where the wall condition enters only through the
//     normals of the curvature: near the contact line it points into the fluid and the wall,
//     so the force there presses the drop onto the wall rather than lifting it (along the
//     corrected normal it pulls a receding contact line off the wall, which the generalized
//     wall, its pressure clamped at 0, cannot hold; doc/design-decisions.md).
//  2. For a fluid particle with a normal within the support of such a wall, n_w is the
//     direction of the wall part of that sum, its distance from the wall d the smallest
//     (x_i - x_k) . (-n_w) over those wall particles, and its unit normal (for the
//     curvature) is blended towards the angle's normal n_theta = n_w cos(theta) + t_w sin(theta),
//       n = normalise(f n_own + (1 - f) n_theta),  f = s^2,  s = clamp((d - dx) / h, 0, 1),
//     so the first fluid layer (d = dx) carries the angle's normal and the condition fades
//     out over one smoothing length above it (a step would make the curvature jump).
//     Brackbill's condition belongs to the contact line, which the particles of the first
//     layer carry; those particles ride up to half a spacing above the first row as the
//     line moves. f = s^2 has zero slope at d = dx, so they keep the angle's normal to first
//     order in that height (f = 0.06 at d = 1.5 dx with h = 2 dx, where f = s gave 0.25 and
//     diluted the condition of a receding line: its angle settled 4-6 degrees low;
//     doc/validation.md, "The contact-angle condition's blend (session 13)").
//     A particle whose own normal has no wall-tangential part (t_w undefined) keeps its own.
// The wall's own particles get no normal and no force: only fluid particles are corrected.

#include "core/Real.hpp"
#include "particles/ParticleSet.hpp"
#include "search/NeighbourList.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

namespace meniscus {

// n_theta = n_w cos(theta) + t_w sin(theta), t_w the unit wall-tangential part of `own`
// (n_w a unit vector into the wall, own the fluid's unit normal into the fluid); returns
// false, and leaves `result` alone, when `own` has no wall-tangential part.
template <int Dim>
bool contactAngleNormal(const Eigen::Matrix<Real, Dim, 1>& wallNormal,
                        const Eigen::Matrix<Real, Dim, 1>& own, Real thetaRadians,
                        Eigen::Matrix<Real, Dim, 1>& result) {
    const Eigen::Matrix<Real, Dim, 1> tangential = own - own.dot(wallNormal) * wallNormal;
    const Real length = tangential.norm();
    if (!(length > Real(1e-9))) return false;
    result = std::cos(thetaRadians) * wallNormal + std::sin(thetaRadians) * (tangential / length);
    return true;
}

template <int Dim>
struct WallContactAngle {
    using Vector = Eigen::Matrix<Real, Dim, 1>;

    // angleOfGroup: theta in degrees per group index of constant/domain, NaN for a group
    // without a contact angle; h the smoothing length, dx the particle spacing.
    WallContactAngle(std::vector<Real> angleOfGroup, Real h, Real dx, Real minimumGradient)
        : h(h), dx(dx), minimumGradient(minimumGradient) {
        for (Real& theta : angleOfGroup) theta *= std::numbers::pi / 180.0;  // NaN stays NaN
        thetaOfGroup = std::move(angleOfGroup);
    }

    bool hasAngle(int group) const {
        const auto g = static_cast<std::size_t>(group);
        return g < thetaOfGroup.size() && !std::isnan(thetaOfGroup[g]);
    }

    // The correction above, in place: grad c (with the walls), the unit normals and which
    // particles have one (|grad c| > minimumGradient).
    void correct(const ParticleSet<Dim>& particles, const NeighbourList& neighbours,
                 std::vector<Vector>& gradient, std::vector<Vector>& unitNormal,
                 std::vector<std::uint8_t>& hasNormal) const {
        const std::size_t n = particles.size();
#pragma omp parallel for schedule(dynamic, NeighbourList::blockSize)
        for (std::size_t i = 0; i < n; ++i) {
            if (!particles.isFluid[i]) continue;
            const Vector xi = particles.position[i];
            const NeighbourList::Neighbours list = neighbours.of(i);
            Vector wallSum = Vector::Zero();
            Real distance = std::numeric_limits<Real>::infinity();
            std::size_t nearest = 0;
            for (std::uint32_t k = 0; k < list.count; ++k) {
                const std::uint32_t j = list.index[k];
                if (particles.isFluid[j] || !hasAngle(particles.group[j])) continue;
                wallSum += (particles.mass[j] / particles.density[j] * list.weight[k]) *
                           (xi - particles.position[j]);
            }
            const Real wallLength = wallSum.norm();
            if (!(wallLength > Real(0))) continue;
            const Vector wallNormal = wallSum / wallLength;  // into the wall
            for (std::uint32_t k = 0; k < list.count; ++k) {
                const std::uint32_t j = list.index[k];
                if (particles.isFluid[j] || !hasAngle(particles.group[j])) continue;
                const Real d = -(xi - particles.position[j]).dot(wallNormal);
                if (d < distance) {
                    distance = d;
                    nearest = j;
                }
            }
            gradient[i] += wallSum;
            const Real magnitude = gradient[i].norm();
            hasNormal[i] = magnitude > minimumGradient ? 1 : 0;
            if (!hasNormal[i]) {
                unitNormal[i] = Vector::Zero();
                continue;
            }
            const Vector own = gradient[i] / magnitude;
            unitNormal[i] = own;
            const Real s = std::clamp((distance - dx) / h, Real(0), Real(1));
            const Real f = s * s;
            const Real theta = thetaOfGroup[static_cast<std::size_t>(particles.group[nearest])];
            Vector angleNormal;
            if (f < Real(1) && contactAngleNormal<Dim>(wallNormal, own, theta, angleNormal)) {
                const Vector blended = f * own + (Real(1) - f) * angleNormal;
                const Real length = blended.norm();
                if (length > Real(1e-12)) unitNormal[i] = blended / length;
            }
        }
    }

    std::vector<Real> thetaOfGroup;  // radians, NaN: no angle
    Real h, dx, minimumGradient;
};

}  // namespace meniscus

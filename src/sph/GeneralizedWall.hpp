#pragma once
// The generalized wall boundary condition of Adami, Hu & Adams (2012, J. Comput. Phys.
// 231:7057), `walls { model generalizedWall; }`: before the force sweep every wall particle
// w takes the pressure extrapolated from its fluid neighbours f (eq. 27, with the
// hydrostatic and wall-acceleration term of eq. 28 folded in),
//
//   p_w = [ sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf ] / sum_f W_wf,
//   r_wf = x_w - x_f,  a_w the acceleration of the wall particle (0 for fixed walls and
//   walls at constant velocity; omega x (omega x r) + domega/dt x r for a rotating wall),
//
// and the density of the inverted equation of state, rho_w = rho(p_w), so that a fluid
// particle sees the wall through the same p_j / rho_j^2 of the momentum sum as a fluid
// neighbour. The wall's density is therefore not integrated (the continuity sweep skips
// wall particles, Interaction.hpp): it follows the fluid at every step, which is what keeps
// the pressure gradient across the interface that of the fluid, instead of that of a
// compressed wall layer as with dynamic walls.
//
// The sum is a Shepard interpolation (Adami 2012, sec. 2.3): it is exact for a pressure
// field that is linear in space and a uniform density, so a fluid at rest in gravity sees
// behind the wall the continuation of its own hydrostatic pressure.
//
// Two departures, for the reasons given:
//  * A wall particle with no fluid neighbour keeps rho = rho0 and p = p(rho0) (no sum to
//    extrapolate; it is not in any fluid particle's support either).
//  * p_w is clamped at 0. Adami et al. run with a background pressure, so their p is
//    positive; without one, the pressure of a free surface touching a wall is noise about
//    0, and a negative wall pressure pulls fluid onto the wall (the tensile instability
//    that dynamic walls avoid by rho_w >= rho0, doc/design-decisions.md). The clamp
//    changes nothing below the surface, where p_w > 0.
//
// With laminar viscosity the same pass gives each wall particle the velocity the viscous
// term sees (Adami 2012, eqs. 22-23), kept apart from the wall's own (prescribed) velocity,
// which the continuity sweep keeps reading:
//
//   u~_w = sum_f u_f W_wf / sum_f W_wf          (the fluid velocity, Shepard-extrapolated)
//   u_w  = 2 u_prescribed - u~_w                 (noSlip: u = u_prescribed at the face)
//
// Adami's u_w assumes that u~_w stands for the fluid at the mirror image of the wall
// particle: the linear profile through (-d, u_w) and (+d, u~_w), s the distance from the
// wall face into the fluid, takes u_prescribed at s = 0. The other conditions of a wall
// group (constant/boundaryProperties, sph/BoundaryProperties.hpp) change the tangential
// component only; the normal one keeps noSlip's, so the wall stays impermeable to the
// viscous term too. Navier slip, u_t - u_prescribed,t = b du_t/ds at s = 0 with slip length b,
// on that same linear profile: u(0) = (u_w + u~)/2, du/ds = (u~ - u_w) / (2 d), so
//   (u_w + u~)/2 - u_p = b (u~ - u_w) / (2 d)
//   u_w = [2 d u_p + (b - d) u~] / (d + b)
// which is noSlip's 2 u_p - u~ at b = 0 and u~ (no shear: freeSlip) as b -> infinity.
// u_p is the wall's velocity at s = 0, the midpoint x_w + (x~_f - x_w) / 2, where the profile
// takes it: for a translating wall the particle's own velocity; for a rotating one (angular
// velocity Omega, sph/BoundaryProperties.hpp) u_w + Omega x (x~_f - x_w) / 2. Taking the
// particle's own Omega x r instead would impose the speed of a point up to 2.5 dx inside the
// rotor: rotatingCylinder2D ran 2.7% slow at the rotor at 20 across with it.
// d is half the distance along the wall normal from the wall particle to the Shepard centroid
// of its fluid neighbours, x~_f = sum_f x_f W_wf / sum_f W_wf (the point where u~_w is exact
// for a linear field); the normal n_w is the direction of x~_f - x_w (for a plane wall the
// tangential parts of the sum cancel). doc/design-decisions.md has the derivation.

#include "core/Real.hpp"
#include "particles/ParticleSet.hpp"
#include "search/NeighbourList.hpp"
#include "sph/EquationOfState.hpp"

#include <algorithm>
#include <cmath>

namespace meniscus {

// The velocity condition of a wall group for the viscous term (constant/boundaryProperties).
enum class WallSlip { noSlip, freeSlip, navierSlip };

struct WallSlipCondition {
    WallSlip slip = WallSlip::noSlip;
    Real slipLength = 0;  // b in m, navierSlip only
};

// What the wall-velocity extrapolation needs and where it writes: per group (indexed by the
// particles' group) the condition, and per particle the output, the velocity a fluid
// neighbour sees in the viscous term (only the wall entries are written).
template <int Dim>
struct WallVelocityOutput {
    const WallSlipCondition* conditions = nullptr;
    Eigen::Matrix<Real, Dim, 1>* viscousVelocity = nullptr;
    // Per group, the angular velocity (rad/s, a vector along the axis) of rotating walls;
    // nullptr: no wall rotates.
    const Eigen::Matrix<Real, 3, 1>* groupAngularVelocity = nullptr;
};

// The velocity of a rigid body at x + offset, from its velocity u at x and its angular
// velocity omega: u + omega x offset (in 2D omega is along z).
template <int Dim>
Eigen::Matrix<Real, Dim, 1> rigidVelocityAt(const Eigen::Matrix<Real, Dim, 1>& u, const Eigen::Matrix<Real, 3, 1>& omega,
                                              const Eigen::Matrix<Real, Dim, 1>& offset) {
    Eigen::Matrix<Real, 3, 1> r = Eigen::Matrix<Real, 3, 1>::Zero();
    r.template head<Dim>() = offset;
    const Eigen::Matrix<Real, 3, 1> turn(omega.y() * r.z() - omega.z() * r.y(), omega.z() * r.x() - omega.x() * r.z(),
                               omega.x() * r.y() - omega.y() * r.x());
    return u + turn.template head<Dim>();
}

// u_w of the viscous term from u_prescribed (the wall's velocity) and the Shepard sums (see
// the head of the file): u~ = sumVelocityW / sumW, x~_f - x_w = -sumRW / sumW.
template <int Dim>
Eigen::Matrix<Real, Dim, 1> viscousWallVelocity(const Eigen::Matrix<Real, Dim, 1>& prescribed,
                                                   const Eigen::Matrix<Real, Dim, 1>& extrapolated,
                                                   const Eigen::Matrix<Real, Dim, 1>& towardsFluid,
                                                   const WallSlipCondition& condition) {
    using Vector = Eigen::Matrix<Real, Dim, 1>;
    const Vector noSlip = Real(2) * prescribed - extrapolated;  // Adami 2012, eq. 22
    if (condition.slip == WallSlip::noSlip) return noSlip;
    const Real distance = towardsFluid.norm();
    if (!(distance > 0)) return noSlip;
    const Vector normal = towardsFluid / distance;
    const Vector normalPart = noSlip.dot(normal) * normal;
    const Vector tangential = extrapolated - extrapolated.dot(normal) * normal;
    if (condition.slip == WallSlip::freeSlip) return normalPart + tangential;
    const Real d = Real(0.5) * distance, b = condition.slipLength;
    const Vector prescribedTangential = prescribed - prescribed.dot(normal) * normal;
    return normalPart + (Real(2) * d * prescribedTangential + (b - d) * tangential) / (d + b);
}

// Pressure and density of every wall particle from the current fluid pressure (which must
// be up to date: it is read here). The neighbour list of a wall particle holds only fluid
// particles (search/NeighbourList.hpp: fixed walls exchange nothing), and all of them with
// either storage (PairStorage::once keeps a wall-fluid pair in the wall's row), so its row
// is the sum over f, gathered without per-thread sums. W is evaluated here from the distance: the list keeps dW/dr / r, and only the
// wall rows (a small part of the list) need W itself.
template <int Dim, class Kernel>
void extrapolateWallPressure(ParticleSet<Dim>& particles, const NeighbourList& neighbours,
                             const Kernel& kernel, const EquationOfState& eos,
                             const Eigen::Matrix<Real, Dim, 1>& gravity,
                             const WallVelocityOutput<Dim>& wallVelocity = {},
                             const Eigen::Matrix<Real, Dim, 1>* wallAcceleration = nullptr) {
    using Vector = Eigen::Matrix<Real, Dim, 1>;
    const std::size_t n = neighbours.size();  // the rows: periodic ghosts have none
    const Vector* position = particles.position.data();
    const Vector* velocity = particles.velocity.data();
    const std::int32_t* group = particles.group.data();
    const bool withVelocity = wallVelocity.viscousVelocity != nullptr;
    const Real* density = particles.density.data();
    const std::uint8_t* isFluid = particles.isFluid.data();
    Real* pressure = particles.pressure.data();
    Real* wallDensity = particles.density.data();
    // (g - a_w) of Adami 2012, eq. 28: a_w per particle (`wallAcceleration`, read for the wall
    // particles; nullptr: every wall fixed or at constant velocity, a_w = 0).

    // Each wall particle writes only its own p and rho and reads only fluid values, so the
    // loop needs no synchronisation (the fluid's rho and p are not written here).
#pragma omp parallel for schedule(dynamic, NeighbourList::blockSize)
    for (std::size_t w = 0; w < n; ++w) {
        if (isFluid[w]) continue;
        const Vector xw = position[w];
        Real sumW = 0, sumPressureW = 0;
        Vector sumDensityRW = Vector::Zero(), sumVelocityW = Vector::Zero(), sumRW = Vector::Zero();
        const NeighbourList::Neighbours list = neighbours.of(w);
        for (std::uint32_t k = 0; k < list.count; ++k) {
            const std::uint32_t f = list.index[k];
            if (!isFluid[f]) continue;  // never in a wall's row today; robust if that changes
            const Vector rwf = xw - position[f];
            const Real W = kernel.value(rwf.norm());
            sumW += W;
            sumPressureW += pressure[f] * W;
            sumDensityRW += (density[f] * W) * rwf;
            if (withVelocity) {
                sumVelocityW += W * velocity[f];
                sumRW += W * rwf;
            }
        }
        if (sumW > 0) {
            const Vector effectiveGravity =
                wallAcceleration ? Vector(gravity - wallAcceleration[w]) : gravity;
            const Real p =
                std::max(Real(0), (sumPressureW + effectiveGravity.dot(sumDensityRW)) / sumW);
            pressure[w] = p;
            wallDensity[w] = eos.density(p);
            if (withVelocity) {
                const auto g = static_cast<std::size_t>(group[w]);
                const Vector towardsFluid = -sumRW / sumW;
                const Vector prescribed = wallVelocity.groupAngularVelocity
                                              ? rigidVelocityAt<Dim>(velocity[w], wallVelocity.groupAngularVelocity[g],
                                                                     Vector(Real(0.5) * towardsFluid))
                                              : velocity[w];
                wallVelocity.viscousVelocity[w] =
                    viscousWallVelocity<Dim>(prescribed, sumVelocityW / sumW, towardsFluid, wallVelocity.conditions[g]);
            }
        } else {
            if (withVelocity) wallVelocity.viscousVelocity[w] = velocity[w];
            pressure[w] = eos.backgroundPressure();  // p(rho0): 0 but for the ideal-gas law
            wallDensity[w] = eos.rho0;
        }
    }
}

}  // namespace meniscus

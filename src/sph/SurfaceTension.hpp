#pragma once
// Surface tension of a free surface (constant/surfaceProperties, sph/SurfaceSettings.hpp):
// the models as small types, each giving the surface force F_i on a fluid particle, and one
// sweep over the step's neighbour list that adds F_i / m_i to the particles' acceleration.
// The models are forces (N), not accelerations: a_i = F_i / m_i is taken in the sweep.
// The pairwise models (akinci, pairwise) give each pair's force on both particles
// (pairTerms), so their sweeps run over either storage of the list (search/PairSums.hpp),
// the solver's pair-once list included; so do csf's passes, but its wall contact-angle
// condition and a gathering model with adhesion need a list of both sides.
//
//  akinci    Akinci, Akinci & Teschner (2013, ACM Trans. Graph. 32(6):182, "Versatile surface
//            tension and adhesion for SPH fluids"): cohesion (their eq. 1-2), normals (eq. 3),
//            curvature (eq. 4), the symmetric factor K_ij (eq. 5), over the kernel's support.
//  pairwise  the seed code's cohesion a_i = -(alpha / m_i) sum_j m_j (x_i - x_j) W_ij, kept
//            for comparison (no calibration to sigma).
//  csf       the continuum surface force (Brackbill, Kothe & Zemach 1992; SPH form of Morris
//            2000, Int. J. Numer. Meth. Fluids 33:333, eq. 12-16) for a single fluid in void,
//            with the curvature of Adami, Hu & Adams (2010, J. Comput. Phys. 229:5011, eq. 20),
//            normalised in the tangent plane (below) so that it holds in a truncated support.
// The pairs are fluid-fluid only: wall particles carry no surface tension (adhesion to the
// walls is Akinci's eq. 6-7, the wetting step of issue 5, not here yet).
// The constants, their 2D counterparts and the continuum relations: doc/surface-tension.md.

#include "core/Real.hpp"
#include "core/Simpson.hpp"
#include "particles/ParticleSet.hpp"
#include "search/NeighbourList.hpp"
#include "search/PairSums.hpp"
#include "sph/FlatInterfaceColour.hpp"  // csf's optional interface curvature
#include "sph/KernelCorrection.hpp"  // csf's optional corrected colour gradient

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <concepts>
#include <functional>
#include <numbers>
#include <optional>
#include <vector>

namespace meniscus {

// Akinci's cohesion kernel over the support radius h_c (their eq. 2, with their h = h_c):
//   C(r) = c [ (h_c - r)^3 r^3 ]                   for h_c/2 < r <= h_c
//          c [ 2 (h_c - r)^3 r^3 - h_c^6 / 64 ]    for 0 < r <= h_c/2
// 3D: c = 32 / (pi h_c^9), as in the paper; it makes the integral of C over space 79/336.
// 2D: c = 25280 / (627 pi h_c^8), which gives the integral of C over the plane the same
// value 79/336 (derived in doc/surface-tension.md, checked by testSurfaceTension).
// C > 0 is attraction; C < 0, for r < 0.2729 h_c, a short-range repulsion.
template <int Dim>
struct AkinciCohesionKernel {
    explicit AkinciCohesionKernel(Real support)
        : supportRadius(support),
          constant(Dim == 3 ? 32.0 / (std::numbers::pi * std::pow(support, 9))
                            : 25280.0 / (627.0 * std::numbers::pi * std::pow(support, 8))),
          offset(std::pow(support, 6) / 64.0) {}

    Real value(Real r) const {
        if (!(r > Real(0)) || r > supportRadius) return Real(0);
        const Real t = supportRadius - r;
        const Real product = t * t * t * r * r * r;
        return Real(2) * r > supportRadius ? constant * product : constant * (Real(2) * product - offset);
    }

    // The continuum relation of the cohesion term for a flat surface, sigma = factor gamma
    // rho0^2 h_c^2: 3D (pi/8) int r^4 C dr = 21/7040 (as issue 5 quotes it), 2D
    // (1/3) int r^3 C dr = 395 / (25536 pi) (doc/surface-tension.md).
    static constexpr Real continuumFactor = Dim == 3 ? 21.0 / 7040.0 : 395.0 / (25536.0 * std::numbers::pi);

    Real supportRadius, constant, offset;
};

// Akinci's adhesion kernel (their eq. 7), for the wetting step:
//   A(r) = a (-4 r^2 / h_c + 6 r - 2 h_c)^(1/4)   for h_c/2 < r <= h_c, 0 otherwise,
// 3D: a = 0.007 / h_c^3.25 (the paper; the seed had 0.07), whose integral over space is
// 0.0157754; 2D: a = (13/1200) / h_c^2.25, the same integral over the plane.
template <int Dim>
struct AkinciAdhesionKernel {
    explicit AkinciAdhesionKernel(Real support)
        : supportRadius(support),
          constant(Dim == 3 ? 0.007 / std::pow(support, 3.25) : (13.0 / 1200.0) / std::pow(support, 2.25)) {}

    Real value(Real r) const {
        if (Real(2) * r <= supportRadius || r > supportRadius) return Real(0);
        // The bracket in double whatever Real is: a difference of terms of size h_c, of which
        // float would keep 1e-7 h_c (benchmarks/results/singlePrecision.md).
        return constant * std::pow(std::max(Real(0), Real(-4.0 * r * r / supportRadius + 6.0 * r - 2.0 * supportRadius)), Real(0.25));
    }

    Real supportRadius, constant;
};

// The surface tension of a flat surface of a fluid of density rho0 whose particles attract
// in pairs with F_ij = -f(r) m_i m_j r_ij / |r_ij|: the work to part two half-spaces is
// 2 sigma (the pair-potential integral of Kirkwood & Buff 1949; doc/surface-tension.md),
//   3D: sigma = (pi/8) rho0^2 int_0^support r^4 f(r) dr,   2D: sigma = (rho0^2/3) int r^3 f(r) dr.
// Simpson's rule over 2000 intervals (f may have kinks at support/2: 2000 is even, so one
// falls on a node).
template <int Dim, class PairFunction>
Real flatSurfaceTension(PairFunction f, Real rho0, Real support) {
    const int power = Dim == 3 ? 4 : 3;
    const Real integral =
        simpsonIntegral([&](Real r) { return std::pow(r, power) * f(r); }, Real(0), support, 2000);
    return (Dim == 3 ? std::numbers::pi / 8.0 : 1.0 / 3.0) * rho0 * rho0 * integral;
}

// grad c_i = sum_j V_j grad_i W_ij over the fluid neighbours j (V_j = m_j / rho_j): the
// gradient of the colour (the kernel sum of the fluid's volume), which at a free surface
// points into the fluid with |grad c| ~ 1 / support; 0 for wall particles. Either storage
// of the list: j's term is V_i grad_j W_ji = -V_i F r_ij.
// `correction` (optional): L_i of every particle (sph/KernelCorrection.hpp); each pair then
// takes (L_i + L_j) / 2 grad_i W_ij, the pressure term's corrected gradient. The sum stays
// antisymmetric in the pair, so the colour that the surface layer's grad c adds up to across
// a flat surface is the flux of the pairs through a plane in the bulk, half the kernel's
// first moment: M_nn / 2 with the plain sum (the lattice's M_nn = 0.974 at h = 1.3 dx), the
// continuum's 1/2 with the correction, as the corrected pressure force of the bulk is
// exact (testSurfaceTension).
template <int Dim>
void colourGradients(const ParticleSet<Dim>& particles, const NeighbourList& neighbours,
                     std::vector<Eigen::Matrix<Real, Dim, 1>>& gradient,
                     const Eigen::Matrix<Real, Dim, Dim>* correction = nullptr) {
    using Vector = Eigen::Matrix<Real, Dim, 1>;
    const std::size_t n = particles.size();
    gradient.resize(n);
    const std::uint8_t* isFluid = particles.isFluid.data();
    const Vector* position = particles.position.data();
    const Real* volume = perParticleValues<Real>(
        neighbours, n, [&](std::size_t i) { return particles.mass[i] / particles.density[i]; });
    const auto pair = [&](std::size_t i, std::uint32_t j, Real F) {
        if (!(isFluid[i] && isFluid[j])) return PairTerms<Vector>{Vector::Zero(), Vector::Zero()};
        const Vector rij = position[i] - position[j];
        if (correction) {
            const Vector gradW = correctedGradient(correction, isFluid, i, j, Vector(F * rij));
            return PairTerms<Vector>{volume[j] * gradW, -volume[i] * gradW};
        }
        return PairTerms<Vector>{(volume[j] * F) * rij, (volume[i] * F) * Vector(-rij)};
    };
    sumOverPairs(neighbours, Vector::Zero().eval(), [&](std::size_t i) { return isFluid[i] != 0; }, pair,
                 [&](std::size_t i, const Vector& sum) {
                     gradient[i] = isFluid[i] ? sum : Vector::Zero();
                     return Real(0);
                 });
}

// F_i = sum over the fluid neighbours j of model.pairForce(i, j, r_ij): the force of a
// pairwise model (akinci, pairwise); walls take no part in cohesion.
template <class Model, int Dim>
Eigen::Matrix<Real, Dim, 1> sumOfFluidPairForces(const Model& model, const ParticleSet<Dim>& p, std::size_t i,
                                                   const NeighbourList::Neighbours& list) {
    Eigen::Matrix<Real, Dim, 1> force = Eigen::Matrix<Real, Dim, 1>::Zero();
    for (std::uint32_t k = 0; k < list.count; ++k) {
        const std::uint32_t j = list.index[k];
        if (p.isFluid[j]) force += model.pairForce(p, i, j, p.position[i] - p.position[j]);
    }
    return force;
}

// akinci: the force of j on i (Akinci 2013, eq. 1, 4, 5; normals eq. 3)
//   F_ij = K_ij [ -gamma m_i m_j C(r_ij) r_ij / |r_ij|  -  gamma m_i (n_i - n_j) ],
//   K_ij = 2 rho0 / (rho_i + rho_j),  n_i = h_c sum_j V_j grad_j W_ij = -h_c grad c_i.
// The normal is taken pointing out of the fluid: with it the curvature term pulls a
// surface particle into a convex fluid and along the surface towards its neighbours, which
// is what the paper says the term does (it minimises the curvature); with the opposite sign
// it pushes them out and apart (testSurfaceTension checks the sign on a disc). F_ji = -F_ij for equal masses: momentum is conserved.
template <int Dim>
struct AkinciSurfaceTension {
    using Vector = Eigen::Matrix<Real, Dim, 1>;

    AkinciSurfaceTension(Real gamma, Real rho0, Real support)
        : gamma(gamma), rho0(rho0), cohesion(support) {}

    // The normals' pre-pass, for the positions of the step.
    void prepare(const ParticleSet<Dim>& particles, const NeighbourList& neighbours) {
        colourGradients(particles, neighbours, normal);
        const Real scale = -cohesion.supportRadius;
        for (Vector& n : normal) n *= scale;
    }

    // F_ij / m_i and F_ji / m_j of the fluid pair (i, j), the accelerations the momentum
    // sweep adds (sph/Interaction.hpp, `surfacePairs`): K_ij is symmetric, the curvature term
    // changes sign with n_i - n_j and the cohesion with r_ij.
    // One square root and one division a pair: K_ij and the cohesion's 1 / r share it,
    //   gamma K_ij = 2 gamma rho0 r q,  gamma K_ij C(r) / r = 2 gamma rho0 C(r) q,
    //   q = 1 / ((rho_i + rho_j) r);
    // r = 0 (coincident particles) keeps K alone.
    PairTerms<Vector> pairAccelerations(const ParticleSet<Dim>& p, std::size_t i, std::size_t j,
                                        const Vector& rij) const {
        const Real r = rij.norm();
        const Real densitySum = p.density[i] + p.density[j];
        const Vector difference = normal[i] - normal[j];
        if (!(r > Real(0))) {
            const Real gammaK = Real(2) * gamma * rho0 / densitySum;
            return {-gammaK * difference, gammaK * difference};
        }
        const Real scale = Real(2) * gamma * rho0 / (densitySum * r);
        const Real gammaK = scale * r;
        const Real cohesionTerm = scale * cohesion.value(r);  // gamma K_ij C / r
        return {-gammaK * difference - (cohesionTerm * p.mass[j]) * rij,
                gammaK * difference + (cohesionTerm * p.mass[i]) * rij};
    }

    // F_ij and F_ji: each side's acceleration times its own mass.
    PairTerms<Vector> pairTerms(const ParticleSet<Dim>& p, std::size_t i, std::size_t j, const Vector& rij) const {
        const PairTerms<Vector> a = pairAccelerations(p, i, j, rij);
        return {p.mass[i] * a.toI, p.mass[j] * a.toJ};
    }

    Vector pairForce(const ParticleSet<Dim>& p, std::size_t i, std::size_t j, const Vector& rij) const {
        return pairTerms(p, i, j, rij).toI;
    }

    Vector forceOn(const ParticleSet<Dim>& p, std::size_t i, const NeighbourList::Neighbours& list) const {
        return sumOfFluidPairForces(*this, p, i, list);
    }

    Real gamma, rho0;
    AkinciCohesionKernel<Dim> cohesion;
    std::vector<Vector> normal;
};

// pairwise: the seed code's cohesion, as a force, F_i = -alpha sum_j m_j (x_i - x_j) W_ij
// (a_i = F_i / m_i as the seed wrote it); antisymmetric for equal masses.
template <int Dim, class Kernel>
struct PairwiseCohesion {
    using Vector = Eigen::Matrix<Real, Dim, 1>;

    PairwiseCohesion(Real alpha, const Kernel& kernel) : alpha(alpha), kernel(kernel) {}

    void prepare(const ParticleSet<Dim>&, const NeighbourList&) {}

    PairTerms<Vector> pairTerms(const ParticleSet<Dim>& p, std::size_t i, std::size_t j, const Vector& rij) const {
        const Real W = kernel.value(rij.norm());
        return {(-alpha * p.mass[j] * W) * rij, (alpha * p.mass[i] * W) * rij};
    }

    Vector pairForce(const ParticleSet<Dim>& p, std::size_t i, std::size_t j, const Vector& rij) const {
        return pairTerms(p, i, j, rij).toI;
    }

    Vector forceOn(const ParticleSet<Dim>& p, std::size_t i, const NeighbourList::Neighbours& list) const {
        return sumOfFluidPairForces(*this, p, i, list);
    }

    Real alpha;
    Kernel kernel;
};

// csf: the continuum surface force for a single fluid in void (Morris 2000, eq. 12-16),
//   F_i = 2 sigma kappa_i grad c_i V_i,
// with grad c the colour gradient (into the fluid, magnitude the surface delta) and the
// curvature kappa = -div(n^), n^ = grad c / |grad c|, in the normalised form of Adami, Hu &
// Adams (2010, eq. 20), kappa_i = -Dim sum_j (n^_j - n^_i) . grad_i W_ij V_j /
// sum_j |r_ij| |grad_i W_ij| V_j, which is exact for a linear field when the neighbours'
// offsets are isotropic. At a free surface they are not: the neighbours with a normal
// (|grad c| > threshold / h, Morris 2000 sec. 3.1) form a shell one or two spacings thick
// along the surface, and Adami's form gives Dim / (Dim - 1) times the curvature and more
// (measured on a lattice disc: 2.4 / R at R = 20 dx, 2.9 / R at 40 dx). The gradient of a
// unit normal field is tangential on both sides (n^ . grad n^ = 0, and n^ does not change
// along itself for the normal of a distance function), so only the tangential offsets
// r_t = r_ij - (r_ij . n^_i) n^_i see it, and the normalisation is taken over them:
//   kappa_i = -(Dim - 1) sum_j (n^_j - n^_i) . grad_i W_ij V_j / sum_j |r_t|^2 |F_ij| V_j,
// F_ij = |grad_i W_ij| / |r_ij|: exact for a circle or sphere with any shell thickness, and
// for a linear normal field whatever the neighbours' spread across the surface.
// The factor 2: the smoothed colour of a flat surface is antisymmetric about the surface,
// c(s) + c(-s) = 1 for a symmetric kernel, so the fluid side, the only one with particles,
// holds exactly half of the integral of |grad c| across it (which is 1); doubling the force
// density there restores the jump sigma kappa. (doc/surface-tension.md; the Laplace jump of
// tutorials/surfaceTension/staticDroplet2D measures it.)
// correctedColourGradient (`correction kernelGradient;` in surfaceTension): grad c with the
// pair-mean corrected kernel gradient (colourGradients), L_i of these positions computed
// here; for runs whose pressure term is corrected too (pressureGradient in sphSchemes):
// the plain sum of the lattice adds up to 0.974 of the colour jump across the surface, as
// the plain pressure force is 0.974 of grad p, so the two errors cancel in the Laplace jump;
// correcting only the pressure lowers the jump (by 2.8-4% measured on staticDroplet2D at
// R/dx 10-20, doc/validation.md session 8, against the 2.6% of that factor alone).
// Two options (doc/validation.md, "csf: the curvature at the interface (session 11)"), both
// off by default:
//  - interface curvature (`curvature interface;`): kappa_i above is that of the level surface
//    through particle i, 1 / r_i on a disc, and the force is doubled over the fluid half of
//    the colour's layer, which lies inside the interface: the jump comes out sigma / (R - e)
//    with e of about half a spacing (measured: the outer ring of a ring disc at 1.057 / R,
//    1.027, 1.013 at R/dx 10, 20, 40). Moving each curvature out to the interface, along
//    the particle's depth d_i below it, kappa_I = kappa_i / (1 + kappa_i d_i / (Dim - 1))
//    (parallel surfaces of a sphere or circle), with d_i the depth at which a flat
//    interface's colour equals i's kernel sum c_i = sum_j V_j W_ij
//    (sph/FlatInterfaceColour.hpp), leaves an error of second order. c_i resolves d_i to
//    about h; deeper particles are taken at h.
//  - extended curvature (`extendCurvature yes;`): a particle whose colour gradient is below
//    the normal threshold has no normal and so, above, no force, although its grad c is part
//    of the layer's colour (2-5% of it at R/dx 10-40, independent of dx: session 8's
//    decomposition). With the option it takes the Shepard mean of its neighbours' curvatures
//    (those with a normal; weights V_j |F_ij|) and carries the force of its own grad c.
template <int Dim>
struct ContinuumSurfaceForce {
    using Vector = Eigen::Matrix<Real, Dim, 1>;
    static constexpr Real normalThreshold = 0.1;  // |grad c| h above which a particle has a normal

    ContinuumSurfaceForce(Real sigma, Real h) : sigma(sigma), minimumGradient(normalThreshold / h) {}

    void prepare(const ParticleSet<Dim>& particles, const NeighbourList& neighbours) {
        if (correctedColourGradient) {
            kernelGradientCorrections(particles, neighbours, colourCorrection);
            colourGradients(particles, neighbours, gradient, colourCorrection.data());
        } else {
            colourGradients(particles, neighbours, gradient);
        }
        const std::size_t n = particles.size();
        unitNormal.resize(n);
        hasNormal.resize(n);
        curvature.assign(n, 0.0);
        for (std::size_t i = 0; i < n; ++i) {
            const Real length = gradient[i].norm();
            hasNormal[i] = length > minimumGradient ? 1 : 0;
            unitNormal[i] = hasNormal[i] ? Vector(gradient[i] / length) : Vector::Zero();
        }
        if (correctNormals) correctNormals(particles, neighbours, gradient, unitNormal, hasNormal);
        // (divergence, normalisation) of kappa_i, over either storage of the list: the pair's
        // terms for j are i's with i and j swapped (r_ji = -r_ij, the same F).
        const std::uint8_t* isFluid = particles.isFluid.data();
        const Vector* position = particles.position.data();
        const Real* volume = perParticleValues<Real>(
            neighbours, n, [&](std::size_t i) { return particles.mass[i] / particles.density[i]; });
        const auto terms = [&](std::size_t i, std::size_t j, const Vector& rij, Real F) {
            const Real along = rij.dot(unitNormal[i]);  // grad_i W_ij = F r_ij, F <= 0
            return Eigen::Vector2d(volume[j] * F * (unitNormal[j] - unitNormal[i]).dot(rij),
                                   -(volume[j] * F * (rij.squaredNorm() - along * along)));
        };
        const auto pair = [&](std::size_t i, std::uint32_t j, Real F) {
            if (!(isFluid[i] && isFluid[j] && hasNormal[i] && hasNormal[j]))
                return PairTerms<Eigen::Vector2d>{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
            const Vector rij = position[i] - position[j];
            return PairTerms<Eigen::Vector2d>{terms(i, j, rij, F), terms(j, i, Vector(-rij), F)};
        };
        sumOverPairs(neighbours, Eigen::Vector2d::Zero().eval(), [&](std::size_t i) { return hasNormal[i] != 0; },
                     pair, [&](std::size_t i, const Eigen::Vector2d& sums) {
                         const Real divergence = sums[0], normalisation = sums[1];
                         curvature[i] =
                             hasNormal[i] && normalisation > Real(0) ? -(Dim - 1) * divergence / normalisation : Real(0);
                         return Real(0);
                     });
        if (interfaceColour) moveCurvaturesToTheInterface(particles, neighbours, volume);
        if (extendCurvature) extendCurvatures(particles, neighbours, volume);
    }

    // `curvature interface;` with this kernel.
    template <class Kernel>
    void useInterfaceCurvature(const Kernel& kernel) {
        interfaceColour.emplace(kernel);
        kernelValue = [kernel](Real r) { return kernel.value(r); };
        deepestDepth = kernel.h;
    }

    Vector forceOn(const ParticleSet<Dim>& p, std::size_t i, const NeighbourList::Neighbours&) const {
        if (!hasNormal[i] && !extendCurvature) return Vector::Zero();
        return (Real(2) * sigma * curvature[i] * p.mass[i] / p.density[i]) * gradient[i];
    }

    // `curvature interface;`: kappa_i / (1 + kappa_i d_i / (Dim - 1)) for the particles with a
    // normal, d_i = min(interfaceColour->depth(c_i), h), c_i = V_i W(0) + sum_j V_j W_ij
    // (fluid j). Past h the flat profile is nearly flat (at h = 1.3 dx: c = 0.762 at 0.5 dx,
    // 0.925 at 1 dx, 0.987 at 1.5 dx) while the particles' sums scatter about it by a percent
    // (a lattice's bulk sum is 1.0105, which would read as the support radius): the depth is
    // not resolved there and is taken as h.
    void moveCurvaturesToTheInterface(const ParticleSet<Dim>& particles, const NeighbourList& neighbours,
                                      const Real* volume) {
        const std::uint8_t* isFluid = particles.isFluid.data();
        const Vector* position = particles.position.data();
        const auto pair = [&](std::size_t i, std::uint32_t j, Real) {
            if (!(isFluid[i] && isFluid[j])) return PairTerms<Real>{Real(0), Real(0)};
            const Real w = kernelValue((position[i] - position[j]).norm());
            return PairTerms<Real>{volume[j] * w, volume[i] * w};
        };
        const Real self = kernelValue(Real(0));
        depth.assign(particles.size(), Real(0));
        sumOverPairs(neighbours, Real(0), [&](std::size_t i) { return hasNormal[i] != 0; }, pair,
                     [&](std::size_t i, Real sum) {
                         if (!hasNormal[i]) return Real(0);
                         depth[i] = std::min(interfaceColour->depth(sum + volume[i] * self), deepestDepth);
                         // A particle outside a small drop's interface (d_i < 0) could make the
                         // denominator vanish: the shift is kept to at most doubling kappa.
                         const Real stretch =
                             std::max(Real(0.5), Real(1) + curvature[i] * depth[i] / Real(Dim - 1));
                         curvature[i] /= stretch;
                         return Real(0);
                     });
    }

    // `extendCurvature yes;`: the fluid particles without a normal take the mean curvature of
    // their neighbours that have one, sum_j V_j |F_ij| kappa_j / sum_j V_j |F_ij| (0 with
    // none in reach).
    void extendCurvatures(const ParticleSet<Dim>& particles, const NeighbourList& neighbours, const Real* volume) {
        const std::uint8_t* isFluid = particles.isFluid.data();
        using Sums = Eigen::Matrix<Real, 2, 1>;
        const auto pair = [&](std::size_t i, std::uint32_t j, Real F) {
            Sums toI = Sums::Zero(), toJ = Sums::Zero();
            if (isFluid[i] && isFluid[j]) {
                if (hasNormal[j]) toI = Sums(-volume[j] * F * curvature[j], -volume[j] * F);
                if (hasNormal[i]) toJ = Sums(-volume[i] * F * curvature[i], -volume[i] * F);
            }
            return PairTerms<Sums>{toI, toJ};
        };
        const auto takes = [&](std::size_t i) { return isFluid[i] && !hasNormal[i]; };
        sumOverPairs(neighbours, Sums::Zero().eval(), takes, pair, [&](std::size_t i, const Sums& sums) {
            if (takes(i)) curvature[i] = sums[1] > Real(0) ? sums[0] / sums[1] : Real(0);
            return Real(0);
        });
    }

    Real sigma, minimumGradient;
    bool correctedColourGradient = false;
    // `curvature interface;`: the flat interface's colour profile and the kernel W(r) for c_i.
    std::optional<FlatInterfaceColour<Dim>> interfaceColour;
    std::function<Real(Real)> kernelValue;
    Real deepestDepth = 0;         // h: the deepest d_i that c_i resolves
    bool extendCurvature = false;  // `extendCurvature yes;`
    std::vector<Real> depth;       // d_i of the particles with a normal (interface curvature)
    std::vector<Eigen::Matrix<Real, Dim, Dim>> colourCorrection;  // its L_i
    // Applied to grad c, the unit normals and hasNormal after they are computed, before the
    // curvature: the walls' contact-angle condition (sph/WallContactAngle.hpp); empty: none.
    std::function<void(const ParticleSet<Dim>&, const NeighbourList&, std::vector<Vector>&, std::vector<Vector>&,
                       std::vector<std::uint8_t>&)>
        correctNormals;
    std::vector<Vector> gradient, unitNormal;
    std::vector<std::uint8_t> hasNormal;
    std::vector<Real> curvature;
};

// a_i += F_i / m_i for every fluid particle, F_i = force(i, its neighbours); returns the
// largest |a_i| of the fluid afterwards (the force time-step limit). The one sweep of the
// surface forces (this file's models, and adhesion with them: sph/Adhesion.hpp).
template <int Dim, class Force>
Real addFluidForces(ParticleSet<Dim>& particles, const NeighbourList& neighbours, const Force& force) {
    const std::size_t n = particles.size();
    Real largest2 = 0.0;
#pragma omp parallel for schedule(dynamic, NeighbourList::blockSize) reduction(max : largest2)
    for (std::size_t i = 0; i < n; ++i) {
        if (!particles.isFluid[i]) continue;
        particles.acceleration[i] += force(i, neighbours.of(i)) / particles.mass[i];
        largest2 = std::max(largest2, particles.acceleration[i].squaredNorm());
    }
    return std::sqrt(largest2);
}

// A model whose force is a sum of pair forces given for both particles of a pair.
template <class Model, int Dim>
concept PairSurfaceModel = requires(const Model& model, const ParticleSet<Dim>& p, const Eigen::Matrix<Real, Dim, 1>& r) {
    { model.pairTerms(p, std::size_t{0}, std::size_t{0}, r) } -> std::same_as<PairTerms<Eigen::Matrix<Real, Dim, 1>>>;
};

// addFluidForces for pair forces, over either storage of the list (search/PairSums.hpp):
// F_i = sum of pairForce(i, j, r_ij).toI over i's pairs and of .toJ over the pairs where i
// is j; a_i += F_i / m_i for the fluid; returns the fluid's largest |a_i| after. pairForce
// gives every pair's terms, wall pairs included (zero where a model has none).
template <int Dim, class PairForce>
Real addFluidPairForces(ParticleSet<Dim>& particles, const NeighbourList& neighbours, const PairForce& pairForce) {
    using Vector = Eigen::Matrix<Real, Dim, 1>;
    const std::uint8_t* isFluid = particles.isFluid.data();
    const Vector* position = particles.position.data();
    const Real largest2 = sumOverPairs(
        neighbours, Vector::Zero().eval(), [&](std::size_t i) { return isFluid[i] != 0; },
        [&](std::size_t i, std::uint32_t j, Real) { return pairForce(i, j, Vector(position[i] - position[j])); },
        [&](std::size_t i, const Vector& force) {
            if (!isFluid[i]) return Real(0);
            particles.acceleration[i] += force / particles.mass[i];
            return particles.acceleration[i].squaredNorm();
        });
    return std::sqrt(largest2);
}

// The model's forces, after its pre-pass: pair by pair for a pair model (fluid pairs only),
// else each fluid particle's gather.
template <int Dim, class Model>
Real addSurfaceForces(ParticleSet<Dim>& particles, const NeighbourList& neighbours, Model& model) {
    model.prepare(particles, neighbours);
    if constexpr (PairSurfaceModel<Model, Dim>) {
        const std::uint8_t* isFluid = particles.isFluid.data();
        return addFluidPairForces(particles, neighbours, [&](std::size_t i, std::uint32_t j, const auto& rij) {
            using Vector = Eigen::Matrix<Real, Dim, 1>;
            if (!(isFluid[i] && isFluid[j])) return PairTerms<Vector>{Vector::Zero(), Vector::Zero()};
            return model.pairTerms(particles, i, j, rij);
        });
    } else {
        return addFluidForces(particles, neighbours, [&](std::size_t i, const NeighbourList::Neighbours& list) {
            return model.forceOn(particles, i, list);
        });
    }
}

}  // namespace meniscus

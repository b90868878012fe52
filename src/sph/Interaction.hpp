#pragma once
// The interaction passes: sweeps over neighbour pairs that compute every enabled rate.
// Each is one pair function given to search/PairSums.hpp, which runs it over a list that
// stores every pair in both rows (each particle gathers) or each pair once (the terms are
// added to both particles, through per-thread sums: the solver's list). The enabled terms are
// template parameters: a run pays only for what it uses.

#include "core/Real.hpp"
#include "core/VectorInstructions.hpp"
#include "particles/ParticleSet.hpp"
#include "search/NeighbourList.hpp"
#include "search/PairSums.hpp"
#include "sph/AkinciMomentumRowAvx512.hpp"
#include "sph/DensityDiffusion.hpp"
#include "sph/EquationOfState.hpp"
#include "sph/KernelCorrection.hpp"  // correctedGradient
#include "sph/Kernels.hpp"           // gradientWeight
#include "sph/SurfaceTension.hpp"    // AkinciSurfaceTension: its vector row
#include "sph/WallDensity.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <type_traits>
#include <vector>

namespace meniscus {

struct InteractionParameters {
    Real h = 0;
    Real c0 = 0;
    Real artificialAlpha = 0;  // Monaghan's alpha
    Real nu = 0;               // kinematic viscosity of the laminar term, m^2/s
    Real laminarEta2 = 0;      // eta^2 of the laminar term's r^2 + eta^2 (Morris: 0.01 h^2)
    Real diffusionDelta = 0;   // the delta of density diffusion (sph/DensityDiffusion.hpp)
    DensityDiffusionModel diffusionModel = DensityDiffusionModel::none;
};

// Separate density and force sweeps, because every integrator (Solver.cpp) advances the
// density with the newest velocity before the pressure is needed:
//
// densityRates: continuity (Monaghan 1992, eq. 3.5) for every particle,
//   drho_i/dt = sum_j m_j u_ij . grad_i W_ij
// with density diffusion (sph/DensityDiffusion.hpp), e.g. Molteni & Colagrossi's (2009,
// Comput. Phys. Commun. 180:861, eq. 8):
//   + delta h c0 sum_j 2 (rho_j - rho_i) r_ji . grad_i W_ij / r_ij^2 V_j.
// Wall particles ("dynamic" boundary, Crespo, Gomez-Gesteira & Dalrymple 2007, CMC 5:173)
// take their density from the same equation and their pressure from the equation of state
// (WallDensity::continuity). With the generalized wall (Adami, Hu & Adams 2012) their
// pressure and density are extrapolated from the fluid instead (sph/GeneralizedWall.hpp),
// so their rows are skipped (WallDensity::extrapolated, rate 0); fluid particles still see
// the walls in their own sum, with the wall velocity (0 for fixed walls).
// Density diffusion (every model) takes fluid-fluid pairs with dynamic walls, whose
// density is that of a compressed layer and not the fluid's. Extrapolated walls carry the fluid's own density
// field continued across the wall (rho(p_w), exact for a linear hydrostatic field), so
// their pairs are included: without them the diffusion sum of a particle near the bottom
// is truncated, and for the hydrostatic density gradient it does not vanish but lowers the
// density of the first fluid rows (measured in tutorials/hydrostatics/tank2D: -2.6% of
// rho0 g H in pressure at y = 0.06 with fluid-fluid pairs only). The same truncation is why
// Fourtakas et al. (2019, Comput. Fluids 190:346) subtract the hydrostatic density from
// the difference (model fourtakas); for molteniColagrossi the wall's extrapolated values
// complete the support instead, and fourtakas and antuono keep them for the same reason.
//
// accelerations: momentum (Monaghan 1992, eq. 3.2 and 4.1), for fluid particles,
//   du_i/dt = -sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) grad_i W_ij + g
// (p_i counted as max(p_i, 0) when j is a wall particle: walls never pull, see below)
// with Monaghan's artificial viscosity (1992, eq. 4.2), for u_ij . r_ij < 0:
//   Pi_ij = -alpha c0 mu_ij / rho_ij,  mu_ij = h u_ij . r_ij / (r_ij^2 + 0.01 h^2),
//   rho_ij = (rho_i + rho_j) / 2.
// or the laminar viscosity of Morris, Fox & Zhu (1997, J. Comput. Phys. 136:214, eq. 8),
//   + sum_j m_j (mu_i + mu_j) r_ij . grad_i W_ij / (rho_i rho_j (r_ij^2 + 0.01 h^2)) u_ij,
// mu = rho nu, i.e. m_j nu (rho_i + rho_j) / (rho_i rho_j) F_ij r_ij^2 / (r_ij^2 + eta^2) u_ij.
// eta^2 = 0.01 h^2 (`viscosity { model laminar; form morris; }`, the default) or 0 (`form
// unregularised;`). F_ij = W'(r)/r is finite at r = 0 for every kernel here (W'(0) = 0), so
// eta guards no division; it only scales pair j by r^2 / (r^2 + eta^2), which on a lattice
// takes 0.7% off the Laplacian of the quintic spline at h = dx (the sum is 0.9940 of it
// with eta, 1.0008 without; 0.9% at h = 2 dx; 1.1% for Wendland C2 at 1.3 dx) at every
// resolution. The unregularised sum is the pair form of
// Espanol & Revenga (2003, Phys. Rev. E 67:026705) and Hu & Adams (2006, J. Comput. Phys.
// 213:844), written with F = W'/r; doc/design-decisions.md has the measurements.
// Against a wall particle u_j is the velocity the wall shows the viscous term: with
// generalized walls the extrapolated u_w of Adami 2012 (eqs. 22-23, sph/GeneralizedWall.hpp,
// `wallVelocity`), with dynamic walls the wall's own velocity (no-slip at the wall
// particles, as DualSPHysics does).
// Both sweeps read the step's neighbour list (search/NeighbourList.hpp), built from the same
// positions, in the cell list's candidate order, with the pair weight
// F_ij = dW/dr(r_ij) / r_ij, so that grad_i W_ij = F_ij r_ij (gradientWeight below): the
// kernel, its square root and its division are evaluated once per pair and step, in a
// vectorised loop, instead of once in each sweep. The list holds no wall-wall pair (fixed
// walls exchange nothing). With a two-sided list the density sweep needs nothing more from
// a wall's row and the force sweep visits fluid rows only; with the solver's pair-once list
// (PairStorage::once) every row is read, since a wall's row carries its pairs with the
// fluid, and the terms a wall particle would get are dropped where it has none (finish).
//
// Loops over particles are scheduled dynamically in blocks of the list's block size: wall
// particles cost little and a thread may lose its core to another process on a shared
// machine; static halves leave the other thread idle in both cases.
// How wall particles get their density: WallDensity (sph/WallDensity.hpp). The diffusion
// term of each model and the pairs it takes: sph/DensityDiffusion.hpp; `inputs` carries
// what antuono (the gradient pre-pass) and fourtakas (equation of state, gravity) need.
// `correction`: with Corrected, L_i of every particle (sph/KernelCorrection.hpp): the
// continuity term takes the same corrected gradient as the pressure term of `accelerations`,
// so that the pressure's work in the momentum equation and the compression's in the
// continuity equation cancel pair by pair (the energy balance of the plain scheme).
template <int Dim, DensityDiffusionModel Diffusion, WallDensity Walls = WallDensity::continuity, bool Corrected = false>
void densityRates(ParticleSet<Dim>& particles, const NeighbourList& neighbours,
                  const InteractionParameters& parameters,
                  const DensityDiffusionInputs<Dim>& inputs = {},
                  const Eigen::Matrix<Real, Dim, Dim>* correction = nullptr) {
    using Vector = Eigen::Matrix<Real, Dim, 1>;
    // The diffusion term only exists for a model: `none` instantiates no diffusion code.
    struct NoDiffusion {};
    using Term = std::conditional_t<Diffusion == DensityDiffusionModel::none, NoDiffusion,
                                    DensityDiffusionTerm<Dim, Diffusion>>;
    [[maybe_unused]] const Term diffusion = [&]() -> Term {
        if constexpr (Diffusion == DensityDiffusionModel::none) return NoDiffusion{};
        else return Term(particles, parameters.h, parameters.c0, parameters.diffusionDelta, inputs);
    }();

    const Vector* position = particles.position.data();
    const Vector* velocity = particles.velocity.data();
    const Real* mass = particles.mass.data();
    [[maybe_unused]] const Real* density = particles.density.data();
    const std::uint8_t* isFluid = particles.isFluid.data();
    Real* densityRate = particles.densityRate.data();
    // V_j = m_j / rho_j of the diffusion term, once per particle and sweep: no division by a
    // particle's value in a pair (benchmarks/results/throughput.md, session 6).
    [[maybe_unused]] const Real* volume = nullptr;
    if constexpr (Diffusion != DensityDiffusionModel::none)
        volume = perParticleValues<Real>(neighbours, particles.size(),
                                           [&](std::size_t i) { return mass[i] / density[i]; });

    // The pair's continuity terms, m_j u_ij . grad_i W_ij for i and m_i u_ji . grad_j W_ji
    // (the same dot product) for j, and its diffusion, antisymmetric in i and j
    // (DensityDiffusionTerm::antisymmetric).
    const auto pair = [&](std::size_t i, std::uint32_t j, Real F) {
        const Vector rij = position[i] - position[j];
        Real uDotGradW;
        if constexpr (Corrected)
            uDotGradW = (velocity[i] - velocity[j]).dot(correctedGradient(correction, isFluid, i, j, Vector(rij * F)));
        else
            uDotGradW = (velocity[i] - velocity[j]).dot(rij * F);
        PairTerms<Real> terms{mass[j] * uDotGradW, mass[i] * uDotGradW};
        if constexpr (Diffusion != DensityDiffusionModel::none) {
            if (diffusesWith<Walls>(isFluid[i] != 0, isFluid[j] != 0)) {
                const Real common = diffusion.antisymmetric(i, j, rij, F);
                terms.toI += common * volume[j];
                terms.toJ -= common * volume[i];
            }
        }
        return terms;
    };
    const auto integrated = [&](std::size_t i) { return Walls == WallDensity::continuity || isFluid[i] != 0; };
    sumOverPairs(neighbours, Real(0), integrated, pair, [&](std::size_t i, Real rate) {
        densityRate[i] = integrated(i) ? rate : Real(0);
        return Real(0);
    });
}

// The largest acceleration of the fluid particles, for the time step.
struct MotionBounds {
    Real maxAcceleration = 0;
};

// No pair term beyond the momentum equation's own: the default of accelerations, with which
// it compiles to the sweep of a run without surface tension (issue 8: pay for what you use).
template <int Dim>
struct NoPairAccelerations {};

// `bodyAcceleration`: gravity plus the constant body force (constant/bodyForce).
// `wallVelocity`: per particle, the velocity of a wall particle in the laminar term (read for
// wall neighbours only); nullptr: the particles' own velocity (dynamic walls).
// `correction`: with Corrected, L_i of every particle (sph/KernelCorrection.hpp), applied to
// the pressure term as (L_i + L_j) / 2 grad_i W_ij (L_i alone against a wall).
// `surfacePairs`: a surface-tension model whose pair accelerations of the fluid pairs,
// pairAccelerations(particles, i, j, r_ij) -> {F_ij / m_i, F_ji / m_j}, are added in this
// sweep: Akinci's (sph/SurfaceTension.hpp, its normals prepared), which then needs no sweep
// of its own (session 13: one pass over the list, its positions and its sums fewer,
// benchmarks/results/throughput.md); nullptr with NoPairAccelerations: none.
template <int Dim, bool ArtificialViscosity, bool LaminarViscosity = false, bool Corrected = false,
          class SurfacePairs = NoPairAccelerations<Dim>>
MotionBounds accelerations(ParticleSet<Dim>& particles, const NeighbourList& neighbours,
                           const InteractionParameters& parameters,
                           const Eigen::Matrix<Real, Dim, 1>& bodyAcceleration,
                           const Eigen::Matrix<Real, Dim, 1>* wallVelocity = nullptr,
                           const Eigen::Matrix<Real, Dim, Dim>* correction = nullptr,
                           const SurfacePairs* surfacePairs = nullptr) {
    using Vector = Eigen::Matrix<Real, Dim, 1>;
    [[maybe_unused]] const Real nu = parameters.nu;
    [[maybe_unused]] const Real eta2 = Real(0.01) * parameters.h * parameters.h;
    [[maybe_unused]] const Real laminarEta2 = parameters.laminarEta2;
    [[maybe_unused]] const Real viscosityFactor = parameters.artificialAlpha * parameters.c0 * parameters.h;

    const Vector* position = particles.position.data();
    const Vector* velocity = particles.velocity.data();
    const Real* density = particles.density.data();
    const Real* pressure = particles.pressure.data();
    const Real* mass = particles.mass.data();
    const std::uint8_t* isFluid = particles.isFluid.data();
    Vector* acceleration = particles.acceleration.data();
    [[maybe_unused]] const Vector* viscousWallVelocity = wallVelocity ? wallVelocity : velocity;
    // What the pairs would otherwise divide by, once per particle and sweep: p / rho^2, the
    // same with p >= 0 (against a wall, below), and with the laminar term 1 / rho. The
    // division by rho_ij (artificial viscosity) and by r^2 + eta^2 remain: they belong to
    // the pair.
    struct PressureTerms {
        Real pressureTerm;      // p / rho^2
        Real wallPressureTerm;  // max(p, 0) / rho^2
    };
    struct PressureAndDensityTerms : PressureTerms {
        Real inverseDensity;
        Real unused;  // 32 bytes: two to a cache line
    };
    using ParticleTerms = std::conditional_t<LaminarViscosity, PressureAndDensityTerms, PressureTerms>;
    const ParticleTerms* terms = perParticleValues<ParticleTerms>(neighbours, particles.size(), [&](std::size_t i) {
        const Real rho = density[i];
        ParticleTerms values{};
        values.pressureTerm = pressure[i] / (rho * rho);
        values.wallPressureTerm = std::max(Real(0), pressure[i]) / (rho * rho);
        if constexpr (LaminarViscosity) values.inverseDensity = Real(1) / rho;
        return values;
    });

    // The pair's momentum terms: -m_j (...) grad_i W_ij for i, +m_i (...) grad_i W_ij for j
    // (grad_j W_ji = -grad_i W_ij, the bracket symmetric). Against a wall particle, a fluid
    // particle's tension (p < 0, pressure noise at a free surface running down a wall) counts
    // as 0: with p_w >= 0 (GeneralizedWall.hpp) the wall then never pulls fluid in. Without it
    // a surface particle of the 2D dam break at L/50 was drawn 0.005 m into the left wall at
    // t = 0.6 s (p_i = -381 Pa, u_x = -0.18 m/s) and stayed there; with it, no crossing in the
    // run. Walls are fixed: their terms are computed and dropped (finish).
    const auto pair = [&](std::size_t i, std::uint32_t j, Real F) {
        const Vector rij = position[i] - position[j];
        const Vector gradW = rij * F;
        const ParticleTerms& particleI = terms[i];
        const ParticleTerms& particleJ = terms[j];
        const bool fluidI = isFluid[i] != 0, fluidJ = isFluid[j] != 0;
        const Real termI = fluidI && !fluidJ ? particleI.wallPressureTerm : particleI.pressureTerm;
        const Real termJ = fluidJ && !fluidI ? particleJ.wallPressureTerm : particleJ.pressureTerm;
        Real factor = termI + termJ;
        PairTerms<Vector> sums;
        if constexpr (Corrected) {
            const Vector correctedGradW = correctedGradient(correction, isFluid, i, j, gradW);
            sums = {-(mass[j] * factor) * correctedGradW, (mass[i] * factor) * correctedGradW};
            factor = 0;
        }
        if constexpr (ArtificialViscosity) {
            // One division: mu_ij / rho_ij = h u.r / ((r^2 + 0.01 h^2) (rho_i + rho_j) / 2).
            const Real uDotR = (velocity[i] - velocity[j]).dot(rij);
            if (uDotR < Real(0))
                factor -= viscosityFactor * uDotR /
                          ((rij.squaredNorm() + eta2) * (Real(0.5) * (density[i] + density[j])));
        }
        if constexpr (Corrected) {
            sums.toI -= (mass[j] * factor) * gradW;
            sums.toJ += (mass[i] * factor) * gradW;
        } else {
            sums = {-(mass[j] * factor) * gradW, (mass[i] * factor) * gradW};
        }
        if constexpr (LaminarViscosity) {
            // u_j of a wall particle: the velocity it shows the viscous term.
            const Vector ui = fluidI ? velocity[i] : viscousWallVelocity[i];
            const Vector uj = fluidJ ? velocity[j] : viscousWallVelocity[j];
            const Real r2 = rij.squaredNorm();
            // (rho_i + rho_j) / (rho_i rho_j) = 1 / rho_i + 1 / rho_j.
            const Real common =
                nu * (particleI.inverseDensity + particleJ.inverseDensity) * F * r2 / (r2 + laminarEta2);
            const Vector uij = ui - uj;
            sums.toI += (mass[j] * common) * uij;
            sums.toJ -= (mass[i] * common) * uij;
        }
        if constexpr (!std::is_same_v<SurfacePairs, NoPairAccelerations<Dim>>) {
            if (fluidI && fluidJ) {
                const PairTerms<Vector> surface = surfacePairs->pairAccelerations(particles, i, j, rij);
                sums.toI += surface.toI;
                sums.toJ += surface.toJ;
            }
        }
        return sums;
    };
    // The maximum is taken here, while the values are in cache, instead of in a pass of its own.
    const auto fluid = [&](std::size_t i) { return isFluid[i] != 0; };
    const auto finish = [&](std::size_t i, const Vector& sum) {
        if (!isFluid[i]) {
            acceleration[i].setZero();
            return Real(0);
        }
        acceleration[i] = sum + bodyAcceleration;
        return acceleration[i].squaredNorm();
    };
#if MENISCUS_SWEEP_AVX512
    // Akinci's fused sweep eight pairs at a time (sph/AkinciMomentumRowAvx512.hpp) where the
    // vector row covers the run: laminar viscosity, no correction, a pair-once list of fluid
    // particles only (no walls, no periodic ghosts), as cubeToSphere3D and the free drops.
    if constexpr (std::is_same_v<SurfacePairs, AkinciSurfaceTension<Dim>> && LaminarViscosity && !ArtificialViscosity &&
                  !Corrected) {
        const std::size_t n = particles.size();
        if (surfacePairs && neighbours.eachPairOnce() && neighbours.size() == n &&
            std::memchr(isFluid, 0, n) == nullptr) {
            AkinciMomentumRowInputs inputs;
            inputs.position = position->data();
            inputs.velocity = velocity->data();
            inputs.normal = surfacePairs->normal.data()->data();
            inputs.mass = mass;
            inputs.density = density;
            static_assert(sizeof(ParticleTerms) % sizeof(double) == 0);
            inputs.pressureTerm = &terms->pressureTerm;
            inputs.inverseDensity = &terms->inverseDensity;
            inputs.termStride = static_cast<int>(sizeof(ParticleTerms) / sizeof(double));
            inputs.nu = nu;
            inputs.laminarEta2 = laminarEta2;
            inputs.twoGammaRho0 = 2 * surfacePairs->gamma * surfacePairs->rho0;
            inputs.cohesionSupport = surfacePairs->cohesion.supportRadius;
            inputs.cohesionConstant = surfacePairs->cohesion.constant;
            inputs.cohesionOffset = surfacePairs->cohesion.offset;
            const Real largest = sumOverRowsOnce(
                neighbours, Vector::Zero().eval(),
                [&](std::size_t i, const NeighbourList::Neighbours& row, const PairSink<Vector>& sink) {
                    return akinciMomentumRowAvx512<Dim>(i, row, inputs, sink);
                },
                finish);
            return {std::sqrt(largest)};
        }
    }
#endif
    const Real maxAcceleration2 = sumOverPairs(neighbours, Vector::Zero().eval(), fluid, pair, finish);
    return {std::sqrt(maxAcceleration2)};
}

// Fluid particles that have crossed a wall, counted from the step's neighbour list (which
// holds, for a fluid particle, every neighbour within the support, walls included).
// Criterion: the wall particles sit on the lattice of spacing dx and each stands for the
// cell of volume dx^Dim around it, so the wall's solid is the union of the squares (cubes)
// |x - x_w|_inf <= dx/2; its face toward the fluid lies dx/2 beyond the first wall layer.
// A fluid particle whose centre is inside one of these cells,
//   max_d |x_i - x_w|_d < dx/2  for some wall neighbour w,
// is inside the wall's solid. The cheaper "nearest wall particle closer than dx/2" tests
// the circle inscribed in the cell and misses a particle in the cell's corners (up to
// dx/sqrt(2) from the wall particle); a kernel-sum wall fraction flags fluid in a corner
// or at a free surface next to a wall, where the support is mostly wall without any
// crossing. At rest, fluid stands about dx from the
// first layer (the face at dx/2), so the margin is half a spacing.
struct WallCrossings {
    std::size_t count = 0;
    std::size_t first = 0;  // index of one crossed particle, when count > 0
};

template <int Dim>
WallCrossings fluidInsideWalls(const ParticleSet<Dim>& particles, const NeighbourList& neighbours,
                               Real spacing) {
    using Vector = Eigen::Matrix<Real, Dim, 1>;
    const std::size_t n = neighbours.size();
    const Real halfSpacing = Real(0.5) * spacing;
    const std::uint8_t* isFluid = particles.isFluid.data();
    std::vector<std::uint8_t> inside(n, 0);
    // Counts per particle of the wall cells it is in (a Real: the sums' type).
    const auto pair = [&](std::size_t i, std::uint32_t j, Real) {
        const Vector rij = particles.position[i] - particles.position[j];
        const Real in = isFluid[i] != isFluid[j] && rij.cwiseAbs().maxCoeff() < halfSpacing ? Real(1) : Real(0);
        return PairTerms<Real>{isFluid[i] ? in : Real(0), isFluid[j] ? in : Real(0)};
    };
    sumOverPairs(neighbours, Real(0), [&](std::size_t i) { return isFluid[i] != 0; }, pair,
                 [&](std::size_t i, Real cells) {
                     inside[i] = isFluid[i] && cells > 0;
                     return Real(0);
                 });
    std::size_t count = 0, first = n;
    for (std::size_t i = 0; i < n; ++i) {
        if (!inside[i]) continue;
        ++count;
        first = std::min(first, i);
    }
    return {count, count > 0 ? first : 0};
}

}  // namespace meniscus

// The neighbour list that stores each pair once (PairStorage::once, search/NeighbourList.hpp)
// and the sweeps that add each pair's terms to both particles (search/PairSums.hpp), against
// the list of both sides and its gathering sweeps, on a random cloud of fluid next to wall
// particles (2D and 3D), with 1 and 2 threads, and with periodic ghosts:
//  * the pair sets are the same (each pair of the two-sided list exactly once);
//  * every sweep of the solver gives the same rates to round-off: continuity with each
//    density-diffusion model and both wall models, momentum (artificial and laminar
//    viscosity), the generalized-wall extrapolation, summation density, shifting, the
//    renormalised gradient, the wall-crossing count, and the pair surface forces (Akinci's
//    normals and force, also as a term of the momentum sweep, on fluid alone too, where
//    the pair-once list takes the term's AVX-512 row; the pairwise cohesion,
//    Akinci's adhesion to the walls, the csf curvature; not with
//    ghosts, which surface tension does not run with). Tolerance: the largest difference
//    over the particles, at most 1e-12 of the largest magnitude of that rate (the sums hold
//    the same terms in another order; round-off is ~1e-16 of a term times ~30 terms). In
//    the float build (-DMENISCUS_REAL=float) that round-off is float's: 16 ulps (1.9e-6)
//    for the rates, worst measured 5.0 ulps (6.0e-7, Akinci's force; the largest |a| 1.8
//    ulps), and 64 ulps (7.6e-6) for the shift with the free-surface treatment, worst
//    measured 21 ulps (2.6e-6: the shift less its normal part, a difference), over 2D, 3D
//    and ghosts, 1 to 3 threads.

#include "particles/ParticleSet.hpp"
#include "search/CellList.hpp"
#include "search/NeighbourList.hpp"
#include "search/PeriodicHalo.hpp"
#include "sph/DensityDiffusion.hpp"
#include "sph/EquationOfState.hpp"
#include "sph/GeneralizedWall.hpp"
#include "sph/Interaction.hpp"
#include "sph/Kernels.hpp"
#include "sph/ParticleShifting.hpp"
#include "sph/SummationDensity.hpp"
#include "sph/Adhesion.hpp"
#include "sph/SurfaceTension.hpp"

#include "support/RoundOff.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace meniscus {
namespace {

constexpr double tolerance = test::roundOffFloor(1e-12, 16);
constexpr double surfaceShiftTolerance = test::roundOffFloor(1e-12, 64);
constexpr double dx = 0.01, rho0 = 1000.0;

template <class T>
double magnitude(const T& value) {
    if constexpr (std::is_arithmetic_v<T>) return std::abs(value);
    else return value.norm();
}

// max_i |a_i - b_i| / max_i |b_i| over the first n entries; NaN if a difference is NaN
// (std::max would drop it, and the comparison with the tolerance pass).
template <class T>
double relativeDifference(const std::vector<T>& a, const std::vector<T>& b, std::size_t n) {
    double difference = 0, scale = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double d = magnitude(T(a[i] - b[i]));
        difference = std::isnan(d) || std::isnan(difference) ? std::nan("") : std::max(difference, d);
        scale = std::max(scale, magnitude(b[i]));
    }
    return scale > 0 ? difference / scale : difference;
}

// A jittered lattice of fluid (cells x cells (x cells) spacings) on three layers of wall
// below and left of it (and behind, in 3D), with random velocities, densities and pressures.
template <int Dim>
struct Cloud {
    using Vector = RealVector<Dim>;
    ParticleSet<Dim> particles;
    WendlandC2<Dim> kernel{1.3 * dx};
    EquationOfState eos{EquationOfStateModel::tait, rho0, 20.0};
    CellList<Dim> cells{2};
    PeriodicHalo<Dim> halo;
    NeighbourList bothSides, once;
    std::size_t rows = 0;

    // wallLayers 0: fluid alone (a free drop).
    explicit Cloud(int side, std::array<bool, Dim> periodic = {}, int wallLayers = 3) {
        std::mt19937 random(42);
        std::uniform_real_distribution<double> unit(-1.0, 1.0);
        std::array<int, 3> low{}, high{};
        for (int d = 0; d < 3; ++d) {
            low[static_cast<std::size_t>(d)] = d < Dim && !periodic[static_cast<std::size_t>(std::min(d, Dim - 1))] ? -wallLayers : 0;
            high[static_cast<std::size_t>(d)] = d < Dim ? side : 1;
        }
        for (int z = low[2]; z < high[2]; ++z)
            for (int y = low[1]; y < high[1]; ++y)
                for (int x = low[0]; x < high[0]; ++x) {
                    const std::array<int, 3> c{x, y, z};
                    bool wall = false;
                    Vector position;
                    for (int d = 0; d < Dim; ++d) {
                        wall = wall || c[static_cast<std::size_t>(d)] < 0;
                        position[d] = (c[static_cast<std::size_t>(d)] + 0.5) * dx;
                    }
                    const std::size_t i = particles.size();
                    particles.resize(i + 1);
                    if (!wall)
                        for (int d = 0; d < Dim; ++d) position[d] += 0.2 * dx * unit(random);
                    particles.position[i] = position;
                    particles.isFluid[i] = wall ? 0 : 1;
                    particles.mass[i] = rho0 * std::pow(dx, Dim) * (1.0 + 0.05 * unit(random));
                    particles.density[i] = rho0 * (1.0 + 0.01 * unit(random));
                    particles.pressure[i] = 1e3 * unit(random);  // both signs: the wall clamp
                    for (int d = 0; d < Dim; ++d)
                        particles.velocity[i][d] = wall ? 0.0 : 0.5 * unit(random);
                }
        Vector lower = Vector::Constant(-wallLayers * dx), upper = Vector::Constant(side * dx);
        bool anyPeriodic = false;
        for (int d = 0; d < Dim; ++d) {
            if (periodic[static_cast<std::size_t>(d)]) lower[d] = 0.0;
            anyPeriodic = anyPeriodic || periodic[static_cast<std::size_t>(d)];
        }
        if (anyPeriodic) {
            halo = PeriodicHalo<Dim>(periodic, lower, upper);
            halo.build(particles, kernel.support());
        }
        rows = anyPeriodic ? halo.realCount() : particles.size();
        const Vector pad = Vector::Constant(2 * kernel.support());
        cells.setBounds(lower - pad, upper + pad, kernel.support(), 2);
        cells.build(particles.position, particles.isFluid.data());
        bothSides.build(cells, particles.position, kernel.support(), particles.isFluid.data(),
                        gradientWeight(kernel), rows, PairStorage::bothSides);
        once.build(cells, particles.position, kernel.support(), particles.isFluid.data(), gradientWeight(kernel),
                   rows, PairStorage::once);
    }

    // The pairs (i, j), i < j in index, of a list.
    std::set<std::pair<std::uint32_t, std::uint32_t>> pairs(const NeighbourList& list, std::size_t& stored) const {
        std::set<std::pair<std::uint32_t, std::uint32_t>> found;
        stored = 0;
        for (std::uint32_t i = 0; i < list.size(); ++i) {
            const NeighbourList::Neighbours n = list.of(i);
            stored += n.count;
            for (std::uint32_t k = 0; k < n.count; ++k) found.insert({std::min(i, n.index[k]), std::max(i, n.index[k])});
        }
        return found;
    }

    // Runs `sweep(list)` on a copy of the particles for each list, returns the two copies.
    template <class Sweep>
    std::pair<ParticleSet<Dim>, ParticleSet<Dim>> both(Sweep&& sweep) const {
        ParticleSet<Dim> a = particles, b = particles;
        sweep(a, once);
        sweep(b, bothSides);
        return {a, b};
    }
};

template <int Dim>
void expectSameRates(Cloud<Dim>& cloud) {
    using Vector = RealVector<Dim>;
    const std::size_t n = cloud.rows;
    InteractionParameters parameters;
    parameters.h = cloud.kernel.h;
    parameters.c0 = cloud.eos.c0;
    parameters.artificialAlpha = 0.1;
    parameters.nu = 1e-3;
    parameters.laminarEta2 = 0.01 * parameters.h * parameters.h;
    parameters.diffusionDelta = 0.1;
    Vector gravity = Vector::Zero();
    gravity[Dim - 1] = -9.81;

    // Pair sets.
    std::size_t storedOnce = 0, storedBoth = 0;
    const auto pairsOnce = cloud.pairs(cloud.once, storedOnce);
    const auto pairsBoth = cloud.pairs(cloud.bothSides, storedBoth);
    EXPECT_EQ(storedOnce, pairsOnce.size()) << "a pair stored twice in the once list";
    EXPECT_TRUE(pairsOnce == pairsBoth) << pairsOnce.size() << " pairs once, " << pairsBoth.size() << " both sides";
    EXPECT_GT(pairsBoth.size(), 5 * n);  // about 10 per fluid particle in 2D; no wall-wall pairs

    // Continuity and diffusion, every model and wall model.
    const auto densityFor = [&]<DensityDiffusionModel Model, WallDensity Walls>() {
        std::vector<Vector> gradientA, gradientB;
        const auto [a, b] = cloud.both([&](ParticleSet<Dim>& p, const NeighbourList& list) {
            std::vector<Vector>& gradient = &list == &cloud.once ? gradientA : gradientB;
            DensityDiffusionInputs<Dim> inputs;
            inputs.eos = &cloud.eos;
            inputs.gravity = gravity;
            renormalisedDensityGradients<Dim, Walls>(p, list, gradient);
            if (cloud.halo.active()) cloud.halo.refresh(gradient);
            inputs.densityGradient = gradient.data();
            p.densityRate.assign(p.size(), 0.0);
            densityRates<Dim, Model, Walls>(p, list, parameters, inputs);
        });
        EXPECT_LE(relativeDifference(gradientA, gradientB, n), tolerance) << "renormalised gradient";
        EXPECT_LE(relativeDifference(a.densityRate, b.densityRate, n), tolerance)
            << "density rate, diffusion " << static_cast<int>(Model) << ", walls " << static_cast<int>(Walls);
    };
    using M = DensityDiffusionModel;
    using W = WallDensity;
    densityFor.template operator()<M::none, W::continuity>();
    densityFor.template operator()<M::molteniColagrossi, W::continuity>();
    densityFor.template operator()<M::molteniColagrossi, W::extrapolated>();
    densityFor.template operator()<M::antuono, W::extrapolated>();
    densityFor.template operator()<M::antuono, W::continuity>();
    densityFor.template operator()<M::fourtakas, W::extrapolated>();

    // Momentum, with the extrapolated walls (and their viscous velocity) first.
    std::vector<Vector> viscousVelocity(cloud.particles.size(), Vector::Zero());
    std::vector<WallSlipCondition> conditions(1);
    const auto [wallsA, wallsB] = cloud.both([&](ParticleSet<Dim>& p, const NeighbourList& list) {
        WallVelocityOutput<Dim> output{conditions.data(), viscousVelocity.data(), nullptr};
        extrapolateWallPressure(p, list, cloud.kernel, cloud.eos, gravity, output);
    });
    EXPECT_LE(relativeDifference(wallsA.pressure, wallsB.pressure, n), tolerance) << "wall pressure";
    EXPECT_LE(relativeDifference(wallsA.density, wallsB.density, n), tolerance) << "wall density";
    const auto forcesFor = [&]<bool Artificial, bool Laminar>() {
        double largestA = 0, largestB = 0;
        const auto [a, b] = cloud.both([&](ParticleSet<Dim>& p, const NeighbourList& list) {
            const double largest =
                accelerations<Dim, Artificial, Laminar>(p, list, parameters, gravity, viscousVelocity.data()).maxAcceleration;
            (&list == &cloud.once ? largestA : largestB) = largest;
        });
        EXPECT_LE(relativeDifference(a.acceleration, b.acceleration, n), tolerance)
            << "acceleration, artificial " << Artificial << ", laminar " << Laminar;
        EXPECT_NEAR(largestA, largestB, tolerance * largestB);
    };
    forcesFor.template operator()<true, false>();
    forcesFor.template operator()<false, true>();
    forcesFor.template operator()<true, true>();

    // Summation density, shifting, wall crossings.
    const auto [sumA, sumB] = cloud.both(
        [&](ParticleSet<Dim>& p, const NeighbourList& list) { summationDensity(p, list, cloud.kernel); });
    EXPECT_LE(relativeDifference(sumA.density, sumB.density, n), tolerance) << "summation density";
    std::vector<Vector> shiftA, shiftB;
    particleShifts(cloud.particles, cloud.once, cloud.kernel, dx, 0.2, 0.1, shiftA);
    particleShifts(cloud.particles, cloud.bothSides, cloud.kernel, dx, 0.2, 0.1, shiftB);
    EXPECT_LE(relativeDifference(shiftA, shiftB, n), tolerance) << "shift";
    // With the free-surface treatment (the cloud's top and right sides are free): the same
    // regions, and the same tangential shifts.
    ShiftingSurface<Dim> surfaceA, surfaceB;
    const auto refreshGhosts = [&](std::vector<std::uint8_t>& flags) {
        if (cloud.halo.active()) cloud.halo.refresh(flags);
    };
    particleShifts(cloud.particles, cloud.once, cloud.kernel, dx, 0.2, 0.1, shiftA, &surfaceA, refreshGhosts);
    particleShifts(cloud.particles, cloud.bothSides, cloud.kernel, dx, 0.2, 0.1, shiftB, &surfaceB, refreshGhosts);
    EXPECT_LE(relativeDifference(shiftA, shiftB, n), surfaceShiftTolerance) << "shift with the free-surface treatment";
    std::size_t nearSurface = 0, sameRegion = 0;
    for (std::size_t i = 0; i < cloud.rows; ++i) {
        sameRegion += surfaceA.region[i] == surfaceB.region[i];
        nearSurface += surfaceB.region[i] != ShiftingRegion::interior;
    }
    EXPECT_EQ(sameRegion, cloud.rows);
    EXPECT_GT(nearSurface, 0u);
    const WallCrossings crossingsA = fluidInsideWalls(cloud.particles, cloud.once, 3 * dx);
    const WallCrossings crossingsB = fluidInsideWalls(cloud.particles, cloud.bothSides, 3 * dx);
    EXPECT_GT(crossingsB.count, 0u);  // with 3 dx as the "spacing", the first fluid rows count
    EXPECT_EQ(crossingsA.count, crossingsB.count);
    EXPECT_EQ(crossingsA.first, crossingsB.first);

    if (cloud.halo.active()) return;
    // Surface forces: the normals of Akinci's model, then each pair model's acceleration and
    // largest |a| (the cloud's masses and densities differ, so K_ij != 1 and m_i != m_j),
    // against the pair sweep over the two-sided list and against each particle's gather of
    // its own forces (forceOn).
    AkinciSurfaceTension<Dim> akinciA(2.0, rho0, cloud.kernel.support()), akinciB = akinciA;
    akinciA.prepare(cloud.particles, cloud.once);
    akinciB.prepare(cloud.particles, cloud.bothSides);
    EXPECT_LE(relativeDifference(akinciA.normal, akinciB.normal, n), tolerance) << "Akinci normals";
    PairwiseCohesion<Dim, WendlandC2<Dim>> pairwise(3.0, cloud.kernel);
    AkinciAdhesion<Dim> adhesion({5.0}, cloud.kernel.support());
    NoCohesion<Dim> noCohesion;
    const auto surfaceFor = [&](auto model, bool withAdhesion, const char* name) {
        double largestA = 0, largestB = 0;
        const auto [a, b] = cloud.both([&](ParticleSet<Dim>& p, const NeighbourList& list) {
            p.acceleration.assign(p.size(), Vector::Zero());
            const double largest = withAdhesion ? addSurfaceAndAdhesionForces(p, list, model, adhesion)
                                                : addSurfaceForces(p, list, model);
            (&list == &cloud.once ? largestA : largestB) = largest;
        });
        EXPECT_LE(relativeDifference(a.acceleration, b.acceleration, n), tolerance) << name;
        ParticleSet<Dim> gathered = cloud.particles;
        gathered.acceleration.assign(gathered.size(), Vector::Zero());
        model.prepare(gathered, cloud.bothSides);
        addFluidForces(gathered, cloud.bothSides, [&](std::size_t i, const NeighbourList::Neighbours& list) {
            Vector force = model.forceOn(gathered, i, list);
            if (withAdhesion) force += adhesion.forceOn(gathered, i, list);
            return force;
        });
        EXPECT_LE(relativeDifference(a.acceleration, gathered.acceleration, n), tolerance) << name << " (gather)";
        EXPECT_GT(largestB, 0) << name;
        EXPECT_NEAR(largestA, largestB, tolerance * largestB) << name;
    };
    surfaceFor(akinciA, false, "akinci");
    surfaceFor(pairwise, false, "pairwise");
    surfaceFor(akinciA, true, "akinci with adhesion");
    surfaceFor(noCohesion, true, "adhesion alone");
    // Akinci's pair term inside the momentum sweep (the solver's path without wetting,
    // Interaction.hpp `surfacePairs`): the accelerations and largest |a| of the momentum
    // sweep followed by the model's own sweep, over either storage (the same terms, summed
    // in another order); the surface term is a real part of them.
    for (const NeighbourList* list : {&cloud.once, &cloud.bothSides}) {
        ParticleSet<Dim> momentumOnly = cloud.particles, separate = cloud.particles, fused = cloud.particles;
        accelerations<Dim, true, true>(momentumOnly, *list, parameters, gravity, viscousVelocity.data());
        accelerations<Dim, true, true>(separate, *list, parameters, gravity, viscousVelocity.data());
        const double largestSeparate = addSurfaceForces(separate, *list, akinciA);
        const double largestFused = accelerations<Dim, true, true>(fused, *list, parameters, gravity,
                                                                   viscousVelocity.data(), nullptr, &akinciA)
                                        .maxAcceleration;
        EXPECT_LE(relativeDifference(fused.acceleration, separate.acceleration, n), tolerance)
            << "akinci in the momentum sweep";
        EXPECT_NEAR(largestFused, largestSeparate, tolerance * largestSeparate);
        EXPECT_GT(relativeDifference(momentumOnly.acceleration, separate.acceleration, n), 1e-3);
    }
    // csf: its curvature pass (a pair sweep) and so its force, which reads no list.
    ContinuumSurfaceForce<Dim> csfA(0.07, cloud.kernel.h), csfB = csfA;
    csfA.prepare(cloud.particles, cloud.once);
    csfB.prepare(cloud.particles, cloud.bothSides);
    std::size_t withNormal = 0;
    for (std::size_t i = 0; i < n; ++i) withNormal += csfB.hasNormal[i];
    EXPECT_GT(withNormal, 0u);
    EXPECT_LE(relativeDifference(csfA.curvature, csfB.curvature, n), tolerance) << "csf curvature";
}

// Akinci's fused momentum sweep on fluid alone (no walls, no ghosts: the configuration in
// which the pair-once list takes the vector row of sph/AkinciMomentumRowAvx512.hpp, where it
// is compiled), laminar viscosity without artificial viscosity, against the momentum sweep
// and the model's own sweep over the two-sided list (scalar pairs).
template <int Dim>
void expectSameAkinciMomentumOnFluidAlone(Cloud<Dim>& cloud) {
    using Vector = RealVector<Dim>;
    const std::size_t n = cloud.particles.size();
    ASSERT_EQ(std::count(cloud.particles.isFluid.begin(), cloud.particles.isFluid.end(), 1), static_cast<long>(n));
    InteractionParameters parameters;
    parameters.h = cloud.kernel.h;
    parameters.c0 = cloud.eos.c0;
    parameters.nu = 1e-3;
    parameters.laminarEta2 = 0.01 * parameters.h * parameters.h;
    const Vector gravity = Vector::Zero();
    AkinciSurfaceTension<Dim> akinciOnce(2.0, rho0, cloud.kernel.support()), akinciBoth = akinciOnce;
    akinciOnce.prepare(cloud.particles, cloud.once);
    akinciBoth.prepare(cloud.particles, cloud.bothSides);
    ParticleSet<Dim> fused = cloud.particles, separate = cloud.particles, momentumOnly = cloud.particles;
    const double largestFused =
        accelerations<Dim, false, true, false, AkinciSurfaceTension<Dim>>(fused, cloud.once, parameters, gravity,
                                                                          nullptr, nullptr, &akinciOnce)
            .maxAcceleration;
    accelerations<Dim, false, true>(separate, cloud.bothSides, parameters, gravity);
    accelerations<Dim, false, true>(momentumOnly, cloud.bothSides, parameters, gravity);
    const double largestSeparate = addSurfaceForces(separate, cloud.bothSides, akinciBoth);
    EXPECT_LE(relativeDifference(fused.acceleration, separate.acceleration, n), tolerance)
        << "akinci in the momentum sweep, fluid alone";
    EXPECT_NEAR(largestFused, largestSeparate, tolerance * largestSeparate);
    EXPECT_GT(relativeDifference(momentumOnly.acceleration, separate.acceleration, n), 1e-3);
    for (std::size_t i = 0; i < n; ++i) ASSERT_TRUE(fused.acceleration[i].allFinite()) << i;
}

class HalfNeighbourList : public ::testing::TestWithParam<int> {
protected:
    void SetUp() override {
        threads_ = omp_get_max_threads();
        omp_set_num_threads(GetParam());
    }
    void TearDown() override { omp_set_num_threads(threads_); }
    int threads_ = 1;
};

TEST_P(HalfNeighbourList, SameRatesAsBothSides2D) {
    Cloud<2> cloud(24);
    expectSameRates(cloud);
}

TEST_P(HalfNeighbourList, SameRatesAsBothSides3D) {
    Cloud<3> cloud(9);
    expectSameRates(cloud);
}

TEST_P(HalfNeighbourList, AkinciMomentumSweepOnFluidAlone2D) {
    Cloud<2> cloud(24, {}, 0);
    expectSameAkinciMomentumOnFluidAlone(cloud);
}

TEST_P(HalfNeighbourList, AkinciMomentumSweepOnFluidAlone3D) {
    Cloud<3> cloud(9, {}, 0);
    expectSameAkinciMomentumOnFluidAlone(cloud);
}

TEST_P(HalfNeighbourList, SameRatesAsBothSidesWithPeriodicGhosts) {
    Cloud<2> cloud(24, {true, false});
    ASSERT_GT(cloud.halo.ghostCount(), 0u);
    expectSameRates(cloud);
}

// The sweeps' partition (NeighbourList::threadRows): contiguous whole blocks that cover the
// rows in order, each thread's pairs within one block's of an equal share, and each thread's
// touched particles (the accumulators it clears) holding its rows and every j of their pairs.
TEST_P(HalfNeighbourList, ThreadRowsCoverTheRowsWithEqualWorkAndTouchedHoldsEveryPair) {
    Cloud<2> cloud(80);
    const NeighbourList& list = cloud.once;
    const std::size_t team = static_cast<std::size_t>(GetParam());
    std::size_t total = 0, largestBlock = 0;
    for (std::size_t b = 0; b < list.blockCount(); ++b) {
        std::size_t block = 0;
        for (std::size_t i = list.blockBegin(b); i < list.blockEnd(b); ++i) block += list.of(i).count;
        total += block;
        largestBlock = std::max(largestBlock, block);
    }
    ASSERT_GT(list.blockCount(), 20u);
    std::size_t next = 0;
    for (std::size_t t = 0; t < team; ++t) {
        const NeighbourList::RowRange rows = list.threadRows(t, team);
        EXPECT_EQ(rows.first, next) << "thread " << t;
        EXPECT_EQ(rows.first % NeighbourList::blockSize, 0u);
        next = rows.last;
        const NeighbourList::RowRange touched = list.touchedParticles(t, team);
        std::size_t pairs = 0;
        for (std::size_t i = rows.first; i < rows.last; ++i) {
            const NeighbourList::Neighbours neighbours = list.of(i);
            pairs += neighbours.count;
            EXPECT_TRUE(i >= touched.first && i < touched.last) << "row " << i;
            for (std::uint32_t k = 0; k < neighbours.count; ++k)
                EXPECT_TRUE(neighbours.index[k] >= touched.first && neighbours.index[k] < touched.last)
                    << "pair " << i << ", " << neighbours.index[k];
        }
        // Rows weigh their pairs plus a few (NeighbourList::rowCost): at most one block off
        // the equal share, with room for that row cost.
        EXPECT_LE(std::abs(static_cast<double>(pairs) - static_cast<double>(total) / static_cast<double>(team)),
                  2.0 * static_cast<double>(largestBlock))
            << "thread " << t;
    }
    EXPECT_EQ(next, list.size());
}

INSTANTIATE_TEST_SUITE_P(Threads, HalfNeighbourList, ::testing::Values(1, 2, 3));

}  // namespace
}  // namespace meniscus

// The generalized wall's pressure extrapolation (Adami, Hu & Adams 2012, eqs. 27-28;
// sph/GeneralizedWall.hpp), the continuity sweep without wall rows, and the wall-crossing
// check (sph/Interaction.hpp), on hand-built particle sets.

#include "particles/ParticleSet.hpp"
#include "search/CellList.hpp"
#include "search/NeighbourList.hpp"
#include "sph/EquationOfState.hpp"
#include "sph/GeneralizedWall.hpp"
#include "sph/Interaction.hpp"
#include "sph/Kernels.hpp"

#include "support/ParticleScene.hpp"
#include "support/RoundOff.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace meniscus {
namespace {

using Vector = RealVector<2>;

constexpr double dx = 0.1;
constexpr double rho0 = 1000;
constexpr double g = 9.81;
constexpr double depth = 1.0;  // H: the free surface at y = H

struct Scene : test::ParticleScene2D {
    Scene() : ParticleScene2D(dx, rho0) {}
};

// Fluid on a jittered lattice over 0 < y < H, 0 < x < 2, above a bottom wall of three
// layers (y = -dx/2, -3dx/2, -5dx/2) and one layer far below (no fluid within the support).
Scene tank(std::uint32_t seed) {
    Scene scene;
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> jitter(-0.2 * dx, 0.2 * dx);
    for (int i = 0; i < 20; ++i)
        for (int j = 0; j < 10; ++j)
            scene.add({(i + 0.5) * dx + jitter(random), (j + 0.5) * dx + jitter(random)}, true);
    for (int i = -3; i < 23; ++i) {
        for (int layer = 0; layer < 3; ++layer)
            scene.add({(i + 0.5) * dx, -(layer + 0.5) * dx}, false);
        scene.add({(i + 0.5) * dx, -6.5 * dx}, false);
    }
    scene.search();
    return scene;
}

TEST(SolverWallsExtrapolation, ContinuesALinearHydrostaticFieldExactly) {
    // Shepard interpolation of p_f plus g . sum rho_f r_wf W / sum W is exact for a linear
    // p = rho0 g (H - y) at uniform density, whatever the fluid positions: the wall particle
    // gets the hydrostatic pressure of its own depth, rho0 g (H - y_w).
    Scene scene = tank(7);
    ParticleSet<2>& p = scene.particles;
    const EquationOfState eos(EquationOfStateModel::tait, rho0, 10 * std::sqrt(g * depth), 7);
    for (std::size_t i = 0; i < p.size(); ++i) {
        p.pressure[i] =
            p.isFluid[i] ? rho0 * g * (depth - p.position[i].y()) : -123.0;  // walls: garbage
        p.density[i] = p.isFluid[i] ? rho0 : 1.0;
    }
    extrapolateWallPressure(p, scene.neighbours, scene.kernel, eos, Vector(0, -g));

    std::size_t checked = 0, isolated = 0;
    for (std::size_t w = 0; w < p.size(); ++w) {
        if (p.isFluid[w]) continue;
        const double y = p.position[w].y();
        bool fluidInSupport = false;  // by brute force, not from the neighbour list
        for (std::size_t f = 0; f < p.size(); ++f)
            fluidInSupport |=
                p.isFluid[f] && (p.position[w] - p.position[f]).norm() < scene.kernel.support();
        if (!fluidInSupport) {  // the layer far below, and the ends of the wall beyond the fluid
            EXPECT_EQ(p.pressure[w], 0.0) << "y = " << y;
            EXPECT_EQ(p.density[w], rho0) << "y = " << y;
            ++isolated;
            continue;
        }
        const double expected = rho0 * g * (depth - y);
        // Float: the Shepard sums' round-off, 8 ulps of p (measured 1 ulp).
        EXPECT_NEAR(p.pressure[w], expected, test::roundOffFloor(1e-10, 8) * expected)
            << "wall particle at " << p.position[w].transpose();
        // rho_w from the inverted equation of state: p(rho_w) = p_w. Float: rho_w's rounding
        // (and the inversion's) times dp/drho = c0^2 (rho / rho0)^6 < 1.5 c0^2: 4 ulps of
        // 1.5 rho0 c0^2 (0.70 Pa; measured 0.18 Pa, 2.3 ulps of rho_w). None in double.
        const double densityRoundOff = test::realIsFloat ? 4 * test::realEpsilon * 1.5 * rho0 * eos.c0 * eos.c0 : 0.0;
        EXPECT_NEAR(eos.pressure(p.density[w]), p.pressure[w], std::max(1e-9 * expected, densityRoundOff));
        EXPECT_GT(p.density[w], rho0);
        ++checked;
    }
    EXPECT_GE(checked, 20u * 2u) << "the two upper layers under the fluid at least";
    EXPECT_GE(isolated, 26u);
    EXPECT_EQ(checked + isolated, 26u * 4u);
}

TEST(SolverWallsExtrapolation, AWallAboveTheSurfaceIsClampedAtZeroPressure) {
    // A lid above fluid at p = 0: g . r_wf < 0, so eq. 27 gives p_w < 0, which would pull
    // the fluid onto the wall; the clamp keeps p_w = 0 and rho_w = rho0.
    Scene scene;
    for (int i = 0; i < 10; ++i) {
        scene.add({(i + 0.5) * dx, 0.5 * dx}, true);
        scene.add({(i + 0.5) * dx, 1.5 * dx}, false);
    }
    scene.search();
    ParticleSet<2>& p = scene.particles;
    for (std::size_t i = 0; i < p.size(); ++i) p.pressure[i] = 0.0;
    const EquationOfState eos(EquationOfStateModel::tait, rho0, 10.0, 7);
    extrapolateWallPressure(p, scene.neighbours, scene.kernel, eos, Vector(0, -g));
    for (std::size_t w = 0; w < p.size(); ++w) {
        if (p.isFluid[w]) continue;
        EXPECT_EQ(p.pressure[w], 0.0);
        EXPECT_EQ(p.density[w], rho0);
    }
    // Without gravity the same lid takes the fluid's pressure (Shepard average).
    for (std::size_t i = 0; i < p.size(); ++i) p.pressure[i] = p.isFluid[i] ? 50.0 : 0.0;
    extrapolateWallPressure(p, scene.neighbours, scene.kernel, eos, Vector(0, 0));
    for (std::size_t w = 0; w < p.size(); ++w)
        if (!p.isFluid[w]) {
            EXPECT_NEAR(p.pressure[w], 50.0, test::roundOffFloor(1e-12, 8 * 50));  // float: 8 ulps of 50 Pa (measured 2)
        }
}

TEST(SolverWallsExtrapolation, WallRowsTakeNoPartInTheContinuityEquation) {
    Scene scene = tank(11);
    ParticleSet<2>& p = scene.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.isFluid[i])
            p.velocity[i] = Vector(0.01 * p.position[i].x(), -0.02);  // toward the wall
    InteractionParameters parameters;
    parameters.h = scene.kernel.h;
    parameters.c0 = 10;

    densityRates<2, DensityDiffusionModel::none, WallDensity::continuity>(p, scene.neighbours, parameters);
    const std::vector<Real> dynamicRates = p.densityRate;
    densityRates<2, DensityDiffusionModel::none, WallDensity::extrapolated>(p, scene.neighbours, parameters);
    std::size_t movingWalls = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.isFluid[i]) {
            // The fluid sees the walls (velocity 0) exactly as with dynamic walls.
            EXPECT_EQ(p.densityRate[i], dynamicRates[i]);
        } else {
            EXPECT_EQ(p.densityRate[i], 0.0);
            movingWalls += dynamicRates[i] != 0.0;
        }
    }
    EXPECT_GT(movingWalls, 20u)
        << "with dynamic walls the first layers are compressed by the inflow";
}

TEST(SolverWallsExtrapolation, FluidInsideAWallCellIsReported) {
    // A bottom wall; its solid is y < 0 (cells of dx around y = -dx/2, -3dx/2, ...).
    Scene scene;
    for (int i = 0; i < 10; ++i)
        for (int layer = 0; layer < 3; ++layer)
            scene.add({(i + 0.5) * dx, -(layer + 0.5) * dx}, false);
    for (int i = 0; i < 10; ++i)
        scene.add({(i + 0.5) * dx, 0.5 * dx}, true);  // at rest: no crossing
    scene.search();
    EXPECT_EQ(fluidInsideWalls(scene.particles, scene.neighbours, dx).count, 0u);

    // In the corner of a wall particle's cell: 0.4 dx from it along each axis (0.57 dx away,
    // farther than dx/2), inside the solid.
    scene.add({4.5 * dx + 0.4 * dx, -0.5 * dx + 0.4 * dx}, true);
    // Just above the face (y = 0.01 dx): outside the solid.
    scene.add({2.5 * dx, 0.01 * dx}, true);
    scene.search();
    const WallCrossings crossings = fluidInsideWalls(scene.particles, scene.neighbours, dx);
    EXPECT_EQ(crossings.count, 1u);
    // The position as the scene holds it, rounded to Real once (exact in both builds).
    EXPECT_NEAR(scene.particles.position[crossings.first].y(), Real(-0.1 * dx), 1e-12);
}

}  // namespace
}  // namespace meniscus

// Hydrostatic initial state: p = rho0 |g| (H - height) against hand-computed values, the
// density through the equation of state, and the mass rho0 dx^dim.

#include "core/Error.hpp"
#include "particles/HydrostaticInitialisation.hpp"
#include "particles/ParticleGenerator.hpp"
#include "sph/EquationOfState.hpp"
#include "support/RoundOff.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace meniscus {
namespace {

constexpr double rho0 = 1000;
constexpr double g = 9.81;

// Water [0,1] x [0,0.5] in a tank [0,1] x [0,1] open at the top, dx 0.05, 3 layers.
// The highest water centre is at y = 0.475, so the surface is at H = 0.5.
GeneratedParticles tank2D() {
    GeneratorSettings settings;
    settings.dimensions = 2;
    settings.spacing = 0.05;
    settings.regions = {
        {"water", RegionKind::fluid, Box{{0, 0, 0}, {1, 0.5, 0}}, {}},
        {"tank", RegionKind::wall, BoxShell{{0, 0, 0}, {1, 1, 0}, 3, {BoxFace::yMax}}, {}},
    };
    return generateParticles(settings);
}

std::size_t particleAt(const GeneratedParticles& particles, const Eigen::Vector3d& x) {
    for (std::size_t p = 0; p < particles.size(); ++p) {
        if ((particles.positions[p] - x).norm() < 1e-9) return p;
    }
    ADD_FAILURE() << "no particle at " << x.transpose();
    return 0;
}

// Tait's pressure from the density, written out here, to check the inverted form used for
// initialisation independently of EquationOfState::pressure.
double taitPressure(double rho, const EquationOfState& tait) {
    return rho0 * tait.c0 * tait.c0 / tait.gamma * (std::pow(rho / tait.rho0, tait.gamma) - 1);
}

InitialState hydrostaticState(const GeneratedParticles& particles, const Eigen::Vector3d& gravity,
                              const EquationOfState& eos) {
    return hydrostaticState(
        particles, gravity, eos.rho0, [&eos](double p) { return eos.density(p); }, eos.backgroundPressure());
}

TEST(Hydrostatic, PressureIsRhoGDepthInTheTank) {
    const GeneratedParticles particles = tank2D();
    const EquationOfState tait(EquationOfStateModel::tait, rho0, 20, 7);
    const InitialState state = hydrostaticState(particles, {0, -g, 0}, tait);
    ASSERT_EQ(state.pressure.size(), particles.size());
    EXPECT_NEAR(state.surfaceHeight[0], 0.5, 1e-12);
    EXPECT_NEAR(state.surfaceHeight[1], 0.5, 1e-12);

    struct Probe {
        Eigen::Vector3d x;
        double pressure;
    };
    const Probe probes[] = {
        {{0.025, 0.025, 0}, rho0 * g * (0.5 - 0.025)},   // bottom of the water
        {{0.525, 0.275, 0}, rho0 * g * (0.5 - 0.275)},   // middle
        {{0.975, 0.475, 0}, rho0 * g * 0.025},           // top row: half a cell deep
        {{-0.125, -0.125, 0}, rho0 * g * (0.5 + 0.125)}, // wall below the water
        {{1.025, 0.325, 0}, rho0 * g * (0.5 - 0.325)},   // side wall beside the water
        {{-0.025, 0.975, 0}, 0.0},                       // side wall above the surface
    };
    for (const Probe& probe : probes) {
        const std::size_t p = particleAt(particles, probe.x);
        EXPECT_NEAR(state.pressure[p], probe.pressure, 1e-9) << probe.x.transpose();
        // The density is Real: in float its rounding (half an ulp, 3e-5 kg/m^3 at 1015) times
        // dp/drho = c0^2 (rho / rho0)^6 < 1.5 c0^2 is up to 0.013 Pa (measured 0.021 Pa): the
        // floor is 2 ulps of 1.5 rho0 c0^2 (0.14 Pa), as in testEquationOfState.
        EXPECT_NEAR(taitPressure(state.density[p], tait), probe.pressure,
                    test::roundOffFloor(1e-6, 2 * 1.5 * rho0 * 20 * 20))
            << probe.x.transpose();
    }
    const std::size_t above = particleAt(particles, {-0.025, 0.975, 0});
    EXPECT_DOUBLE_EQ(state.density[above], rho0);
    // 4660 Pa at the bottom: to first order rho / rho0 = 1 + p / (rho0 c0^2) = 1.01165; the
    // curvature of Tait's law takes a little off ((1 + 7 x 0.01165)^(1/7) = 1.01126).
    const std::size_t bottom = particleAt(particles, {0.025, 0.025, 0});
    EXPECT_NEAR(state.density[bottom], rho0 * 1.01126, 0.01);
    for (const double m : state.mass) EXPECT_DOUBLE_EQ(m, rho0 * 0.05 * 0.05);
}

TEST(Hydrostatic, LinearAndIdealGasLawsCountTheDepthFromTheirPressureAtRho0) {
    // Both have drho/dp = 1/c0^2, so rho = rho0 + rho0 g depth / c0^2 exactly; the ideal gas
    // carries its background pressure rho0 c0^2 on top (and rho0 at the surface, not 0).
    const GeneratedParticles particles = tank2D();
    const double c0 = 20;
    for (const EquationOfStateModel model : {EquationOfStateModel::linear, EquationOfStateModel::idealGas}) {
        const EquationOfState eos(model, rho0, c0);
        const double background = model == EquationOfStateModel::idealGas ? rho0 * c0 * c0 : 0.0;
        EXPECT_EQ(eos.backgroundPressure(), background);
        const InitialState state = hydrostaticState(particles, {0, -g, 0}, eos);
        const std::size_t bottom = particleAt(particles, {0.025, 0.025, 0});
        const double depth = 0.5 - 0.025;
        EXPECT_NEAR(state.pressure[bottom], background + rho0 * g * depth, 1e-9 * (1 + background));
        // Float: the density's rounding, 2 ulps of rho0 (measured 0.36 ulp).
        EXPECT_NEAR(state.density[bottom], rho0 + rho0 * g * depth / (c0 * c0),
                    test::roundOffFloor(1e-10, 2) * rho0) << toString(model);
        const std::size_t above = particleAt(particles, {-0.025, 0.975, 0});  // wall above the surface
        EXPECT_NEAR(state.density[above], rho0, 1e-12 * rho0) << toString(model);
        EXPECT_NEAR(state.pressure[above], background, 1e-12 * (1 + background));
    }
}

TEST(Hydrostatic, HeightsAreMeasuredAgainstGravityInAnyDirection) {
    // Gravity along -x: "up" is +x; a fluid block x in [0, 0.5] has its surface at x = 0.5.
    GeneratorSettings settings;
    settings.dimensions = 3;
    settings.spacing = 0.1;
    settings.regions = {{"water", RegionKind::fluid, Box{{0, 0, 0}, {0.5, 0.2, 0.2}}, {}}};
    const GeneratedParticles particles = generateParticles(settings);
    const InitialState state =
        hydrostaticState(particles, {-2 * g, 0, 0}, rho0, [](double) { return rho0; });
    for (std::size_t p = 0; p < particles.size(); ++p) {
        EXPECT_NEAR(state.pressure[p], rho0 * 2 * g * (0.5 - particles.positions[p].x()), 1e-9);
    }
    EXPECT_DOUBLE_EQ(state.mass[0], rho0 * 1e-3);  // dx^3
}

TEST(Hydrostatic, EachFluidRegionHasItsOwnSurfaceAndWallsTheHighest) {
    // Two columns side by side, 0.3 and 0.6 deep, on a floor.
    GeneratorSettings settings;
    settings.dimensions = 2;
    settings.spacing = 0.1;
    settings.regions = {
        {"low", RegionKind::fluid, Box{{0, 0, 0}, {1, 0.3, 0}}, {}},
        {"high", RegionKind::fluid, Box{{2, 0, 0}, {3, 0.6, 0}}, {}},
        {"floor", RegionKind::wall, Box{{0, -0.2, 0}, {3, 0, 0}}, {}},
    };
    const GeneratedParticles particles = generateParticles(settings);
    const InitialState state =
        hydrostaticState(particles, {0, -g, 0}, rho0, [](double p) { return rho0 + p / 100.0; });
    EXPECT_NEAR(state.surfaceHeight[0], 0.3, 1e-12);
    EXPECT_NEAR(state.surfaceHeight[1], 0.6, 1e-12);
    EXPECT_NEAR(state.surfaceHeight[2], 0.6, 1e-12);
    const std::size_t low = particleAt(particles, {0.05, 0.05, 0});
    const std::size_t high = particleAt(particles, {2.05, 0.05, 0});
    const std::size_t floor = particleAt(particles, {0.05, -0.15, 0});
    EXPECT_NEAR(state.pressure[low], rho0 * g * 0.25, 1e-9);
    EXPECT_NEAR(state.pressure[high], rho0 * g * 0.55, 1e-9);
    EXPECT_NEAR(state.pressure[floor], rho0 * g * 0.75, 1e-9);
    EXPECT_NEAR(state.density[high], rho0 + rho0 * g * 0.55 / 100.0, 1e-9);  // the callable
}

TEST(Hydrostatic, NoGravityMeansNoPressure) {
    const GeneratedParticles particles = tank2D();
    const InitialState state = hydrostaticState(particles, Eigen::Vector3d::Zero(),
                                                EquationOfState(EquationOfStateModel::tait, rho0, 20, 7));
    for (std::size_t p = 0; p < particles.size(); ++p) {
        EXPECT_EQ(state.pressure[p], 0.0);
        EXPECT_DOUBLE_EQ(state.density[p], rho0);
    }
}

TEST(Hydrostatic, GravityAlongZIsIgnoredIn2D) {
    const GeneratedParticles particles = tank2D();
    const InitialState state =
        hydrostaticState(particles, {0, -g, -5}, rho0, [](double) { return rho0; });
    const std::size_t bottom = particleAt(particles, {0.025, 0.025, 0});
    EXPECT_NEAR(state.pressure[bottom], rho0 * g * 0.475, 1e-9);
}

TEST(Hydrostatic, UniformState) {
    const GeneratedParticles particles = tank2D();
    const InitialState state = uniformState(particles, rho0);
    ASSERT_EQ(state.density.size(), particles.size());
    EXPECT_EQ(state.pressure.back(), 0.0);
    EXPECT_EQ(state.density.back(), rho0);
    EXPECT_DOUBLE_EQ(state.mass.back(), rho0 * 0.0025);
}

TEST(Hydrostatic, Errors) {
    const GeneratedParticles particles = tank2D();
    EXPECT_THROW(uniformState(particles, 0), FatalError);
    EXPECT_THROW(
        hydrostaticState(particles, {0, std::nan(""), 0}, rho0, [](double) { return rho0; }),
        FatalError);
    try {
        hydrostaticState(particles, {0, -g, 0}, rho0, [](double p) { return rho0 - p; });
        FAIL() << "a negative density was accepted";
    } catch (const FatalError& error) {
        EXPECT_NE(error.message().find("region 'water'"), std::string::npos) << error.message();
        EXPECT_EQ(error.keyword(), "equationOfState");
    }
}

}  // namespace
}  // namespace meniscus

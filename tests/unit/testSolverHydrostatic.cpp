// A 2D tank at rest, run end to end (meniscusGen, then meniscus, as subprocesses): water
// 0.2 m deep in a tank 0.4 m wide and 0.3 m high (dynamic walls, boxShell open at the top),
// spacing 0.01 m, started from the hydrostatic state. After settling, the pressure away from
// the walls and the surface must be rho0 g (H - y); the walls must hold the water at every
// written time; and the mass is conserved exactly (particle masses are constant).

#include "core/Real.hpp"
#include "fields/TimeDirectory.hpp"
#include "particles/Domain.hpp"
#include "sph/CaseState.hpp"
#include "support/SmallTank.hpp"
#include "support/TemporaryCase.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>

namespace meniscus {
namespace {

using test::SmallTank;
using test::TemporaryCase;

constexpr double settlingTime = 0.5;

struct FluidTotals {
    std::size_t count = 0;
    double mass = 0;
};

// The masses as the solver holds them: rounded to Real (core/Real.hpp; meniscusGen writes the
// start in double, 0.1 kg is 0.1 + 1.5e-9 in float; the later times are written from Real and
// round to themselves), the identity in double.
FluidTotals fluidTotals(const Snapshot& state) {
    FluidTotals totals;
    for (std::size_t i = 0; i < state.size(); ++i)
        if (state.isFluid[i]) {
            ++totals.count;
            totals.mass += double(Real(state.mass[i]));
        }
    return totals;
}

TEST(SolverHydrostaticTank, PressureIsHydrostaticAndTheWallsHoldTheWater) {
    TemporaryCase tank("hydrostaticTank2D");
    test::writeSmallTank(tank, {.endTime = settlingTime, .hOverDx = 1.3, .walls = "dynamic"});
    ASSERT_EQ(tank.run("meniscusGen"), 0) << tank.err;
    ASSERT_EQ(tank.run("meniscus"), 0) << tank.out << tank.err;

    const Domain domain = readDomainFile(tank.dir() / "constant" / "domain");
    const Snapshot initial = readTimeDirectory(tank.dir() / "0", domain);
    const FluidTotals initialTotals = fluidTotals(initial);
    ASSERT_EQ(initialTotals.count, 40u * 20u);

    const auto times = findTimeDirectories(tank.dir());
    ASSERT_EQ(times.size(), 6u) << "0 and five write times";
    for (const auto& time : times) {
        const Snapshot state = readTimeDirectory(time.path, domain);
        // Masses are constant and no particle is created or lost: the sum is bit-identical.
        const FluidTotals totals = fluidTotals(state);
        EXPECT_EQ(totals.count, initialTotals.count) << time.name;
        EXPECT_EQ(totals.mass, initialTotals.mass) << time.name;
        // The inner faces of the walls are x = 0, x = 0.4 and y = 0: every fluid centre
        // stays strictly inside.
        std::size_t escaped = 0;
        for (std::size_t i = 0; i < state.size(); ++i) {
            if (!state.isFluid[i]) continue;
            const Eigen::Vector3d& x = state.position[i];
            if (!SmallTank::holds(x)) {
                if (escaped++ < 5) ADD_FAILURE() << "t = " << time.name << ": fluid particle at " << x.transpose()
                                                 << " is in or beyond a wall";
            }
        }
        EXPECT_EQ(escaped, 0u) << time.name;
    }

    // Pressure after settling, more than 3 spacings from the walls and the surface, where
    // the kernel is complete and the wall layers' own pressure noise does not reach.
    const Snapshot settled = readTimeDirectory(times.back().path, domain);
    ASSERT_NEAR(settled.time, settlingTime, 1e-12);
    const double margin = 3 * SmallTank::spacing;
    double largestError = 0, sumError = 0, sumSignedError = 0;
    std::size_t counted = 0;
    for (std::size_t i = 0; i < settled.size(); ++i) {
        if (!settled.isFluid[i]) continue;
        const Eigen::Vector3d& x = settled.position[i];
        if (!SmallTank::interior(x, margin)) continue;
        const double error = settled.pressure[i] - SmallTank::rho0 * SmallTank::g * (SmallTank::depth - x.y());
        largestError = std::max(largestError, std::abs(error));
        sumError += std::abs(error);
        sumSignedError += error;
        ++counted;
    }
    ASSERT_GT(counted, 300u) << "the interior holds most of the 800 fluid particles";
    const double bottomPressure = SmallTank::rho0 * SmallTank::g * SmallTank::depth;  // 1962 Pa
    std::cout << "[ measured ] " << counted << " interior particles: max |p - rho0 g (H - y)| = "
              << largestError << " Pa (" << 100 * largestError / bottomPressure
              << "% of rho0 g H), mean |error| = " << sumError / double(counted)
              << " Pa, mean error = " << sumSignedError / double(counted) << " Pa\n";
    // Measured (spacing 0.01, t = 0.5 s, one thread): max 62 Pa = 3.2% of rho0 g H, mean
    // error +9.6 Pa = 0.5%. The mean is the systematic part: dynamic walls hold the fluid about
    // half a spacing off the wall, so the same water stands a little higher than H; the rest
    // is the acoustic noise of weak compressibility, not fully damped by alpha = 0.02: with
    // c0 = 10 sqrt(2 g H), the whole of rho0 g H is a density change of only 0.5%, so 3% of
    // it is a density error of 1.5e-4 relative. The tolerances leave
    // a margin of about 1.5 over the measured values; a sign error in gravity, in the
    // pressure gradient or a broken wall exceeds them by far (errors of order rho0 g H).
    EXPECT_LE(largestError, 0.05 * bottomPressure);
    EXPECT_LE(std::abs(sumSignedError) / double(counted), 0.01 * bottomPressure);
}

}  // namespace
}  // namespace meniscus

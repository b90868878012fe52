// Restart: a run to t1 = 0.05 s, continued with startFrom latestTime to t2 = 0.1 s, against
// one uninterrupted run to t2, on a small 2D dam break (water 0.1 x 0.2 m in a tank
// 0.4 x 0.3 m, spacing 0.01 m: 200 fluid and 318 wall particles), one thread, binary
// fields (exact doubles). The restarted run must match the uninterrupted one bit for bit
// (issue 3, item 8), for every integrator and wall model. That holds because the solver
// carries nothing from step to step that is not written or recomputed identically:
//  - particles are written in memory order and re-ordered by cell at the same step indices
//    in both runs (every sortInterval steps of the step index, not of the run), on a cell
//    grid fixed by the domain and the walls, so every neighbour sum is taken in the same
//    order;
//  - the symplectic scheme's acceleration a^n = a(x^n, rho^n, u^{n-1/2}) is written as
//    dUdt and read back (recomputing it from u^n changes every velocity-dependent force);
//  - the time step is chosen from the written state (|u| of u^n, |a| of dUdt).
// Before these (session 1) a restart differed by 2e-8 m and 2e-6 m/s with artificial
// viscosity, and by round-off (1e-16 m) without it.

#include "fields/TimeDirectory.hpp"
#include "particles/Domain.hpp"
#include "sph/CaseState.hpp"
#include "support/SmallDamBreak.hpp"
#include "support/TemporaryCase.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace meniscus {
namespace {

namespace fs = std::filesystem;

using test::TemporaryCase;

using test::SmallDamBreakScheme;
using test::writeSmallDamBreak;
using test::largestDifference;
using test::Difference;
using test::smallDamBreakSpacing;

struct RestartRuns {
    Snapshot uninterrupted, restarted;
    std::string uninterruptedLog, restartLog;  // the second meniscus run's log, for the restart
};

// Runs the case to t2 = 0.1 in one go, and to t1 = 0.05 then on to t2 from the latest time.
void runBothWays(const SmallDamBreakScheme& scheme, RestartRuns& runs) {
    TemporaryCase oneGo("damBreakOneGo");
    writeSmallDamBreak(oneGo, 0.1, scheme);
    ASSERT_EQ(oneGo.run("meniscusGen"), 0) << oneGo.err;
    ASSERT_EQ(oneGo.run("meniscus"), 0) << oneGo.out << oneGo.err;

    TemporaryCase twoGoes("damBreakRestarted");
    writeSmallDamBreak(twoGoes, 0.05, scheme);
    ASSERT_EQ(twoGoes.run("meniscusGen"), 0) << twoGoes.err;
    ASSERT_EQ(twoGoes.run("meniscus"), 0) << twoGoes.out << twoGoes.err;
    ASSERT_TRUE(fs::exists(twoGoes.dir() / "0.05"));
    ASSERT_FALSE(fs::exists(twoGoes.dir() / "0.1"));
    writeSmallDamBreak(twoGoes, 0.1, scheme);
    ASSERT_EQ(twoGoes.run("meniscus"), 0) << twoGoes.out << twoGoes.err;
    EXPECT_NE(twoGoes.out.find("Starting from time 0.05"), std::string::npos) << twoGoes.out;
    runs.uninterruptedLog = oneGo.out;
    runs.restartLog = twoGoes.out;

    const Domain domain = readDomainFile(oneGo.dir() / "constant" / "domain");
    runs.uninterrupted = readTimeDirectory(oneGo.dir() / "0.1", domain);
    runs.restarted = readTimeDirectory(twoGoes.dir() / "0.1", domain);
    ASSERT_EQ(runs.uninterrupted.size(), 518u);
    ASSERT_EQ(runs.restarted.size(), runs.uninterrupted.size());
    EXPECT_EQ(runs.restarted.time, runs.uninterrupted.time);
}

void report(const char* label, const RestartRuns& runs) {
    const Difference d = largestDifference(runs.uninterrupted, runs.restarted);
    std::cout << "[ measured ] " << label << ": steps " << runs.uninterrupted.step << " / "
              << runs.restarted.step << ", largest differences: position " << d.position
              << " m, velocity " << d.velocity << " m/s, density " << d.density
              << " kg/m^3, pressure " << d.pressure << " Pa\n";
}

// The written state of both runs at t2, particle by particle in written order.
void expectBitExact(const RestartRuns& runs) {
    const Snapshot& a = runs.uninterrupted;
    const Snapshot& b = runs.restarted;
    EXPECT_EQ(b.step, a.step);
    EXPECT_EQ(b.deltaT, a.deltaT);
    EXPECT_TRUE(b.position == a.position);
    EXPECT_TRUE(b.velocity == a.velocity);
    EXPECT_TRUE(b.density == a.density);
    EXPECT_TRUE(b.pressure == a.pressure);
    EXPECT_TRUE(b.group == a.group);
    // The ids travel with the particles (read from the written id, not numbered in file
    // order), and are the labels meniscusGen gave: each of 0..N-1 once.
    EXPECT_FALSE(a.idsFromFileOrder);
    EXPECT_FALSE(b.idsFromFileOrder);
    EXPECT_TRUE(b.id == a.id);
    std::vector<std::int32_t> sortedIds(a.id);
    std::sort(sortedIds.begin(), sortedIds.end());
    for (std::size_t k = 0; k < sortedIds.size(); ++k) EXPECT_EQ(sortedIds[k], static_cast<std::int32_t>(k));
    EXPECT_TRUE(b.acceleration == a.acceleration);
}

const SmallDamBreakScheme tutorialScheme{"{ model artificial; alpha 0.02; }", 1e-3, 20};

// No velocity-dependent force and a pinned step (maxDeltaT 5e-5 s below the Courant limit).
TEST(SolverRestart, IsBitExactWithoutVelocityDependentForces) {
    RestartRuns runs;
    runBothWays({"{ model none; }", 5e-5, 20}, runs);
    if (HasFatalFailure()) return;
    report("no viscosity, pinned step", runs);
    expectBitExact(runs);
}

// The tutorial's scheme: artificial viscosity (velocity-dependent), adaptive step, and a
// sort interval (7) that does not divide the steps to the restart.
TEST(SolverRestart, IsBitExactWithTheTutorialScheme) {
    RestartRuns runs;
    SmallDamBreakScheme scheme = tutorialScheme;
    scheme.sortInterval = 7;
    runBothWays(scheme, runs);
    if (HasFatalFailure()) return;
    report("tutorial scheme, adaptive step", runs);
    expectBitExact(runs);
    // With the default skin the list is kept over steps, and searched again for each written
    // state (Solver.cpp, rebuildNeighbours), which is what keeps the restart exact.
    EXPECT_NE(runs.uninterruptedLog.find(" refreshes (skin 0.05"), std::string::npos)
        << runs.uninterruptedLog;
    EXPECT_FALSE(runs.uninterrupted.acceleration.empty()) << "the symplectic scheme writes dUdt";
}

TEST(SolverRestart, IsBitExactWithGeneralizedWalls) {
    RestartRuns runs;
    SmallDamBreakScheme scheme = tutorialScheme;
    scheme.walls = "generalizedWall";
    runBothWays(scheme, runs);
    if (HasFatalFailure()) return;
    expectBitExact(runs);
}

TEST(SolverRestart, IsBitExactWithSummationDensity) {
    RestartRuns runs;
    SmallDamBreakScheme scheme = tutorialScheme;
    scheme.walls = "generalizedWall";
    scheme.density = "summation";
    scheme.diffusion = "{ model none; }";
    runBothWays(scheme, runs);
    if (HasFatalFailure()) return;
    expectBitExact(runs);
}

// The kernel-gradient correction (sph/KernelCorrection.hpp) is recomputed from the state
// before each force sweep and reused by the next step's first density sweep: the restart
// computes the same L from the written state. Also a free-surface flow with it: the run
// must reach its end.
TEST(SolverRestart, IsBitExactWithTheKernelGradientCorrection) {
    RestartRuns runs;
    SmallDamBreakScheme scheme = tutorialScheme;
    scheme.walls = "generalizedWall";
    scheme.diffusion = "{ model fourtakas; delta 0.1; }";
    scheme.pressureGradientCorrection = "kernelGradient";
    scheme.sortInterval = 7;
    runBothWays(scheme, runs);
    if (HasFatalFailure()) return;
    EXPECT_NE(runs.uninterruptedLog.find("pressure gradient: kernel-gradient correction"), std::string::npos);
    expectBitExact(runs);
}

// The other integrators carry no state between steps; they write no dUdt.
class SolverRestartIntegrator : public ::testing::TestWithParam<const char*> {};

TEST_P(SolverRestartIntegrator, IsBitExact) {
    RestartRuns runs;
    SmallDamBreakScheme scheme = tutorialScheme;
    scheme.integrator = GetParam();
    runBothWays(scheme, runs);
    if (HasFatalFailure()) return;
    expectBitExact(runs);
    EXPECT_TRUE(runs.uninterrupted.acceleration.empty());
}

INSTANTIATE_TEST_SUITE_P(Integrators, SolverRestartIntegrator,
                         ::testing::Values("euler", "rk2", "predictorCorrector"));

// The sound-speed line of a solver log ("Sound speed: c0 = 14.0071 m/s (...").
std::string soundSpeedLine(const std::string& log) {
    const std::size_t at = log.find("Sound speed: c0 = ");
    return at == std::string::npos ? "" : log.substr(at, log.find(" m/s", at) - at);
}

// `c0 auto` was once chosen again at every start from the fluid height of the start state:
// a restart of a dam break at 0.05 s saw a lower column (H = 0.0954 m instead of 0.1 m in
// the tiny case) and ran on with a smaller c0, another equation of state. It is now chosen
// from the case's first time directory, so a restart keeps it.
TEST(SolverRestart, AutoSoundSpeedIsKeptOnRestart) {
    RestartRuns runs;
    SmallDamBreakScheme scheme{"{ model artificial; alpha 0.02; }", 1e-3, 20};
    scheme.c0 = "auto";
    runBothWays(scheme, runs);
    if (HasFatalFailure()) return;
    report("c0 auto, tutorial scheme", runs);
    EXPECT_EQ(soundSpeedLine(runs.restartLog), soundSpeedLine(runs.uninterruptedLog));
    expectBitExact(runs);
}

}  // namespace
}  // namespace meniscus

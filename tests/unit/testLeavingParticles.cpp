// Particles leaving the domain (issue 7, item 3; system/sphSchemes leavingParticles,
// doc/robustness.md). A block of 10 x 10 fluid particles at p = 0 (uniform density, no
// walls) falls freely out of the bottom of its domain (min y = -0.02 m): no pair force
// acts, so particle k is at y0_k - g t^2/2 and leaves when that drops below -0.02 m: the
// bottom row (y0 = 0.005 m) at t = 0.0714 s, the next at 0.0845 s, the third at 0.0958 s.
//  - remove (the default): at each write time the written particles are exactly those
//    still inside (ids and count from the analytic fall), at their analytic positions
//    (1e-9 m); the log counts them;
//  - a restart after removals is bit exact against the uninterrupted run, symplectic and
//    rk2, on the same block started with an (unsupported) hydrostatic pressure, so that the
//    removed particles had neighbours whose rates their removal changes;
//  - stop: the run ends with a FATAL ERROR naming time, step, id, group and position, after
//    writing the last good state, which holds all 100 particles.

#include "fields/TimeDirectory.hpp"
#include "sph/CaseState.hpp"
#include "support/RoundOff.hpp"
#include "support/TemporaryCase.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>

namespace meniscus {
namespace {

namespace fs = std::filesystem;

constexpr double g = 9.81, bottom = -0.02;

void writeFallingBlock(const test::TemporaryCase& fallCase, const std::string& leaving,
                       double endTime, const std::string& integrator = "symplectic",
                       const std::string& initialPressure = "none") {
    fallCase.write("system/controlDict", R"(
application meniscus; startFrom latestTime; startTime 0; stopAt endTime; endTime )" +
                                             std::to_string(endTime) + R"(;
deltaT 1e-5; adjustTimeStep yes; maxDeltaT 1e-3;
writeControl adjustableRunTime; writeInterval 0.02; purgeWrite 0;
writeFormat binary; writePrecision 8; timeFormat general; timePrecision 6; runTimeModifiable no;
)");
    fallCase.write("system/sphSchemes", R"(
kernel wendlandC2; hOverDx 1.3; density continuity; densityDiffusion { model none; }
viscosity { model artificial; alpha 0.02; } walls { model generalizedWall; } integrator )" +
                                            integrator + R"(;
sortInterval 7;
)" + leaving);
    fallCase.write("constant/transportProperties",
                   "rho0 1000; nu 1e-6; equationOfState { model tait; c0 20; gamma 7; }\n");
    fallCase.write("constant/g", "value (0 -9.81 0);\n");
    fallCase.write("system/particlesDict", R"(
dimensions 2; spacing 0.01;
domain { min (-0.05 -0.02 0); max (0.15 0.15 0); periodic (); }
regions { block { kind fluid; shape box; min (0 0 0); max (0.1 0.1 0); } }
initialPressure )" + initialPressure + R"(;
)");
}

TEST(LeavingParticles, AreRemovedAsTheyFallOutOfTheDomain) {
    test::TemporaryCase fallCase("leavingRemove");
    writeFallingBlock(fallCase, "", 0.1);
    ASSERT_EQ(fallCase.run("meniscusGen"), 0) << fallCase.err;
    ASSERT_EQ(fallCase.run("meniscus"), 0) << fallCase.out << fallCase.err;
    EXPECT_NE(fallCase.out.find("Particles leaving the domain"), std::string::npos);
    EXPECT_NE(fallCase.out.find("Removed 10 particle(s) outside the domain"), std::string::npos)
        << fallCase.out;
    EXPECT_NE(fallCase.out.find("Particles removed outside the domain: 30"), std::string::npos)
        << fallCase.out;

    const Domain domain = readDomainFile(fallCase.dir() / "constant" / "domain");
    const Snapshot initial = readTimeDirectory(fallCase.dir() / "0", domain);
    ASSERT_EQ(initial.size(), 100u);
    std::map<std::int32_t, Eigen::Vector3d> start;
    // The start as the solver holds it, rounded to Real once (the same in double): in float
    // 0.005 m is 0.005 - 1.1e-10.
    for (std::size_t i = 0; i < initial.size(); ++i) start[initial.id[i]] = toDouble(toReal(initial.position[i]));
    std::size_t checked = 0;
    for (const auto& time : findTimeDirectories(fallCase.dir())) {
        const Snapshot state = readTimeDirectory(time.path, domain);
        const double drop = 0.5 * g * state.time * state.time;
        std::size_t expected = 0;
        for (const auto& [id, x] : start) expected += x.y() - drop >= bottom;
        EXPECT_EQ(state.size(), expected) << "t = " << state.time;
        for (std::size_t i = 0; i < state.size(); ++i) {
            const Eigen::Vector3d x0 = start.at(state.id[i]);
            EXPECT_GE(x0.y() - drop, bottom)
                << "id " << state.id[i] << " should be gone at t = " << state.time;
            const Eigen::Vector3d x = toDouble(toReal(state.position[i]));  // 0 is as written
            // Float: each of the run's 786 steps rounds y (half an ulp, 3.7e-9 m, at 0.1 m),
            // and the rounding of a slowly falling y is biased: measured 1.8e-7 m at most; the
            // floor is 8 ulps of 1 m (9.5e-7 m), a third of the 786 half-ulps (2.9e-6 m).
            EXPECT_NEAR(x.y(), x0.y() - drop, test::roundOffFloor(1e-9, 8)) << "id " << state.id[i];
            EXPECT_NEAR(x.x(), x0.x(), 1e-12);
        }
        ++checked;
    }
    EXPECT_EQ(checked, 6u) << "0, 0.02, ..., 0.1";
    EXPECT_EQ(readTimeDirectory(fallCase.dir() / "0.1", domain).size(), 70u);
}

// The symplectic scheme (which carries a^n through dUdt) and rk2 (which recomputes it). The
// block starts with a hydrostatic pressure that nothing supports, so it spreads as it falls
// and the particles that leave had neighbours: their removal changes the others' rates.
class LeavingParticlesRestart : public ::testing::TestWithParam<const char*> {};

TEST_P(LeavingParticlesRestart, ARestartAfterARemovalIsBitExact) {
    test::TemporaryCase oneGo("leavingOneGo"), twoGoes("leavingTwoGoes");
    writeFallingBlock(oneGo, "", 0.1, GetParam(), "hydrostatic");
    writeFallingBlock(twoGoes, "", 0.08, GetParam(),
                      "hydrostatic");  // after the first row has gone (t = 0.0714 s)
    ASSERT_EQ(oneGo.run("meniscusGen"), 0) << oneGo.err;
    ASSERT_EQ(oneGo.run("meniscus"), 0) << oneGo.out << oneGo.err;
    ASSERT_EQ(twoGoes.run("meniscusGen"), 0) << twoGoes.err;
    ASSERT_EQ(twoGoes.run("meniscus"), 0) << twoGoes.out << twoGoes.err;
    ASSERT_EQ(twoGoes.run("meniscusDict", "system/controlDict -entry endTime -set 0.1"), 0)
        << twoGoes.err;
    ASSERT_EQ(twoGoes.run("meniscus"), 0) << twoGoes.out << twoGoes.err;
    const Domain domain = readDomainFile(oneGo.dir() / "constant" / "domain");
    const Snapshot restartFrom = readTimeDirectory(twoGoes.dir() / "0.08", domain);
    ASSERT_LT(restartFrom.size(), 100u) << "some particles have gone before the restart";
    const Snapshot a = readTimeDirectory(oneGo.dir() / "0.1", domain);
    const Snapshot b = readTimeDirectory(twoGoes.dir() / "0.1", domain);
    ASSERT_LT(a.size(), restartFrom.size()) << "and more after it";
    std::cout << "[ measured ] " << GetParam() << ": " << restartFrom.size()
              << " particles at 0.08 s, " << a.size() << " at 0.1 s\n";
    ASSERT_EQ(b.size(), a.size());
    EXPECT_EQ(b.step, a.step);
    EXPECT_EQ(b.deltaT, a.deltaT);
    EXPECT_TRUE(b.id == a.id);
    EXPECT_TRUE(b.position == a.position);
    EXPECT_TRUE(b.velocity == a.velocity);
    EXPECT_TRUE(b.density == a.density);
    EXPECT_TRUE(b.acceleration == a.acceleration);
}

INSTANTIATE_TEST_SUITE_P(Integrators, LeavingParticlesRestart,
                         ::testing::Values("symplectic", "rk2"));

TEST(LeavingParticles, StopTheRunWhenTheUserChoosesStop) {
    test::TemporaryCase fallCase("leavingStop");
    writeFallingBlock(fallCase, "leavingParticles stop;\n", 0.1);
    ASSERT_EQ(fallCase.run("meniscusGen"), 0) << fallCase.err;
    ASSERT_EQ(fallCase.run("meniscus"), 1) << fallCase.out << fallCase.err;
    const std::string& error = fallCase.err;
    EXPECT_NE(error.find("FATAL ERROR"), std::string::npos) << error;
    EXPECT_NE(error.find("a particle left the domain at time 0.07"), std::string::npos) << error;
    EXPECT_NE(error.find("(step "), std::string::npos) << error;
    EXPECT_NE(error.find("of group 'block' at (0.005 -0.0200"), std::string::npos) << error;
    EXPECT_NE(error.find("outside the bounds (-0.05 -0.02) to (0.15 0.15) of constant/domain"),
              std::string::npos)
        << error;
    EXPECT_NE(error.find("with 9 more"), std::string::npos) << error;
    EXPECT_NE(error.find("leavingParticles"), std::string::npos) << error;
    EXPECT_NE(error.find("system/sphSchemes  line: 5"), std::string::npos) << "the keyword's line: " << error;
    EXPECT_NE(error.find("The last good state"), std::string::npos) << error;
    // The last good state: the latest time directory, all 100 particles inside.
    const Domain domain = readDomainFile(fallCase.dir() / "constant" / "domain");
    const auto times = findTimeDirectories(fallCase.dir());
    const Snapshot last = readTimeDirectory(times.back().path, domain);
    EXPECT_GT(last.time, 0.06);
    EXPECT_LT(last.time, 0.0714);
    EXPECT_EQ(last.size(), 100u);
}

TEST(LeavingParticles, AnUnknownChoiceListsTheValidOnes) {
    test::TemporaryCase fallCase("leavingBad");
    writeFallingBlock(fallCase, "leavingParticles delete;\n", 0.1);
    ASSERT_EQ(fallCase.run("meniscusGen"), 1) << "meniscusGen checks system/sphSchemes";
    EXPECT_NE(fallCase.err.find("leavingParticles"), std::string::npos) << fallCase.err;
    EXPECT_NE(fallCase.err.find("remove"), std::string::npos) << fallCase.err;
    EXPECT_NE(fallCase.err.find("stop"), std::string::npos) << fallCase.err;
}

}  // namespace
}  // namespace meniscus

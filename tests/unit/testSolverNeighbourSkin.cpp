// The neighbour list kept over steps (neighbourListSkin, Solver.cpp rebuildNeighbours) gives
// the run of a list searched every step, to round-off: the small dam break (518 particles)
// to t = 0.1 s with the default skin (0.05 of the support), a wide one (0.3) and none, for
// the symplectic scheme and rk2 (whose intermediate stage refreshes too). The sums take the
// same terms in another order, so the runs differ by round-off that the flow amplifies
// (measured: at most 1.3e-11 m, 1.7e-9 m/s, 6.3e-8 kg/m^3; tolerances 1e-9 m, a
// ten-millionth of a spacing, 1e-6 m/s and 1e-6 kg/m^3). A list that misses pairs exceeds
// them: with the check of the displacement removed (the list kept until the next
// re-ordering) the default skin's runs differ by 9e-8 and 2e-7 m, 7e-6 and 2e-5 m/s, 8e-4
// and 1.3e-3 kg/m^3 (session 16). The log says how the list was kept.
#include "fields/TimeDirectory.hpp"
#include "particles/Domain.hpp"
#include "sph/CaseState.hpp"
#include "support/SmallDamBreak.hpp"
#include "support/TemporaryCase.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <string>

namespace meniscus {
namespace {

using test::SmallDamBreakScheme;
using test::TemporaryCase;

struct Run {
    Snapshot state;
    std::string log;
};

Run runWithSkin(const std::string& name, SmallDamBreakScheme scheme, const std::string& skin) {
    scheme.neighbourListSkin = skin;
    TemporaryCase damBreak(name);
    test::writeSmallDamBreak(damBreak, 0.1, scheme);
    Run run;
    EXPECT_EQ(damBreak.run("meniscusGen"), 0) << damBreak.err;
    EXPECT_EQ(damBreak.run("meniscus"), 0) << damBreak.out << damBreak.err;
    run.log = damBreak.out;
    run.state = readTimeDirectory(damBreak.dir() / "0.1", readDomainFile(damBreak.dir() / "constant" / "domain"));
    return run;
}

void compare(const SmallDamBreakScheme& scheme, const std::string& label) {
    const Run none = runWithSkin(label + "NoSkin", scheme, "0");
    const Run standard = runWithSkin(label + "Skin", scheme, "");
    const Run wide = runWithSkin(label + "WideSkin", scheme, "0.3");
    EXPECT_NE(none.log.find("Neighbour list: searched every step"), std::string::npos) << none.log;
    EXPECT_EQ(none.log.find(" refreshes (skin "), std::string::npos) << none.log;
    for (const Run* run : {&standard, &wide}) {
        EXPECT_NE(run->log.find("Neighbour list: kept over steps"), std::string::npos) << run->log;
        EXPECT_NE(run->log.find(" refreshes (skin "), std::string::npos) << run->log;
        ASSERT_EQ(run->state.size(), none.state.size());
        const test::Difference d = test::largestDifference(none.state, run->state);
        std::cout << "[ measured ] " << label << (run == &wide ? ", skin 0.3" : ", skin 0.05")
                  << " against none: largest differences: position " << d.position << " m, velocity "
                  << d.velocity << " m/s, density " << d.density << " kg/m^3\n";
        EXPECT_LE(d.position, 1e-9);
        EXPECT_LE(d.velocity, 1e-6);
        EXPECT_LE(d.density, 1e-6);
    }
}

const SmallDamBreakScheme tutorialScheme{"{ model artificial; alpha 0.02; }", 1e-3, 20};

TEST(SolverNeighbourSkin, GivesTheRunOfASearchEveryStepWithTheSymplecticScheme) { compare(tutorialScheme, "symplectic"); }

TEST(SolverNeighbourSkin, GivesTheRunOfASearchEveryStepWithRk2AndGeneralizedWalls) {
    SmallDamBreakScheme scheme = tutorialScheme;
    scheme.integrator = "rk2";
    scheme.walls = "generalizedWall";
    compare(scheme, "rk2");
}

}  // namespace
}  // namespace meniscus

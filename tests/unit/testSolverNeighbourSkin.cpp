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

struct CaseRun {
    Snapshot state;
    std::string log;
};

// Generates and runs a written case; its log and the state written at `time`.
CaseRun generateAndRun(TemporaryCase& written, const std::string& time) {
    CaseRun run;
    EXPECT_EQ(written.run("meniscusGen"), 0) << written.err;
    EXPECT_EQ(written.run("meniscus"), 0) << written.out << written.err;
    run.log = written.out;
    run.state = readTimeDirectory(written.dir() / time, readDomainFile(written.dir() / "constant" / "domain"));
    return run;
}

CaseRun runWithSkin(const std::string& name, SmallDamBreakScheme scheme, const std::string& skin) {
    scheme.neighbourListSkin = skin;
    TemporaryCase damBreak(name);
    test::writeSmallDamBreak(damBreak, 0.1, scheme);
    return generateAndRun(damBreak, "0.1");
}

void compare(const SmallDamBreakScheme& scheme, const std::string& label) {
    const CaseRun none = runWithSkin(label + "NoSkin", scheme, "0");
    const CaseRun standard = runWithSkin(label + "Skin", scheme, "");
    const CaseRun wide = runWithSkin(label + "WideSkin", scheme, "0.3");
    EXPECT_NE(none.log.find("Neighbour list: searched every step"), std::string::npos) << none.log;
    EXPECT_EQ(none.log.find(" refreshes (skin "), std::string::npos) << none.log;
    for (const CaseRun* run : {&standard, &wide}) {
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

// A sessile drop with csf and a wall contact angle (tutorials/wetting/sessileDrop2D at
// R0 = 6 dx): the contact-angle condition gathers over a list of both sides of every pair
// (Solver.cpp, bothSidesNeighbours_), which the skin keeps and refreshes too. To t = 2 ms.
// Measured: 1.1e-18 m, 1.6e-15 m/s, 8e-13 kg/m^3 against no skin; with the both-sides list
// left unrefreshed between searches 6e-6 m, 4.4e-3 m/s, 0.50 kg/m^3 (session 16).
CaseRun runSessileDrop(const std::string& name, const std::string& skin) {
    TemporaryCase drop(name);
    drop.write("system/controlDict",
               "application meniscus;\nstartFrom latestTime;\nstartTime 0;\nstopAt endTime;\nendTime 0.002;\n"
               "deltaT 1e-7;\nadjustTimeStep yes;\nmaxDeltaT 1e-4;\nwriteControl adjustableRunTime;\n"
               "writeInterval 0.001;\npurgeWrite 0;\nwriteFormat binary;\nwritePrecision 8;\ntimeFormat general;\n"
               "timePrecision 6;\nrunTimeModifiable no;\n");
    drop.write("system/sphSchemes",
               "kernel wendlandC2;\nhOverDx 2.0;\ndensity continuity;\ndensityDiffusion { model none; }\n"
               "viscosity { model laminar; }\nwalls { model generalizedWall; }\nintegrator symplectic;\n"
               "timeStep { courant 0.2; force 0.25; viscous 0.125; capillary 0.25; }\n" +
                   (skin.empty() ? std::string() : "neighbourListSkin " + skin + ";\n"));
    drop.write("constant/transportProperties",
               "rho0 1000;\nnu 1e-4;\nequationOfState { model tait; c0 5; gamma 7; }\n");
    drop.write("constant/g", "value (0 -1 0);\n");
    drop.write("constant/boundaryProperties", "plate { condition freeSlip; }\n");
    drop.write("constant/surfaceProperties",
               "surfaceTension { model csf; sigma 0.0728; }\nwetting { plate { contactAngle 60; } }\n");
    drop.write("system/particlesDict", R"(
dimensions 2;
spacing 1e-4;
regions
{
    water { kind fluid; shape sphere; centre (0 0 0); radius 0.0006;
            halfSpace { point (0 0 0); normal (0 1 0); } }
    plate { kind wall; shape boxShell; min (-0.0015 0 0); max (0.0015 0.001 0); open (xMin xMax yMax); }
}
initialPressure none;
)");
    return generateAndRun(drop, "0.002");
}

TEST(SolverNeighbourSkin, GivesTheRunOfASearchEveryStepWithTheSymplecticScheme) { compare(tutorialScheme, "symplectic"); }

TEST(SolverNeighbourSkin, GivesTheRunOfASearchEveryStepWithRk2AndGeneralizedWalls) {
    SmallDamBreakScheme scheme = tutorialScheme;
    scheme.integrator = "rk2";
    scheme.walls = "generalizedWall";
    compare(scheme, "rk2");
}

TEST(SolverNeighbourSkin, GivesTheRunOfASearchEveryStepWithAWallContactAngle) {
    const CaseRun none = runSessileDrop("sessileNoSkin", "0");
    const CaseRun standard = runSessileDrop("sessileSkin", "");
    EXPECT_NE(standard.log.find("Neighbour list: kept over steps"), std::string::npos) << standard.log;
    EXPECT_NE(standard.log.find(" refreshes (skin "), std::string::npos) << standard.log;
    ASSERT_EQ(standard.state.size(), none.state.size());
    const test::Difference d = test::largestDifference(none.state, standard.state);
    std::cout << "[ measured ] sessile drop (csf, contact angle 60), skin 0.05 against none: largest differences: position "
              << d.position << " m, velocity " << d.velocity << " m/s, density " << d.density << " kg/m^3\n";
    // Round-off on a drop of R0 = 6e-4 m: as the dam break's, relative to its size.
    EXPECT_LE(d.position, 1e-11);
    EXPECT_LE(d.velocity, 1e-7);
    EXPECT_LE(d.density, 1e-6);
}

}  // namespace
}  // namespace meniscus

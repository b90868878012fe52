// Free fall of a fluid block far from any wall, run end to end (meniscusGen, then meniscus,
// as subprocesses). The block starts with a hydrostatic pressure that nothing supports, so
// it spreads as it falls and the internal forces are far from zero; but they are pair
// forces, equal and opposite (Monaghan 1992, eq. 3.2 and 4.1), so the momentum changes
// only by gravity: the centre of mass follows z0 - g t^2/2 and its velocity -g t.
// The symplectic (kick-drift-kick) integrator is exact for a constant acceleration, so the
// only error left is round-off: the tolerance 1e-6 (relative to g t^2/2 and g t) is loose
// (measured: below 3e-14 in 2D and 3D).

#include "fields/TimeDirectory.hpp"
#include "particles/Domain.hpp"
#include "sph/CaseState.hpp"
#include "support/RoundOff.hpp"
#include "support/TemporaryCase.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace meniscus {
namespace {

namespace fs = std::filesystem;

using test::TemporaryCase;

struct CentreOfMass {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
    double mass = 0;
};

// The state as the solver holds it: the written initial state (double) rounded to Real once
// (core/Real.hpp; the same state in the double build). The free fall is measured from it,
// so that a float run is not charged with the rounding of its start (0.1 kg is 0.1 + 1.5e-9
// in float, 0.005 m is 0.005 - 1.1e-10).
Snapshot asHeldInReal(Snapshot state) {
    for (auto* field : {&state.position, &state.velocity})
        for (Eigen::Vector3d& v : *field) v = toDouble(toReal(v));
    for (double& m : state.mass) m = double(Real(m));
    return state;
}

CentreOfMass centreOfMass(const Snapshot& state) {
    CentreOfMass centre;
    for (std::size_t i = 0; i < state.size(); ++i) {
        centre.position += state.mass[i] * state.position[i];
        centre.velocity += state.mass[i] * state.velocity[i];
        centre.mass += state.mass[i];
    }
    centre.position /= centre.mass;
    centre.velocity /= centre.mass;
    return centre;
}

// The largest speed of a particle relative to the centre of mass: proof that the block
// did not merely translate, i.e. that internal forces acted.
double largestRelativeSpeed(const Snapshot& state, const Eigen::Vector3d& centreVelocity) {
    double largest = 0;
    for (const auto& u : state.velocity) largest = std::max(largest, (u - centreVelocity).norm());
    return largest;
}

void writeFreeFallCase(const TemporaryCase& fallCase, int dimensions) {
    fallCase.write("system/controlDict", R"(
application     meniscus;
startFrom       latestTime;
startTime       0;
stopAt          endTime;
endTime         0.1;
deltaT          1e-5;
adjustTimeStep  yes;
maxDeltaT       1e-3;
writeControl    adjustableRunTime;
writeInterval   0.025;
purgeWrite      0;
writeFormat     binary;         // exact doubles: the test compares to round-off
writePrecision  8;
timeFormat      general;
timePrecision   6;
runTimeModifiable no;
)");
    fallCase.write("system/sphSchemes", R"(
kernel          wendlandC2;
hOverDx         1.3;
density         continuity;
densityDiffusion { model molteniColagrossi; delta 0.1; }
viscosity       { model artificial; alpha 0.02; }
walls           { model dynamic; }
integrator      symplectic;
timeStep        { courant 0.2; force 0.25; viscous 0.125; }
)");
    fallCase.write("constant/transportProperties", R"(
rho0            1000;
nu              1e-6;
equationOfState { model tait; c0 auto; gamma 7; }
)");
    // 10 x 10 particles in 2D, 5 x 5 x 5 in 3D; the domain leaves room for the fall
    // (0.049 m in 0.1 s) so that no particle leaves the search region.
    const bool plane = dimensions == 2;
    fallCase.write("constant/g", plane ? "value (0 -9.81 0);\n" : "value (0 0 -9.81);\n");
    fallCase.write("system/particlesDict",
                   std::string("dimensions ") + (plane ? "2" : "3") + ";\nspacing 0.01;\n" +
                       "domain { min (-0.2 -0.2 -0.2); max (0.3 0.3 0.3); periodic (); }\n" +
                       "regions { block { kind fluid; shape box; min (0 0 0); max " +
                       (plane ? "(0.1 0.1 0)" : "(0.05 0.05 0.05)") + "; } }\n" +
                       "initialPressure hydrostatic;\n");
}

void expectFreeFall(int dimensions, std::size_t expectedParticles) {
    TemporaryCase fallCase("freeFall" + std::to_string(dimensions) + "D");
    writeFreeFallCase(fallCase, dimensions);
    ASSERT_EQ(fallCase.run("meniscusGen"), 0) << fallCase.err;
    ASSERT_EQ(fallCase.run("meniscus"), 0) << fallCase.out << fallCase.err;

    const Domain domain = readDomainFile(fallCase.dir() / "constant" / "domain");
    const Snapshot initial = readTimeDirectory(fallCase.dir() / "0", domain);
    ASSERT_EQ(initial.size(), expectedParticles);
    const CentreOfMass start = centreOfMass(asHeldInReal(initial));
    const Eigen::Vector3d g = dimensions == 2 ? Eigen::Vector3d(0, -9.81, 0) : Eigen::Vector3d(0, 0, -9.81);

    const auto times = findTimeDirectories(fallCase.dir());
    ASSERT_EQ(times.size(), 5u) << "0 and the four write times";
    // Float: each step rounds the positions, and early in the fall (t = 0.025 s, a shift of
    // 3 mm) their round-off is above 1e-6 of the shift: the floor is 2 ulps of the block's
    // size (2.4e-8 m in 2D; measured 3.4e-9 m). None in double.
    const double blockSize = dimensions == 2 ? 0.1 : 0.05;
    const double positionRoundOff = test::realIsFloat ? 2 * test::realEpsilon * blockSize : 0.0;
    double largestInternalSpeed = 0;
    for (const auto& time : times) {
        if (time.time == 0) continue;
        const Snapshot state = readTimeDirectory(time.path, domain);
        ASSERT_EQ(state.size(), expectedParticles) << time.name;
        const double t = state.time;
        EXPECT_NEAR(t, time.time, 1e-12) << "uniform/time agrees with the directory name";
        const CentreOfMass centre = centreOfMass(state);
        EXPECT_DOUBLE_EQ(centre.mass, start.mass) << "masses are constant";

        const Eigen::Vector3d expectedShift = 0.5 * g * t * t;
        const Eigen::Vector3d expectedVelocity = g * t;
        const double shiftError = (centre.position - start.position - expectedShift).norm();
        const double velocityError = (centre.velocity - expectedVelocity).norm();
        EXPECT_LE(shiftError, std::max(1e-6 * expectedShift.norm(), positionRoundOff))
            << "t = " << t << ": centre of mass moved by " << (centre.position - start.position).transpose()
            << ", free fall gives " << expectedShift.transpose();
        EXPECT_LE(velocityError, 1e-6 * expectedVelocity.norm())
            << "t = " << t << ": centre-of-mass velocity " << centre.velocity.transpose()
            << ", free fall gives " << expectedVelocity.transpose();
        std::cout << "[ measured ] " << dimensions << "D t = " << t << "  |shift error| / (g t^2/2) = "
                  << shiftError / expectedShift.norm()
                  << "  |velocity error| / (g t) = " << velocityError / expectedVelocity.norm()
                  << "  max |u - u_cm| = " << largestRelativeSpeed(state, centre.velocity) << " m/s\n";
        largestInternalSpeed = std::max(largestInternalSpeed, largestRelativeSpeed(state, centre.velocity));
    }
    // The unsupported hydrostatic pressure must have set the particles moving relative to
    // each other (measured: up to 0.04 m/s in 2D, 0.009 m/s in 3D, against round-off of
    // 1e-15 m/s), else the test would only check a rigid translation.
    EXPECT_GT(largestInternalSpeed, 2e-3);
}

TEST(SolverFreeFall, CentreOfMassOfA2DBlockFallsFreely) { expectFreeFall(2, 100); }

TEST(SolverFreeFall, CentreOfMassOfA3DBlockFallsFreely) { expectFreeFall(3, 125); }

}  // namespace
}  // namespace meniscus

// The order of accuracy in time of each integrator (system/sphSchemes `integrator`), on a
// stretching drop (the initial condition of Monaghan's elliptical drop, 1994, J. Comput.
// Phys. 110:399, sec. 5: a disc of water, radius 0.5 m, with u = A (x, -y), A = 1/s, no
// gravity, no walls) at spacing 0.02 m (1,961 particles), c0 = 20 m/s, run to t = 0.2 s,
// with steps of 4e-4, 2e-4 and 1e-4 s (Courant numbers c0 dt / h of 0.31 to 0.08), against
// a reference run of the symplectic scheme at 1.25e-5 s (its error there, 3e-9 m, is 1/60
// of the finest run's). The error is the largest distance of a particle
// from its place in the reference. Halving the step must divide it by about 2 for a first-
// order scheme and by about 4 for a second-order one.
//
// A case without walls and without artificial viscosity: the clamps of the wall models
// (p_w >= 0 for generalized walls, rho_w >= rho0 for dynamic ones) and the switch of
// artificial viscosity (approaching pairs only) make the equations non-smooth, and the
// observed order is then 1 for every scheme (measured on a small dam break with
// generalized walls: rk2 1.07, predictorCorrector 1.04).
//
// Measured (position errors at 4e-4, 2e-4, 1e-4 s; observed orders):
//   euler               2.7e-5, 1.3e-5, 6.7e-6 m; 1.00, 1.00 (one force sweep per step)
//   symplectic          3.1e-6, 8.2e-7, 2.0e-7 m; 1.93, 2.02 (one)
//   rk2                 7.9e-6, 3.3e-6, 8.2e-7 m; 1.29, 2.00 (two)
//   predictorCorrector  7.8e-6, 3.2e-6, 8.2e-7 m; 1.27, 1.99 (two)

#include "fields/FieldIO.hpp"
#include "particles/Domain.hpp"
#include "sph/CaseState.hpp"
#include "support/RoundOff.hpp"
#include "support/SmallDamBreak.hpp"
#include "support/TemporaryCase.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace meniscus {
namespace {

using test::TemporaryCase;

constexpr double spacing = 0.02;

Snapshot stretchedDrop(const std::string& integrator, double deltaT) {
    std::ostringstream name;
    name << "drop_" << integrator << "_" << deltaT;
    TemporaryCase drop(name.str());
    drop.write("system/particlesDict",
               "dimensions 2;\nspacing 0.02;\n"
               // The drop stretches to x = +-0.61 by t = 0.2: a domain that holds it (the
               // default, its bounds plus one support, would remove the tips).
               "domain { min (-1 -1 0); max (1 1 0); }\n"
               "regions { water { kind fluid; shape sphere; centre (0 0 0); radius 0.5; } }\n");
    drop.write("constant/transportProperties",
               "rho0 1000;\nnu 0;\nequationOfState { model tait; c0 20; gamma 7; }\n");
    std::ostringstream controlDict;
    controlDict << "application meniscus;\nstartFrom latestTime;\nstartTime 0;\nstopAt endTime;\n"
                << "endTime 0.2;\ndeltaT " << deltaT << ";\nadjustTimeStep yes;\nmaxDeltaT " << deltaT << ";\n"
                << "writeControl adjustableRunTime;\nwriteInterval 0.2;\npurgeWrite 0;\n"
                << "writeFormat binary;\nwritePrecision 8;\ntimeFormat general;\ntimePrecision 6;\n"
                << "runTimeModifiable no;\n";
    drop.write("system/controlDict", controlDict.str());
    drop.write("system/sphSchemes",
               "kernel wendlandC2;\nhOverDx 1.3;\ndensity continuity;\ndensityDiffusion { model none; }\n"
               "viscosity { model none; }\nwalls { model generalizedWall; }\nintegrator " + integrator +
                   ";\ntimeStep { courant 0.4; force 0.25; viscous 0.125; }\n");
    EXPECT_EQ(drop.run("meniscusGen"), 0) << drop.err;
    // u = A (x, -y): the drop stretches along x and thins along y.
    const std::vector<Eigen::Vector3d> positions = readVectorField(drop.dir() / "0" / "positions");
    std::vector<Eigen::Vector3d> velocity(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i) velocity[i] = {positions[i].x(), -positions[i].y(), 0.0};
    writeVectorField(drop.dir() / "0" / "U", velocity, FieldWriteOptions{WriteFormat::Binary, 8, "0"});

    EXPECT_EQ(drop.run("meniscus"), 0) << drop.out << drop.err;
    EXPECT_NE(drop.out.find("integrator: " + integrator), std::string::npos) << drop.out;
    const Domain domain = readDomainFile(drop.dir() / "constant" / "domain");
    return readTimeDirectory(drop.dir() / "0.2", domain);
}

const Snapshot& reference() {
    static const Snapshot state = stretchedDrop("symplectic", 1.25e-5);
    return state;
}

// log2 of the error ratios between successive halvings of the step.
std::vector<double> observedOrders(const std::string& integrator, std::vector<double> steps) {
    std::vector<double> errors;
    for (double deltaT : steps) {
        const Snapshot state = stretchedDrop(integrator, deltaT);
        if (state.size() != reference().size() || state.size() == 0) {
            ADD_FAILURE() << "particle counts differ";
            return {};
        }
        errors.push_back(test::largestDifference(state, reference()).position);
    }
    std::cout << "[ measured ] " << integrator << ": position errors " << errors[0] << ", " << errors[1] << ", "
              << errors[2] << " m; orders " << std::log2(errors[0] / errors[1]) << ", "
              << std::log2(errors[1] / errors[2]) << "\n";
    EXPECT_LT(errors[2], 0.01 * spacing) << "the error must be far below a spacing";
    return {std::log2(errors[0] / errors[1]), std::log2(errors[1] / errors[2])};
}

// In the float build the positions (0.5 m) carry float's round-off, 6e-8 m a step, which
// over the run's 500 to 2,000 steps is of the finest run's error (2e-7 m): the measured
// order is that of the round-off (0.01-0.03, benchmarks/results/singlePrecision.md), and the
// coarsest step is already at Courant 0.31: there are no larger steps to measure it at.
constexpr const char* floatRoundOffDominates =
    "float build: at these steps the position error is float's round-off, not the scheme's";

TEST(SolverIntegrators, EulerIsFirstOrder) {
    if (test::realIsFloat) GTEST_SKIP() << floatRoundOffDominates;
    for (double order : observedOrders("euler", {4e-4, 2e-4, 1e-4})) {
        EXPECT_GT(order, 0.8);
        EXPECT_LT(order, 1.4);
    }
}

class SecondOrderIntegrator : public ::testing::TestWithParam<const char*> {};

TEST_P(SecondOrderIntegrator, IsSecondOrder) {
    if (test::realIsFloat) GTEST_SKIP() << floatRoundOffDominates;
    const std::vector<double> orders = observedOrders(GetParam(), {4e-4, 2e-4, 1e-4});
    ASSERT_EQ(orders.size(), 2u);
    // The finest pair is in the asymptotic range; the coarsest step (Courant 0.31) is not
    // quite (rk2: 1.3 there, 2.0 on the finest pair).
    EXPECT_GT(orders[1], 1.7);
    EXPECT_LT(orders[1], 2.4);
    EXPECT_GT(orders[0], 1.1);
}

INSTANTIATE_TEST_SUITE_P(Integrators, SecondOrderIntegrator,
                         ::testing::Values("symplectic", "rk2", "predictorCorrector"));

}  // namespace
}  // namespace meniscus

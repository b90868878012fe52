// Function objects on solver runs with known answers (meniscusGen and meniscus as
// subprocesses, then meniscusPost):
//  - a 2D tank at rest (water 0.4 x 0.2 m, spacing 0.01 m, generalized walls): once it has
//    settled, the tank carries the water's weight (wallForce: Newton's third law, since the
//    fluid does not accelerate), a probe at mid-depth reads rho0 g (H - y), the mass does
//    not drift; run in two parts, the restart writing under its own start time;
//  - a free block of water in uniform motion without gravity or walls, compressed by 0.5%
//    so that it expands as it moves: the momentum stays M U0 (the pair forces are
//    antisymmetric), the centroid moves at U0, the kinetic energy grows from M |U0|^2 / 2.

#include "core/Real.hpp"
#include "fields/FieldIO.hpp"
#include "support/PostScene.hpp"
#include "support/RoundOff.hpp"
#include "support/SmallTank.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

namespace meniscus {
namespace {

namespace fs = std::filesystem;
using test::TemporaryCase;

constexpr double rho0 = 1000, g = 9.81, spacing = 0.01;

// The mass of `particles` particles of rho0 dx^2 as the solver holds it: each particle's mass
// rounded to Real once (core/Real.hpp; 0.1 kg is 0.1 + 1.5e-9 in float), the identity in double.
double heldMass(int particles) { return particles * double(Real(rho0 * spacing * spacing)); }

const std::string controlDict = R"(
application meniscus; startFrom latestTime; startTime 0; stopAt endTime; endTime ENDTIME;
deltaT 1e-5; adjustTimeStep yes; maxDeltaT 1e-3;
writeControl adjustableRunTime; writeInterval WRITEINTERVAL; purgeWrite 0;
writeFormat binary; writePrecision 8; timeFormat general; timePrecision 6; runTimeModifiable no;
)";

std::string withTimes(std::string text, const std::string& endTime, const std::string& writeInterval) {
    text.replace(text.find("ENDTIME"), 7, endTime);
    text.replace(text.find("WRITEINTERVAL"), 13, writeInterval);
    return text;
}

const std::string schemes = R"(
kernel wendlandC2; hOverDx 1.3; density continuity;
densityDiffusion { model molteniColagrossi; delta 0.1; }
viscosity { model artificial; alpha 0.02; }
integrator symplectic; timeStep { courant 0.2; force 0.25; viscous 0.125; }
)";

// Mean of a column over the rows with time in [from, to].
double meanOver(const test::DatTable& table, const std::string& column, double from, double to) {
    double sum = 0;
    int count = 0;
    for (std::size_t k = 0; k < table.rows.size(); ++k)
        if (table.at(k, "time") >= from && table.at(k, "time") <= to) {
            sum += table.at(k, column);
            ++count;
        }
    EXPECT_GT(count, 10);
    return sum / count;
}

TEST(FunctionObjectsInRunPhysics, SettledTankCarriesItsWeight) {
    TemporaryCase tank("tank");
    const std::string functions = R"(
functions
{
    tankForce { type wallForce; walls (tank); writeControl timeStep; writeInterval 5; }
    midDepth  { type probes; fields (p); points ((0.2 0.1 0) (0.05 0.05 0)); writeControl timeStep; writeInterval 5; }
    balance   { type conservation; writeControl timeStep; writeInterval 50; }
    energy    { type energies; writeControl timeStep; writeInterval 50; }
}
)";
    // Run to 0.25 s, then restart to 0.5 s: the function objects of the restart write under
    // postProcessing/<name>/0.25/.
    test::writeSmallTank(tank, {.hOverDx = 1.3, .walls = "generalizedWall"});
    tank.write("system/controlDict", withTimes(controlDict, "0.25", "0.25") + functions);
    ASSERT_EQ(tank.run("meniscusGen"), 0) << tank.err;
    ASSERT_EQ(tank.run("meniscus"), 0) << tank.out << tank.err;
    tank.write("system/controlDict", withTimes(controlDict, "0.5", "0.25") + functions);
    ASSERT_EQ(tank.run("meniscus"), 0) << tank.out << tank.err;

    const double H = 0.2, weight = rho0 * g * 0.4 * H;
    const auto firstRun = test::readDat(tank.dir() / "postProcessing/tankForce/0/tankForce.dat");
    EXPECT_NEAR(firstRun.rows.back()[0], 0.25, 1e-3) << "the first run's file ends at its end";
    const auto force = test::readDat(tank.dir() / "postProcessing/tankForce/0.25/tankForce.dat");
    EXPECT_NEAR(force.at(0, "time"), 0.25, 1e-9) << "the restart's file starts at its start";
    ASSERT_EQ(force.columns, (std::vector<std::string>{"time", "F_x", "F_y"}));
    // Settled: the second half of the run, over the sloshing that remains.
    const double meanFy = meanOver(force, "F_y", 0.25, 0.5);
    const double meanFx = meanOver(force, "F_x", 0.25, 0.5);
    std::cout << "settled tank: mean F_y " << meanFy << " N/m against the weight " << weight << " (ratio "
              << -meanFy / weight << "), mean F_x " << meanFx << "\n";
    EXPECT_NEAR(-meanFy, weight, 0.01 * weight) << "the tank carries the weight of the water";
    EXPECT_NEAR(meanFx, 0, 0.001 * weight);

    // Probes: mid-depth and near a corner, against the hydrostatic pressure of the water's
    // actual height (the cells of the particles reach H), within 3% of rho0 g H.
    const auto probes = test::readDat(tank.dir() / "postProcessing/midDepth/0.25/midDepth.dat");
    std::cout << "probes: p(0.2, 0.1) " << meanOver(probes, "p_0", 0.25, 0.5) << " against " << rho0 * g * (H - 0.1)
              << ", p(0.05, 0.05) " << meanOver(probes, "p_1", 0.25, 0.5) << " against " << rho0 * g * (H - 0.05)
              << " Pa\n";
    EXPECT_NEAR(meanOver(probes, "p_0", 0.25, 0.5), rho0 * g * (H - 0.1), 0.03 * rho0 * g * H);
    EXPECT_NEAR(meanOver(probes, "p_1", 0.25, 0.5), rho0 * g * (H - 0.05), 0.03 * rho0 * g * H);

    const auto balance = test::readDat(tank.dir() / "postProcessing/balance/0.25/balance.dat");
    EXPECT_EQ(balance.rows.back()[balance.column("massDrift")], 0) << "particle masses are constant";
    EXPECT_NEAR(balance.at(0, "mass"), heldMass(40 * 20), 1e-6) << "rho0 0.4 H";
    const auto energy = test::readDat(tank.dir() / "postProcessing/energy/0.25/energy.dat");
    EXPECT_LT(energy.rows.back()[energy.column("kinetic")], 1e-4 * weight * H) << "at rest";

    // meniscusPost over the written times gives the same force at the written times.
    ASSERT_EQ(tank.run("meniscusPost", "-func 'wallForce(walls=(tank))' -time 0.25:"), 0) << tank.err;
    const auto post = test::readDat(tank.dir() / "postProcessing/wallForce/0.25/wallForce.dat");
    ASSERT_EQ(post.rows.size(), 2u);
    EXPECT_NEAR(-post.at(1, "F_y"), weight, 0.02 * weight);
}

TEST(FunctionObjectsInRunPhysics, UniformFlowKeepsItsMomentum) {
    TemporaryCase flow("uniformFlow");
    flow.write("system/controlDict", withTimes(controlDict, "0.02", "0.01") + R"(
functions
{
    balance { type conservation; writeControl timeStep; writeInterval 10; }
    energy  { type energies; writeControl timeStep; writeInterval 10; }
    block   { type dropletShape; writeControl timeStep; writeInterval 10; }
}
)");
    flow.write("system/sphSchemes", schemes + "walls { model generalizedWall; }\n");
    flow.write("constant/transportProperties",
               "rho0 1000; nu 1e-6; equationOfState { model tait; c0 10; gamma 7; }\n");
    flow.write("system/particlesDict", R"(
dimensions 2; spacing 0.01;
regions { water { kind fluid; shape box; min (0 0 0); max (0.1 0.1 0); } }
)");
    ASSERT_EQ(flow.run("meniscusGen"), 0) << flow.err;
    // Every particle moving at U0 (0/U), the block compressed to 1.005 rho0 (0/rho; the
    // mass stays rho0 dx^2): the Tait pressure, 507 Pa, drives it apart.
    const Eigen::Vector3d U0(0.5, -0.25, 0);
    const auto positions = readVectorField(flow.dir() / "0" / "positions");
    FieldWriteOptions options;
    options.location = "0";
    writeVectorField(flow.dir() / "0" / "U", std::vector<Eigen::Vector3d>(positions.size(), U0), options);
    writeScalarField(flow.dir() / "0" / "rho", std::vector<double>(positions.size(), 1.005 * rho0), options);
    std::filesystem::remove(flow.dir() / "0" / "p");
    ASSERT_EQ(flow.run("meniscus"), 0) << flow.out << flow.err;

    const double M = heldMass(10 * 10);  // rho0 0.1 0.1, the masses as held in Real
    // In float each step rounds the velocities (0.5 m/s to half an ulp, 3e-8 m/s): over the
    // run's ~80 steps and 100 particles of 0.1 kg the momentum walks by about 3e-8 sqrt(80 x
    // 100) 0.1 = 2.7e-7 kg m/s; measured |P - P0| up to 1.3e-7 (0.11 ulp of M), the mean U_x
    // 4.8e-9 m/s off. The floor, 2 ulps of M (2.4e-6 kg m/s), and of 1 m/s for the mean velocity.
    constexpr double momentumRoundOff = test::roundOffFloor(1e-9, 2), driftRoundOff = test::roundOffFloor(1e-10, 2);
    const auto balance = test::readDat(flow.dir() / "postProcessing/balance/0/balance.dat");
    double largestDrift = 0;
    for (std::size_t k = 0; k < balance.rows.size(); ++k)
        largestDrift = std::max(largestDrift, balance.at(k, "momentumDrift"));
    std::cout << "uniform flow: " << balance.rows.size() << " samples, largest |P - P0| " << largestDrift
              << " kg m/s for M |U0| = " << M * U0.norm() << "\n";
    ASSERT_GT(balance.rows.size(), 5u);
    for (std::size_t k = 0; k < balance.rows.size(); ++k) {
        EXPECT_NEAR(balance.at(k, "momentum_x"), M * U0.x(), momentumRoundOff * M) << "row " << k;
        EXPECT_NEAR(balance.at(k, "momentum_y"), M * U0.y(), momentumRoundOff * M) << "row " << k;
        EXPECT_LT(balance.at(k, "momentumDrift"), driftRoundOff * M) << "row " << k;
        EXPECT_EQ(balance.at(k, "massDrift"), 0);
    }
    // The block drifts at U0 as a whole; its mean velocity is U0 and the kinetic energy of
    // the mean motion M |U0|^2 / 2 is a lower bound of the total.
    const auto block = test::readDat(flow.dir() / "postProcessing/block/0/block.dat");
    const std::size_t last = block.rows.size() - 1;
    const double t = block.at(last, "time");
    EXPECT_NEAR(block.at(last, "U_x"), U0.x(), momentumRoundOff);
    EXPECT_NEAR(block.at(last, "x"), 0.05 + U0.x() * t, 1e-6);
    const auto energy = test::readDat(flow.dir() / "postProcessing/energy/0/energy.dat");
    EXPECT_NEAR(energy.at(0, "kinetic"), 0.5 * M * U0.squaredNorm(), 1e-9);
    const double expansion = energy.rows.back()[energy.column("kinetic")] - 0.5 * M * U0.squaredNorm();
    std::cout << "uniform flow: kinetic energy of the expansion " << expansion << " J/m\n";
    EXPECT_GT(expansion, 1e-6 * 0.5 * M * U0.squaredNorm()) << "the block must have moved apart";
}

}  // namespace
}  // namespace meniscus

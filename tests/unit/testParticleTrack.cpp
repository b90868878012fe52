// particleTrack (issue 6): follows chosen particles by id, and the particles nearest to
// given points at the start, through re-orderings. Known answers:
//  - snapshots of a lattice in uniform translation x = x0 + U t, shuffled between times:
//    the tracked rows are x0 + U t of the chosen particles (exact to 1e-12 m);
//  - a block of fluid at rest pressure (p = 0, uniform density) falling freely with no walls:
//    no pair force acts (p = 0, no relative velocity), so every particle follows
//    y0 - g t^2/2, which the symplectic scheme integrates exactly for any step sequence;
//    the rows, in the run and through meniscusPost over the written times, agree with it to
//    1e-9 m (measured 6e-12 m: the .dat holds 10 significant digits), while the solver's
//    re-sort by cell has changed the particle order.

#include "fields/TimeDirectory.hpp"
#include "post/ParticleTrack.hpp"
#include "sph/CaseState.hpp"
#include "support/PostScene.hpp"
#include "support/RoundOff.hpp"
#include "support/TemporaryCase.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace meniscus {
namespace {

using test::vec;

Snapshot translatedLattice(double t, const Eigen::Vector3d& velocity, int shuffle) {
    Snapshot s = test::emptySnapshot(2, 0.01);
    test::addLattice(
        s, vec(0, 0), vec(0.1, 0.1), [](const Eigen::Vector3d&) { return true; }, 0, true, 1000, {},
        velocity);
    s.id.resize(s.size());
    std::iota(s.id.begin(), s.id.end(), 0);
    for (auto& x : s.position) x += velocity * t;
    for (std::size_t i = 0; i < s.size(); ++i)
        s.pressure[i] = 10.0 * s.id[i];  // a label to check the columns by
    // Re-order as the solver's cell sort does: every array by the same permutation.
    std::vector<std::size_t> order(s.size());
    std::iota(order.begin(), order.end(), 0);
    std::rotate(order.begin(), order.begin() + shuffle, order.end());
    std::reverse(order.begin(), order.end());
    Snapshot shuffled = s;
    for (std::size_t k = 0; k < order.size(); ++k) {
        shuffled.position[k] = s.position[order[k]];
        shuffled.velocity[k] = s.velocity[order[k]];
        shuffled.pressure[k] = s.pressure[order[k]];
        shuffled.id[k] = s.id[order[k]];
    }
    shuffled.time = t;
    return shuffled;
}

TEST(ParticleTrack, FollowsIdsAndTheNearestParticleThroughReOrderings) {
    test::PostCase postCase(2, 0.01, {{"water", 0, GroupKind::Fluid}});
    const Dictionary dict = test::functionDict(
        "type particleTrack; ids (5 42); nearest ((0.0351 0.0749 0)); writeControl timeStep;");
    const Eigen::Vector3d velocity = vec(0.3, -0.1);
    const Snapshot first = translatedLattice(0, velocity, 0);
    std::vector<Eigen::Vector3d> start(first.size());
    for (std::size_t i = 0; i < first.size(); ++i)
        start[static_cast<std::size_t>(first.id[i])] = first.position[i];
    // The lattice point nearest to (0.0351 0.0749): (0.035 0.075).
    std::int32_t nearestId = -1;
    for (std::size_t i = 0; i < first.size(); ++i)
        if ((first.position[i] - vec(0.035, 0.075)).norm() < 1e-12) nearestId = first.id[i];
    ASSERT_GE(nearestId, 0);
    {
        ParticleTrack track("track", dict, postCase.context);
        const std::vector<double> times{0, 0.1, 0.25};
        for (std::size_t k = 0; k < times.size(); ++k) {
            Snapshot s = translatedLattice(times[k], velocity, static_cast<int>(17 * k));
            if (k == 2) {  // particle 42 has left the run (removed outside the domain)
                const auto gone = std::find(s.id.begin(), s.id.end(), 42) - s.id.begin();
                for (auto* field : {&s.position, &s.velocity}) field->erase(field->begin() + gone);
                for (auto* field : {&s.density, &s.pressure, &s.mass})
                    field->erase(field->begin() + gone);
                s.group.erase(s.group.begin() + gone);
                s.isFluid.erase(s.isFluid.begin() + gone);
                s.id.erase(s.id.begin() + gone);
            }
            track.execute(s);
        }
        EXPECT_EQ(track.ids(), (std::vector<std::int32_t>{5, 42, nearestId}));
    }
    const test::DatTable table = test::readDat(postCase.dir() / "postProcessing/track/0/track.dat");
    ASSERT_EQ(table.rows.size(), 3u);
    const std::vector<std::string> expectedColumns{"time",  "x_5", "y_5",  "U_x_5",
                                                   "U_y_5", "p_5", "rho_5"};
    ASSERT_GE(table.columns.size(), expectedColumns.size());
    EXPECT_TRUE(std::equal(expectedColumns.begin(), expectedColumns.end(), table.columns.begin()));
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
        const double t = table.at(r, "time");
        for (const std::int32_t id : {std::int32_t{5}, std::int32_t{42}, nearestId}) {
            const std::string s = "_" + std::to_string(id);
            if (id == 42 && r == 2) {
                EXPECT_TRUE(std::isnan(table.at(r, "x" + s)))
                    << "a particle that is gone gives nan";
                continue;
            }
            const Eigen::Vector3d expected = start[static_cast<std::size_t>(id)] + velocity * t;
            EXPECT_NEAR(table.at(r, "x" + s), expected.x(), 1e-12) << "id " << id << " t " << t;
            EXPECT_NEAR(table.at(r, "y" + s), expected.y(), 1e-12) << "id " << id << " t " << t;
            EXPECT_DOUBLE_EQ(table.at(r, "U_x" + s), velocity.x());
            EXPECT_DOUBLE_EQ(table.at(r, "p" + s), 10.0 * id);
            EXPECT_DOUBLE_EQ(table.at(r, "rho" + s), 1000.0);
        }
    }
    bool nearestNamed = false;
    for (const auto& line : table.header)
        nearestNamed = nearestNamed ||
                       line.find("particle " + std::to_string(nearestId) + ": nearest to") == 0;
    EXPECT_TRUE(nearestNamed) << "the header says how each particle was chosen";
}

// A restart keeps the particle `nearest` chose at the first start: at the restart time the
// lattice has moved by 0.03 m, so another particle is nearest to the point, but the track
// goes on with the first one (read from postProcessing/track/0/track.dat); points other
// than those of the first start are chosen anew.
TEST(ParticleTrack, ARestartKeepsTheParticlesChosenAtTheFirstStart) {
    test::PostCase postCase(2, 0.01, {{"water", 0, GroupKind::Fluid}});
    const Dictionary dict = test::functionDict(
        "type particleTrack; nearest ((0.0351 0.0749 0)); writeControl timeStep;");
    const Eigen::Vector3d velocity = vec(0.3, 0);
    std::int32_t firstChoice = -1;
    {
        ParticleTrack track("track", dict, postCase.context);
        track.execute(translatedLattice(0, velocity, 0));
        firstChoice = track.ids().at(0);
    }
    FunctionObjectContext restart = postCase.context;
    restart.startTimeName = "0.1";
    const Snapshot later = translatedLattice(0.1, velocity, 5);
    {
        ParticleTrack track("track", dict, restart);
        track.execute(later);
        ASSERT_EQ(track.ids(), std::vector<std::int32_t>{firstChoice});
    }
    const test::DatTable table = test::readDat(postCase.dir() / "postProcessing/track/0.1/track.dat");
    ASSERT_EQ(table.rows.size(), 1u);
    const auto self = std::find(later.id.begin(), later.id.end(), firstChoice) - later.id.begin();
    EXPECT_NEAR(table.at(0, "x_" + std::to_string(firstChoice)), later.position[self].x(), 1e-12);
    bool saysSo = false;
    for (const auto& line : table.header) saysSo = saysSo || line.find("at the run's first start") != std::string::npos;
    EXPECT_TRUE(saysSo) << "the header says where the choice came from";
    // Another point: a new choice at the restart (the particle nearest now).
    const Dictionary other = test::functionDict(
        "type particleTrack; nearest ((0.0451 0.0349 0)); writeControl timeStep;");
    FunctionObjectContext again = postCase.context;
    again.startTimeName = "0.2";
    ParticleTrack track("track", other, again);
    track.execute(later);
    const auto nearestNow = std::min_element(later.position.begin(), later.position.end(), [](const auto& a, const auto& b) {
        return (a - vec(0.0451, 0.0349)).squaredNorm() < (b - vec(0.0451, 0.0349)).squaredNorm();
    }) - later.position.begin();
    EXPECT_EQ(track.ids(), std::vector<std::int32_t>{later.id[nearestNow]});
    EXPECT_NE(later.id[nearestNow], firstChoice);
}

TEST(ParticleTrack, BadSettingsAreFatal) {
    test::PostCase postCase(2, 0.01, {{"water", 0, GroupKind::Fluid}});
    EXPECT_THROW(ParticleTrack("t", test::functionDict("type particleTrack;"), postCase.context),
                 FatalError);
    EXPECT_THROW(
        ParticleTrack("t", test::functionDict("type particleTrack; ids (-1);"), postCase.context),
        FatalError);
    EXPECT_THROW(
        ParticleTrack("t", test::functionDict("type particleTrack; idz (1);"), postCase.context),
        FatalError);
    ParticleTrack unknown("t", test::functionDict("type particleTrack; ids (100000);"),
                          postCase.context);
    try {
        unknown.execute(translatedLattice(0, vec(0, 0), 0));
        ADD_FAILURE() << "an id that is not in the state must be fatal";
    } catch (const FatalError& error) {
        EXPECT_NE(error.message().find("particle id 100000 is not in the state"), std::string::npos)
            << error.message();
        EXPECT_EQ(error.keyword(), "ids");
    }
}

// The free-falling block, tracked in the run and by meniscusPost over its time directories.
void writeFallingBlock(const test::TemporaryCase& fallCase) {
    fallCase.write("system/controlDict", R"(
application meniscus; startFrom latestTime; startTime 0; stopAt endTime; endTime 0.05;
deltaT 1e-5; adjustTimeStep yes; maxDeltaT 1e-3;
writeControl adjustableRunTime; writeInterval 0.025; purgeWrite 0;
writeFormat binary; writePrecision 8; timeFormat general; timePrecision 6; runTimeModifiable no;
functions
{
    track { type particleTrack; ids (0 57); nearest ((0.0549 0.0951 0)); writeControl timeStep; writeInterval 1; }
}
)");
    fallCase.write("system/sphSchemes", R"(
kernel wendlandC2; hOverDx 1.3; density continuity; densityDiffusion { model none; }
viscosity { model artificial; alpha 0.02; } walls { model generalizedWall; } integrator symplectic;
sortInterval 5;
)");
    fallCase.write("constant/transportProperties",
                   "rho0 1000; nu 1e-6; equationOfState { model tait; c0 20; gamma 7; }\n");
    fallCase.write("constant/g", "value (0 -9.81 0);\n");
    fallCase.write("system/particlesDict", R"(
dimensions 2; spacing 0.01;
domain { min (-0.2 -0.2 0); max (0.3 0.3 0); periodic (); }
regions { block { kind fluid; shape box; min (0 0 0); max (0.1 0.1 0); } }
initialPressure none;
)");
}

void expectFreeFallRows(const test::DatTable& table, const Snapshot& initial,
                        std::size_t expectedRows) {
    ASSERT_EQ(table.rows.size(), expectedRows);
    ASSERT_EQ(table.columns.size(), 1u + 3 * 6);
    std::vector<Eigen::Vector3d> start(initial.size());
    for (std::size_t i = 0; i < initial.size(); ++i)
        start[static_cast<std::size_t>(initial.id[i])] = toDouble(toReal(initial.position[i]));  // as held in Real
    double largest = 0, largestSpeedError = 0;
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
        const double t = table.at(r, "time");
        for (std::size_t c = 1; c < table.columns.size(); c += 6) {
            const std::string name = table.columns[c];  // x_<id>
            const auto id = static_cast<std::size_t>(std::stoi(name.substr(2)));
            const Eigen::Vector3d expected = start[id] + vec(0, -0.5 * 9.81 * t * t);
            const double error =
                std::hypot(table.rows[r][c] - expected.x(), table.rows[r][c + 1] - expected.y());
            // Float: the start rounded to Real once (above), then each step rounds the
            // positions (half an ulp, 3.7e-9 m, at 0.1 m), a bias over the fall's steps:
            // the floor is 8 ulps of 1 m (9.5e-7 m), as in testLeavingParticles.
            EXPECT_LE(error, test::roundOffFloor(1e-9, 8)) << "id " << id << " at t = " << t;
            // The velocity likewise: each of the 388 steps rounds U (half an ulp, 1.5e-8 m/s,
            // at 0.5 m/s; 5.8e-6 m/s in all), measured 1.6e-6 m/s in float: 32 ulps of 1 m/s
            // (3.8e-6 m/s). Positions: measured 3.0e-8 m.
            EXPECT_NEAR(table.rows[r][c + 3], -9.81 * t, test::roundOffFloor(1e-9, 32))
                << "U_y of id " << id << " at t = " << t;
            largest = std::max(largest, error);
            largestSpeedError = std::max(largestSpeedError, std::abs(table.rows[r][c + 3] + 9.81 * t));
        }
    }
    std::cout << "[ measured ] largest |x - x_analytic| of the tracked particles: " << largest
              << " m, of U_y: " << largestSpeedError << " m/s, over " << table.rows.size() << " rows\n";
}

TEST(ParticleTrack, AFreelyFallingBlockInTheRunAndThroughMeniscusPost) {
    test::TemporaryCase fallCase("trackFall");
    writeFallingBlock(fallCase);
    ASSERT_EQ(fallCase.run("meniscusGen"), 0) << fallCase.err;
    ASSERT_EQ(fallCase.run("meniscus"), 0) << fallCase.out << fallCase.err;
    const Domain domain = readDomainFile(fallCase.dir() / "constant" / "domain");
    const Snapshot initial = readTimeDirectory(fallCase.dir() / "0", domain);
    const Snapshot last = readTimeDirectory(fallCase.dir() / "0.05", domain);
    ASSERT_EQ(initial.size(), 100u);
    ASSERT_EQ(last.size(), 100u);
    EXPECT_FALSE(initial.idsFromFileOrder) << "meniscusGen writes 0/id";
    EXPECT_NE(last.id, initial.id)
        << "the re-sort by cell has re-ordered the particles (else the test proves little)";

    const test::DatTable inRun = test::readDat(fallCase.dir() / "postProcessing/track/0/track.dat");
    expectFreeFallRows(inRun, initial,
                       static_cast<std::size_t>(last.step) + 1);  // the start and every step
    EXPECT_EQ(inRun.columns[1], "x_0");
    EXPECT_EQ(inRun.columns[7], "x_57");

    ASSERT_EQ(fallCase.run("meniscusPost",
                           "-func 'particleTrack(ids=(0 57), nearest=((0.0549 0.0951 0)))'"),
              0)
        << fallCase.out << fallCase.err;
    const test::DatTable post =
        test::readDat(fallCase.dir() / "postProcessing/particleTrack/0/particleTrack.dat");
    expectFreeFallRows(post, initial, 3);  // 0, 0.025, 0.05
    EXPECT_EQ(post.columns, inRun.columns) << "the same particles, chosen at time 0";
}

}  // namespace
}  // namespace meniscus

// Particle ids (ParticleSet.hpp): labels for life, written by meniscusGen to 0/id, carried
// by the cell re-sort, the periodic ghosts (testPeriodicHalo), restarts (testSolverRestart*,
// which compare them bit for bit) and the VTK output; a case without 0/id (written before
// ids) is numbered in file order, with a log line; a bad id file is a FatalError.

#include "fields/TimeDirectory.hpp"
#include "particles/ParticleSet.hpp"
#include "sph/CaseState.hpp"
#include "support/TemporaryCase.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <numeric>

namespace meniscus {
namespace {

namespace fs = std::filesystem;

TEST(ParticleIds, TheReorderPermutesTheIdsWithThePositions) {
    ParticleSet<2> particles;
    particles.resize(4);
    for (std::size_t i = 0; i < 4; ++i) particles.position[i] = RealVector<2>(Real(i), 0);
    EXPECT_EQ(particles.id, (std::vector<std::int32_t>{0, 1, 2, 3})) << "resize numbers them";
    ScratchBuffer scratch;
    particles.reorder({2, 0, 3, 1}, scratch);
    EXPECT_EQ(particles.id, (std::vector<std::int32_t>{2, 0, 3, 1}));
    for (std::size_t i = 0; i < 4; ++i)
        EXPECT_EQ(particles.position[i].x(), Real(particles.id[i]));
}

void writeBlock(const test::TemporaryCase& block) {
    block.write("system/controlDict", R"(
application meniscus; startFrom latestTime; startTime 0; stopAt endTime; endTime 0.002;
deltaT 1e-5; adjustTimeStep yes; maxDeltaT 1e-3; writeControl adjustableRunTime; writeInterval 0.002;
purgeWrite 0; writeFormat ascii; writePrecision 8; timeFormat general; timePrecision 6; runTimeModifiable no;
functions { vtk { type vtkWrite; } }
)");
    block.write("system/sphSchemes", "kernel wendlandC2; hOverDx 1.3; sortInterval 1;\n");
    block.write("constant/transportProperties",
                "rho0 1000; nu 1e-6; equationOfState { model tait; c0 20; gamma 7; }\n");
    block.write("constant/g", "value (0 -9.81 0);\n");
    block.write("system/particlesDict", R"(
dimensions 2; spacing 0.01;
domain { min (-0.2 -0.2 0); max (0.3 0.3 0); periodic (); }
regions { block { kind fluid; shape box; min (0 0 0); max (0.1 0.05 0); } }
initialPressure hydrostatic;
)");
}

TEST(ParticleIds, ACaseWithoutIdsIsNumberedInFileOrderAndWritesThem) {
    test::TemporaryCase block("idsOld");
    writeBlock(block);
    ASSERT_EQ(block.run("meniscusGen"), 0) << block.err;
    ASSERT_TRUE(fs::exists(block.dir() / "0" / "id"));
    fs::remove(block.dir() / "0" / "id");  // as a case of before the ids
    ASSERT_EQ(block.run("meniscus"), 0) << block.out << block.err;
    EXPECT_NE(block.out.find("Particle ids: 0/id is absent"), std::string::npos) << block.out;
    const Domain domain = readDomainFile(block.dir() / "constant" / "domain");
    const Snapshot initial = readTimeDirectory(block.dir() / "0", domain);
    EXPECT_TRUE(initial.idsFromFileOrder);
    const Snapshot last = readTimeDirectory(block.dir() / "0.002", domain);
    ASSERT_FALSE(last.idsFromFileOrder) << "the run writes the ids";
    ASSERT_EQ(last.size(), initial.size());
    // Particle k of 0/ is the one with id k: its group and mass, and it has moved less than a
    // spacing.
    for (std::size_t i = 0; i < last.size(); ++i) {
        const auto k = static_cast<std::size_t>(last.id[i]);
        EXPECT_EQ(last.mass[i], initial.mass[k]);
        EXPECT_LT((last.position[i] - initial.position[k]).norm(), 0.005) << "id " << k;
    }
    // The VTK output carries the ids.
    const std::string vtp = block.read("VTK/idsOld_0.vtp");
    EXPECT_NE(vtp.find("Name=\"id\""), std::string::npos);
}

TEST(ParticleIds, ARepeatedOrNegativeIdIsFatal) {
    test::TemporaryCase block("idsBad");
    writeBlock(block);
    ASSERT_EQ(block.run("meniscusGen"), 0) << block.err;
    const Domain domain = readDomainFile(block.dir() / "constant" / "domain");
    const std::size_t n = readTimeDirectory(block.dir() / "0", domain).size();
    FieldWriteOptions options;
    options.format = WriteFormat::Ascii;
    std::vector<std::int32_t> ids(n);
    std::iota(ids.begin(), ids.end(), 0);
    ids[3] = 7;
    writeLabelField(block.dir() / "0" / "id", ids, options);
    ASSERT_EQ(block.run("meniscus"), 1);
    EXPECT_NE(block.err.find("two particles have the id 7"), std::string::npos) << block.err;
    EXPECT_NE(block.err.find("0/id"), std::string::npos) << block.err;
    ids[3] = -2;
    writeLabelField(block.dir() / "0" / "id", ids, options);
    ASSERT_EQ(block.run("meniscus"), 1);
    EXPECT_NE(block.err.find("ids must be non-negative"), std::string::npos) << block.err;
}

}  // namespace
}  // namespace meniscus

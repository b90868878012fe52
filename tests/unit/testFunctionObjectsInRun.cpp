// Function objects in a real solver run (meniscusGen and meniscus as subprocesses) on a
// small 2D dam break (200 fluid, 318 wall particles, 0.05 s): surfaceFront writes
// postProcessing/<name>/<startTime>/<name>.dat with its header and one line per execution,
// its values agree with the written time directories, and a restart writes under the new
// start time; vtkWrite writes VTK/<case>_<step>.vtp and VTK/<case>.vtp.series.

#include "fields/TimeDirectory.hpp"
#include "particles/Domain.hpp"
#include "post/SurfaceFront.hpp"
#include "sph/CaseState.hpp"
#include "support/TemporaryCase.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace meniscus {
namespace {

namespace fs = std::filesystem;

using test::TemporaryCase;

void writeDamBreakCase(const TemporaryCase& damBreak, double endTime) {
    damBreak.write("system/controlDict",
                   "application meniscus;\nstartFrom latestTime;\nstartTime 0;\nstopAt endTime;\n"
                   "endTime " + std::to_string(endTime) + ";\n"
                   "deltaT 1e-5;\nadjustTimeStep yes;\nmaxDeltaT 1e-3;\n"
                   "writeControl adjustableRunTime;\nwriteInterval 0.01;\npurgeWrite 0;\n"
                   "writeFormat binary;\nwritePrecision 8;\ntimeFormat general;\ntimePrecision 6;\n"
                   "runTimeModifiable no;\n"
                   R"(
functions
{
    front           // every 10 steps
    {
        type            surfaceFront;
        direction       (1 0 0);
        writeControl    timeStep;
        writeInterval   10;
    }
    frontAtWrites   // at the solver's write times, to compare with the time directories
    {
        type            surfaceFront;
        writeControl    writeTime;
    }
    vtk
    {
        type            vtkWrite;
    }
}
)");
    damBreak.write("system/sphSchemes",
                   "kernel wendlandC2;\nhOverDx 1.3;\ndensity continuity;\n"
                   "densityDiffusion { model molteniColagrossi; delta 0.1; }\n"
                   "viscosity { model artificial; alpha 0.02; }\nwalls { model dynamic; }\n"
                   "integrator symplectic;\ntimeStep { courant 0.2; force 0.25; viscous 0.125; }\n");
    damBreak.write("constant/transportProperties",
                   "rho0 1000;\nnu 1e-6;\nequationOfState { model tait; c0 auto; gamma 7; }\n");
    damBreak.write("constant/g", "value (0 -9.81 0);\n");
    damBreak.write("system/particlesDict", R"(
dimensions 2;
spacing 0.01;
regions
{
    water { kind fluid; shape box;      min (0 0 0); max (0.1 0.2 0); }
    tank  { kind wall;  shape boxShell; min (0 0 0); max (0.4 0.3 0); open (yMax); }
}
initialPressure hydrostatic;
)");
}

struct FrontLine {
    double time = 0, front = 0, back = 0;
    long count = 0;
};

struct FrontFile {
    std::vector<std::string> header;
    std::vector<FrontLine> lines;
};

FrontFile readFrontFile(const fs::path& file) {
    FrontFile result;
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("#", 0) == 0) {
            EXPECT_TRUE(result.lines.empty()) << "header lines come first: " << line;
            result.header.push_back(line);
            continue;
        }
        std::istringstream words(line);
        FrontLine values;
        words >> values.time >> values.front >> values.back >> values.count;
        EXPECT_TRUE(words && (words >> std::ws).eof()) << "four columns expected: '" << line << "'";
        result.lines.push_back(values);
    }
    return result;
}

long lastStep(const fs::path& caseDir) {
    return readTimeState(findTimeDirectories(caseDir).back().path / "uniform" / "time").step;
}

TEST(FunctionObjectsInRun, SurfaceFrontWritesOneLinePerExecution) {
    TemporaryCase damBreak("damBreakFront");
    writeDamBreakCase(damBreak, 0.05);
    ASSERT_EQ(damBreak.run("meniscusGen"), 0) << damBreak.err;
    ASSERT_EQ(damBreak.run("meniscus"), 0) << damBreak.out << damBreak.err;

    const fs::path file = damBreak.dir() / "postProcessing" / "front" / "0" / "front.dat";
    ASSERT_TRUE(fs::exists(file)) << file;
    const FrontFile front = readFrontFile(file);
    ASSERT_EQ(front.header.size(), 2u);
    EXPECT_NE(front.header[0].find("surfaceFront"), std::string::npos) << front.header[0];
    EXPECT_EQ(front.header[1], "# time front back count");

    // The start state, then every step whose index is a multiple of 10.
    const long steps = lastStep(damBreak.dir());
    ASSERT_GT(steps, 100);
    EXPECT_EQ(static_cast<long>(front.lines.size()), 1 + steps / 10) << steps << " steps";

    // The start: the water column's cells span x in [0, 0.1] exactly, from the outermost
    // particles' centres 0.005 and 0.095 as the run holds them (rounded to Real once: in float
    // 0.095 is 0.095 - 1.2e-9; the same in double).
    // The .dat file has 10 significant digits: exact for 0.1 and 0, not for the float values.
    constexpr double halfSpacing = 0.005;
    const auto asWritten = [](double value) {
        char text[32];
        std::snprintf(text, sizeof text, "%.10g", value);
        return std::stod(text);
    };
    EXPECT_EQ(front.lines.front().time, 0.0);
    EXPECT_NEAR(front.lines.front().front, asWritten(double(Real(0.1 - halfSpacing)) + halfSpacing), 1e-12);
    EXPECT_NEAR(front.lines.front().back, asWritten(double(Real(halfSpacing)) - halfSpacing), 1e-12);
    for (std::size_t k = 0; k < front.lines.size(); ++k) {
        EXPECT_EQ(front.lines[k].count, 200) << "line " << k;
        if (k > 0) {
            EXPECT_GT(front.lines[k].time, front.lines[k - 1].time) << "line " << k;
        }
    }
    // The column collapses: by 0.05 s the foot has moved out (about 0.5 cm; never back).
    EXPECT_GT(front.lines.back().front, 0.1 + 0.002);
}

TEST(FunctionObjectsInRun, SurfaceFrontAtWriteTimesMatchesTheTimeDirectories) {
    TemporaryCase damBreak("damBreakFrontAtWrites");
    writeDamBreakCase(damBreak, 0.05);
    ASSERT_EQ(damBreak.run("meniscusGen"), 0) << damBreak.err;
    ASSERT_EQ(damBreak.run("meniscus"), 0) << damBreak.out << damBreak.err;

    const FrontFile front =
        readFrontFile(damBreak.dir() / "postProcessing" / "frontAtWrites" / "0" / "frontAtWrites.dat");
    const auto times = findTimeDirectories(damBreak.dir());
    ASSERT_EQ(times.size(), 6u);
    ASSERT_EQ(front.lines.size(), times.size()) << "the start state and each write";
    const Domain domain = readDomainFile(damBreak.dir() / "constant" / "domain");
    for (std::size_t k = 0; k < times.size(); ++k) {
        Snapshot state = readTimeDirectory(times[k].path, domain);
        // As the run held it: the start as written (double) rounded to Real once, as the
        // later times are written (a no-op in double).
        for (Eigen::Vector3d& x : state.position) x = toDouble(toReal(x));
        const auto expected = SurfaceFront::measure(state, {1, 0, 0}, {});
        // The .dat file has 10 significant digits.
        EXPECT_NEAR(front.lines[k].time, times[k].time, 1e-10) << times[k].name;
        EXPECT_NEAR(front.lines[k].front, expected.front, 1e-9) << times[k].name;
        EXPECT_NEAR(front.lines[k].back, expected.back, 1e-9) << times[k].name;
        EXPECT_EQ(front.lines[k].count, static_cast<long>(expected.count)) << times[k].name;
    }
}

TEST(FunctionObjectsInRun, ARestartWritesUnderItsStartTime) {
    TemporaryCase damBreak("damBreakFrontRestart");
    writeDamBreakCase(damBreak, 0.02);
    ASSERT_EQ(damBreak.run("meniscusGen"), 0) << damBreak.err;
    ASSERT_EQ(damBreak.run("meniscus"), 0) << damBreak.out << damBreak.err;
    const fs::path first = damBreak.dir() / "postProcessing" / "frontAtWrites" / "0" / "frontAtWrites.dat";
    const std::string firstText = TemporaryCase::slurp(first);

    writeDamBreakCase(damBreak, 0.04);
    ASSERT_EQ(damBreak.run("meniscus"), 0) << damBreak.out << damBreak.err;
    EXPECT_EQ(TemporaryCase::slurp(first), firstText) << "the first run's output is kept";
    const FrontFile second = readFrontFile(damBreak.dir() / "postProcessing" / "frontAtWrites" / "0.02" /
                                           "frontAtWrites.dat");
    ASSERT_EQ(second.lines.size(), 3u) << "the start state 0.02, then 0.03 and 0.04";
    EXPECT_NEAR(second.lines[0].time, 0.02, 1e-12);
    EXPECT_NEAR(second.lines[2].time, 0.04, 1e-12);
}

TEST(FunctionObjectsInRun, VtkWriteWritesOneFilePerWriteAndTheSeries) {
    TemporaryCase damBreak("damBreakVtk");
    writeDamBreakCase(damBreak, 0.03);
    ASSERT_EQ(damBreak.run("meniscusGen"), 0) << damBreak.err;
    ASSERT_EQ(damBreak.run("meniscus"), 0) << damBreak.out << damBreak.err;

    const std::string series = TemporaryCase::slurp(damBreak.dir() / "VTK" / "damBreakVtk.vtp.series");
    ASSERT_FALSE(series.empty());
    std::size_t vtpFiles = 0;
    for (const auto& entry : fs::directory_iterator(damBreak.dir() / "VTK"))
        vtpFiles += entry.path().extension() == ".vtp";
    const auto times = findTimeDirectories(damBreak.dir());
    ASSERT_EQ(times.size(), 4u);
    EXPECT_EQ(vtpFiles, times.size()) << "the start state and each write";

    std::size_t previous = 0;
    for (const auto& time : times) {
        const long step = time.time == 0 ? 0 : readTimeState(time.path / "uniform" / "time").step;
        const std::string name = "damBreakVtk_" + std::to_string(step) + ".vtp";
        EXPECT_TRUE(fs::exists(damBreak.dir() / "VTK" / name)) << name;
        const std::size_t at = series.find("\"" + name + "\"");
        ASSERT_NE(at, std::string::npos) << name << " missing from\n" << series;
        EXPECT_GE(at, previous) << "the series lists the files in time order";
        previous = at;
        // The file's time follows its name in the same entry.
        const std::string entry = series.substr(at, series.find('}', at) - at);
        std::ostringstream timeText;
        timeText << time.time;
        EXPECT_NE(entry.find(timeText.str()), std::string::npos) << entry;
    }
}

// `-noFunctionObjects` runs the solver alone.
TEST(FunctionObjectsInRun, NoFunctionObjectsWritesNoPostProcessing) {
    TemporaryCase damBreak("damBreakNoFunctions");
    writeDamBreakCase(damBreak, 0.01);
    ASSERT_EQ(damBreak.run("meniscusGen"), 0) << damBreak.err;
    ASSERT_EQ(damBreak.run("meniscus", "-noFunctionObjects"), 0) << damBreak.out << damBreak.err;
    EXPECT_TRUE(fs::exists(damBreak.dir() / "0.01"));
    EXPECT_FALSE(fs::exists(damBreak.dir() / "postProcessing"));
    EXPECT_FALSE(fs::exists(damBreak.dir() / "VTK"));
}

}  // namespace
}  // namespace meniscus

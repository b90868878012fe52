// Bad input through the real entry points (issue 7): the solver's own reading of a case
// (runSolver with -dry-run, in this process, on a case that meniscusGen generated), the
// generator's reading of system/particlesDict (readCaseSettings, readParticlesDict,
// generateParticles, as meniscusGen calls them) and the field reader on damaged time
// directories. Each mistake must stop with a FatalError that names the file, the line
// where there is one, and the keyword, and says what is wrong; nothing may crash (a crash
// here kills the test program). The dictionary syntax itself is covered, case by case, in
// testDictionaryErrors.cpp and the applications' exit status in testApplications.cpp; the
// cases here are others.

#include "core/Dictionary.hpp"
#include "particles/ParticleGenerator.hpp"
#include "post/FunctionObjectList.hpp"
#include "particles/ParticlesDict.hpp"
#include "sph/Kernels.hpp"
#include "sph/Solver.hpp"
#include "sph/SphSettings.hpp"
#include "support/TemporaryCase.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace meniscus {
namespace {

namespace fs = std::filesystem;

using test::TemporaryCase;

// The tiny tank of tests/unit/data/cases, generated once (binary fields) for all tests.
const fs::path& generatedTank() {
    static const fs::path dir = [] {
        const fs::path root = fs::temp_directory_path() / ("meniscus_badInput_" + std::to_string(::getpid()));
        fs::remove_all(root);
        fs::create_directories(root);
        const fs::path tank = root / "tinyTank2D";
        fs::copy(fs::path(MENISCUS_TEST_DATA) / "cases" / "tinyTank2D", tank, fs::copy_options::recursive);
        const std::string command = "OMP_NUM_THREADS=1 '" +
                                    (fs::path(MENISCUS_BINARY_DIR) / "bin" / "meniscusGen").string() +
                                    "' -case '" + tank.string() + "' >/dev/null 2>&1";
        if (std::system(command.c_str()) != 0) ADD_FAILURE() << "meniscusGen failed on " << tank;
        std::atexit([] {
            std::error_code ignored;
            fs::remove_all(fs::temp_directory_path() / ("meniscus_badInput_" + std::to_string(::getpid())),
                           ignored);
        });
        return tank;
    }();
    return dir;
}

class Tank : public TemporaryCase {
public:
    Tank() : TemporaryCase("tinyTank2D") {
        fs::remove_all(dir());
        fs::copy(generatedTank(), dir(), fs::copy_options::recursive);
    }
    // What meniscus -dry-run does, in this process.
    void dryRun() const {
        SolverOptions options;
        options.caseDir = dir();
        options.dryRun = true;
        options.makeObserver = [](const RunInfo& info) -> std::unique_ptr<StepObserver> {
            const Dictionary controlDict = Dictionary::readFile(info.caseDir / "system" / "controlDict");
            const FunctionObjectContext context{info.caseDir, info.caseDir.filename().string(),
                                                info.startTimeName, info.domain};
            return std::make_unique<FunctionObjectList>(&controlDict.subDict("functions"), context);
        };
        std::ostringstream log;
        runSolver(options, log);
    }

    // What meniscusGen reads and checks before it writes anything.
    void generate() const {
        const CaseSettings caseSettings = readCaseSettings(dir());
        const double supportFactor = kernelSupportFactor(caseSettings.scheme.kernel);
        const int layers = static_cast<int>(std::ceil(supportFactor * caseSettings.scheme.hOverDx - 1e-9));
        const Dictionary dict = Dictionary::readFile(dir() / "system" / "particlesDict");
        generateParticles(readParticlesDict(dict, layers).generator);
    }
};

// The error a call gives, or a test failure if it gives none.
FatalError errorOf(const std::function<void()>& call) {
    try {
        call();
    } catch (const FatalError& error) {
        return error;
    }
    ADD_FAILURE() << "no FatalError";
    return FatalError("none");
}

bool endsWith(const std::string& text, const std::string& end) {
    return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

enum class Entry { Solver, Generator };

struct LineMistake {
    std::string name;
    Entry entry;
    std::string file;         // relative to the case
    std::string line;         // the pristine line, without its indentation
    std::string replacement;  // the mistake
    std::string keyword;      // what the error must name
    int lineOffset;           // the error's line from the replaced one, or noLine (0 expected)
    std::vector<std::string> mentions;
};

constexpr int noLine = -1000;

std::ostream& operator<<(std::ostream& out, const LineMistake& m) { return out << m.name; }

class BadCaseLine : public testing::TestWithParam<LineMistake> {};

TEST_P(BadCaseLine, NamesFileLineAndKeyword) {
    const LineMistake& m = GetParam();
    Tank tank;
    const int line = tank.replaceLine(m.file, m.line, m.replacement);
    const FatalError error = errorOf([&] {
        if (m.entry == Entry::Solver) tank.dryRun();
        else tank.generate();
    });
    EXPECT_TRUE(endsWith(error.where().file, m.file)) << error.report();
    EXPECT_EQ(error.where().line, m.lineOffset == noLine ? 0 : line + m.lineOffset) << error.report();
    EXPECT_EQ(error.keyword(), m.keyword) << error.report();
    for (const std::string& mention : m.mentions)
        EXPECT_NE(error.message().find(mention), std::string::npos) << "'" << mention << "' not in\n"
                                                                    << error.report();
}

std::string lineCaseName(const testing::TestParamInfo<LineMistake>& info) { return info.param.name; }

const std::string schemes = "system/sphSchemes";
const std::string transport = "constant/transportProperties";
const std::string gravity = "constant/g";
const std::string control = "system/controlDict";
const std::string particles = "system/particlesDict";
const std::string domainFile = "constant/domain";

const std::string kernelLine = "kernel          wendlandC2;";
const std::string hOverDxLine = "hOverDx         1.3;";
const std::string densityLine = "density         continuity;";
const std::string diffusionLine = "densityDiffusion { model molteniColagrossi; delta 0.1; }";
const std::string viscosityLine = "viscosity       { model artificial; alpha 0.02; }";
const std::string wallsLine = "walls           { model dynamic; }";
const std::string integratorLine = "integrator      symplectic;";
const std::string timeStepLine = "timeStep        { courant 0.2; force 0.25; viscous 0.125; }";

// clang-format off
const LineMistake schemeMistakes[] = {
    {"HOverDxNotANumber", Entry::Solver, schemes, hOverDxLine, "hOverDx one;", "hOverDx", 0,
     {"Expected a number but found 'one'"}},
    {"HOverDxNegative", Entry::Solver, schemes, hOverDxLine, "hOverDx -1.3;", "hOverDx", 0,
     {"between 0.5 and 4"}},
    {"HOverDxNaN", Entry::Solver, schemes, hOverDxLine, "hOverDx nan;", "hOverDx", 0, {"nan"}},
    {"HOverDxMissingSemicolon", Entry::Solver, schemes, hOverDxLine, "hOverDx 1.3", "hOverDx", 2,
     {"missing ';'"}},
    {"KernelGivenAList", Entry::Solver, schemes, kernelLine, "kernel (wendlandC2);", "kernel", 0,
     {"Expected a word"}},
    {"KernelCaseWrong", Entry::Solver, schemes, kernelLine, "kernel WendlandC2;", "kernel", 0,
     {"'WendlandC2'", "did you mean 'wendlandC2'?"}},
    {"DensityMisspelt", Entry::Solver, schemes, densityLine, "density continuty;", "density", 0,
     {"'continuty'", "continuity or summation", "did you mean 'continuity'?"}},
    {"DensityKeywordMisspelt", Entry::Solver, schemes, densityLine, "densty continuity;", "densty", 0,
     {"did you mean 'density'?"}},
    {"DiffusionModelUnknown", Entry::Solver, schemes, diffusionLine,
     "densityDiffusion { model molteni; delta 0.1; }", "model", 0, {"'molteni'", "molteniColagrossi"}},
    {"DiffusionModelMissing", Entry::Solver, schemes, diffusionLine, "densityDiffusion { delta 0.1; }",
     "model", 0, {"'model' not found"}},
    {"DiffusionDeltaAboveOne", Entry::Solver, schemes, diffusionLine,
     "densityDiffusion { model molteniColagrossi; delta 2; }", "delta", 0, {"between 0 and 1"}},
    {"DiffusionKeywordMisspelt", Entry::Solver, schemes, diffusionLine,
     "densityDiffusion { model molteniColagrossi; detla 0.1; }", "detla", 0, {"did you mean 'delta'?"}},
    {"DiffusionGivenAWord", Entry::Solver, schemes, diffusionLine, "densityDiffusion molteniColagrossi;",
     "densityDiffusion", 0, {"sub-dictionary"}},
    {"ViscosityAlphaNegative", Entry::Solver, schemes, viscosityLine,
     "viscosity { model artificial; alpha -0.02; }", "alpha", 0, {"must not be negative"}},
    {"ViscosityAlphaAVector", Entry::Solver, schemes, viscosityLine,
     "viscosity { model artificial; alpha (0.02 0 0); }", "alpha", 0, {"Expected a number"}},
    {"WallModelUnknown", Entry::Solver, schemes, wallsLine, "walls { model dynamc; }", "model", 0,
     {"'dynamc'", "generalizedWall", "did you mean 'dynamic'?"}},
    {"WallKeywordMisspelt", Entry::Solver, schemes, wallsLine, "walls { modle dynamic; }", "modle", 0,
     {"did you mean 'model'?"}},
    {"IntegratorUnknown", Entry::Solver, schemes, integratorLine, "integrator leapfrog;", "integrator", 0,
     {"'leapfrog'", "symplectic", "euler"}},
    {"TimeStepForceZero", Entry::Solver, schemes, timeStepLine,
     "timeStep { courant 0.2; force 0; viscous 0.125; }", "force", 0, {"(0, 1]"}},
    {"TimeStepViscousNotANumber", Entry::Solver, schemes, timeStepLine,
     "timeStep { courant 0.2; force 0.25; viscous small; }", "viscous", 0, {"Expected a number"}},
    {"SummationWithDynamicWalls", Entry::Solver, schemes, densityLine, "density summation;", "density",
     0, {"generalizedWall"}},
    {"SortIntervalZero", Entry::Solver, schemes, integratorLine, "integrator symplectic; sortInterval 0;",
     "sortInterval", 0, {"at least 1"}},
    {"NeighbourListSkinTooLarge", Entry::Solver, schemes, integratorLine, "integrator symplectic; neighbourListSkin 2;",
     "neighbourListSkin", 0, {"between 0", "0.5", "0.05 is the default"}},
    {"SchemesUnclosedBrace", Entry::Solver, schemes, wallsLine, "walls { model dynamic;", "walls", 0,
     {"Missing '}'"}},
};

const LineMistake transportMistakes[] = {
    {"NuNegative", Entry::Solver, transport, "nu              1e-6;", "nu -1e-6;", "nu", 0,
     {"must not be negative"}},
    {"NuAWord", Entry::Solver, transport, "nu              1e-6;", "nu water;", "nu", 0,
     {"Expected a number but found 'water'"}},
    {"Rho0Missing", Entry::Solver, transport, "rho0            1000;", "", "rho0", noLine,
     {"'rho0' not found"}},
    {"Rho0Zero", Entry::Solver, transport, "rho0            1000;", "rho0 0;", "rho0", 0, {"positive"}},
    {"C0Negative", Entry::Solver, transport, "c0          auto;", "c0 -10;", "c0", 0, {"positive, or auto"}},
    {"C0Misspelt", Entry::Solver, transport, "c0          auto;", "c0 aut;", "c0", 0, {"'aut'"}},
    {"GammaBelowOne", Entry::Solver, transport, "gamma       7;", "gamma 0.5;", "gamma", 0, {"at least 1"}},
    {"GammaWithoutTait", Entry::Solver, transport, "model       tait;", "model linear;", "gamma", 2,
     {"tait"}},
    {"TransportKeywordMisspelt", Entry::Solver, transport, "nu              1e-6;", "mu 1e-6;", "mu", 0,
     {"did you mean 'nu'?"}},
    {"ExpectedSpeedNegative", Entry::Solver, transport, "gamma       7;", "gamma 7; expectedSpeed -1;",
     "expectedSpeed", 0, {"must not be negative"}},
    {"GravityTwoComponents", Entry::Solver, gravity, "value           (0 -9.81 0);", "value (0 -9.81);",
     "value", 0, {"3 components but found 2"}},
    {"GravityAWord", Entry::Solver, gravity, "value           (0 -9.81 0);", "value down;", "value", 0,
     {"Expected a list"}},
};

const LineMistake controlMistakes[] = {
    {"StartFromMisspelt", Entry::Solver, control, "startFrom       latestTime;", "startFrom lastTime;",
     "startFrom", 0, {"'lastTime'", "latestTime"}},
    {"StartTimeWithoutDirectory", Entry::Solver, control, "startTime       0;",
     "startTime 0.001; startFrom startTime;", "startTime", 0, {"no time directory", "0.001",
                                                                "the time directories are: 0"}},
    {"DeltaTZero", Entry::Solver, control, "deltaT          1e-5;", "deltaT 0;", "deltaT", 0, {"positive"}},
    {"WriteIntervalNegative", Entry::Solver, control, "writeInterval   0.005;", "writeInterval -1;",
     "writeInterval", 0, {"positive"}},
    {"WritePrecisionAWord", Entry::Solver, control, "writePrecision  8;", "writePrecision high;",
     "writePrecision", 0, {"Expected an integer"}},
    {"FunctionWithoutType", Entry::Solver, control, "type            vtkWrite;", "", "type", -2,
     {"'type' not found"}},
    {"FunctionOfAGroupThatDoesNotExist", Entry::Solver, control, "direction       (1 0 0);",
     "direction (1 0 0); groups (oil);", "groups", 0, {"'oil'", "water"}},
    {"FunctionWriteIntervalZero", Entry::Solver, control, "writeInterval   10;", "writeInterval 0;",
     "writeInterval", 0, {}},
};

const LineMistake particleMistakes[] = {
    {"SpacingZero", Entry::Generator, particles, "spacing         0.01;", "spacing 0;", "spacing", 0,
     {"positive"}},
    {"SpacingAWord", Entry::Generator, particles, "spacing         0.01;", "spacing fine;", "spacing", 0,
     {"Expected a number but found 'fine'"}},
    {"SpacingMissing", Entry::Generator, particles, "spacing         0.01;", "", "spacing", noLine,
     {"'spacing' not found"}},
    {"DimensionsNotAnInteger", Entry::Generator, particles, "dimensions      2;", "dimensions 2.5;",
     "dimensions", 0, {"Expected an integer"}},
    {"RegionsMisspelt", Entry::Generator, particles, "regions", "regons", "regons", 0,
     {"did you mean 'regions'?"}},
    {"RegionKindMissing", Entry::Generator, particles, "kind    fluid;", "", "kind", -2, {"'kind' not found"}},
    {"ShapeKeywordMisspelt", Entry::Generator, particles, "shape   box;", "shpe box;", "shpe", 0,
     {"did you mean 'shape'?"}},
    {"SphereGivenBoxKeywords", Entry::Generator, particles, "shape   box;", "shape sphere; centre (0.05 0.05 0);",
     "min", 1, {"Unknown keyword 'min'", "centre or radius"}},
    {"SphereWithoutRadius", Entry::Generator, particles, "kind    fluid;",
     "kind fluid; shape sphere; centre (0.05 0.05 0); radius 0.02; } drop { kind fluid; shape sphere; "
     "centre (0.05 0.12 0); } water2 {", "radius", 0, {"'radius' not found"}},
    {"LayersZero", Entry::Generator, particles, "open    (yMax);", "open (yMax); layers 0;", "layers", 0,
     {}},
    {"OpenOnAFilledBox", Entry::Generator, particles, "shape   box;", "shape box; open (yMax);", "open", 0,
     {}},
    {"OriginTwoComponents", Entry::Generator, particles, "spacing         0.01;",
     "spacing 0.01; origin (0 0);", "origin", 0, {"3 components but found 2"}},
    {"PeriodicUnknownAxis", Entry::Generator, particles, "spacing         0.01;",
     "spacing 0.01; domain { min (-0.1 -0.1 0); max (0.3 0.3 0); periodic (q); }", "periodic", 0, {}},
    {"DomainMinAboveMax", Entry::Generator, particles, "spacing         0.01;",
     "spacing 0.01; domain { min (0.3 0.3 0); max (-0.1 -0.1 0); }", "max", 0, {"max must exceed min"}},
    {"MaxAVectorOfWords", Entry::Generator, particles, "max     (0.2 0.15 0);", "max (a b c);", "max", 0,
     {"Expected a number but found 'a'"}},
};
// clang-format on

INSTANTIATE_TEST_SUITE_P(Schemes, BadCaseLine, testing::ValuesIn(schemeMistakes), lineCaseName);
INSTANTIATE_TEST_SUITE_P(Transport, BadCaseLine, testing::ValuesIn(transportMistakes), lineCaseName);
INSTANTIATE_TEST_SUITE_P(Control, BadCaseLine, testing::ValuesIn(controlMistakes), lineCaseName);
INSTANTIATE_TEST_SUITE_P(Particles, BadCaseLine, testing::ValuesIn(particleMistakes), lineCaseName);

// ---- Damaged files of the case: missing, wrong length, truncated, non-finite ----------

struct FileDamage {
    std::string name;
    std::function<void(const Tank&)> damage;
    std::string file;     // the error names it (its end)
    int line;             // -1: any line
    std::string keyword;  // "" where the error has none
    std::vector<std::string> mentions;
};

std::ostream& operator<<(std::ostream& out, const FileDamage& d) { return out << d.name; }

class BadCaseFile : public testing::TestWithParam<FileDamage> {};

TEST_P(BadCaseFile, NamesTheFile) {
    const FileDamage& d = GetParam();
    Tank tank;
    d.damage(tank);
    const FatalError error = errorOf([&] { tank.dryRun(); });
    EXPECT_TRUE(endsWith(error.where().file, d.file)) << error.report();
    if (d.line >= 0) {
        EXPECT_EQ(error.where().line, d.line) << error.report();
    }
    EXPECT_EQ(error.keyword(), d.keyword) << error.report();
    for (const std::string& mention : d.mentions)
        EXPECT_NE(error.message().find(mention), std::string::npos) << "'" << mention << "' not in\n"
                                                                    << error.report();
    EXPECT_NE(error.report().find("--> FATAL ERROR"), std::string::npos);
}

std::string fileCaseName(const testing::TestParamInfo<FileDamage>& info) { return info.param.name; }

// The offset of the first value of a binary field: just after the '(' that follows the count.
std::size_t firstBinaryValue(const std::string& text) {
    const std::size_t header = text.find("// * *");
    return text.find('(', text.find('\n', header)) + 1;
}

void rewrite(const Tank& tank, const std::string& relative, const std::function<void(std::string&)>& edit) {
    std::string text = tank.read(relative);
    edit(text);
    std::ofstream(tank.dir() / relative, std::ios::binary | std::ios::trunc) << text;
}

// The count line of a field file, e.g. "268", replaced by `count`.
void setCount(std::string& text, const std::string& count) {
    const std::size_t header = text.find("// * *");
    const std::size_t start = text.find('\n', header) + 1;
    const std::size_t countStart = text.find_first_not_of("\n ", start);
    const std::size_t countEnd = text.find_first_of("\n(", countStart);
    text.replace(countStart, countEnd - countStart, count);
}

const double nan = std::numeric_limits<double>::quiet_NaN();

// clang-format off
const FileDamage fileDamages[] = {
    {"PositionsMissing", [](const Tank& t) { fs::remove(t.dir() / "0" / "positions"); }, "0/positions", 0,
     "", {"cannot open"}},
    {"RhoMissing", [](const Tank& t) { fs::remove(t.dir() / "0" / "rho"); }, "0/rho", 0, "", {}},
    {"PositionsADirectory", [](const Tank& t) {
         fs::remove(t.dir() / "0" / "positions"); fs::create_directory(t.dir() / "0" / "positions"); },
     "0/positions", 0, "", {}},
    {"RhoEmptyFile", [](const Tank& t) { std::ofstream(t.dir() / "0" / "rho", std::ios::trunc); }, "0/rho", -1,
     "", {"FoamFile"}},
    {"RhoTruncatedBinary", [](const Tank& t) {
         rewrite(t, "0/rho", [](std::string& s) { s.resize(firstBinaryValue(s) + 100); }); },
     "0/rho", -1, "", {"truncated"}},
    {"PositionsTruncatedBinary", [](const Tank& t) {
         rewrite(t, "0/positions", [](std::string& s) { s.resize(firstBinaryValue(s) + 24 * 10 + 5); }); },
     "0/positions", -1, "", {"truncated"}},
    {"RhoNaNInBinary", [](const Tank& t) {
         rewrite(t, "0/rho", [](std::string& s) { std::memcpy(&s[firstBinaryValue(s) + 8 * 7], &nan, 8); }); },
     "0/rho", -1, "", {"non-finite", "index 7"}},
    {"PositionNaNInBinary", [](const Tank& t) {
         rewrite(t, "0/positions", [](std::string& s) { std::memcpy(&s[firstBinaryValue(s) + 8 * 4], &nan, 8); }); },
     "0/positions", -1, "", {"non-finite"}},
    {"RhoShorterThanPositions", [](const Tank& t) {
         rewrite(t, "0/rho", [](std::string& s) {
             setCount(s, "267");
             const std::size_t close = s.rfind(')');
             s.erase(close - 8, 8); }); },
     "0/rho", -1, "", {"267", "268"}},
    {"MassCountLargerThanData", [](const Tank& t) {
         rewrite(t, "0/mass", [](std::string& s) { setCount(s, "300"); }); },
     "0/mass", -1, "", {}},
    {"UWrongClass", [](const Tank& t) {
         rewrite(t, "0/U", [](std::string& s) {
             s.replace(s.find("vectorField"), 11, "scalarField"); }); },
     "0/U", -1, "class", {"'scalarField'", "expected vectorField"}},
    {"RhoUnknownFormat", [](const Tank& t) {
         rewrite(t, "0/rho", [](std::string& s) { s.replace(s.find("binary;"), 7, "text;"); }); },
     "0/rho", -1, "format", {"'text'", "ascii", "binary"}},
    {"GroupIndexNotInDomain", [](const Tank& t) {
         rewrite(t, "0/group", [](std::string& s) {
             const std::int32_t seven = 7; std::memcpy(&s[firstBinaryValue(s) + 4 * 3], &seven, 4); }); },
     "0/group", 0, "group", {"group 7", "groups 0 to 1"}},
    {"DomainMissing", [](const Tank& t) { fs::remove(t.dir() / "constant" / "domain"); }, "constant/domain", 0,
     "", {}},
    {"DomainSpacingZero", [](const Tank& t) {
         rewrite(t, "constant/domain", [](std::string& s) { s.replace(s.find("spacing     0.01;"), 17, "spacing 0;"); }); },
     "constant/domain", -1, "spacing", {"positive"}},
    {"DomainSpacingNegative", [](const Tank& t) {
         rewrite(t, "constant/domain", [](std::string& s) { s.replace(s.find("spacing     0.01;"), 17, "spacing -0.01;"); }); },
     "constant/domain", -1, "spacing", {"positive"}},
    {"DomainGroupKindUnknown", [](const Tank& t) {
         rewrite(t, "constant/domain", [](std::string& s) { s.replace(s.find("kind wall;"), 10, "kind solid;"); }); },
     "constant/domain", -1, "kind", {"'solid'", "wall"}},
    {"SchemesMissing", [](const Tank& t) { fs::remove(t.dir() / "system" / "sphSchemes"); }, "system/sphSchemes",
     0, "", {"Cannot open"}},
    {"ControlDictMissing", [](const Tank& t) { fs::remove(t.dir() / "system" / "controlDict"); },
     "system/controlDict", 0, "", {"Cannot open"}},
    {"UniformTimeGarbage", [](const Tank& t) {
         std::ofstream(t.dir() / "0" / "uniform" / "time", std::ios::trunc) << "value (;\n"; },
     "0/uniform/time", -1, "", {}},
};
// clang-format on

INSTANTIATE_TEST_SUITE_P(Fields, BadCaseFile, testing::ValuesIn(fileDamages), fileCaseName);

}  // namespace
}  // namespace meniscus

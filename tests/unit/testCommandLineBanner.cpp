// The log banner (what the command line and the case look like at the top of every log)
// and the Log helpers.

#include "core/CommandLine.hpp"
#include "core/Log.hpp"
#include "core/VectorInstructions.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <sstream>

namespace meniscus {
namespace {

BannerFacts exampleFacts() {
    BannerFacts facts;
    facts.version = "0.1.0";
    facts.build = "0.1.0 (GCC 12.2.0, optimised)";
    facts.exec = "meniscus -case droplet";
    facts.date = "Jun 03 2024";
    facts.time = "10:19:37";
    facts.host = "node7";
    facts.pid = 4242;
    facts.caseDir = "/home/user/run/droplet";
    facts.nProcs = 1;
    facts.ompThreads = 2;
    return facts;
}

TEST(Banner, OpenFoamStyleText) {
    const std::string expected =
        "/*---------------------------------------------------------------------------*\\\n"
        "|  Meniscus: SPH for microfluidics                                            |\n"
        "|  Version:  0.1.0                                                            |\n"
        "\\*---------------------------------------------------------------------------*/\n"
        "Build  : 0.1.0 (GCC 12.2.0, optimised)\n"
        "Exec   : meniscus -case droplet\n"
        "Date   : Jun 03 2024\n"
        "Time   : 10:19:37\n"
        "Host   : node7\n"
        "PID    : 4242\n"
        "Case   : /home/user/run/droplet\n"
        "nProcs : 1\n"
        "Threads: 2 (OpenMP)\n"
        "\n"
        "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n"
        "\n";
    EXPECT_EQ(bannerText(exampleFacts()), expected);
}

// The wait policy the runtime was given (core/ThreadPolicy.hpp) follows the thread count.
TEST(Banner, ThreadWaitPolicy) {
    BannerFacts facts = exampleFacts();
    facts.threadWait = "OMP_WAIT_POLICY=passive, GOMP_SPINCOUNT=300";
    EXPECT_NE(bannerText(facts).find("Threads: 2 (OpenMP; OMP_WAIT_POLICY=passive, GOMP_SPINCOUNT=300)\n"),
              std::string::npos)
        << bannerText(facts);
}

TEST(Banner, CurrentFactsOfThisProcess) {
    CommandLine cl("meniscus", "Weakly compressible SPH solver");
    std::ostringstream help;
    const char* argv[] = {"./meniscus"};
    ASSERT_TRUE(cl.parse(1, argv, help));
    const BannerFacts facts = currentBannerFacts(cl.commandLine(), cl.caseDir());
    EXPECT_EQ(facts.version, MENISCUS_VERSION);
    EXPECT_EQ(facts.build.rfind(MENISCUS_VERSION, 0), 0u) << facts.build;
    // The Build line says which neighbour-search path this build runs.
    EXPECT_NE(facts.build.find(std::string("search ") + searchInstructions()), std::string::npos) << facts.build;
    EXPECT_EQ(facts.exec, "meniscus");
    EXPECT_EQ(facts.caseDir, std::filesystem::current_path().string());
    EXPECT_EQ(facts.date.size(), 11u) << facts.date;  // "Jun 03 2024"
    EXPECT_EQ(facts.time.size(), 8u) << facts.time;   // "10:19:37"
    EXPECT_FALSE(facts.host.empty());
    EXPECT_GT(facts.pid, 0);
    EXPECT_EQ(facts.nProcs, 1);
    EXPECT_GE(facts.ompThreads, 1);
}

TEST(Log, WritesWhenEnabledAndSwallowsWhenNot) {
    std::ostringstream out;
    Log log(out);
    log << "Time = " << 0.01 << '\n';
    log.info() << "deltaT = " << 1e-5 << '\n';
    log.warning("c0 chosen from gravity");
    log.setEnabled(false);
    log << "hidden\n";
    log.banner(exampleFacts());
    log.setEnabled(true);
    log.end();
    EXPECT_EQ(out.str(),
              "Time = 0.01\ndeltaT = 1e-05\n\n--> WARNING\nc0 chosen from gravity\n\nEnd\n\n");
}

TEST(Log, SilentFromTheStart) {
    std::ostringstream out;
    Log log(out, false);
    log.banner(exampleFacts());
    log << 42;
    EXPECT_TRUE(out.str().empty());
    EXPECT_FALSE(log.enabled());
}

TEST(FormatDuration, UnitsAsAPersonReadsThem) {
    EXPECT_EQ(formatDuration(0), "0.0s");
    EXPECT_EQ(formatDuration(4.24), "4.2s");
    EXPECT_EQ(formatDuration(42.4), "42s");
    EXPECT_EQ(formatDuration(59.6), "1m00s");
    EXPECT_EQ(formatDuration(83), "1m23s");
    EXPECT_EQ(formatDuration(3599.4), "59m59s");
    EXPECT_EQ(formatDuration(7500), "2h05m");
    EXPECT_EQ(formatDuration(273600), "3d04h");
    EXPECT_EQ(formatDuration(-1), "--");
    EXPECT_EQ(formatDuration(std::numeric_limits<double>::infinity()), "--");
}

}  // namespace
}  // namespace meniscus

#include "core/Log.hpp"

#include "core/Real.hpp"
#include "core/VectorInstructions.hpp"

#include <omp.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>

namespace meniscus {

namespace {

// OpenFOAM's frame is 79 columns wide.
constexpr std::size_t bannerWidth = 79;

std::string boxLine(const std::string& text) {
    std::string line = "|  " + text;
    if (line.size() < bannerWidth - 1) line.resize(bannerWidth - 1, ' ');
    return line + "|\n";
}

std::string compilerName() {
#if defined(__clang__)
    return std::string("Clang ") + __clang_version__;
#elif defined(__GNUC__)
    return std::string("GCC ") + __VERSION__;
#else
    return "unknown compiler";
#endif
}

std::string formatted(const char* format, long a, long b) {
    std::array<char, 64> buffer{};
    std::snprintf(buffer.data(), buffer.size(), format, a, b);
    return buffer.data();
}

}  // namespace

BannerFacts currentBannerFacts(const std::string& commandLine,
                               const std::filesystem::path& caseDir) {
    BannerFacts facts;
    facts.version = MENISCUS_VERSION;
#ifdef NDEBUG
    const char* mode = "optimised";
#else
    const char* mode = "debug";
#endif
    // The precision of the particle data (cmake -DMENISCUS_REAL, core/Real.hpp) and the
    // instructions of the neighbour search and of the vectorised sweep rows
    // (core/VectorInstructions.hpp): which build ran.
    facts.build = facts.version + " (" + compilerName() + ", " + mode + ", particle data " + realName +
                  ", search " + searchInstructions() + ", Akinci sweep " + sweepInstructions() + ")";
    facts.exec = commandLine;

    const std::time_t now = std::time(nullptr);
    std::tm local{};
    localtime_r(&now, &local);
    std::array<char, 32> buffer{};
    std::strftime(buffer.data(), buffer.size(), "%b %d %Y", &local);
    facts.date = buffer.data();
    std::strftime(buffer.data(), buffer.size(), "%H:%M:%S", &local);
    facts.time = buffer.data();

    std::array<char, 256> host{};
    if (gethostname(host.data(), host.size() - 1) == 0) facts.host = host.data();
    facts.pid = static_cast<long>(getpid());
    facts.caseDir = caseDir.string();
    facts.nProcs = 1;
    facts.ompThreads = omp_get_max_threads();
    for (const char* variable : {"OMP_WAIT_POLICY", "GOMP_SPINCOUNT"}) {
        if (const char* value = std::getenv(variable)) {
            if (!facts.threadWait.empty()) facts.threadWait += ", ";
            facts.threadWait += std::string(variable) + '=' + value;
        }
    }
    return facts;
}

std::string bannerText(const BannerFacts& facts) {
    const std::string rule(bannerWidth - 4, '-');
    std::string out;
    out += "/*" + rule + "*\\\n";
    out += boxLine("Meniscus: SPH for microfluidics");
    out += boxLine("Version:  " + facts.version);
    out += "\\*" + rule + "*/\n";
    out += "Build  : " + facts.build + '\n';
    out += "Exec   : " + facts.exec + '\n';
    out += "Date   : " + facts.date + '\n';
    out += "Time   : " + facts.time + '\n';
    out += "Host   : " + facts.host + '\n';
    out += "PID    : " + std::to_string(facts.pid) + '\n';
    out += "Case   : " + facts.caseDir + '\n';
    out += "nProcs : " + std::to_string(facts.nProcs) + '\n';
    out += "Threads: " + std::to_string(facts.ompThreads) + " (OpenMP" +
           (facts.threadWait.empty() ? std::string() : "; " + facts.threadWait) + ")\n";
    out += "\n//";
    for (std::size_t i = 0; i < (bannerWidth - 5) / 2; ++i) out += " *";
    out += " //\n\n";
    return out;
}

std::string formatDuration(double seconds) {
    if (!std::isfinite(seconds) || seconds < 0) return "--";
    // Tenths only while they matter; beyond, the two largest units, as a person reads them.
    if (seconds < 9.95) {
        std::array<char, 16> buffer{};
        std::snprintf(buffer.data(), buffer.size(), "%.1fs", seconds);
        return buffer.data();
    }
    const long totalSeconds = std::lround(seconds);
    if (totalSeconds < 60) return std::to_string(totalSeconds) + "s";
    if (totalSeconds < 3600) return formatted("%ldm%02lds", totalSeconds / 60, totalSeconds % 60);
    const long totalMinutes = std::lround(seconds / 60);
    if (totalMinutes < 24 * 60)
        return formatted("%ldh%02ldm", totalMinutes / 60, totalMinutes % 60);
    const long totalHours = std::lround(seconds / 3600);
    return formatted("%ldd%02ldh", totalHours / 24, totalHours % 24);
}

void Log::warning(const std::string& message) {
    info() << "\n--> WARNING\n" << message << "\n\n";
}

}  // namespace meniscus

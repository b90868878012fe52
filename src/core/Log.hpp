#pragma once
// The run log in OpenFOAM style: the banner every application prints first, an Info-like
// stream for the rest, and small formatting helpers for log lines. The application owns
// its Log and passes it where output is needed; a silent Log lets tests run quietly.

#include <filesystem>
#include <ostream>
#include <string>

namespace meniscus {

// What the banner says, gathered once so that the text can be tested.
struct BannerFacts {
    std::string version;      // MENISCUS_VERSION
    std::string build;        // version, compiler, optimised or debug
    std::string exec;         // the command line as typed
    std::string date;         // "Jun 03 2024"
    std::string time;         // "10:19:37"
    std::string host;
    long pid = 0;
    std::string caseDir;      // absolute
    int nProcs = 1;           // MPI ranks; 1 until Meniscus runs in parallel
    int ompThreads = 1;
    // How idle threads wait, as the OpenMP runtime was told (core/ThreadPolicy.hpp):
    // "OMP_WAIT_POLICY=passive, GOMP_SPINCOUNT=300"; empty when neither is set.
    std::string threadWait;
};

// The facts for this process now: date, time, host, PID, OpenMP threads.
BannerFacts currentBannerFacts(const std::string& commandLine,
                               const std::filesystem::path& caseDir);

// The banner: the box with name and version, the facts, and OpenFOAM's `// * * *` rule.
std::string bannerText(const BannerFacts& facts);

// A duration for ETA and timing lines: "4.2s", "42s", "1m23s", "2h05m", "3d04h";
// "--" for a negative or non-finite value (no estimate yet).
std::string formatDuration(double seconds);

class Log {
public:
    // Writes to `out` when enabled; a disabled Log swallows everything.
    explicit Log(std::ostream& out, bool enabled = true) : out_(&out), enabled_(enabled) {}
    Log(const Log&) = delete;
    Log& operator=(const Log&) = delete;

    bool enabled() const { return enabled_; }
    void setEnabled(bool enabled) { enabled_ = enabled; }

    // The stream for ordinary log lines (OpenFOAM's Info).
    std::ostream& info() { return enabled_ ? *out_ : sink_; }
    template <class T>
    std::ostream& operator<<(const T& value) {
        return info() << value;
    }

    void banner(const BannerFacts& facts) { info() << bannerText(facts) << std::flush; }
    // "--> WARNING" and the message, in the log where the user reads the run.
    void warning(const std::string& message);
    // The last line of every successful run.
    void end() { info() << "End\n" << std::endl; }

private:
    std::ostream* out_;
    bool enabled_;
    std::ostream sink_{nullptr};  // no buffer: writes are discarded
};

}  // namespace meniscus

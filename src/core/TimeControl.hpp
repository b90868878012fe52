#pragma once
// The time loop's control with OpenFOAM's controlDict semantics: where the run starts, how
// long a step may be, when a step is written, when the run stops, which old time
// directories purgeWrite removes, and which settings a re-read controlDict changes.
//
// The solver's loop:
//
//   TimeControl control(settings, existingTimes);
//   while (control.running()) {
//       if (settings.runTimeModifiable && watcher.modified())
//           control.updateSettings(readTimeControlSettings(Dictionary::readFile(...)));
//       const double dt = control.limitDeltaT(stableDeltaT);
//       ... advance the particles by dt ...
//       control.advance(dt);
//       if (control.writeTime()) { write control.timeName(); purge control.directoriesToPurge(); }
//   }
//
// Times are plain values here; naming them (TimeName.hpp) is left to the caller, except in
// the inline conveniences at the end.

#include "core/TimeControlSettings.hpp"
#include "core/TimeName.hpp"

#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace meniscus {

// Seconds on a wall clock and on the process's CPU clock, from any fixed origin. Injected so
// that clockTime and cpuTime writing can be tested without waiting.
struct RunClocks {
    std::function<double()> wallSeconds;
    std::function<double()> cpuSeconds;
    static RunClocks system();  // steady_clock and std::clock
};

class TimeControl {
public:
    // `existingTimes`: the time directories already in the case, in any order; startFrom
    // firstTime/latestTime picks the earliest/latest (0 when there are none, as OpenFOAM).
    TimeControl(TimeControlSettings settings, const std::vector<double>& existingTimes,
                RunClocks clocks = RunClocks::system());

    const TimeControlSettings& settings() const { return settings_; }
    double startTime() const { return startTime_; }
    double time() const { return time_; }
    double deltaT() const { return deltaT_; }   // of the last step; settings' deltaT before
    std::int64_t stepIndex() const { return stepIndex_; }
    // On a restart, the step index stored with the start time, so that writeControl
    // timeStep keeps counting where the previous run stopped. Before the first advance().
    void setStartStep(std::int64_t step);

    // The step to take next, given the largest step the physics allows. With adjustTimeStep
    // off: the fixed deltaT. With it on: at most maxDeltaT and, for adjustableRunTime, cut so
    // that the next write time and endTime are hit exactly, in equal steps rather than a
    // sliver at the end (a step may be stretched by up to 1% instead of adding one).
    double limitDeltaT(double proposed) const;

    // Completes a step of `dt`: the time, step index, whether to write, whether to stop.
    void advance(double dt);

    // True until endTime is reached (relative tolerance 1e-9) or a stop took effect.
    bool running() const;
    // After advance(): write this time. The end of the run is always written, except when
    // stopped with noWriteNow.
    bool writeTime() const { return writeTime_; }
    // Whether advance(dt) would make a write time (a copy advances; this one is unchanged):
    // the solver searches the neighbours afresh for a state it will write (Solver.cpp).
    bool writesAfter(double dt) const {
        TimeControl next(*this);
        next.advance(dt);
        return next.writeTime();
    }

    // Stop as the settings' stopAt would, taking effect at the next advance(): writeNow
    // writes that step and stops, noWriteNow stops without writing, nextWrite stops after
    // the next regular write, endTime withdraws an earlier request. A request outlasts
    // updateSettings().
    void requestStop(StopAt stopAt);

    // New settings from a re-read controlDict. endTime, deltaT, adjustTimeStep, maxDeltaT,
    // writeControl, writeInterval, purgeWrite, stopAt and the formats take effect; startFrom
    // and startTime matter only at the start and are ignored. An endTime already passed ends
    // the run after one more step, which is written.
    void updateSettings(const TimeControlSettings& settings);

    // After a write: the written times beyond the newest purgeWrite ones, oldest first, each
    // returned once (never the start time, which this run did not write).
    std::vector<double> timesToPurge();
    // The same as directory names; a name shared with a time that is kept is left out, so
    // that a too-low timePrecision cannot make the run delete what it just wrote.
    std::vector<std::string> directoriesToPurge(const std::function<std::string(double)>& name);

    // Seconds since construction on the injected clocks, and an estimate of the seconds
    // left from the progress so far (negative before any progress).
    double elapsedClockTime() const;
    double elapsedCpuTime() const;
    double estimatedSecondsLeft() const;

    // Conveniences naming times with the settings' timeFormat and timePrecision.
    std::string timeName() const { return nameOf(time_); }
    std::vector<std::string> directoriesToPurge() {
        return directoriesToPurge([this](double t) { return nameOf(t); });
    }

private:
    std::string nameOf(double t) const {
        return meniscus::timeName(t, settings_.timeFormat, settings_.timePrecision);
    }
    bool beforeEnd(double t) const;
    // The next write time of runTime/adjustableRunTime.
    double nextWriteTime() const;
    // The write index at time t for the run-time controls, or at `elapsed` for the clocks.
    std::int64_t writeIndexNow(double dt) const;

    TimeControlSettings settings_;
    RunClocks clocks_;
    double wallOrigin_ = 0;
    double cpuOrigin_ = 0;

    double startTime_ = 0;
    double time_ = 0;
    double deltaT_ = 0;
    std::int64_t startStep_ = 0;
    std::int64_t stepIndex_ = 0;
    std::int64_t writeIndex_ = 0;    // intervals passed (OpenFOAM's writeTimeIndex)
    bool writeTime_ = false;
    bool stopped_ = false;
    bool finalStepPending_ = false;  // endTime moved behind the current, unwritten time
    std::optional<StopAt> requestedStop_;
    std::deque<double> writtenTimes_;
};

}  // namespace meniscus

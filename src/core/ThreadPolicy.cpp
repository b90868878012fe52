#include "core/ThreadPolicy.hpp"

#include <omp.h>
#include <sched.h>

#include <cstdlib>
#include <unistd.h>
#include <vector>

namespace meniscus {

namespace {

// With OMP_PROC_BIND set, the runtime has bound this (the initial) thread to its first
// place before main(), and a re-executed program inherits that one-place mask: its threads
// would all share one core (measured: 2 threads at the speed of 1). The union of the places,
// which the runtime derived from the mask the program was started with (or which the user
// gave in OMP_PLACES), is the mask to re-execute with.
void restoreMaskOfAllPlaces() {
    const int places = omp_get_num_places();
    if (places <= 0) return;
    cpu_set_t mask;
    CPU_ZERO(&mask);
    for (int place = 0; place < places; ++place) {
        std::vector<int> processors(static_cast<std::size_t>(omp_get_place_num_procs(place)));
        omp_get_place_proc_ids(place, processors.data());
        for (const int processor : processors)
            if (processor >= 0 && processor < CPU_SETSIZE) CPU_SET(processor, &mask);
    }
    if (CPU_COUNT(&mask) > 0) sched_setaffinity(0, sizeof(mask), &mask);
}

}  // namespace

void usePassiveThreadWaitUnlessSet(char* argv[]) {
    if (std::getenv("OMP_WAIT_POLICY") != nullptr) return;
    if (setenv("OMP_WAIT_POLICY", "passive", 0) != 0) return;
    // A short spin before sleeping (GNU libgomp; other runtimes ignore the variable): 300
    // rounds of its wait loop, about 4 us here, catch the next parallel region of a step when
    // the serial code between two is shorter, without the sleep and wake-up (about 16 us a
    // region on this machine). 2D dam break at 100k on 2 threads: +1.3% idle, -1% (within
    // the spread) with a core taken; 1000 rounds lost 4.5% with a core taken
    // (benchmarks/results/throughput.md, session 15).
    setenv("GOMP_SPINCOUNT", "300", 0);
    restoreMaskOfAllPlaces();
    execv("/proc/self/exe", argv);
    // execv returns only on failure: run on, with the runtime's default policy.
}

}  // namespace meniscus

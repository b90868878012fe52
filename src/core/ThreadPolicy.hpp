#pragma once
// OpenMP threads that spin while they wait for work make a run several times slower as
// soon as another process holds one of the cores (seen on the 2-core machines this is
// developed on: 2 threads slower than 1). The applications therefore run with
// OMP_WAIT_POLICY=passive unless the user has set a policy. The OpenMP runtime reads its
// environment when it is loaded, before main(), so the setting needs a re-start of the
// program with the variable set: call this first thing in main().

namespace meniscus {

// If OMP_WAIT_POLICY is unset, sets it to passive (with GOMP_SPINCOUNT=300 unless that is
// set: a spin of a few microseconds before a thread sleeps) and re-executes the program with
// the same arguments (once; on failure it carries on with the default policy).
void usePassiveThreadWaitUnlessSet(char* argv[]);

}  // namespace meniscus

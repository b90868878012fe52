#pragma once
// Which hand-vectorised code paths this build compiles, from the target's instruction sets
// (-march=native, CMake option MENISCUS_NATIVE). Kept in one place so that the code and the
// log's Build line (core/Log.cpp) agree.
//
// MENISCUS_SEARCH_AVX512: the neighbour search's candidate test eight at a time
// (search/NeighbourList.hpp), for double particle data; -DMENISCUS_SCALAR_SEARCH keeps the
// scalar loops, to compare the two.
#if defined(__AVX512F__) && defined(__AVX512VL__) && defined(__AVX512BW__) && !defined(MENISCUS_REAL_FLOAT) && \
    !defined(MENISCUS_SCALAR_SEARCH)
#define MENISCUS_SEARCH_AVX512 1
#endif

// MENISCUS_SWEEP_AVX512: the rows of Akinci's fused momentum sweep eight pairs at a time
// (sph/AkinciMomentumRowAvx512.hpp), for double particle data; -DMENISCUS_SCALAR_SWEEPS keeps
// the scalar rows, to compare the two.
#if defined(__AVX512F__) && defined(__AVX512VL__) && !defined(MENISCUS_REAL_FLOAT) && \
    !defined(MENISCUS_SCALAR_SWEEPS)
#define MENISCUS_SWEEP_AVX512 1
#endif

namespace meniscus {

// For the log: the instructions the neighbour search's candidate test uses.
inline constexpr const char* searchInstructions() {
#if MENISCUS_SEARCH_AVX512
    return "AVX-512";
#else
    return "scalar";
#endif
}

// For the log: the instructions of the vectorised sweep rows (Akinci's momentum sweep).
inline constexpr const char* sweepInstructions() {
#if MENISCUS_SWEEP_AVX512
    return "AVX-512";
#else
    return "scalar";
#endif
}

}  // namespace meniscus

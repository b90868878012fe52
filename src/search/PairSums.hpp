#pragma once
// The loop of every pair sweep, for both storages of the neighbour list
// (search/NeighbourList.hpp). A sweep gives one pair function, pair(i, j, F) -> PairTerms
// {toI, toJ}: what the pair (i, j) adds to particle i and to particle j (F = the list's
// weight), so that its arithmetic is written once for both storages:
//   bothSides: each row i gathers toI over its own pairs (toJ is not used: the compiler
//              drops it), threads write only their own rows;
//   once:      each pair is read once and adds toI to i and toJ to j. Each thread adds into
//              its own copy of the sums (the list's ScratchBuffer) over the particles it
//              touches, and the copies are summed at the end: no atomics, no colouring; the
//              copies cost about sizeof(T) a particle whatever the thread count, and two
//              passes over them (measured in benchmarks/results/throughput.md).
// Then finish(i, total_i) for every row; its return values are reduced by max (the largest
// acceleration of a force sweep; return 0 where there is nothing to reduce).
// needsRow(i): whether i's own sum is wanted. With bothSides the other rows are not read
// (finish gets zero); with once they are read all the same (their pairs carry the other
// particle's terms) and finish gets whatever they summed.
// Ghosts (search/PeriodicHalo.hpp: particles past list.size()) have no row; the terms given
// to them are summed into their copies and never read.
// The sums are the same terms in another order as with bothSides: equal to round-off
// (tests/unit/testHalfNeighbourList.cpp).

#include "core/Real.hpp"
#include "search/NeighbourList.hpp"

#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <new>
#include <vector>

namespace meniscus {

template <class T>
struct PairTerms {
    T toI;
    T toJ;
};

// value(i) for every particle i < particleCount (rows and ghosts), in parallel, into the
// list's buffer of per-particle values (valid until the next call on the same list): what a
// pair function would otherwise compute from its particles' fields for each of their pairs,
// such as m_j / rho_j (a division, which costs several multiplications' latency and is not
// pipelined as they are), now once per particle and sweep.
template <class T, class Value>
const T* perParticleValues(const NeighbourList& list, std::size_t particleCount, Value&& value) {
    T* const values = list.particleValues().template storage<T>(particleCount);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < particleCount; ++i) new (values + i) T(value(i));
    return values;
}

// Where a row of a pair-once sweep adds the terms of its pairs' other particles: this
// thread's copy of the sums, own[j - first] for particle j (every j of the thread's rows
// lies in [first, first + its length): NeighbourList::touchedParticles).
template <class T>
struct PairSink {
    T* own;
    std::uint32_t first;
    void add(std::uint32_t j, const T& term) const { own[j - first] += term; }
};

// The pair-once sweep a row at a time: row(i, neighbours, sink) -> the sum of particle i's
// terms over its row, the other particles' terms added through sink. sumOverPairs gives it
// the scalar row of a pair function; a sweep may give a row written for vector registers
// instead (sph/AkinciMomentumRowAvx512.hpp). The copies, their partition and the totals are
// this function's alone, whichever row runs. Returns the max of finish, as sumOverPairs.
template <class T, class Row, class Finish>
Real sumOverRowsOnce(const NeighbourList& list, const T& zero, Row&& row, Finish&& finish) {
    Real largest = 0;
    // Each thread's copy spans only the particles it touches (NeighbourList::touchedParticles:
    // its rows and a few rows of cells beyond, in cell order), one after the other in the
    // list's scratch: about n values in all for any thread count, not n a thread (3D dam
    // break at 1M on 2 threads: 24 bytes a particle less; benchmarks/results/throughput.md,
    // session 9).
    std::vector<std::size_t>& offsets = list.copyOffsets();
    T* copies = nullptr;
    const auto placeCopies = [&](std::size_t team) {
        offsets.assign(team + 1, 0);
        for (std::size_t t = 0; t < team; ++t) {
            const NeighbourList::RowRange range = list.touchedParticles(t, team);
            offsets[t + 1] = offsets[t] + (range.last - range.first);
        }
        copies = list.scratch().template storage<T>(offsets[team]);
    };
    // Placed before the threads start, for the team they will be: one barrier fewer than a
    // `single` inside (with the passive wait policy every barrier wakes a sleeping thread,
    // about 10-15 us on this machine; benchmarks/results/throughput.md, session 15).
    const std::size_t plannedTeam = static_cast<std::size_t>(omp_get_max_threads());
    placeCopies(plannedTeam);
#pragma omp parallel num_threads(plannedTeam) reduction(max : largest)
    {
        const std::size_t team = static_cast<std::size_t>(omp_get_num_threads());
        const std::size_t thread = static_cast<std::size_t>(omp_get_thread_num());
        // Fewer threads than asked for (a nested region, OMP_DYNAMIC): every thread of the
        // team takes this branch, so the `single` is met by all of them.
        if (team != plannedTeam) {
#pragma omp single
            placeCopies(team);
        }
        const NeighbourList::RowRange touched = list.touchedParticles(thread, team);
        // own[j - touched.first] is particle j's sum in this thread's copy. A thread clears,
        // fills and adds only to its own copy, so no barrier stands between the three.
        T* const own = copies + offsets[thread];
        for (std::size_t i = touched.first; i < touched.last; ++i) new (own + (i - touched.first)) T(zero);
        // The list's partition, not on demand: which thread's copy a term lands in then
        // depends only on the list and the thread count, so a rerun on as many threads
        // gives the same bits (with dynamic the copies' rounding changed from run to run),
        // and each thread reads the rows it built (NeighbourList::threadRows).
        const NeighbourList::RowRange ownRows = list.threadRows(thread, team);
        const PairSink<T> sink{own, static_cast<std::uint32_t>(touched.first)};
        for (std::size_t i = ownRows.first; i < ownRows.last; ++i) {
            const T sumI = row(i, list.of(i), sink);
            own[i - touched.first] += sumI;
        }
#pragma omp barrier
        // Each thread totals its own rows: its copy is then read where it was written.
        for (std::size_t i = ownRows.first; i < ownRows.last; ++i) {
            // Only the copies whose thread touched i: the others do not hold it.
            T total = zero;
            for (std::size_t t = 0; t < team; ++t) {
                const NeighbourList::RowRange range = list.touchedParticles(t, team);
                if (i >= range.first && i < range.last) total += copies[offsets[t] + (i - range.first)];
            }
            largest = std::max(largest, Real(finish(i, total)));
        }
    }
    return largest;
}

template <class T, class NeedsRow, class Pair, class Finish>
Real sumOverPairs(const NeighbourList& list, const T& zero, NeedsRow&& needsRow,
                  Pair&& pair, Finish&& finish) {
    const std::size_t rows = list.size();
    Real largest = 0;
    if (!list.eachPairOnce()) {
#pragma omp parallel for schedule(dynamic, NeighbourList::blockSize) reduction(max : largest)
        for (std::size_t i = 0; i < rows; ++i) {
            T sum = zero;
            if (needsRow(i)) {
                const NeighbourList::Neighbours neighbours = list.of(i);
                for (std::uint32_t k = 0; k < neighbours.count; ++k)
                    sum += pair(i, neighbours.index[k], neighbours.weight[k]).toI;
            }
            largest = std::max(largest, Real(finish(i, sum)));
        }
        return largest;
    }
    // The pair-once storage: each row's pairs one at a time (the scalar row of sumOverRowsOnce).
    return sumOverRowsOnce(list, zero,
                           [&](std::size_t i, const NeighbourList::Neighbours& neighbours, PairSink<T> sink) {
                               T sumI = zero;
                               for (std::uint32_t k = 0; k < neighbours.count; ++k) {
                                   const std::uint32_t j = neighbours.index[k];
                                   const PairTerms<T> terms = pair(i, j, neighbours.weight[k]);
                                   sumI += terms.toI;
                                   sink.add(j, terms.toJ);
                               }
                               return sumI;
                           },
                           finish);
}

}  // namespace meniscus

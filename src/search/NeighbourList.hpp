#pragma once
// Neighbour lists built once per step from the cell-linked list: for every particle i the
// indices j of the particles within the search radius (j != i) and a weight w(r_ij) of
// their distance given by the caller (in SPH the kernel's dW/dr / r, so that
// grad_i W_ij = w r_ij), in the cell list's candidate order. The two sweeps of a step (density, then forces) see
// the same positions, so searching once and reading the list twice replaces the second
// 3^Dim-cell search and its distance tests (Dominguez, Crespo, Gomez-Gesteira & Marongiu
// 2011, Int. J. Numer. Meth. Fluids 67:2026, compare cell-linked lists with and without
// stored neighbour lists).
//
// Storage: particles are cut into fixed blocks of `blockSize` consecutive indices; each block
// owns its pair arrays, so blocks are filled in parallel without a counting pass (in the
// thread's staging arrays, then copied to the block's, of its exact size), and the arrays
// keep their capacity from step to step (no allocation once warm but where a block grows).
// The candidates of a row of cells are filtered without a branch (write, then advance the
// count by the test's 0 or 1): about a third of the candidates are neighbours in 2D, a
// branch on the distance test is mispredicted often. With AVX-512 eight candidates are
// tested at once and the kept ones compressed (MENISCUS_SEARCH_AVX512 below).
//
// Two storages (PairStorage): bothSides, every pair in the rows of both particles (the
// sweeps gather: each row sums its own pairs), or once, each pair in one row only (the
// sweeps of search/PairSums.hpp add each pair's terms to both particles): half the pairs to
// search, store and read. Where a pair is kept with `once`:
//  * fluid-fluid (active-active): in the row of the one that comes first in the cell order
//    (rank), found through the forward half of the stencil (CellList::forEachForwardCandidateRow;
//    the rank test matters only within a particle's own cell);
//  * wall-fluid: in the wall's row (whole stencil, rows with fluid only, as with bothSides),
//    so that a wall's row holds all its fluid neighbours in both storages and the
//    generalized-wall extrapolation stays a gather;
//  * with a periodic ghost (rows < positions): in the real particle's row (a ghost has no
//    row; its source gets its share from its own pair with the ghost of the other); the
//    fluid rows then search the whole stencil, as the forward half would miss a ghost behind.

#include "core/Real.hpp"
#include "core/ScratchBuffer.hpp"
#include "core/VectorInstructions.hpp"
#include "search/CellList.hpp"

#include <Eigen/Core>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

#if defined(__AVX__)
#include <immintrin.h>
#endif

// The candidate test eight at a time with AVX-512 (MENISCUS_SEARCH_AVX512, core/VectorInstructions.hpp):
// the same pairs in the same order as the scalar loops, with their squared distances bit for
// bit (the same operations, below).

namespace meniscus {

enum class PairStorage { bothSides, once };

// The stored weight of a pair: single precision whatever Real is. The weight (in SPH the
// kernel's dW/dr / r) is computed in Real from the distance in Real and rounded once, a
// relative change of at most 6e-8, far below the kernel's own discretisation error; the
// positions, fields and every sum stay in Real, and both particles of a pair read the same
// weight, so the sweeps still conserve momentum to round-off. It is a third of the list's
// bytes less (8 a pair, not 12): the list is half the memory of a particle in 3D (issue 8's
// 600 bytes a particle at 1M; benchmarks/results/throughput.md, session 9).
using PairWeight = float;

class NeighbourList {
public:
    static constexpr std::size_t blockSize = 256;

    // The neighbours of one particle: index[k] and weight[k] for k < count.
    struct Neighbours {
        const std::uint32_t* index;
        const PairWeight* weight;
        std::uint32_t count;
    };

    std::size_t size() const { return count_.size(); }
    // The pairs row i holds: its neighbours (of(i).count) and, with a skin, the skin's after them.
    std::uint32_t held(std::size_t i) const { return held_[i]; }
    // Whether each pair is in one row only (PairStorage::once).
    bool eachPairOnce() const { return storage_ == PairStorage::once; }
    // The accumulators of the sweeps over a PairStorage::once list (search/PairSums.hpp).
    ScratchBuffer& scratch() const { return scratch_; }
    // Where each thread's copy of the accumulators starts in scratch() (search/PairSums.hpp).
    std::vector<std::size_t>& copyOffsets() const { return copyOffsets_; }
    // The per-particle values a sweep computes before its pairs (perParticleValues in
    // search/PairSums.hpp), kept from sweep to sweep as the accumulators are.
    ScratchBuffer& particleValues() const { return particleValues_; }
    std::size_t blockCount() const { return blocks_.size(); }
    std::size_t blockBegin(std::size_t block) const { return block * blockSize; }
    std::size_t blockEnd(std::size_t block) const { return std::min(size(), (block + 1) * blockSize); }

    Neighbours of(std::size_t i) const {
        const Block& block = blocks_[i / blockSize];
        const std::uint32_t first = first_[i];
        return {block.index.data() + first, block.weight.data() + first, count_[i]};
    }

    // Pairs (i, j) with |x_i - x_j| < radius and j != i, except those where neither i nor j
    // is active (active[i] == 0 and active[j] == 0: in SPH two fixed wall particles), each
    // with weight(r). weight is evaluated for every pair, in a loop of its own that the
    // compiler vectorises when weight is inline and free of calls.
    // `rows`: only the first rows particles get a list (0: all); the others are candidates
    // only (periodic ghosts, search/PeriodicHalo.hpp, which take their values from their
    // sources instead of computing them).
    // `skin` (a Verlet list, refresh below): the pairs within radius + skin are held, those
    // within radius first in each row and counted (Neighbours::count), the others after
    // them; the cells must be of at least (radius + skin) / subdivisions.
    template <int Dim, class Weight>
    void build(const CellList<Dim>& cells, const std::vector<Eigen::Matrix<Real, Dim, 1>>& positions,
               Real supportRadius, const std::uint8_t* active, Weight&& weight, std::size_t rows = 0,
               PairStorage storage = PairStorage::bothSides, Real skin = 0) {
        using Vector = Eigen::Matrix<Real, Dim, 1>;
        const std::size_t n = rows > 0 ? rows : positions.size();
        const Real radius = supportRadius + skin;
        const Real radius2 = radius * radius;
        const Real within2 = supportRadius * supportRadius;
        skin_ = skin > 0;
        held_.resize(n);
        storage_ = storage;
        const bool once = storage == PairStorage::once;
        // With ghosts the forward stencil would miss a ghost in the cells behind.
        const bool forward = once && n == positions.size();
        const std::uint32_t realCount = static_cast<std::uint32_t>(n);
        const std::vector<std::uint32_t>& order = cells.cellOrder();
        if (once) rank_.resize(positions.size());
        const std::uint32_t* rank = rank_.data();
        const std::uint32_t* sortedBase = cells.cellOrder().data();
        first_.resize(n);
        count_.resize(n);
        blocks_.resize((n + blockSize - 1) / blockSize);
        const Vector* x = positions.data();
        const std::size_t blocks = blocks_.size();
        blockPairs_.resize(blocks);
        blockTouched_.resize(blocks);
        if (staging_.size() < static_cast<std::size_t>(omp_get_max_threads()))
            staging_.resize(static_cast<std::size_t>(omp_get_max_threads()));
#if MENISCUS_SEARCH_AVX512
        // The candidates' coordinates (an array an axis) and active flags in cell order, so
        // that eight candidates of a row are one contiguous load each: in the scratch buffer,
        // which the sweeps use only after the build (25 bytes a particle in 3D, about what
        // the sweeps' per-thread sums of 3-vectors already hold there: the peak memory does
        // not rise, benchmarks/results/throughput.md, session 10).
        const std::size_t candidates = order.size();
        Real* const sortedCoordinates =
            scratch_.storage<Real>(Dim * candidates + (candidates + sizeof(Real) - 1) / sizeof(Real));
        std::uint8_t* const sortedActive = reinterpret_cast<std::uint8_t*>(sortedCoordinates + Dim * candidates);
#endif
        // The blocks of each thread: the partition of the last build (the same rows, about
        // the same work), so each thread searches the rows it swept and integrated.
#pragma omp parallel
        {
            // The ranks (and the sorted copies) first, in the same parallel region (one start
            // of the threads fewer).
#if MENISCUS_SEARCH_AVX512
#pragma omp for schedule(static)
            for (std::size_t k = 0; k < candidates; ++k) {
                const std::uint32_t j = order[k];
                if (once) rank_[j] = static_cast<std::uint32_t>(k);
                for (int d = 0; d < Dim; ++d) sortedCoordinates[d * candidates + k] = x[j][d];
                sortedActive[k] = active[j];
            }
#else
            if (once) {
#pragma omp for schedule(static)
                for (std::size_t k = 0; k < order.size(); ++k) rank_[order[k]] = static_cast<std::uint32_t>(k);
            }
#endif
            const BlockRange range = threadBlocks(static_cast<std::size_t>(omp_get_thread_num()),
                                                  static_cast<std::size_t>(omp_get_num_threads()));
            // The block is filled in the thread's staging arrays (indices, and squared
            // distances in Real until the weights are rounded to PairWeight), then copied to
            // arrays of its exact size: the branch-free writes below need room for a whole
            // row of candidates, which the block's own arrays then need not keep.
            Staging& staging = staging_[static_cast<std::size_t>(omp_get_thread_num())];
            for (std::size_t b = range.first; b < range.last; ++b) {
                Block& block = blocks_[b];
                std::size_t used = 0;
                for (std::size_t i = blockBegin(b), end = blockEnd(b); i < end; ++i) {
                    first_[i] = static_cast<std::uint32_t>(used);
                    const Vector xi = x[i];
                    const std::uint32_t self = static_cast<std::uint32_t>(i);
                    const bool activeI = active[i] != 0;
                    [[maybe_unused]] const std::uint32_t rankI = once ? rank[i] : 0;
#if MENISCUS_SEARCH_AVX512
                    // The four tests of the scalar loops below, on eight candidates at once;
                    // the kept ones are packed to the front (compress) and written whole, the
                    // count advanced by their number.
                    // With a skin the pairs beyond the support go to the skin's staging arrays
                    // (skinUsed of them for this particle), appended after the row's others.
                    std::size_t skinUsed = 0;
                    const auto visitRow = [&](const std::uint32_t* row, std::uint32_t length) {
                        // Room for every candidate of the row and a whole vector beyond.
                        if (staging.index.size() < used + length + 8) staging.grow(used + length + 8);
                        if (skin_ && staging.skinIndex.size() < skinUsed + length + 8) {
                            staging.skinIndex.resize(2 * (skinUsed + length + 8));
                            staging.skinDistance.resize(2 * (skinUsed + length + 8));
                        }
                        // Everything the loop reads in locals, not through the captured
                        // references: a vector store may alias anything (__m256i is
                        // may_alias), so the compiler would reload each captured value, and
                        // the count, after every store.
                        std::uint32_t* const index = staging.index.data();
                        Real* const distance = staging.distance.data();
                        std::uint32_t* const skinIndex = staging.skinIndex.data();
                        Real* const skinDistance = staging.skinDistance.data();
                        const bool split = skin_;
                        const __m512d within2Lanes = _mm512_set1_pd(within2);
                        std::size_t skinKept = skinUsed;
                        const Real* const coordinates = sortedCoordinates;
                        const std::uint8_t* const flags = sortedActive;
                        const std::size_t stride = candidates;
                        const bool pairOnce = once, rowActive = activeI;
                        __m512d centre[Dim];
                        for (int d = 0; d < Dim; ++d) centre[d] = _mm512_set1_pd(xi[d]);
                        const __m512d radius2Lanes = _mm512_set1_pd(radius2);
                        const __m256i selfLanes = _mm256_set1_epi32(static_cast<int>(self));
                        const __m256i rankLanes = _mm256_set1_epi32(static_cast<int>(rankI));
                        const __m256i realCountLanes = _mm256_set1_epi32(static_cast<int>(realCount));
                        const __m256i laneOffsets = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
                        const auto activeLanes = [flags](std::size_t at, __mmask8 lanes) {
                            const __m128i values = _mm_maskz_loadu_epi8(lanes, flags + at);
                            return static_cast<__mmask8>(_mm_test_epi8_mask(values, values));
                        };
                        std::size_t kept = used;
                        const std::size_t rowRank = static_cast<std::size_t>(row - sortedBase);
                        for (std::uint32_t k = 0; k < length; k += 8) {
                            const std::uint32_t left = length - k;
                            const __mmask8 lanes = left >= 8 ? __mmask8(0xFF) : static_cast<__mmask8>((1u << left) - 1);
                            const std::size_t at = rowRank + k;
                            // The squared distance as GCC compiles the scalar loops' Eigen
                            // squaredNorm with FMA: dx^2 + dy^2 unfused (one packed multiply,
                            // then an add), dz^2 fused onto it. The _round forms are builtins
                            // that GCC does not contract, as it would the plain intrinsics (their
                            // maskz forms: GCC 12's unmasked ones read an undefined register,
                            // which -Wmaybe-uninitialized reports).
                            constexpr int nearest = _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC;
                            __m512d difference[Dim];
                            for (int d = 0; d < Dim; ++d)
                                difference[d] = _mm512_maskz_sub_round_pd(
                                    0xFF, centre[d], _mm512_maskz_loadu_pd(lanes, coordinates + d * stride + at), nearest);
                            __m512d r2 = _mm512_maskz_add_round_pd(
                                0xFF, _mm512_maskz_mul_round_pd(0xFF, difference[0], difference[0], nearest),
                                _mm512_maskz_mul_round_pd(0xFF, difference[1], difference[1], nearest), nearest);
                            if constexpr (Dim == 3) r2 = _mm512_fmadd_pd(difference[2], difference[2], r2);
                            __mmask8 keep = _mm512_mask_cmp_pd_mask(lanes, r2, radius2Lanes, _CMP_LT_OQ);
                            const __m256i j = _mm256_maskz_loadu_epi32(lanes, row + k);
                            if (pairOnce) {
                                const __mmask8 activeJ = activeLanes(at, lanes);
                                if (rowActive) {
                                    const __m256i ranks = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(at)), laneOffsets);
                                    keep &= _mm256_cmpge_epu32_mask(j, realCountLanes) |
                                            (activeJ & _mm256_cmpgt_epu32_mask(ranks, rankLanes));
                                } else {
                                    keep &= activeJ;
                                }
                            } else {
                                keep &= _mm256_cmpneq_epu32_mask(j, selfLanes);
                                if (!rowActive) keep &= activeLanes(at, lanes);
                            }
                            if (split) {
                                const __mmask8 far = keep & ~_mm512_mask_cmp_pd_mask(keep, r2, within2Lanes, _CMP_LT_OQ);
                                _mm256_storeu_si256(reinterpret_cast<__m256i*>(skinIndex + skinKept),
                                                    _mm256_maskz_compress_epi32(far, j));
                                _mm512_storeu_pd(skinDistance + skinKept, _mm512_maskz_compress_pd(far, r2));
                                skinKept += static_cast<std::size_t>(__builtin_popcount(far));
                                keep &= ~far;
                            }
                            _mm256_storeu_si256(reinterpret_cast<__m256i*>(index + kept), _mm256_maskz_compress_epi32(keep, j));
                            _mm512_storeu_pd(distance + kept, _mm512_maskz_compress_pd(keep, r2));
                            kept += static_cast<std::size_t>(__builtin_popcount(keep));
                        }
                        used = kept;
                        skinUsed = skinKept;
                    };
#else
                    const auto visitRow = [&](const std::uint32_t* row, std::uint32_t length) {
                        // Room for every candidate of the row, so the branch-free write below
                        // never overruns.
                        if (staging.index.size() < used + length) staging.grow(used + length);
                        std::uint32_t* index = staging.index.data();
                        Real* distance = staging.distance.data();
                        if (once) {
                            // The candidate's rank is its place in the cell order, where `row` points.
                            const std::uint32_t rowRank = static_cast<std::uint32_t>(row - sortedBase);
                            if (activeI) {
                                for (std::uint32_t k = 0; k < length; ++k) {
                                    const std::uint32_t j = row[k];
                                    const Real r2 = (xi - x[j]).squaredNorm();
                                    index[used] = j;
                                    distance[used] = r2;
                                    used += static_cast<std::size_t>((r2 < radius2) &
                                                                     ((j >= realCount) | ((active[j] != 0) & (rowRank + k > rankI))));
                                }
                            } else {
                                for (std::uint32_t k = 0; k < length; ++k) {
                                    const std::uint32_t j = row[k];
                                    const Real r2 = (xi - x[j]).squaredNorm();
                                    index[used] = j;
                                    distance[used] = r2;
                                    used += static_cast<std::size_t>((r2 < radius2) & (active[j] != 0));
                                }
                            }
                        } else if (activeI) {
                            for (std::uint32_t k = 0; k < length; ++k) {
                                const std::uint32_t j = row[k];
                                const Real r2 = (xi - x[j]).squaredNorm();
                                index[used] = j;
                                distance[used] = r2;
                                used += static_cast<std::size_t>((r2 < radius2) & (j != self));
                            }
                        } else {
                            for (std::uint32_t k = 0; k < length; ++k) {
                                const std::uint32_t j = row[k];
                                const Real r2 = (xi - x[j]).squaredNorm();
                                index[used] = j;
                                distance[used] = r2;
                                used += static_cast<std::size_t>((r2 < radius2) & (j != self) & (active[j] != 0));
                            }
                        }
                    };
#endif
                    // An inactive particle pairs only with active ones: rows without any are
                    // skipped (CellList::forEachActiveCandidateRow; the list is the same).
                    if (forward && activeI) cells.forEachForwardCandidateRow(i, visitRow);
                    else if (activeI) cells.forEachCandidateRow(i, visitRow);
                    else cells.forEachActiveCandidateRow(i, visitRow);
                    count_[i] = static_cast<std::uint32_t>(used - first_[i]);
#if MENISCUS_SEARCH_AVX512
                    if (skinUsed > 0) {
                        if (staging.index.size() < used + skinUsed) staging.grow(used + skinUsed);
                        // A loop, not std::copy: a few pairs, where memmove's call costs more.
                        for (std::size_t k = 0; k < skinUsed; ++k) {
                            staging.index[used + k] = staging.skinIndex[k];
                            staging.distance[used + k] = staging.skinDistance[k];
                        }
                        used += skinUsed;
                    }
                    held_[i] = static_cast<std::uint32_t>(used - first_[i]);
#else
                    held_[i] = count_[i];
                    if (skin_)
                        count_[i] = partitionRow(staging.index.data() + first_[i], staging.distance.data() + first_[i],
                                                 held_[i], within2, staging);
#endif
                }
                // The block's weights at once: three long loops, not three short ones a row
                // (2D: about 9 pairs a row, where each loop's start and tail cost more than
                // the row's work). In place, then rounded in a loop of its own: the two
                // vectorise, one loop that narrows as it computes did not (scalar
                // divisions, GCC 12).
                Real* const distance = staging.distance.data();
                squareRootsInPlace(distance, static_cast<std::uint32_t>(used));
                for (std::size_t k = 0; k < used; ++k) distance[k] = weight(distance[k]);
                block.fit(used);
                PairWeight* const w = block.weight.data();
                for (std::size_t k = 0; k < used; ++k) w[k] = static_cast<PairWeight>(distance[k]);
                std::copy(staging.index.data(), staging.index.data() + used, block.index.data());
                blockPairs_[b] = used;
                // The particles the block's pairs name (its rows and their j), for the range of
                // the sweeps' accumulators each thread touches (touchedParticles).
                std::uint32_t low = static_cast<std::uint32_t>(blockBegin(b));
                std::uint32_t high = static_cast<std::uint32_t>(blockEnd(b));
                for (std::size_t k = 0; k < used; ++k) {
                    low = std::min(low, staging.index[k]);
                    high = std::max(high, staging.index[k] + 1);
                }
                blockTouched_[b] = {low, high};
            }
        }
        partitionRows();
    }

    // A Verlet list's step (Verlet 1967, Phys. Rev. 159:98), for a list built with a skin:
    // the held pairs sorted again into those within `radius` of the current positions
    // (counted, first in the row) and the others, and the weights from the current
    // positions. While no particle has moved more than half the skin since the build, every
    // pair within the radius is held (the solver checks that: Solver.cpp, rebuildNeighbours),
    // so the rows hold the pairs a new search finds, with the same weights bit for bit (the
    // squared distance as the scalar loops compute it, the AVX-512 test's equal), in another
    // order: a sweep's sums differ from a new search's by round-off.
    // A block's pairs at once, as build computes their weights: the squared distances row by
    // row, then the square roots and the weights in long loops that vectorise.
    template <int Dim, class Weight>
    void refresh(const std::vector<Eigen::Matrix<Real, Dim, 1>>& positions, Real radius, Weight&& weight) {
        using Vector = Eigen::Matrix<Real, Dim, 1>;
        const Real radius2 = radius * radius;
        const Vector* x = positions.data();
        if (staging_.size() < static_cast<std::size_t>(omp_get_max_threads()))
            staging_.resize(static_cast<std::size_t>(omp_get_max_threads()));
#pragma omp parallel
        {
            const BlockRange range = threadBlocks(static_cast<std::size_t>(omp_get_thread_num()),
                                                  static_cast<std::size_t>(omp_get_num_threads()));
            Staging& staging = staging_[static_cast<std::size_t>(omp_get_thread_num())];
            for (std::size_t b = range.first; b < range.last; ++b) {
                Block& block = blocks_[b];
                const std::size_t pairs = block.index.size();
                if (staging.distance.size() < pairs) staging.grow(pairs);
                Real* const distance = staging.distance.data();
                std::uint32_t* const index = block.index.data();
                // The distances of all the block's rows first: the vector loads of the sort
                // below would otherwise wait for the scalar stores just before them (a
                // store-to-load forwarding stall).
                for (std::size_t i = blockBegin(b), end = blockEnd(b); i < end; ++i) {
                    const Vector xi = x[i];
                    for (std::uint32_t k = first_[i], last = first_[i] + held_[i]; k < last; ++k)
                        distance[k] = (xi - x[index[k]]).squaredNorm();
                }
                for (std::size_t i = blockBegin(b), end = blockEnd(b); i < end; ++i)
                    count_[i] = partitionRow(index + first_[i], distance + first_[i], held_[i], radius2, staging);
                squareRootsInPlace(distance, static_cast<std::uint32_t>(pairs));
                PairWeight* const w = block.weight.data();
                for (std::size_t k = 0; k < pairs; ++k) distance[k] = weight(distance[k]);
                for (std::size_t k = 0; k < pairs; ++k) w[k] = static_cast<PairWeight>(distance[k]);
            }
        }
    }

    // The rows [first, last) of thread t of a team: contiguous, whole blocks, with about
    // equal work (stored pairs, plus rowCost a row for the stencil's cell rows), from the
    // last build's counts. Contiguous rather than blocks dealt round-robin: this machine's
    // two cores exchange a cache line in about 220 ns (a ping-pong between two threads:
    // 440 ns a round trip), so every loop of a step gives each thread the same particles
    // (the build, the pair sweeps, and, with schedule(static) over the rows, the
    // integration), and the data a thread reads is the data it wrote
    // (benchmarks/results/throughput.md, session 8). Depends only on the list and the team
    // size, so a rerun on as many threads gives the same bits.
    struct RowRange {
        std::size_t first;
        std::size_t last;
    };
    RowRange threadRows(std::size_t t, std::size_t team) const {
        const BlockRange blocks = threadBlocks(t, team);
        return {std::min(size(), blocks.first * blockSize), std::min(size(), blocks.last * blockSize)};
    }

    // The particles [first, last) whose sums the pairs of thread t's rows (threadRows) add
    // to: its rows and their neighbours. A thread clears and fills only these of its copy
    // of the accumulators (search/PairSums.hpp): with contiguous rows in cell order they are
    // its rows and a few rows of cells beyond, not the whole particle set.
    RowRange touchedParticles(std::size_t t, std::size_t team) const {
        if (team == partitionTeam_ && touched_.size() == team) return touched_[t];
        return touchedByBlocks(threadBlocks(t, team));
    }

    // sqrt of the kept squared distances, four at a time where AVX is there: a std::sqrt loop
    // stays scalar because of errno (-fmath-errno), and Eigen's packet sqrt is not exact
    // (Eigen 3.4 with AVX-512 uses rsqrt14 and two Newton steps). vsqrtpd is correctly
    // rounded (IEEE 754), as std::sqrt is, so the distances are the same bit for bit (vsqrtps in float).
    // Public for the on-the-fly search (search/OnTheFlyNeighbours.hpp).
    static void squareRootsInPlace(Real* values, std::uint32_t count) {
        std::uint32_t k = 0;
#if defined(__AVX__)
#if defined(MENISCUS_REAL_FLOAT)
        for (; k + 8 <= count; k += 8) _mm256_storeu_ps(values + k, _mm256_sqrt_ps(_mm256_loadu_ps(values + k)));
#else
        for (; k + 4 <= count; k += 4) _mm256_storeu_pd(values + k, _mm256_sqrt_pd(_mm256_loadu_pd(values + k)));
#endif
#endif
        for (; k < count; ++k) values[k] = std::sqrt(values[k]);
    }

private:
    struct BlockRange {
        std::size_t first;
        std::size_t last;
    };

    RowRange touchedByBlocks(BlockRange blocks) const {
        std::size_t low = std::numeric_limits<std::size_t>::max(), high = 0;
        for (std::size_t b = blocks.first; b < blocks.last; ++b) {
            low = std::min(low, blockTouched_[b].first);
            high = std::max(high, blockTouched_[b].last);
        }
        if (high == 0) return {0, 0};
        return {low, high};
    }

    // Equal numbers of blocks when there is no partition for this team yet.
    BlockRange threadBlocks(std::size_t t, std::size_t team) const {
        const std::size_t blocks = blocks_.size();
        if (partitionTeam_ != team || partition_.size() != team + 1 || partition_.back() != blocks)
            return {blocks * t / team, blocks * (t + 1) / team};
        return {partition_[t], partition_[t + 1]};
    }

    // A row's cost beside its pairs: the stencil's cell rows and the row's own bookkeeping,
    // about as much as this many pairs (a guess; the partition is not sensitive to it).
    static constexpr std::size_t rowCost = 4;

    void partitionRows() {
        const std::size_t team = static_cast<std::size_t>(omp_get_max_threads());
        const std::size_t blocks = blocks_.size();
        std::size_t total = 0;
        for (std::size_t b = 0; b < blocks; ++b) total += blockPairs_[b] + rowCost * (blockEnd(b) - blockBegin(b));
        partition_.assign(team + 1, blocks);
        partition_[0] = 0;
        std::size_t sum = 0, t = 1;
        for (std::size_t b = 0; b < blocks && t < team; ++b) {
            sum += blockPairs_[b] + rowCost * (blockEnd(b) - blockBegin(b));
            while (t < team && sum * team >= total * t) partition_[t++] = b + 1;
        }
        partitionTeam_ = team;
        touched_.resize(team);
        for (std::size_t u = 0; u < team; ++u) touched_[u] = touchedByBlocks({partition_[u], partition_[u + 1]});
    }

    struct Block {
        std::vector<std::uint32_t> index;
        std::vector<PairWeight> weight;
        // Room for `pairs`, kept from step to step: the capacity is memory held for the whole
        // run, so a block reallocates to pairs + 1/32 when it outgrows its arrays or holds
        // more than 1/16 spare (growth by a quarter left 11% of the list unused: 3D dam
        // break at 1M, 26.8 million pairs in 29.8 million places). A reallocation copies
        // nothing (the block is refilled from the staging arrays).
        void fit(std::size_t pairs) {
            const std::size_t capacity = index.capacity();
            if (capacity < pairs || capacity > pairs + pairs / 16) {
                std::vector<std::uint32_t>().swap(index);
                std::vector<PairWeight>().swap(weight);
                index.reserve(pairs + pairs / 32);
                weight.reserve(pairs + pairs / 32);
            }
            index.resize(pairs);
            weight.resize(pairs);
        }
    };

    // A thread's arrays for the block it is filling (build).
    struct Staging {
        std::vector<std::uint32_t> index;
        std::vector<Real> distance;
        std::vector<std::uint32_t> rowIndex;  // a row's copy (partitionRow)
        std::vector<Real> rowDistance;
        std::vector<std::uint32_t> skinIndex;  // a row's pairs beyond the support (AVX-512: build, partitionRow)
        std::vector<Real> skinDistance;
        void grow(std::size_t atLeast) {
            const std::size_t size = std::max(atLeast, 2 * index.size());
            index.resize(size);
            distance.resize(size);
        }
    };

#if MENISCUS_SEARCH_AVX512
    // The pairs of a row with a squared distance below limit2 moved to its front (in their
    // order), the others after them; returns how many are below. Eight at a time: those
    // below compressed to the front in place (the front never passes what was read, and a
    // masked store writes no lane beyond them), the others to a copy appended after them.
    static std::uint32_t partitionRow(std::uint32_t* index, Real* distance2, std::uint32_t length, Real limit2,
                                      Staging& staging) {
        if (staging.skinIndex.size() < length + 8) {
            staging.skinIndex.resize(length + 8);
            staging.skinDistance.resize(length + 8);
        }
        std::uint32_t* const farIndex = staging.skinIndex.data();
        Real* const farDistance = staging.skinDistance.data();
        const __m512d limitLanes = _mm512_set1_pd(limit2);
        std::uint32_t nearCount = 0, farCount = 0;
        for (std::uint32_t k = 0; k < length; k += 8) {
            const std::uint32_t left = length - k;
            const __mmask8 lanes = left >= 8 ? __mmask8(0xFF) : static_cast<__mmask8>((1u << left) - 1);
            const __m256i j = _mm256_maskz_loadu_epi32(lanes, index + k);
            const __m512d r2 = _mm512_maskz_loadu_pd(lanes, distance2 + k);
            const __mmask8 inside = _mm512_mask_cmp_pd_mask(lanes, r2, limitLanes, _CMP_LT_OQ);
            const __mmask8 outside = lanes & ~inside;
            const int insideCount = __builtin_popcount(inside);
            const __mmask8 written = static_cast<__mmask8>((1u << insideCount) - 1);
            _mm256_mask_storeu_epi32(index + nearCount, written, _mm256_maskz_compress_epi32(inside, j));
            _mm512_mask_storeu_pd(distance2 + nearCount, written, _mm512_maskz_compress_pd(inside, r2));
            _mm256_storeu_si256(reinterpret_cast<__m256i*>(farIndex + farCount), _mm256_maskz_compress_epi32(outside, j));
            _mm512_storeu_pd(farDistance + farCount, _mm512_maskz_compress_pd(outside, r2));
            nearCount += static_cast<std::uint32_t>(insideCount);
            farCount += static_cast<std::uint32_t>(__builtin_popcount(outside));
        }
        for (std::uint32_t k = 0; k < farCount; ++k) {
            index[nearCount + k] = farIndex[k];
            distance2[nearCount + k] = farDistance[k];
        }
        return nearCount;
    }
#else
    // The pairs of a row with a squared distance below limit2 moved to its front (in their
    // order), the others to its back (in reverse order); returns how many are below. Without
    // a branch on the test (mispredicted: a skin's pairs are a few percent of a row's, the
    // pairs that come and go are anywhere in it): each pair is written at both ends, and
    // one of the two ends advances.
    static std::uint32_t partitionRow(std::uint32_t* index, Real* distance2, std::uint32_t length, Real limit2,
                                      Staging& staging) {
        if (staging.rowIndex.size() < length) {
            staging.rowIndex.resize(length);
            staging.rowDistance.resize(length);
        }
        std::uint32_t* const rowIndex = staging.rowIndex.data();
        Real* const rowDistance = staging.rowDistance.data();
        std::copy(index, index + length, rowIndex);
        std::copy(distance2, distance2 + length, rowDistance);
        std::uint32_t front = 0, back = length;
        for (std::uint32_t k = 0; k < length; ++k) {
            const std::uint32_t j = rowIndex[k];
            const Real r2 = rowDistance[k];
            const std::uint32_t below = r2 < limit2;
            index[front] = j;
            distance2[front] = r2;
            index[back - 1] = j;
            distance2[back - 1] = r2;
            front += below;
            back -= 1 - below;
        }
        return front;
    }
#endif

    std::vector<Block> blocks_;
    std::vector<Staging> staging_;  // one a thread (build)
    std::vector<std::uint32_t> first_;
    std::vector<std::uint32_t> count_;  // the pairs within the radius (first in the row)
    std::vector<std::uint32_t> held_;   // all the pairs held: count_ and, with a skin, the skin's
    bool skin_ = false;
    std::vector<std::uint32_t> rank_;  // position of each particle in the cell order (once)
    std::vector<std::size_t> blockPairs_;  // pairs stored in each block (last build)
    std::vector<RowRange> blockTouched_;  // the particles each block's pairs name: [first, last)
    std::vector<std::size_t> partition_;   // first block of each thread, then the block count
    std::size_t partitionTeam_ = 0;
    std::vector<RowRange> touched_;  // touchedParticles of each thread of partitionTeam_
    PairStorage storage_ = PairStorage::bothSides;
    mutable ScratchBuffer scratch_;
    mutable std::vector<std::size_t> copyOffsets_;
    mutable ScratchBuffer particleValues_;
};

}  // namespace meniscus

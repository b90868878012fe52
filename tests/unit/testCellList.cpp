// The cell-linked list finds exactly the neighbours a brute-force search finds, in 2D and
// 3D, including particles outside the bounds (put in the border cells); its parallel build
// gives the same list for any thread count, and followCellOrder the list of a new build.
#include "search/CellList.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <random>
#include <numeric>
#include <set>
#include <vector>

using namespace meniscus;

namespace {

template <int Dim>
void compareWithBruteForce(std::size_t n, double support, double outside) {
    using Vector = RealVector<Dim>;
    std::mt19937 random(42);
    std::uniform_real_distribution<double> uniform(-outside, 1.0 + outside);
    std::vector<Vector> positions(n);
    for (auto& x : positions)
        for (int d = 0; d < Dim; ++d) x[d] = uniform(random);
    CellList<Dim> cells(Vector::Zero(), Vector::Ones(), support);
    cells.build(positions);
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < n; ++i) {
        std::set<std::uint32_t> found;
        cells.forEachCandidate(i, [&](std::uint32_t j) {
            if (j != i && (positions[i] - positions[j]).norm() < support) found.insert(j);
        });
        std::set<std::uint32_t> expected;
        for (std::size_t j = 0; j < n; ++j)
            if (j != i && (positions[i] - positions[j]).norm() < support) expected.insert(static_cast<std::uint32_t>(j));
        ASSERT_EQ(found, expected) << "particle " << i;
        pairs += expected.size();
    }
    EXPECT_GT(pairs, n);  // the test exercises real neighbourhoods
}

}  // namespace

TEST(CellList, MatchesBruteForceIn2D) { compareWithBruteForce<2>(2000, 0.05, 0.0); }
TEST(CellList, MatchesBruteForceIn3D) { compareWithBruteForce<3>(3000, 0.12, 0.0); }
TEST(CellList, FindsNeighboursOfParticlesOutsideTheBounds) { compareWithBruteForce<2>(2000, 0.05, 0.2); }

TEST(CellList, CellOrderIsAPermutationGroupedByCell) {
    std::vector<RealVector<2>> positions{{0.95, 0.95}, {0.05, 0.05}, {0.5, 0.5}, {0.06, 0.04}};
    CellList<2> cells(RealVector<2>::Zero(), RealVector<2>::Ones(), 0.1);
    cells.build(positions);
    const auto& order = cells.cellOrder();
    ASSERT_EQ(order.size(), 4u);
    EXPECT_EQ(order[0], 1u);
    EXPECT_EQ(order[1], 3u);
    EXPECT_EQ(order[2], 2u);
    EXPECT_EQ(order[3], 0u);
}

// forEachActiveCandidateRow: for every particle, the active candidates are those of
// forEachCandidateRow (no active neighbour is lost), and rows without an active particle
// are skipped: with a few active particles in one corner, most particles visit no row.
TEST(CellList, ActiveRowsHoldEveryActiveCandidate) {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    const std::size_t n = 3000;
    std::vector<RealVector<3>> positions(n);
    std::vector<std::uint8_t> active(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        for (int d = 0; d < 3; ++d) positions[i][d] = uniform(random);
        active[i] = positions[i].maxCoeff() < 0.3;  // the corner x, y, z < 0.3
    }
    CellList<3> cells(RealVector<3>::Zero(), RealVector<3>::Ones(), 0.1, 2);
    cells.build(positions, active.data());
    std::size_t withoutRows = 0;
    for (std::size_t i = 0; i < n; ++i) {
        std::multiset<std::uint32_t> all, fromActiveRows;
        cells.forEachCandidate(i, [&](std::uint32_t j) {
            if (active[j]) all.insert(j);
        });
        std::size_t rows = 0;
        cells.forEachActiveCandidateRow(i, [&](const std::uint32_t* row, std::uint32_t length) {
            ++rows;
            std::size_t activeInRow = 0;
            for (std::uint32_t k = 0; k < length; ++k)
                if (active[row[k]]) {
                    fromActiveRows.insert(row[k]);
                    ++activeInRow;
                }
            EXPECT_GT(activeInRow, 0u) << "a row without an active particle was visited";
        });
        ASSERT_EQ(fromActiveRows, all) << "particle " << i;
        withoutRows += rows == 0;
    }
    EXPECT_GT(withoutRows, n / 2) << "particles far from the active corner visit no row";
    // Built without flags, every row is visited.
    cells.build(positions);
    std::size_t rowsWithout = 0, rowsAll = 0;
    cells.forEachActiveCandidateRow(0, [&](const std::uint32_t*, std::uint32_t) { ++rowsWithout; });
    cells.forEachCandidateRow(0, [&](const std::uint32_t*, std::uint32_t) { ++rowsAll; });
    EXPECT_EQ(rowsWithout, rowsAll);
}

namespace {

// Every pair within the support exactly once: from the forward rows of the particle that
// comes first in the cell order (rank), with half-support cells as the solver uses.
template <int Dim>
void forwardRowsHoldEachPairOnce(std::size_t n, double support) {
    using Vector = RealVector<Dim>;
    std::mt19937 random(7);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    std::vector<Vector> positions(n);
    for (auto& x : positions)
        for (int d = 0; d < Dim; ++d) x[d] = uniform(random);
    CellList<Dim> cells(Vector::Zero(), Vector::Ones(), support, 2);
    cells.build(positions);
    std::vector<std::uint32_t> rank(n);
    for (std::size_t k = 0; k < n; ++k) rank[cells.cellOrder()[k]] = static_cast<std::uint32_t>(k);
    std::multiset<std::pair<std::uint32_t, std::uint32_t>> found;
    for (std::size_t i = 0; i < n; ++i)
        cells.forEachForwardCandidateRow(i, [&](const std::uint32_t* row, std::uint32_t length) {
            for (std::uint32_t k = 0; k < length; ++k) {
                const std::uint32_t j = row[k];
                if (rank[j] > rank[i] && (positions[i] - positions[j]).norm() < support)
                    found.insert({std::min<std::uint32_t>(i, j), std::max<std::uint32_t>(i, j)});
            }
        });
    std::multiset<std::pair<std::uint32_t, std::uint32_t>> expected;
    for (std::uint32_t i = 0; i < n; ++i)
        for (std::uint32_t j = i + 1; j < n; ++j)
            if ((positions[i] - positions[j]).norm() < support) expected.insert({i, j});
    EXPECT_EQ(found, expected);
    EXPECT_GT(expected.size(), n);
}

}  // namespace

TEST(CellList, ForwardRowsHoldEachPairOnceIn2D) { forwardRowsHoldEachPairOnce<2>(2000, 0.05); }
TEST(CellList, ForwardRowsHoldEachPairOnceIn3D) { forwardRowsHoldEachPairOnce<3>(3000, 0.12); }

namespace {

// What a list holds, as the searches see it: the cell order, and for every particle the
// rows of all candidates and of the active ones (pointers made offsets into the order).
template <int Dim>
std::vector<std::uint32_t> listContents(const CellList<Dim>& cells, std::size_t n) {
    std::vector<std::uint32_t> contents(cells.cellOrder());
    const std::uint32_t* base = cells.cellOrder().data();
    for (std::size_t i = 0; i < n; ++i) {
        const auto record = [&](const std::uint32_t* row, std::uint32_t length) {
            contents.push_back(static_cast<std::uint32_t>(row - base));
            contents.push_back(length);
        };
        cells.forEachCandidateRow(i, record);
        contents.push_back(~0u);
        cells.forEachActiveCandidateRow(i, record);
        contents.push_back(~0u);
    }
    return contents;
}

// Random particles, a third of them active, some outside the bounds.
template <int Dim>
std::vector<RealVector<Dim>> randomParticles(std::size_t n, std::vector<std::uint8_t>& active) {
    std::mt19937 random(11);
    std::uniform_real_distribution<double> uniform(-0.1, 1.1);
    std::vector<RealVector<Dim>> positions(n);
    active.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        for (int d = 0; d < Dim; ++d) positions[i][d] = uniform(random);
        active[i] = i % 3 == 0;
    }
    return positions;
}

// The build's per-thread windows and cell splits (CellList::build) follow the particles'
// order: random particles (every thread's window spans the domain) and particles in cell
// order then moved by up to half a cell, as between two re-orderings of a run (windows
// overlap a little, the splits fall at the threads' first particles) must both give the
// one-thread list.
template <int Dim>
void sameListForAnyThreadCount(std::size_t n, double support, bool nearlyInCellOrder) {
    using Vector = RealVector<Dim>;
    std::vector<std::uint8_t> active;
    std::vector<Vector> positions = randomParticles<Dim>(n, active);
    if (nearlyInCellOrder) {
        CellList<Dim> cells(Vector::Zero(), Vector::Ones(), support, 2);
        cells.build(positions, active.data());
        std::vector<Vector> ordered(n);
        std::vector<std::uint8_t> orderedActive(n);
        std::mt19937 random(5);
        std::uniform_real_distribution<double> jitter(-0.25 * support, 0.25 * support);
        for (std::size_t k = 0; k < n; ++k) {
            ordered[k] = positions[cells.cellOrder()[k]];
            for (int d = 0; d < Dim; ++d) ordered[k][d] += Real(jitter(random));
            orderedActive[k] = active[cells.cellOrder()[k]];
        }
        positions = ordered;
        active = orderedActive;
    }
    const int threadsBefore = omp_get_max_threads();
    std::vector<std::uint32_t> oneThread;
    for (int threads : {1, 2, 3, 7}) {
        omp_set_num_threads(threads);
        CellList<Dim> cells(Vector::Zero(), Vector::Ones(), support, 2);
        cells.build(positions, active.data());
        const std::vector<std::uint32_t> contents = listContents(cells, n);
        if (threads == 1) oneThread = contents;
        else EXPECT_EQ(contents, oneThread) << threads << " threads";
    }
    omp_set_num_threads(threadsBefore);
}

template <int Dim>
void followCellOrderIsANewBuild(std::size_t n, double support) {
    using Vector = RealVector<Dim>;
    std::vector<std::uint8_t> active;
    std::vector<Vector> positions = randomParticles<Dim>(n, active);
    CellList<Dim> cells(Vector::Zero(), Vector::Ones(), support, 2);
    cells.build(positions, active.data());
    const std::vector<std::uint32_t> order = cells.cellOrder();
    std::vector<Vector> reordered(n);
    std::vector<std::uint8_t> reorderedActive(n);
    for (std::size_t k = 0; k < n; ++k) {
        reordered[k] = positions[order[k]];
        reorderedActive[k] = active[order[k]];
    }
    std::vector<std::uint32_t> identity(n);
    std::iota(identity.begin(), identity.end(), 0u);
    ASSERT_NE(order, identity) << "the random particles were in cell order already";
    cells.followCellOrder();
    CellList<Dim> rebuilt(Vector::Zero(), Vector::Ones(), support, 2);
    rebuilt.build(reordered, reorderedActive.data());
    EXPECT_EQ(cells.cellOrder(), identity);
    EXPECT_EQ(listContents(cells, n), listContents(rebuilt, n));
}

}  // namespace

TEST(CellList, SameListForAnyThreadCountIn2D) { sameListForAnyThreadCount<2>(5000, 0.05, false); }
TEST(CellList, SameListForAnyThreadCountIn3D) { sameListForAnyThreadCount<3>(5000, 0.12, false); }
TEST(CellList, SameListForAnyThreadCountNearlyInCellOrderIn2D) { sameListForAnyThreadCount<2>(5000, 0.05, true); }
TEST(CellList, SameListForAnyThreadCountNearlyInCellOrderIn3D) { sameListForAnyThreadCount<3>(5000, 0.12, true); }
TEST(CellList, FollowCellOrderGivesTheListOfANewBuildIn2D) { followCellOrderIsANewBuild<2>(3000, 0.05); }
TEST(CellList, FollowCellOrderGivesTheListOfANewBuildIn3D) { followCellOrderIsANewBuild<3>(3000, 0.12); }

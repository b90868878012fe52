// The stored neighbour list holds exactly the brute-force pairs (distance below the radius,
// not itself, not two inactive particles), each with its weight rounded once, for both
// storages, in 2D and 3D, with periodic-ghost-like candidates beyond the rows:
//  * bothSides: every pair in the rows of both of its real particles;
//  * once: every pair in exactly one row; an active-inactive pair in the inactive
//    particle's row (the wall's), a pair with a ghost in the real particle's row.
// The clouds are dense enough that the cell rows hold from one to about twenty candidates,
// so the candidate test's vector path (eight at a time, NeighbourList.hpp) meets whole
// vectors, partial ones and single candidates.
#include "search/NeighbourList.hpp"

#include "support/RoundOff.hpp"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <utility>

using namespace meniscus;

namespace {

template <int Dim>
void checkPairs(std::size_t n, std::size_t rows, double radius, PairStorage storage) {
    using Vector = RealVector<Dim>;
    std::mt19937 random(11);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    std::vector<Vector> positions(n);
    std::vector<std::uint8_t> active(n);
    for (std::size_t i = 0; i < n; ++i) {
        for (int d = 0; d < Dim; ++d) positions[i][d] = uniform(random);
        active[i] = positions[i][0] > 0.3 || i % 7 == 0;  // a block of "walls" on the left, a few fluid among them
    }
    CellList<Dim> cells(Vector::Zero(), Vector::Ones(), radius, 2);
    cells.build(positions, active.data());
    // A weight with no symmetry that would hide a swapped pair: 1/r + r^2.
    const auto weight = [](double r) { return 1.0 / r + r * r; };
    NeighbourList list;
    list.build(cells, positions, radius, active.data(), weight, rows, storage);
    ASSERT_EQ(list.size(), rows);

    std::map<std::pair<std::uint32_t, std::uint32_t>, int> stored;  // (row, j) -> times
    for (std::size_t i = 0; i < rows; ++i) {
        const NeighbourList::Neighbours neighbours = list.of(i);
        for (std::uint32_t k = 0; k < neighbours.count; ++k) {
            const std::uint32_t j = neighbours.index[k];
            ASSERT_LT(j, n);
            const double r = (positions[i] - positions[j]).norm();
            ASSERT_NEAR(neighbours.weight[k], weight(r), test::pairWeightFloor(1e-12, 1) * weight(r))
                << "pair " << i << ", " << j;
            ++stored[{static_cast<std::uint32_t>(i), j}];
        }
    }
    std::size_t expectedPairs = 0, wallRowPairs = 0, ghostPairs = 0;
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 1; j < n; ++j) {
            if ((positions[i] - positions[j]).norm() >= radius || !(active[i] || active[j])) continue;
            const std::uint32_t a = static_cast<std::uint32_t>(i), b = static_cast<std::uint32_t>(j);
            const int inA = stored.count({a, b}) ? stored[{a, b}] : 0;
            const int inB = stored.count({b, a}) ? stored[{b, a}] : 0;
            if (i >= rows) {  // two ghosts: no row
                ASSERT_EQ(inA + inB, 0);
                continue;
            }
            ++expectedPairs;
            if (storage == PairStorage::bothSides) {
                ASSERT_EQ(inA, 1) << "pair " << i << ", " << j;
                ASSERT_EQ(inB, j < rows ? 1 : 0) << "pair " << i << ", " << j;
                continue;
            }
            ASSERT_EQ(inA + inB, 1) << "pair " << i << ", " << j << " (once)";
            if (j >= rows) {
                ASSERT_EQ(inA, 1) << "a pair with a ghost is in the real particle's row";
                ++ghostPairs;
            } else if (active[i] != active[j]) {
                ASSERT_EQ(active[i] ? inB : inA, 1) << "an active-inactive pair is in the inactive one's row";
                ++wallRowPairs;
            }
        }
    }
    // Nothing stored that is not a brute-force pair: every stored place was counted above.
    std::size_t storedPlaces = 0;
    for (const auto& entry : stored) {
        ASSERT_EQ(entry.second, 1) << "pair " << entry.first.first << ", " << entry.first.second << " twice";
        ++storedPlaces;
    }
    std::size_t expectedPlaces = expectedPairs;
    if (storage == PairStorage::bothSides) {
        expectedPlaces = 0;
        for (std::size_t i = 0; i < rows; ++i)
            for (std::size_t j = 0; j < n; ++j)
                if (j != i && (positions[i] - positions[j]).norm() < radius && (active[i] || active[j])) ++expectedPlaces;
    }
    EXPECT_EQ(storedPlaces, expectedPlaces);
    EXPECT_GT(expectedPairs, 5 * rows);  // real neighbourhoods
    if (storage == PairStorage::once) {
        EXPECT_GT(wallRowPairs, 0u);
        if (rows < n) {
            EXPECT_GT(ghostPairs, 0u);
        }
    }
}

}  // namespace

TEST(NeighbourListPairs, BothSidesIn2D) { checkPairs<2>(3000, 3000, 0.06, PairStorage::bothSides); }
TEST(NeighbourListPairs, BothSidesIn3D) { checkPairs<3>(3000, 3000, 0.15, PairStorage::bothSides); }
TEST(NeighbourListPairs, OnceIn2D) { checkPairs<2>(3000, 3000, 0.06, PairStorage::once); }
TEST(NeighbourListPairs, OnceIn3D) { checkPairs<3>(3000, 3000, 0.15, PairStorage::once); }
TEST(NeighbourListPairs, BothSidesWithGhostsIn2D) { checkPairs<2>(3000, 2500, 0.06, PairStorage::bothSides); }
TEST(NeighbourListPairs, OnceWithGhostsIn2D) { checkPairs<2>(3000, 2500, 0.06, PairStorage::once); }
TEST(NeighbourListPairs, OnceWithGhostsIn3D) { checkPairs<3>(3000, 2500, 0.15, PairStorage::once); }

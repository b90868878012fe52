// A Verlet list (NeighbourList::refresh; the solver's neighbourListSkin): a list searched
// within the radius and a skin, after every particle moved by less than half the skin and
// the list was refreshed, counts in its rows exactly the pairs a new search finds within the
// radius, with the weights it gives them (compared bit for bit), and still holds the skin's
// pairs after them. In 2D and 3D, with the pair-once storage the solver uses and walls
// ("inactive") among the particles. Moved by more than half the skin, the kept list misses
// pairs: the test of the check is that it can fail.
#include "search/NeighbourList.hpp"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <utility>

using namespace meniscus;

namespace {

template <int Dim>
using Vector = Eigen::Matrix<Real, Dim, 1>;

// (lower index, higher index) -> weight of the pairs a list's rows count.
template <int Dim>
std::map<std::pair<std::uint32_t, std::uint32_t>, PairWeight> weightedPairs(const NeighbourList& list) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, PairWeight> pairs;
    for (std::size_t i = 0; i < list.size(); ++i) {
        const NeighbourList::Neighbours row = list.of(i);
        for (std::uint32_t k = 0; k < row.count; ++k) {
            const auto a = static_cast<std::uint32_t>(i), b = row.index[k];
            pairs[{std::min(a, b), std::max(a, b)}] = row.weight[k];
        }
    }
    return pairs;
}

// Missing pairs of the refreshed list against a new search, after each particle moved by
// `move` (a fraction of the skin) in a random direction.
template <int Dim>
std::size_t missingAfterMove(double move) {
    const std::size_t n = 3000;
    const Real radius = Dim == 2 ? 0.06 : 0.15, skin = 0.2 * radius;
    std::mt19937 random(5);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    std::vector<Vector<Dim>> positions(n);
    std::vector<std::uint8_t> active(n);
    for (std::size_t i = 0; i < n; ++i) {
        for (int d = 0; d < Dim; ++d) positions[i][d] = uniform(random);
        active[i] = positions[i][0] > 0.3 || i % 7 == 0;
    }
    // A weight that is not 0 beyond the radius: a pair counted beyond it would show.
    const auto weight = [](Real r) { return 1 / r + r * r; };
    CellList<Dim> skinCells(Vector<Dim>::Zero(), Vector<Dim>::Ones(), radius + skin, 2);
    skinCells.build(positions, active.data());
    NeighbourList kept;
    kept.build(skinCells, positions, radius, active.data(), weight, 0, PairStorage::once, skin);
    const std::size_t held = [&] {
        std::size_t pairs = 0;
        for (std::size_t i = 0; i < n; ++i) pairs += kept.held(i);
        return pairs;
    }();

    for (std::size_t i = 0; i < n; ++i) {
        Vector<Dim> direction;
        for (int d = 0; d < Dim; ++d) direction[d] = uniform(random) - 0.5;
        positions[i] += (move * skin / direction.norm()) * direction;
    }
    kept.refresh(positions, radius, weight);

    CellList<Dim> cells(Vector<Dim>::Zero(), Vector<Dim>::Ones(), radius, 2);
    cells.build(positions, active.data());
    NeighbourList fresh;
    fresh.build(cells, positions, radius, active.data(), weight, 0, PairStorage::once);

    const auto expected = weightedPairs<Dim>(fresh);
    const auto refreshed = weightedPairs<Dim>(kept);
    EXPECT_GT(expected.size(), 20 * n / 2 / (Dim == 2 ? 2 : 1)) << "too few pairs to test";
    std::size_t missing = 0;
    for (const auto& [pair, w] : expected) {
        const auto found = refreshed.find(pair);
        if (found == refreshed.end()) {
            ++missing;
            continue;
        }
        EXPECT_EQ(found->second, w) << "pair " << pair.first << ", " << pair.second;
    }
    // Nothing beyond the radius is counted, and the list still holds the skin's pairs.
    for (const auto& [pair, w] : refreshed) EXPECT_TRUE(expected.count(pair)) << "pair " << pair.first << ", " << pair.second;
    EXPECT_GT(held, refreshed.size());
    return missing;
}

TEST(NeighbourListRefresh, KeepsEveryPairWhileParticlesMoveLessThanHalfTheSkinIn2D) {
    EXPECT_EQ(missingAfterMove<2>(0.49), 0u);
}
TEST(NeighbourListRefresh, KeepsEveryPairWhileParticlesMoveLessThanHalfTheSkinIn3D) {
    EXPECT_EQ(missingAfterMove<3>(0.49), 0u);
}
// Moved by twice the skin, some pairs come from beyond the searched radius: the check sees it.
TEST(NeighbourListRefresh, MissesPairsWhenParticlesMoveFartherIn2D) { EXPECT_GT(missingAfterMove<2>(2.0), 0u); }

}  // namespace

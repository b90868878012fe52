// Periodic boundaries as halo copies (search/PeriodicHalo.hpp): on a lattice that tiles a
// periodic box every particle has the same neighbours as in an infinite lattice, a particle
// that crosses a face comes back on the other side, and the ghosts carry their sources'
// values.
#include "search/CellList.hpp"
#include "search/NeighbourList.hpp"
#include "search/PeriodicHalo.hpp"

#include "support/RoundOff.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace meniscus;

namespace {

// A lattice of nx x ny cell centres with spacing dx in [0, nx dx) x [0, ny dx), periodic
// along the axes asked; neighbour counts within `support` of each real particle.
template <int Dim>
std::vector<std::uint32_t> neighbourCounts(ParticleSet<Dim>& particles, PeriodicHalo<Dim>& halo,
                                           const RealVector<Dim>& lower,
                                           const RealVector<Dim>& upper, double support) {
    using Vector = RealVector<Dim>;
    halo.build(particles, support);
    CellList<Dim> cells(lower - Vector::Constant(support), upper + Vector::Constant(support), support, 2);
    cells.build(particles.position, particles.isFluid.data());
    NeighbourList list;
    list.build(cells, particles.position, support, particles.isFluid.data(), [](double r) { return r; },
               halo.realCount());
    std::vector<std::uint32_t> counts(halo.realCount());
    for (std::size_t i = 0; i < counts.size(); ++i) counts[i] = list.of(i).count;
    return counts;
}

ParticleSet<2> lattice2D(int nx, int ny, double dx) {
    ParticleSet<2> particles;
    particles.resize(static_cast<std::size_t>(nx * ny));
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const auto k = static_cast<std::size_t>(j * nx + i);
            particles.position[k] = {(i + 0.5) * dx, (j + 0.5) * dx};
            particles.density[k] = 1000 + k;  // something to copy
        }
    return particles;
}

TEST(PeriodicHalo, UniformLatticeHasTheSameNeighbourCountEverywhere2D) {
    const double dx = 0.1, support = 2.6 * dx;
    ParticleSet<2> particles = lattice2D(10, 7, dx);
    PeriodicHalo<2> halo({true, true}, RealVector<2>(0, 0), RealVector<2>(1.0, 0.7));
    const auto counts = neighbourCounts(particles, halo, RealVector<2>(0, 0), RealVector<2>(1.0, 0.7), support);
    // The infinite lattice: the points (i, j) != 0 with i^2 + j^2 < 2.6^2: 20 of them.
    int expected = 0;
    for (int i = -3; i <= 3; ++i)
        for (int j = -3; j <= 3; ++j) expected += (i || j) && (i * i + j * j) * dx * dx < support * support;
    ASSERT_EQ(expected, 20);
    for (std::size_t i = 0; i < counts.size(); ++i) EXPECT_EQ(counts[i], static_cast<std::uint32_t>(expected)) << i;
    // Corners: ghosts along both axes (and diagonal ones); the real particles unchanged.
    EXPECT_EQ(halo.realCount(), 70u);
    EXPECT_GT(halo.ghostCount(), 0u);
    for (std::size_t k = 0; k < halo.ghostCount(); ++k)
        EXPECT_EQ(particles.density[halo.realCount() + k], particles.density[halo.source(k)]);
}

TEST(PeriodicHalo, UniformLatticeHasTheSameNeighbourCountEverywhere3D) {
    const double dx = 0.1, support = 2.2 * dx;
    ParticleSet<3> particles;
    const int n = 6;
    particles.resize(n * n * n);
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i)
                particles.position[static_cast<std::size_t>((k * n + j) * n + i)] = {Real((i + 0.5) * dx), Real((j + 0.5) * dx),
                                                                                     Real((k + 0.5) * dx)};
    const RealVector<3> lower(0, 0, 0), upper(n * dx, n * dx, n * dx);
    PeriodicHalo<3> halo({true, true, true}, lower, upper);
    const auto counts = neighbourCounts(particles, halo, lower, upper, support);
    int expected = 0;
    for (int i = -3; i <= 3; ++i)
        for (int j = -3; j <= 3; ++j)
            for (int k = -3; k <= 3; ++k)
                expected += (i || j || k) && (i * i + j * j + k * k) * dx * dx < support * support;
    for (std::size_t i = 0; i < counts.size(); ++i) EXPECT_EQ(counts[i], static_cast<std::uint32_t>(expected)) << i;
}

TEST(PeriodicHalo, OnlyThePeriodicAxisWraps) {
    // Periodic in x only: the rows at the y ends have fewer neighbours, every column the same.
    const double dx = 0.1, support = 2.6 * dx;
    ParticleSet<2> particles = lattice2D(8, 9, dx);
    PeriodicHalo<2> halo({true, false}, RealVector<2>(0, 0), RealVector<2>(0.8, 0.9));
    const auto counts = neighbourCounts(particles, halo, RealVector<2>(0, 0), RealVector<2>(0.8, 0.9), support);
    for (int j = 0; j < 9; ++j)
        for (int i = 1; i < 8; ++i) EXPECT_EQ(counts[static_cast<std::size_t>(j * 8 + i)], counts[static_cast<std::size_t>(j * 8)]);
    EXPECT_LT(counts[0], counts[4 * 8]);
}

TEST(PeriodicHalo, AParticleCrossingAFaceReappearsOnTheOtherSide) {
    const double dx = 0.1, support = 2.6 * dx;
    ParticleSet<2> particles = lattice2D(10, 10, dx);
    PeriodicHalo<2> halo({true, true}, RealVector<2>(0, 0), RealVector<2>(1.0, 1.0));
    halo.build(particles, support);
    // Particle 9 (x = 0.95, y = 0.05) moves across the x = 1 face and the y = 0 face.
    particles.position[9] += RealVector<2>(0.1, -0.1);
    particles.id[9] = 1234;
    halo.build(particles, support);
    EXPECT_EQ(particles.size(), halo.realCount() + halo.ghostCount());
    EXPECT_EQ(halo.realCount(), 100u);
    // The wrapped coordinates (0.95 + 0.1 - 1, 0.05 - 0.1 + 1) carry the round-off of numbers
    // of the domain's length 1: in float, 2 ulps of 1 (measured 0.4 and 0.1 ulp).
    constexpr double wrapTolerance = test::roundOffFloor(1e-12, 2);
    EXPECT_NEAR(particles.position[9].x(), 0.05, wrapTolerance);
    EXPECT_NEAR(particles.position[9].y(), 0.95, wrapTolerance);
    EXPECT_EQ(particles.id[9], 1234);  // removing and re-adding ghosts keeps the real ids
    // Its ghosts: one shifted by +1 in x, one by -1 in y, one by both.
    int ghosts = 0;
    for (std::size_t k = 0; k < halo.ghostCount(); ++k) {
        EXPECT_EQ(particles.id[halo.realCount() + k], particles.id[halo.source(k)]) << "a ghost has its source's id";
        if (halo.source(k) != 9) continue;
        ++ghosts;
        const RealVector<2> shift = particles.position[halo.realCount() + k] - particles.position[9];
        EXPECT_TRUE(std::abs(shift.x() - 1.0) < 1e-12 || std::abs(shift.x()) < 1e-12);
        EXPECT_TRUE(std::abs(shift.y() + 1.0) < 1e-12 || std::abs(shift.y()) < 1e-12);
    }
    EXPECT_EQ(ghosts, 3);
    // refresh copies a changed value of the source to its ghosts.
    particles.velocity[9] = RealVector<2>(3, 4);
    halo.refresh(particles.velocity);
    for (std::size_t k = 0; k < halo.ghostCount(); ++k)
        if (halo.source(k) == 9) {
            EXPECT_EQ(particles.velocity[halo.realCount() + k], RealVector<2>(3, 4));
        }
}

}  // namespace

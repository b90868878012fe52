#pragma once
// Test support: a hand-placed 2D particle set at rest (mass rho0 dx^2, density rho0 each),
// its Wendland C2 kernel at h = 1.3 dx and its neighbour list, for tests that call the
// sweeps directly (density diffusion, wall extrapolation).

#include "particles/ParticleSet.hpp"
#include "search/CellList.hpp"
#include "search/NeighbourList.hpp"
#include "sph/Interaction.hpp"
#include "sph/Kernels.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace meniscus::test {

struct ParticleScene2D {
    using Vector = RealVector<2>;

    ParticleScene2D(double dx, double rho0) : kernel(1.3 * dx), spacing(dx), referenceDensity(rho0) {}

    ParticleSet<2> particles;
    WendlandC2<2> kernel;
    NeighbourList neighbours;
    CellList<2> cells{2};
    double spacing, referenceDensity;

    void add(const Vector& x, bool fluid) {
        const std::size_t i = particles.size();
        particles.resize(i + 1);
        particles.position[i] = x;
        particles.isFluid[i] = fluid ? 1 : 0;
        particles.mass[i] = referenceDensity * spacing * spacing;
        particles.density[i] = referenceDensity;
    }
    // The cell list over the particles' extent (padded by a support) and the neighbour list.
    void search() {
        Vector lower = particles.position[0], upper = lower;
        for (const Vector& x : particles.position) {
            lower = lower.cwiseMin(x);
            upper = upper.cwiseMax(x);
        }
        const Vector pad = Vector::Constant(kernel.support());
        cells.setBounds(lower - pad, upper + pad, kernel.support());
        cells.build(particles.position);
        neighbours.build(cells, particles.position, kernel.support(), particles.isFluid.data(),
                         gradientWeight(kernel));
    }
};

// A disc of concentric rings of spacing dx, radii R - (k + 1/2) dx, each ring's points dx
// apart (as the surface layers of a relaxed drop are; a lattice disc's staircase surface has
// the curvature of its steps, not 1/R), and a centre particle when the innermost ring leaves
// room for it. The radii are taken in whole spacings, exact for a whole or half R/dx: as
// R - (k + 0.5) dx the innermost test fell on either side of -0.5 dx by the rounding of a
// fused multiply-add, and a -march=native build and a portable one (the sanitized tests)
// built different discs.
inline ParticleScene2D ringDisc(double radiusInSpacings, double dx) {
    using Vector = ParticleScene2D::Vector;
    constexpr double pi = std::numbers::pi;
    ParticleScene2D scene(dx, 1000);
    for (int k = 0;; ++k) {
        const double rInSpacings = radiusInSpacings - (k + 0.5);
        const double r = rInSpacings * dx;
        if (rInSpacings < 0.3) {
            if (rInSpacings > -0.5) scene.add(Vector::Zero(), true);
            break;
        }
        const int m = std::max(1, static_cast<int>(std::lround(2 * pi * r / dx)));
        for (int q = 0; q < m; ++q) {
            const double angle = 2 * pi * (q + 0.5 * (k % 2)) / m;
            scene.add(r * Vector(std::cos(angle), std::sin(angle)), true);
        }
    }
    scene.search();
    return scene;
}

}  // namespace meniscus::test

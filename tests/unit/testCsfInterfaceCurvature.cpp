// csf's curvature options (sph/SurfaceTension.hpp, ContinuumSurfaceForce; sph/
// FlatInterfaceColour.hpp): the flat interface's colour profile against the kernels'
// normalisation and a flat lattice's kernel sums, the interface curvature of a ring disc
// against 1/R, and the Laplace jump that csf's force density holds on a ring disc with and
// without the options, falling with dx. (The settings' keywords and errors: testSurfaceTension.)

#include "search/CellList.hpp"
#include "search/NeighbourList.hpp"
#include "sph/Interaction.hpp"
#include "sph/FlatInterfaceColour.hpp"
#include "sph/Kernels.hpp"
#include "sph/SurfaceTension.hpp"
#include "support/ParticleScene.hpp"
#include "support/RoundOff.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>
#include <numbers>

namespace meniscus {
namespace {

using Vector = RealVector<2>;
constexpr double pi = std::numbers::pi;

// The kernel projected on a plane integrates to 1 (each kernel's normalisation), the
// profile runs from 1/2 at the interface to 1 at the support, and depth inverts colour.
template <int Dim, class Kernel>
void checkProfile(const Kernel& kernel) {
    const FlatInterfaceColour<Dim> profile(kernel);
    EXPECT_NEAR(profile.projectedIntegral(), 1, 1e-5) << Kernel::name << " " << Dim << "D";
    EXPECT_DOUBLE_EQ(profile.colour(0), 0.5);
    EXPECT_DOUBLE_EQ(profile.colour(kernel.support()), 1);
    EXPECT_DOUBLE_EQ(profile.depth(1.2), kernel.support());
    double previous = 0.5;
    // In float the last few points, where the colour is 1 to within an ulp, say nothing: to
    // 0.8 of the support there (csf reads depths to h, half the support with Wendland C2).
    for (int k = 1; k < (test::realIsFloat ? 17 : 20); ++k) {
        const double d = k * kernel.support() / 20;
        EXPECT_GT(profile.colour(d), previous);
        previous = profile.colour(d);
        // In float the colour's round-off, an ulp of 1, is a depth of ulps / c'(d), which grows
        // towards the support where the profile flattens: 8 of them (the double build: 0).
        const double slope = (profile.colour(d + 0.01 * kernel.h) - profile.colour(d - 0.01 * kernel.h)) /
                             (0.02 * kernel.h);
        const double tolerance = 1e-9 * kernel.h + 1e-6 * d + (test::realIsFloat ? 8 * test::realEpsilon / slope : 0);
        ASSERT_GT(slope, 0) << "d " << d;
        EXPECT_NEAR(profile.depth(profile.colour(d)), d, tolerance);
        EXPECT_NEAR(profile.depth(1 - profile.colour(d)), -d, tolerance);
    }
}

TEST(FlatInterfaceColour, ProfilesOfTheKernels) {
    checkProfile<2>(WendlandC2<2>(0.013));
    checkProfile<3>(WendlandC2<3>(0.013));
    checkProfile<2>(CubicSpline<2>(0.013));
    checkProfile<3>(QuinticSpline<3>(0.013));
}

// A flat lattice surface (block 40 x 20 of spacing dx, its top at y = 20 dx): the kernel sum
// of the top row, read through the profile, gives its depth dx/2 to 0.1 dx (measured
// 0.574 dx: the lattice's sums are not the continuum's integral, its bulk sum is 1.0105).
// The second and third rows' sums (1.0055, 1.0105) read as h or deeper, where the profile is
// flat and csf takes the depth as h (ContinuumSurfaceForce).
TEST(FlatInterfaceColour, DepthsOfAFlatLatticeSurface) {
    const double dx = 0.01;
    test::ParticleScene2D scene(dx, 1000);
    for (int i = 0; i < 40; ++i)
        for (int j = 0; j < 20; ++j) scene.add(Vector((i + 0.5) * dx, (j + 0.5) * dx), true);
    scene.search();
    const FlatInterfaceColour<2> profile(scene.kernel);
    int rows = 0;
    for (std::size_t i = 0; i < scene.particles.size(); ++i) {
        const Vector x = scene.particles.position[i];
        if (std::abs(x.x() - 20.5 * dx) > 0.1 * dx || x.y() < 17 * dx) continue;
        double sum = scene.kernel.value(0) * dx * dx;
        const auto list = scene.neighbours.of(i);
        for (std::uint32_t k = 0; k < list.count; ++k)
            sum += dx * dx * scene.kernel.value((x - scene.particles.position[list.index[k]]).norm());
        const double depth = 20 * dx - x.y();
        if (depth < dx)
            EXPECT_NEAR(profile.depth(sum), depth, 0.1 * dx);
        else
            EXPECT_GE(profile.depth(sum), scene.kernel.h) << "depth " << depth / dx << " dx";
        ++rows;
    }
    EXPECT_EQ(rows, 3);
}

// csf on a ring disc of R/dx = radius with the options given.
struct DiscMeasures {
    double outerCurvature;  // mean kappa_i R over the outer ring
    double jump;            // sum over r_i > R/2 of F_i . (-r^_i) / (2 pi r_i), over sigma / R
};

DiscMeasures measureDisc(double radius, bool interface, bool extend, bool corrected) {
    const double dx = 0.01, R = radius * dx, sigma = 0.07;
    test::ParticleScene2D scene = test::ringDisc(radius, dx);
    ContinuumSurfaceForce<2> csf(sigma, scene.kernel.h);
    if (interface) csf.useInterfaceCurvature(scene.kernel);
    csf.extendCurvature = extend;
    csf.correctedColourGradient = corrected;
    csf.prepare(scene.particles, scene.neighbours);
    double curvature = 0, jump = 0;
    int count = 0;
    for (std::size_t i = 0; i < scene.particles.size(); ++i) {
        const Vector x = scene.particles.position[i];
        const double r = x.norm();
        if (r >= R - dx) {
            curvature += csf.curvature[i];
            ++count;
        }
        // From R/2 out: the test disc's three innermost points at dx/2 have a spurious normal
        // (doc/validation.md, session 9), which the solver's ring packing does not make.
        if (r > R / 2) jump += -csf.forceOn(scene.particles, i, scene.neighbours.of(i)).dot(x / r) / (2 * pi * r);
    }
    return {curvature / count * R, jump / (sigma / R)};
}

// The outer ring's curvature is 1 / (R - dx/2) at its own radius (testSurfaceTension:
// kappa R 1.057, 1.027, 1.013 at R/dx 10, 20, 40); moved out to the interface it is 1/R to
// round-off of the depth estimate (measured 0.9991, 0.9978, 0.9986): within 0.4%.
TEST(CsfInterfaceCurvature, TheOuterRingOfADiscHasTheInterfaceCurvature) {
    for (double radius : {10.0, 20.0, 40.0}) {
        const DiscMeasures particle = measureDisc(radius, false, false, false);
        const DiscMeasures interface = measureDisc(radius, true, false, false);
        EXPECT_NEAR(particle.outerCurvature, 1 / (1 - 0.5 / radius), 0.006) << "R/dx " << radius;
        EXPECT_NEAR(interface.outerCurvature, 1, 0.004) << "R/dx " << radius;
    }
}

// The jump that csf's force density holds, int f dr across the surface (the pressure inside
// in equilibrium), against sigma / R. Measured (plain colour gradient / corrected):
//   options          R/dx 10          20               40
//   none             0.984 / 1.030    0.945 / 0.990    0.923 / 0.968   (the error grows)
//   interface        0.930 / 0.974    0.918 / 0.962    0.910 / 0.955
//   extend           1.070 / 1.089    1.022 / 1.047    0.996 / 1.023
//   both             1.011 / 1.030    0.993 / 1.018    0.982 / 1.008
// With both options and the corrected colour gradient the error falls, 3.0%, 1.8%, 0.8%
// (what is left is of first order: the colour of a convex surface is below 1/2 at the
// interface by O(h / R)); with the plain gradient it tends to the lattice moment 0.974 of
// the plain sum, which the plain pressure force shares (so it cancels in a run's jump).
TEST(CsfInterfaceCurvature, TheJumpOfTheForceDensityConvergesWithBothOptions) {
    double previous = 1;
    for (const auto& [radius, tolerance] : {std::pair{10.0, 0.04}, std::pair{20.0, 0.025}, std::pair{40.0, 0.012}}) {
        const DiscMeasures both = measureDisc(radius, true, true, true);
        const double error = std::abs(both.jump - 1);
        EXPECT_LT(error, tolerance) << "R/dx " << radius;
        EXPECT_LT(error, previous) << "R/dx " << radius;
        previous = error;
        // Each option alone leaves an error that does not fall below 2% at R/dx 40.
        EXPECT_GT(std::abs(measureDisc(radius, false, true, true).jump - 1), 0.02) << "R/dx " << radius;
        EXPECT_GT(std::abs(measureDisc(radius, true, false, true).jump - 1), 0.02) << "R/dx " << radius;
    }
}

// A sphere of concentric shells of spacing dx, radii R - (k + 1/2) dx, each a Fibonacci
// spiral of round(4 pi r^2 / dx^2) points (the 3D counterpart of test::ringDisc), volume dx^3
// each, with its Wendland C2 kernel at h = 1.3 dx and neighbour list.
struct ShellSphere {
    using Vector3 = RealVector<3>;
    ParticleSet<3> particles;
    WendlandC2<3> kernel;
    NeighbourList neighbours;
    CellList<3> cells{3};

    ShellSphere(double radiusInSpacings, double dx) : kernel(1.3 * dx) {
        const double goldenAngle = pi * (3 - std::sqrt(5.0));
        std::vector<Vector3> points;
        for (int k = 0;; ++k) {
            const double r = (radiusInSpacings - (k + 0.5)) * dx;
            if (r < 0.3 * dx) break;
            const int m = std::max(1, static_cast<int>(std::lround(4 * pi * r * r / (dx * dx))));
            for (int q = 0; q < m; ++q) {
                const double z = 1 - (2 * q + 1.0) / m, ring = std::sqrt(1 - z * z), angle = goldenAngle * q + k;
                points.push_back(r * Vector3(ring * std::cos(angle), ring * std::sin(angle), z));
            }
        }
        particles.resize(points.size());
        for (std::size_t i = 0; i < points.size(); ++i) {
            particles.position[i] = points[i];
            particles.isFluid[i] = 1;
            particles.mass[i] = 1000 * dx * dx * dx;
            particles.density[i] = 1000;
        }
        const Vector3 pad = Vector3::Constant(radiusInSpacings * dx + kernel.support());
        cells.setBounds(-pad, pad, kernel.support());
        cells.build(particles.position);
        neighbours.build(cells, particles.position, kernel.support(), particles.isFluid.data(), gradientWeight(kernel));
    }
};

// In 3D the curvature is the sum of the two principal ones, 2/R on a sphere, and the shift
// to the interface divides by 1 + kappa d / 2. On the outer shell (measured, kappa R / 2):
// at the particles 1.0774 and 1.0478 at R/dx 8 and 12 (2 / (R - dx/2): 1.0667, 1.0435); at
// the interface 1.0089 and 1.0021, within 1.5% and 0.5%, falling. The jump of the force
// density, sum over r_i > R/2 of F_i . (-r^_i) / (4 pi r_i^2), against 2 sigma / R, with
// both options and the corrected colour gradient: 1.075 and 1.049, falling at first order
// (in 3D the colour of the convex interface is further below 1/2, by the two curvatures; a
// run relaxes from it: doc/validation.md); without the options 1.072 and 1.018.
TEST(CsfInterfaceCurvature, TheOuterShellOfASphereHasTheInterfaceCurvature) {
    double previousCurvature = 1, previousJump = 1;
    for (const auto& [radius, tolerance] : {std::pair{8.0, 0.015}, std::pair{12.0, 0.005}}) {
        const double dx = 0.01, R = radius * dx, sigma = 0.07;
        ShellSphere sphere(radius, dx);
        ContinuumSurfaceForce<3> csf(sigma, sphere.kernel.h);
        csf.useInterfaceCurvature(sphere.kernel);
        csf.extendCurvature = true;
        csf.correctedColourGradient = true;
        csf.prepare(sphere.particles, sphere.neighbours);
        double curvature = 0, jump = 0;
        int count = 0;
        for (std::size_t i = 0; i < sphere.particles.size(); ++i) {
            const RealVector<3> x = sphere.particles.position[i];
            const double r = x.norm();
            if (r >= R - dx) {
                curvature += csf.curvature[i];
                ++count;
            }
            if (r > R / 2) jump += -csf.forceOn(sphere.particles, i, sphere.neighbours.of(i)).dot(x / r) / (4 * pi * r * r);
        }
        const double curvatureError = std::abs(curvature / count * R / 2 - 1);
        const double jumpError = std::abs(jump / (2 * sigma / R) - 1);
        EXPECT_LT(curvatureError, tolerance) << "R/dx " << radius;
        EXPECT_LT(curvatureError, previousCurvature) << "R/dx " << radius;
        EXPECT_LT(jumpError, 0.65 / radius) << "R/dx " << radius;  // first order: 8.1% at 8, 5.4% at 12
        EXPECT_LT(jumpError, previousJump) << "R/dx " << radius;
        previousCurvature = curvatureError;
        previousJump = jumpError;
    }
}

}  // namespace
}  // namespace meniscus

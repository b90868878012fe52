// dropletShape and pressureJump against generated drops of known shape: a lattice disc,
// sphere and ellipse (radius, centroid, semi-axes, asphericity, velocity) and a disc with a
// known inside and outside pressure.

#include "post/DropletShape.hpp"
#include "post/FreeSurface.hpp"
#include "post/FunctionObjectList.hpp"
#include "post/PressureJump.hpp"
#include "support/PostScene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace meniscus {
namespace {

using test::addLattice;
using test::PostCase;

constexpr double rho0 = 1000, dx = 0.001;
const Eigen::Vector3d centre(0.0513, 0.0477, 0.0391);  // off the lattice's symmetry points

// The ellipse (ellipsoid) x^2/a^2 + y^2/b^2 [+ z^2/c^2] <= 1 about `centre`, at velocity U.
Snapshot ellipsoid(int dims, double a, double b, double c, const Eigen::Vector3d& velocity = test::vec(0.01, -0.02, 0.03)) {
    Snapshot snapshot = test::emptySnapshot(dims, dx);
    Eigen::Vector3d middle = centre;
    Eigen::Vector3d axes(a, b, c);
    if (dims == 2) middle.z() = 0, axes.z() = 1;
    Eigen::Vector3d u = velocity;
    if (dims == 2) u.z() = 0;
    addLattice(snapshot, middle - axes, middle + axes,
               [&](const Eigen::Vector3d& x) {
                   double sum = 0;
                   for (int d = 0; d < dims; ++d) sum += std::pow((x[d] - middle[d]) / axes[d], 2);
                   return sum <= 1;
               },
               0, true, rho0, {}, u);
    return snapshot;
}

std::vector<std::size_t> all(const Snapshot& snapshot) {
    std::vector<std::size_t> indices(snapshot.size());
    for (std::size_t i = 0; i < indices.size(); ++i) indices[i] = i;
    return indices;
}

const KernelFunction kernel2D("wendlandC2", 2, 1.3 * dx);
const KernelFunction kernel3D("wendlandC2", 3, 1.3 * dx);

// A disc of radius 20 dx: the lattice holds the disc's area up to its perimeter's roughness,
// so the equivalent radius errs by a fraction of dx (Gauss's circle problem: the count
// errs by O(R^(2/3)) cells, a radius error O(R^(-1/3)) dx); the statement: within 0.1 dx
// (measured: radius +0.027 dx, semi-axes +0.068 and +0.002 dx, centroid 0.072 dx off,
// asphericity 0.0137 over 111 surface particles).
TEST(DropletShape, DiscRadiusCentroidAndRoundness) {
    const double R = 20 * dx;
    const Snapshot disc = ellipsoid(2, R, R, 0);
    const DropletMeasures m = DropletShape::measure(disc, all(disc), kernel2D, defaultSurfaceThreshold);
    EXPECT_NEAR(m.radius, R, 0.1 * dx);
    EXPECT_NEAR(m.centroid.x(), centre.x(), 0.1 * dx);
    EXPECT_NEAR(m.centroid.y(), centre.y(), 0.1 * dx);
    EXPECT_NEAR(m.semiAxes[0], R, 0.1 * dx);
    EXPECT_NEAR(m.semiAxes[1], R, 0.1 * dx);
    // The outer layer only: about the perimeter over dx particles (2 pi 20 = 126).
    EXPECT_GT(m.surfaceCount, 90u);
    EXPECT_LT(m.surfaceCount, 180u);
    // The outer layer's radii spread over about dx/2 of R: asphericity ~ 0.5 dx / R / sqrt(12).
    EXPECT_LT(m.asphericity, 0.5 * dx / R);
    EXPECT_NEAR(m.velocity.x(), 0.01, 1e-15);
    EXPECT_NEAR(m.velocity.y(), -0.02, 1e-15);
    EXPECT_NEAR(m.volume, std::numbers::pi * R * R, 2 * 0.1 * dx * 2 * std::numbers::pi * R);
}

// Measured: radius -0.008 dx, semi-axes within 0.039 dx, asphericity 0.033 (616 surface
// particles) for R = 8 dx.
TEST(DropletShape, SphereRadiusIn3D) {
    const double R = 8 * dx;
    const Snapshot sphere = ellipsoid(3, R, R, R);
    const DropletMeasures m = DropletShape::measure(sphere, all(sphere), kernel3D, defaultSurfaceThreshold);
    EXPECT_NEAR(m.radius, R, 0.1 * dx);
    EXPECT_NEAR((m.centroid - centre).norm(), 0, 0.1 * dx);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(m.semiAxes[k], R, 0.15 * dx) << k;
    EXPECT_LT(m.asphericity, 0.5 * dx / R);
    EXPECT_NEAR(m.velocity.z(), 0.03, 1e-15);
}

// The std/mean of the distance from the centre over the boundary of an ellipse, sampled
// evenly along its arc length, as the surface particles sample it.
double ellipseAsphericity(double a, double b) {
    double sumLength = 0, sumR = 0, sumR2 = 0;
    const int n = 20000;
    for (int k = 0; k < n; ++k) {
        const double t = 2 * std::numbers::pi * (k + 0.5) / n;
        const double ds = std::hypot(a * std::sin(t), b * std::cos(t));
        const double r = std::hypot(a * std::cos(t), b * std::sin(t));
        sumLength += ds;
        sumR += r * ds;
        sumR2 += r * r * ds;
    }
    const double mean = sumR / sumLength;
    return std::sqrt(sumR2 / sumLength - mean * mean) / mean;
}

// An ellipse 30 dx by 15 dx at an angle to nothing (axes along x and y): semi-axes within
// 0.1 dx, the asphericity within 5% of the continuous ellipse's (its surface particles sit
// dx/2 inside, on an ellipse of semi-axes a - dx/2, b - dx/2). Measured: semi-axes -0.007
// and +0.010 dx, asphericity 0.2445 against 0.2398 (2%).
TEST(DropletShape, EllipseSemiAxesAndAsphericity) {
    const double a = 30 * dx, b = 15 * dx;
    const Snapshot ellipse = ellipsoid(2, a, b, 0);
    const DropletMeasures m = DropletShape::measure(ellipse, all(ellipse), kernel2D, defaultSurfaceThreshold);
    EXPECT_NEAR(m.semiAxes[0], a, 0.1 * dx);
    EXPECT_NEAR(m.semiAxes[1], b, 0.1 * dx);
    EXPECT_NEAR(m.radius, std::sqrt(a * b), 0.1 * dx);
    const double expected = ellipseAsphericity(a - 0.5 * dx, b - 0.5 * dx);
    EXPECT_NEAR(m.asphericity, expected, 0.05 * expected) << "expected " << expected;
}

TEST(DropletShape, FunctionObjectColumns) {
    PostCase postCase(3, dx, {{"drop", 0, GroupKind::Fluid}});
    const Dictionary functions = test::functionDict("drop { type dropletShape; }");
    FunctionObjectList list(&functions, postCase.context);
    list.executeAll(ellipsoid(3, 8 * dx, 6 * dx, 4 * dx));
    const auto table = test::readDat(postCase.dir() / "postProcessing/drop/0/drop.dat");
    EXPECT_EQ(table.columns, (std::vector<std::string>{"time", "x", "y", "z", "volume", "radius", "a", "b", "c",
                                                       "asphericity", "U_x", "U_y", "U_z", "colourLevelRadius",
                                                       "colourLevelAsphericity"}));
    EXPECT_NEAR(table.at(0, "a"), 8 * dx, 0.15 * dx);
    EXPECT_NEAR(table.at(0, "b"), 6 * dx, 0.15 * dx);
    EXPECT_NEAR(table.at(0, "c"), 4 * dx, 0.15 * dx);
    EXPECT_NEAR(table.at(0, "radius"), std::cbrt(8 * 6 * 4) * dx, 0.1 * dx);
    // The rays' mean radius lies between the smallest and largest semi-axis; an ellipsoid
    // this far from round reads tens of percent (testColourLevelSurface has the exact checks).
    EXPECT_GT(table.at(0, "colourLevelRadius"), 4 * dx);
    EXPECT_LT(table.at(0, "colourLevelRadius"), 8 * dx);
    EXPECT_GT(table.at(0, "colourLevelAsphericity"), 0.1);
}

// A disc of radius 20 dx at p = 80 Pa whose outer two layers carry a smeared surface
// pressure (200 Pa, which must not count), in a ring of air at 30 Pa out to 3R.
TEST(PressureJump, InsideMinusOutsideAndVoid) {
    const double R = 20 * dx;
    Snapshot snapshot = test::emptySnapshot(2, dx);
    const Eigen::Vector3d middle(centre.x(), centre.y(), 0);
    addLattice(snapshot, middle - Eigen::Vector3d(R, R, 0), middle + Eigen::Vector3d(R, R, 0),
               [&](const Eigen::Vector3d& x) { return (x - middle).norm() <= R; }, 0, true, rho0,
               [&](const Eigen::Vector3d& x) { return (x - middle).norm() > R - 2 * dx ? 200.0 : 80.0; });
    addLattice(snapshot, middle - Eigen::Vector3d(3 * R, 3 * R, 0), middle + Eigen::Vector3d(3 * R, 3 * R, 0),
               [&](const Eigen::Vector3d& x) { return (x - middle).norm() > R && (x - middle).norm() <= 3 * R; },
               1, true, 1.2, [&](const Eigen::Vector3d& x) { return (x - middle).norm() < 1.2 * R ? 999.0 : 30.0; });
    std::vector<std::size_t> drop, air;
    for (std::size_t i = 0; i < snapshot.size(); ++i) (snapshot.group[i] == 0 ? drop : air).push_back(i);

    const auto inAir = PressureJump::measure(snapshot, drop, air, 0.5, 1.5);
    EXPECT_NEAR(inAir.radius, R, 0.1 * dx);
    EXPECT_NEAR(inAir.inside, 80, 1e-12);
    EXPECT_NEAR(inAir.outside, 30, 1e-12) << "the air within 1.2 R (999 Pa) lies inside outsideFraction 1.5";
    EXPECT_NEAR(inAir.jump(), 50, 1e-12);
    EXPECT_GT(inAir.insideCount, 250u);  // pi (10 dx)^2 = 314

    const auto inVoid = PressureJump::measure(snapshot, drop, {}, 0.5, 1.5);
    EXPECT_EQ(inVoid.outside, 0);
    EXPECT_NEAR(inVoid.jump(), 80, 1e-12);

    PostCase postCase(2, dx, {{"drop", 0, GroupKind::Fluid}, {"air", 1, GroupKind::Fluid}});
    const Dictionary functions = test::functionDict("jump { type pressureJump; groups (drop); outside (air); }");
    FunctionObjectList list(&functions, postCase.context);
    list.executeAll(snapshot);
    const auto table = test::readDat(postCase.dir() / "postProcessing/jump/0/jump.dat");
    EXPECT_EQ(table.columns, (std::vector<std::string>{"time", "inside", "outside", "jump", "radius"}));
    EXPECT_NEAR(table.at(0, "jump"), 50, 1e-9);
}

}  // namespace
}  // namespace meniscus

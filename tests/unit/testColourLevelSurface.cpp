// The colour-level surface (post/ColourLevelSurface.hpp) against drops of known shape cut
// from a lattice (sites at (i + 1/2) dx, as meniscusGen places them): the radius of a disc
// and a sphere, the lattice's floor of the asphericity at R/dx 6.2 and 12.4 (the cube of
// tutorials/surfaceTension/cubeToSphere3D at a/10 and a/20 has R = 0.6204 a), and an
// ellipse and an ellipsoid whose std/mean of the radius over the rays is known.

#include "post/ColourLevelSurface.hpp"
#include "post/DropletShape.hpp"
#include "support/PostScene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace meniscus {
namespace {

constexpr double rho0 = 1000, dx = 0.001;
const Eigen::Vector3d offCentre(0.0513, 0.0477, 0.0391);  // off the lattice's symmetry points

// The ellipse (ellipsoid) sum (x_d / axes_d)^2 <= 1 about `middle`, on the lattice.
Snapshot latticeEllipsoid(int dims, const Eigen::Vector3d& axes, Eigen::Vector3d middle = offCentre) {
    Snapshot snapshot = test::emptySnapshot(dims, dx);
    Eigen::Vector3d extent = axes;
    if (dims == 2) middle.z() = 0, extent.z() = 1;
    test::addLattice(snapshot, middle - extent, middle + extent,
                     [&](const Eigen::Vector3d& x) {
                         double sum = 0;
                         for (int d = 0; d < dims; ++d) sum += std::pow((x[d] - middle[d]) / extent[d], 2);
                         return sum <= 1;
                     },
                     0, true, rho0);
    return snapshot;
}

std::vector<std::size_t> all(const Snapshot& snapshot) {
    std::vector<std::size_t> indices(snapshot.size());
    for (std::size_t i = 0; i < indices.size(); ++i) indices[i] = i;
    return indices;
}

ColourLevelShape measured(int dims, const Eigen::Vector3d& axes, double smoothing = colourLevelSmoothing) {
    const Snapshot drop = latticeEllipsoid(dims, axes);
    return colourLevelShape(drop, all(drop), measureDropletBulk(drop, all(drop)).centroid, smoothing);
}

// The exact radius of the ellipse (ellipsoid) along each ray, 1 / sqrt(sum d_k^2 / a_k^2),
// its std/mean over the same rays as colourLevelShape's.
double analyticAsphericity(int dims, const Eigen::Vector3d& axes) {
    const int count = dims == 2 ? colourLevelRays2D : colourLevelRays3D;
    std::vector<double> radii;
    for (const auto& d : rayDirections(dims, count)) {
        double sum = 0;
        for (int k = 0; k < dims; ++k) sum += d[k] * d[k] / (axes[k] * axes[k]);
        radii.push_back(1 / std::sqrt(sum));
    }
    return radiusStatistics(radii).asphericity;
}

TEST(ColourLevelSurface, RayDirectionsAreUnitAndBalanced) {
    for (const int dims : {2, 3}) {
        const auto directions = rayDirections(dims, dims == 2 ? colourLevelRays2D : colourLevelRays3D);
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (const auto& d : directions) {
            EXPECT_NEAR(d.norm(), 1, 1e-14);
            sum += d;
        }
        // Equal areas: the mean direction is 0 (Fibonacci: to O(1/count)).
        EXPECT_LT(sum.norm() / directions.size(), 2.0 / directions.size()) << dims;
    }
}

// A sphere (disc) cut from the lattice, centred off its symmetry points: the lattice's floor
// of the asphericity, and the mean radius. Measured (h_m = 1.3 dx): 3D 0.0182 at R/dx 6.2,
// 0.0088 at 12.4, mean radius -0.089 and -0.049 dx from R; 2D 0.0311 and 0.0129, -0.085 and
// +0.031 dx. (h_m = 1.0 / 1.6 / 2.0 dx: 3D 0.0242 / 0.0146 / 0.0115 at 6.2, mean radius
// -0.058 / -0.128 / -0.195 dx: a wider kernel rounds the lattice more and shrinks the level.)
// The statements: the floor within 1.25 times the measured one, falling with dx (at
// least by 0.6 from R/dx 6.2 to 12.4; measured 0.48 in 3D, 0.42 in 2D), the mean radius
// within 0.15 dx of R.
TEST(ColourLevelSurface, LatticeSphereAndDiscFloor) {
    struct Case { int dims; double coarseFloor, fineFloor; };
    for (const Case c : {Case{3, 0.0182, 0.0088}, Case{2, 0.0311, 0.0129}}) {
        const double coarseR = 6.2 * dx, fineR = 12.4 * dx;
        const ColourLevelShape coarse = measured(c.dims, test::vec(coarseR, coarseR, coarseR));
        const ColourLevelShape fine = measured(c.dims, test::vec(fineR, fineR, fineR));
        EXPECT_LT(coarse.asphericity, 1.25 * c.coarseFloor) << c.dims << "D, R/dx 6.2";
        EXPECT_LT(fine.asphericity, 1.25 * c.fineFloor) << c.dims << "D, R/dx 12.4";
        EXPECT_LT(fine.asphericity, 0.6 * coarse.asphericity) << c.dims << "D";
        EXPECT_NEAR(coarse.meanRadius, coarseR, 0.15 * dx) << c.dims << "D";
        EXPECT_NEAR(fine.meanRadius, fineR, 0.15 * dx) << c.dims << "D";
    }
}

// An ellipsoid of semi-axes (1.05, 1, 1/1.05) R and an ellipse of (1.05, 1/1.05) R: the
// exact std/mean of the radius over the rays is 0.0252 (3D) and 0.0345 (2D), about the
// issue's 3%. The lattice's roughness adds to it in quadrature. Measured at R/dx 6.2 and
// 12.4: 3D 0.0297 and 0.0264, 2D 0.0431 and 0.0377. The statements: within 10% of
// sqrt(exact^2 + floor^2), floor the sphere's of the same R (measured -4.4% and -1.0% in
// 3D, -7.2% and +2.4% in 2D); at R/dx 12.4 within 15% of the exact value (measured +4.9%
// in 3D, +9.3% in 2D). A measure that read only the lattice, or twice the shape, fails.
TEST(ColourLevelSurface, EllipsoidAndEllipseAgainstTheirExactRadii) {
    for (const int dims : {3, 2}) {
        for (const double R : {6.2 * dx, 12.4 * dx}) {
            const Eigen::Vector3d axes = dims == 3 ? test::vec(1.05 * R, R, R / 1.05) : test::vec(1.05 * R, R / 1.05, 0);
            const double exact = analyticAsphericity(dims, axes);
            const double floor = measured(dims, test::vec(R, R, R)).asphericity;
            const ColourLevelShape m = measured(dims, axes);
            const double expected = std::hypot(exact, floor);
            EXPECT_NEAR(m.asphericity, expected, 0.1 * expected) << dims << "D, R/dx " << R / dx << ", exact " << exact;
            if (R > 10 * dx) {
                EXPECT_NEAR(m.asphericity, exact, 0.15 * exact) << dims << "D, exact " << exact;
            }
        }
    }
}

// A ray with no crossing (the centre outside a ring's fluid along it) reads 0; the others
// the ring's outer radius.
TEST(ColourLevelSurface, RayWithoutCrossingReadsZero) {
    Snapshot ring = test::emptySnapshot(2, dx);
    const Eigen::Vector3d middle(offCentre.x(), offCentre.y(), 0);
    const double outer = 12 * dx, inner = 6 * dx;
    test::addLattice(ring, middle - test::vec(outer, outer), middle + test::vec(outer, outer),
                     [&](const Eigen::Vector3d& x) {
                         const double r = (x - middle).norm();
                         return r <= outer && (r >= inner || x.x() < middle.x());  // a half-filled hole
                     },
                     0, true, rho0);
    const auto directions = rayDirections(2, 8);
    const std::vector<double> radii = colourLevelRadii(ring, all(ring), middle, directions);
    for (std::size_t k = 0; k < directions.size(); ++k) EXPECT_NEAR(radii[k], outer, 0.5 * dx) << k;
    // Rays from the hole cross the outer level all the same (the walk comes in from outside);
    // from a centre 1.5 R to the side of the ring, those that miss it read 0 (the two rays
    // 22.5 degrees off -x hit it: the ring spans 41.8 degrees each side).
    const std::vector<double> outside = colourLevelRadii(ring, all(ring), middle + test::vec(1.5 * outer, 0), directions);
    std::size_t none = 0;
    for (const double r : outside) none += r == 0;
    EXPECT_EQ(none, directions.size() - 2);
}

}  // namespace
}  // namespace meniscus

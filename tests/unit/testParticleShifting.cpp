// Particle shifting of Sun et al. (2017; sph/ParticleShifting.hpp): nothing moves on a
// uniform lattice, and a particle with a crowded side is pushed away from it. With the
// free-surface treatment: no shift along the normal at and near a flat free surface, the
// interior's shift unchanged, and the surface of a disc found all round and nowhere inside.
#include "sph/ParticleShifting.hpp"

#include "support/ParticleScene.hpp"
#include "support/RoundOff.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace meniscus {
namespace {

constexpr double dx = 0.1;
// Round-off floors (support/RoundOff.hpp; the literals in double): a shift that cancels by
// symmetry, an eigenvalue of order 1, a few ulps; two shifts compared, relative to the
// shift, 64 ulps (float measured: 8); the normal part left by the projection, relative to
// the tangential shift that remains (smaller than the normal part removed), 1024 ulps
// (float measured: 150).
constexpr double cancelledRoundOff = test::roundOffFloor(1e-15, 4);
constexpr double eigenvalueRoundOff = test::roundOffFloor(1e-12, 4);
constexpr double shiftRoundOff = test::roundOffFloor(1e-12, 64);
constexpr double projectionRoundOff = test::roundOffFloor(1e-12, 1024);

test::ParticleScene2D lattice(const RealVector<2>& displacementOfRight) {
    test::ParticleScene2D scene(dx, 1000);
    for (int i = -5; i <= 5; ++i)
        for (int j = -5; j <= 5; ++j) {
            RealVector<2> x(i * dx, j * dx);
            if (i == 1 && j == 0) x += displacementOfRight;  // the centre's right neighbour
            scene.add(x, true);
        }
    scene.search();
    return scene;
}

std::size_t centreOf(const test::ParticleScene2D& scene) {
    for (std::size_t i = 0; i < scene.particles.size(); ++i)
        if (scene.particles.position[i].norm() < 1e-12) return i;
    return scene.particles.size();
}

TEST(ParticleShifting, NothingMovesOnAUniformLattice) {
    test::ParticleScene2D scene = lattice(RealVector<2>::Zero());
    std::vector<RealVector<2>> shift;
    particleShifts(scene.particles, scene.neighbours, scene.kernel, dx, 0.2, 0.1, shift);
    EXPECT_LT(shift[centreOf(scene)].norm(), cancelledRoundOff * dx);
}

TEST(ParticleShifting, APushAwayFromACrowdedSide) {
    // The right neighbour 0.3 dx closer: the centre moves left (-x), by a small fraction of dx.
    test::ParticleScene2D scene = lattice(RealVector<2>(-0.3 * dx, 0));
    std::vector<RealVector<2>> shift;
    particleShifts(scene.particles, scene.neighbours, scene.kernel, dx, 0.2, 0.1, shift);
    const RealVector<2> s = shift[centreOf(scene)];
    EXPECT_LT(s.x(), 0.0);
    EXPECT_NEAR(s.y(), 0.0, cancelledRoundOff);
    EXPECT_LT(-s.x(), 0.05 * dx) << "a shift, not a jump";
    // Proportional to CFL Ma: twice the Mach number, twice the shift.
    std::vector<RealVector<2>> doubled;
    particleShifts(scene.particles, scene.neighbours, scene.kernel, dx, 0.2, 0.2, doubled);
    EXPECT_NEAR(doubled[centreOf(scene)].x(), 2 * s.x(), 1e-15);
}

TEST(ParticleShifting, SmallestEigenvalueOfARotatedMatrix) {
    const Eigen::Matrix3d rotation =
        (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
    const Eigen::Matrix<Real, 3, 3> a =
        (rotation * Eigen::Vector3d(1.1, 0.3, 0.8).asDiagonal() * rotation.transpose()).cast<Real>();
    EXPECT_NEAR(smallestEigenvalue<3>(a), 0.3, eigenvalueRoundOff);
    EXPECT_NEAR(smallestEigenvalue<3>(Eigen::Matrix<Real, 3, 3>::Identity().eval()), 1.0, 1e-15);
    const Eigen::Matrix2d r2 = Eigen::Rotation2Dd(0.4).toRotationMatrix();
    const Eigen::Matrix<Real, 2, 2> b = (r2 * Eigen::Vector2d(0.5, 0.9).asDiagonal() * r2.transpose()).cast<Real>();
    EXPECT_NEAR(smallestEigenvalue<2>(b), 0.5, eigenvalueRoundOff);
}

// A block of fluid, 41 x 16 spacings, whose top row lies at y = 0, every particle moved by
// up to 0.15 dx in each direction (a disordered lattice, as a flow leaves it).
test::ParticleScene2D perturbedHalfSpace() {
    test::ParticleScene2D scene(dx, 1000);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> jitter(-0.15 * dx, 0.15 * dx);
    for (int i = -20; i <= 20; ++i)
        for (int j = -15; j <= 0; ++j) scene.add(RealVector<2>(i * dx + jitter(random), j * dx + jitter(random)), true);
    scene.search();
    return scene;
}

TEST(ParticleShifting, NoNormalShiftAtAndNearAFlatFreeSurface) {
    test::ParticleScene2D scene = perturbedHalfSpace();
    std::vector<RealVector<2>> plain, treated;
    ShiftingSurface<2> surface;
    particleShifts(scene.particles, scene.neighbours, scene.kernel, dx, 0.2, 0.1, plain);
    particleShifts(scene.particles, scene.neighbours, scene.kernel, dx, 0.2, 0.1, treated, &surface);
    const double support = scene.kernel.support();
    // The column |x| < 8 dx, far from the block's sides (which are free surfaces too).
    double plainNormal = 0, treatedNormal = 0, largestTreated = 0, plainOutward = 0, treatedOutward = 0;
    int top = 0, near = 0, inner = 0;
    for (std::size_t i = 0; i < scene.particles.size(); ++i) {
        const RealVector<2> x = scene.particles.position[i];
        if (std::abs(x.x()) > 8 * dx || x.y() < -10 * dx) continue;
        const double depth = -x.y();
        if (depth < 0.5 * dx) {  // the top row: on the surface, its normal about +y
            ++top;
            EXPECT_EQ(surface.region[i], ShiftingRegion::surface) << "top row particle at " << x.transpose()
                                                                  << ", lambda " << surface.lambda[i];
            EXPECT_GT(surface.normal[i].y(), 0.9) << "outward normal at " << x.transpose();
        }
        if (depth < support - 0.5 * dx) {  // within the truncated support of the surface
            ++near;
            EXPECT_NE(surface.region[i], ShiftingRegion::interior) << "at depth " << depth / dx << " dx";
            EXPECT_NEAR(treated[i].dot(surface.normal[i]), 0.0, projectionRoundOff * treated[i].norm() + 1e-300);
            plainNormal = std::max(plainNormal, double(std::abs(plain[i].y())));
            treatedNormal = std::max(treatedNormal, double(std::abs(treated[i].y())));
            largestTreated = std::max(largestTreated, double(treated[i].norm()));
            plainOutward += plain[i].y();
            treatedOutward += treated[i].y();
        }
        if (depth > 2 * support + 0.5 * dx) {  // no surface particle within a support
            ++inner;
            EXPECT_EQ(surface.region[i], ShiftingRegion::interior) << "at depth " << depth / dx << " dx";
            EXPECT_LE((treated[i] - plain[i]).norm(), shiftRoundOff * plain[i].norm()) << "the interior's shift is Sun's";
        }
    }
    EXPECT_GE(top, 15);
    EXPECT_GT(near, 2 * top);
    EXPECT_GT(inner, 3 * top);
    // Without the treatment the surface layers move outward (+y): the fluid swells. With it
    // they move along the surface: what is left along y is the tilt of the estimated
    // normal from the true one, |dr| sin(tilt), a few degrees with this jitter, which
    // averages out over the layer.
    EXPECT_GT(plainOutward / near, 0.2 * plainNormal) << "the plain shift swells the layer";
    EXPECT_LT(std::abs(treatedOutward), 0.05 * plainOutward) << "plain " << plainOutward << ", treated " << treatedOutward;
    EXPECT_LT(treatedNormal, 0.15 * plainNormal) << "plain " << plainNormal << ", treated " << treatedNormal;
    EXPECT_GT(largestTreated, 0.0) << "the tangential shift is kept";
}

TEST(ParticleShifting, FindsTheSurfaceOfADiscAllRoundAndNoneInside) {
    constexpr double radius = 20;  // in spacings
    test::ParticleScene2D scene = test::ringDisc(radius, dx);
    std::vector<RealVector<2>> shift;
    ShiftingSurface<2> surface;
    particleShifts(scene.particles, scene.neighbours, scene.kernel, dx, 0.2, 0.1, shift, &surface);
    const double support = scene.kernel.support();
    int outer = 0, inner = 0;
    for (std::size_t i = 0; i < scene.particles.size(); ++i) {
        const RealVector<2> x = scene.particles.position[i];
        const double r = x.norm();
        if (r > (radius - 1) * dx) {  // the outer ring, all round
            ++outer;
            EXPECT_EQ(surface.region[i], ShiftingRegion::surface) << "at angle " << std::atan2(x.y(), x.x())
                                                                  << ", lambda " << surface.lambda[i];
            EXPECT_GT(surface.normal[i].dot(x / r), 0.99) << "the normal is radial, outward";
        } else if (r < radius * dx - 2 * support - dx) {
            ++inner;
            EXPECT_EQ(surface.region[i], ShiftingRegion::interior) << "at r = " << r / dx << " dx, lambda "
                                                                   << surface.lambda[i];
        }
        if (surface.region[i] == ShiftingRegion::surface) {
            EXPECT_GT(r, radius * dx - support) << "a surface particle deep inside";
        }
    }
    EXPECT_GE(outer, 120);  // 2 pi 19.5
    EXPECT_GT(inner, 500);
}

}  // namespace
}  // namespace meniscus

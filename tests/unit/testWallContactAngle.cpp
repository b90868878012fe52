// The csf contact-angle condition at the walls (sph/WallContactAngle.hpp): the angle's
// normal n_w cos(theta) + t_w sin(theta) (its angle with the wall, its sign, the wall
// tangent taken from the fluid's own normal), the correction of the colour gradient on a
// block of fluid standing on a wall (the wetted wall is no surface, the contact-line
// particle carries the angle, far particles and walls without an angle are left alone),
// and the wetting keyword's input errors with csf. The gradient the force uses is the colour's
// with the wall; the unit normal the curvature uses carries the angle.

#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "sph/AdhesionSettings.hpp"
#include "sph/SurfaceTension.hpp"
#include "sph/WallContactAngle.hpp"
#include "support/ParticleScene.hpp"
#include "support/RoundOff.hpp"
#include "support/WettingInput.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace meniscus {
namespace {

using Vector = RealVector<2>;
constexpr double degree = std::numbers::pi / 180.0;
const double none = std::numeric_limits<double>::quiet_NaN();
// The angle reaches the condition as Real radians: in float, theta * degree is rounded (pi/2
// by 4.4e-8 rad, 2.5e-6 degree) and the normal makes the rounded angle with the wall
// (measured in float: 1.8e-6 to 3.9e-6 degree at 30 ... 150). Its floor is one ulp of
// 180 degrees (2.1e-5 degree); in double the tolerance is 1e-9 degree.
constexpr double angleTolerance = test::roundOffFloor(1e-9, 180);
// A unit normal's components from that rounded angle (cos of the rounded pi/2 is 4.4e-8):
// 2 ulps of 1 (measured in float: 0.37 ulp and 0.25 ulp).
constexpr double unitTolerance = test::roundOffFloor(1e-12, 2);

TEST(ContactAngleNormal, MakesTheAngleWithTheWallOnTheSideOfTheFluidsOwnNormal) {
    const Vector intoWall(0, -1);
    for (const double theta : {0.0, 30.0, 60.0, 90.0, 120.0, 150.0, 180.0}) {
        for (const double side : {-1.0, 1.0}) {
            // The fluid's own normal (into the fluid) of a right (side -1) or left (+1) edge.
            const Vector own = Vector(side * 0.6, 0.8);
            Vector n;
            ASSERT_TRUE(contactAngleNormal<2>(intoWall, own, theta * degree, n));
            EXPECT_NEAR(n.norm(), 1.0, unitTolerance);
            // The angle between n and the wall's normal (into the wall) is theta ...
            EXPECT_NEAR(std::acos(std::clamp(double(n.dot(intoWall)), -1.0, 1.0)) / degree, theta, angleTolerance);
            // ... and its tangential part points along the own normal's (into the drop).
            if (theta > 0 && theta < 180) {
                EXPECT_GT(n.x() * side, 0) << theta;
            }
        }
    }
    // theta = 90: the normal is the wall tangent; 30: mostly into the wall (a spread film).
    Vector n;
    ASSERT_TRUE(contactAngleNormal<2>(intoWall, Vector(-0.6, 0.8), 90 * degree, n));
    EXPECT_NEAR((n - Vector(-1, 0)).norm(), 0, unitTolerance);
    ASSERT_TRUE(contactAngleNormal<2>(intoWall, Vector(-0.6, 0.8), 30 * degree, n));
    EXPECT_NEAR((n - Vector(-0.5, -std::sqrt(3.0) / 2)).norm(), 0, unitTolerance);
    // A normal along the wall's has no tangent: no correction.
    Vector untouched(7, 7);
    EXPECT_FALSE(contactAngleNormal<2>(intoWall, Vector(0, 1), 60 * degree, untouched));
    EXPECT_EQ(untouched, Vector(7, 7));
    // 3D: the tangent is the wall-plane part of the own normal.
    RealVector<3> n3;
    ASSERT_TRUE(contactAngleNormal<3>(RealVector<3>(0, 0, -1), RealVector<3>(0.3, -0.4, 0.5),
                                      60 * degree, n3));
    EXPECT_NEAR(n3.z(), -0.5, unitTolerance);
    EXPECT_NEAR(n3.x() / n3.y(), 0.3 / -0.4, 1e-12);
}

// A block of fluid on x < 0, 0 < y < 8 dx, on a wall of three rows (group 1 under x < 0 and
// beyond, group 2 under x > 12 dx); the contact line at x = 0.
struct BlockOnAWall {
    explicit BlockOnAWall(double dx) : scene(dx, 1000) {
        for (int i = -20; i < 30; ++i)
            for (int l = 0; l < 3; ++l) {
                scene.add(Vector((i + 0.5) * dx, -(l + 0.5) * dx), false);
                scene.particles.group.back() = i < 12 ? 1 : 2;
            }
        for (int i = -16; i < 0; ++i)
            for (int j = 0; j < 8; ++j) {
                if (i == -1 && j == 0) corner = scene.particles.size();
                if (i == -1 && j == 6) high = scene.particles.size();
                if (i == -8 && j == 0) bottom = scene.particles.size();
                scene.add(Vector((i + 0.5) * dx, (j + 0.5) * dx), true);
            }
        scene.search();
    }
    test::ParticleScene2D scene;
    std::size_t corner = 0, high = 0, bottom = 0;
};

// grad c, the unit normals and hasNormal as ContinuumSurfaceForce::prepare makes them, then
// the condition's correction.
struct Colour {
    std::vector<Vector> gradient, normal;
    std::vector<std::uint8_t> has;
};

Colour fluidColour(const test::ParticleScene2D& scene, double minimumGradient) {
    Colour c;
    colourGradients(scene.particles, scene.neighbours, c.gradient);
    for (const Vector& g : c.gradient) {
        c.has.push_back(g.norm() > minimumGradient ? 1 : 0);
        c.normal.push_back(c.has.back() ? Vector(g.normalized()) : Vector::Zero());
    }
    return c;
}

Colour corrected(const test::ParticleScene2D& scene, const WallContactAngle<2>& condition,
                 double minimumGradient) {
    Colour c = fluidColour(scene, minimumGradient);
    condition.correct(scene.particles, scene.neighbours, c.gradient, c.normal, c.has);
    return c;
}

// grad c_i with the wall particles in the sum, by hand.
Vector colourWithWall(const test::ParticleScene2D& scene, std::size_t i, const Vector& fluidPart) {
    const auto& p = scene.particles;
    Vector sum = fluidPart;
    for (std::size_t k = 0; k < p.size(); ++k) {
        const Vector r = p.position[i] - p.position[k];
        if (!p.isFluid[k] && r.norm() < scene.kernel.support())
            sum += p.mass[k] / p.density[k] * (scene.kernel.derivative(r.norm()) / r.norm()) * r;
    }
    return sum;
}

TEST(WallContactAngle, TheWettedWallIsNoSurfaceAndTheContactLineCarriesTheAngle) {
    const double dx = 0.01;
    for (const double theta : {30.0, 60.0, 90.0, 120.0, 150.0}) {
        BlockOnAWall block(dx);
        const double h = block.scene.kernel.h;
        const ContinuumSurfaceForce<2> csf(0.07, h);
        const Colour own = fluidColour(block.scene, csf.minimumGradient);
        const WallContactAngle<2> condition({Real(none), Real(theta), Real(none)}, h, dx, csf.minimumGradient);
        const Colour c = corrected(block.scene, condition, csf.minimumGradient);

        // Without the wall in the colour the bottom layer is a surface (its gradient points
        // up, as strong as a free surface's); with it, it is none.
        EXPECT_TRUE(own.has[block.bottom]);
        EXPECT_GT(own.gradient[block.bottom].norm(), csf.minimumGradient * 5);
        EXPECT_LT(c.gradient[block.bottom].norm(), 0.05 * own.gradient[block.bottom].norm())
            << theta;
        EXPECT_FALSE(c.has[block.bottom]);
        EXPECT_EQ(c.normal[block.bottom], Vector::Zero());
        // The contact-line particle (first layer, d = dx): its unit normal makes theta with
        // the wall's (into the wall) and points into the fluid (x < 0) along the wall ...
        const Vector n = c.normal[block.corner];
        EXPECT_TRUE(c.has[block.corner]);
        EXPECT_NEAR(n.norm(), 1.0, unitTolerance);
        EXPECT_NEAR(std::acos(std::clamp(double(n.dot(Vector(0, -1))), -1.0, 1.0)) / degree, theta, angleTolerance);
        EXPECT_LT(n.x(), 0);
        // ... while its grad c (the force's) is the colour's with the wall, not rotated:
        // into the fluid and the wall.
        const Vector withWall =
            colourWithWall(block.scene, block.corner, own.gradient[block.corner]);
        // The condition sums the list's single-precision weights, colourWithWall exact ones.
        EXPECT_NEAR((c.gradient[block.corner] - withWall).norm(), 0,
                    test::pairWeightFloor(1e-9, 2) * withWall.norm());
        EXPECT_LT(withWall.x(), 0);
        EXPECT_LT(withWall.y(), 0);
        // Beyond a support above the wall nothing changes.
        EXPECT_EQ(c.gradient[block.high], own.gradient[block.high]);
        EXPECT_EQ(c.normal[block.high], own.normal[block.high]);
        // Walls take no normal.
        EXPECT_EQ(c.gradient[0], Vector::Zero());
        EXPECT_FALSE(c.has[0]);
    }
}

TEST(WallContactAngle, OnlyTheGroupsWithAnAngleTakePart) {
    const double dx = 0.01;
    BlockOnAWall block(dx);
    const double h = block.scene.kernel.h;
    const Colour own = fluidColour(block.scene, 0.1 / h);
    // The block stands on group 1; an angle on group 2 only (far away) changes nothing.
    const WallContactAngle<2> elsewhere({none, none, 60.0}, h, dx, 0.1 / h);
    const Colour c = corrected(block.scene, elsewhere, 0.1 / h);
    for (std::size_t i = 0; i < c.gradient.size(); ++i) {
        EXPECT_EQ(c.gradient[i], own.gradient[i]) << i;
        EXPECT_EQ(c.normal[i], own.normal[i]) << i;
        EXPECT_EQ(c.has[i], own.has[i]) << i;
    }
}

TEST(WallContactAngle, BlendsOverOneSmoothingLengthAboveTheFirstLayer) {
    // The second layer (d = 2 dx) is blended with f = (dx / h)^2: its normal lies between
    // the angle's normal and its own (the colour's with the wall).
    const double dx = 0.01, theta = 150;
    BlockOnAWall block(dx);
    const double h = block.scene.kernel.h;
    const std::size_t second = block.corner + 1;  // i = -1, j = 1
    // The scene rounds its positions to Real once (1.5 dx is not a float): compare with the
    // rounded value, exact in both builds.
    ASSERT_NEAR(block.scene.particles.position[second].y(), Real(1.5 * dx), 1e-12);
    const Colour own = fluidColour(block.scene, 0.1 / h);
    const Vector ownWithWall =
        colourWithWall(block.scene, second, own.gradient[second]).normalized();
    const WallContactAngle<2> condition({Real(none), Real(theta), Real(none)}, h, dx, 0.1 / h);
    const Colour c = corrected(block.scene, condition, 0.1 / h);
    Vector angleNormal;
    ASSERT_TRUE(contactAngleNormal<2>(Vector(0, -1), ownWithWall, theta * degree, angleNormal));
    const double f = (dx / h) * (dx / h);
    const Vector expected = (f * ownWithWall + (1 - f) * angleNormal).normalized();
    // Float: the blend of two unit normals in Real, 2 ulps of 1 (measured 0.7 ulp).
    EXPECT_NEAR((c.normal[second] - expected).norm(), 0, test::roundOffFloor(1e-9, 2));
    EXPECT_GT((c.normal[second] - ownWithWall).norm(), 0.1);  // a real correction
}

using test::plateDomain;
using test::wettingError;

TEST(WallContactAngleSettings, ContactAngleSelectsTheConditionWithCsfAndNamesTheValidModels) {
    EXPECT_EQ(wettingError("wetting { plate { contactAngle 60; } }", "csf"), "");
    EXPECT_EQ(wettingError("wetting { plate { contactAngle 60; } lid { beta 2; } }", "csf"), "");
    const std::string pairwise =
        wettingError("wetting\n{\n    plate { contactAngle 60; }\n}\n", "pairwise");
    EXPECT_NE(pairwise.find("--> FATAL ERROR"), std::string::npos) << pairwise;
    EXPECT_NE(pairwise.find("akinci (Akinci adhesion) or csf"), std::string::npos) << pairwise;
    EXPECT_NE(pairwise.find("keyword: contactAngle"), std::string::npos) << pairwise;
    EXPECT_NE(pairwise.find("constant/surfaceProperties"), std::string::npos) << pairwise;
    EXPECT_NE(pairwise.find("line: 4"), std::string::npos) << pairwise;
    const std::string wide = wettingError("wetting { plate { contactAngle 181; } }", "csf");
    EXPECT_NE(wide.find("between 0 and 180 degrees"), std::string::npos) << wide;
    const std::string group = wettingError("wetting { plat { contactAngle 60; } }", "csf");
    EXPECT_NE(group.find("did you mean 'plate'"), std::string::npos) << group;
}

}  // namespace
}  // namespace meniscus

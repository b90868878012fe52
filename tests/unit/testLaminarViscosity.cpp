// The laminar viscosity of Morris, Fox & Zhu (1997, eq. 8; sph/Interaction.hpp) and the wall
// velocity of the viscous term (Adami, Hu & Adams 2012, eqs. 22-23, with freeSlip and Navier
// slip; sph/GeneralizedWall.hpp), on hand-placed lattices.
#include "sph/BoundaryProperties.hpp"
#include "sph/GeneralizedWall.hpp"
#include "sph/Interaction.hpp"

#include "support/ParticleScene.hpp"
#include "support/RoundOff.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace meniscus {
namespace {

constexpr double dx = 0.1;
constexpr double rho0 = 1000;
constexpr double nu = 1e-3;

// A fluid lattice 30 x 30 around the origin with u_x = y^2 / 2: nu lap u = (nu, 0).
test::ParticleScene2D quadraticShear() {
    test::ParticleScene2D scene(dx, rho0);
    for (int i = -15; i < 15; ++i)
        for (int j = -15; j < 15; ++j) {
            scene.add({(i + 0.5) * dx, (j + 0.5) * dx}, true);
            const double y = (j + 0.5) * dx;
            scene.particles.velocity.back() = RealVector<2>(0.5 * y * y, 0);
        }
    scene.search();
    return scene;
}

TEST(LaminarViscosity, ApproximatesTheLaplacianOfAQuadraticShear) {
    test::ParticleScene2D scene = quadraticShear();
    InteractionParameters parameters;
    parameters.h = scene.kernel.h;
    parameters.nu = nu;
    // Away from the lattice's edges the sum is that of an infinite lattice: for Wendland C2 at
    // h = 1.3 dx its second moment, with Morris's 0.01 h^2 in the denominator (form morris),
    // is 0.9627 of the continuous one, without it (form unregularised) 0.9739 (both computed
    // by hand from the kernel; tutorials/viscousFlow take the quintic spline at h = dx, 0.9940
    // and 1.0008).
    for (const auto& [eta2, expected] : {std::pair{0.01 * scene.kernel.h * scene.kernel.h, 0.9627}, std::pair{0.0, 0.9739}}) {
        parameters.laminarEta2 = eta2;
        accelerations<2, false, true>(scene.particles, scene.neighbours, parameters, RealVector<2>::Zero());
        std::size_t checked = 0;
        for (std::size_t i = 0; i < scene.particles.size(); ++i) {
            if (scene.particles.position[i].cwiseAbs().maxCoeff() > 0.5) continue;
            EXPECT_NEAR(scene.particles.acceleration[i].x() / nu, expected, 0.001) << i;
            EXPECT_NEAR(scene.particles.acceleration[i].y(), 0.0, 1e-12);
            ++checked;
        }
        EXPECT_GT(checked, 50u);
    }
    // Without the laminar term (and at rest in pressure) nothing accelerates.
    accelerations<2, false, false>(scene.particles, scene.neighbours, parameters, RealVector<2>::Zero());
    for (std::size_t i = 0; i < scene.particles.size(); ++i)
        EXPECT_EQ(scene.particles.acceleration[i], RealVector<2>::Zero());
}

TEST(WallVelocity, NoSlipFreeSlipAndNavierSlipOfALinearProfile) {
    // A wall particle at distance d below the face (s = -d), fluid centroid at s = +d along
    // the normal (0, 1); fluid velocity u~ = (3, 0.5), the wall prescribed at (1, 0).
    const RealVector<2> prescribed(1, 0), extrapolated(3, 0.5), towardsFluid(0, 0.4);
    const double d = 0.2;
    const auto velocity = [&](WallSlip slip, double b) {
        return viscousWallVelocity<2>(prescribed, extrapolated, towardsFluid, {slip, Real(b)});
    };
    // noSlip: Adami's 2 u_p - u~ in both components.
    EXPECT_TRUE(velocity(WallSlip::noSlip, 0).isApprox(RealVector<2>(-1, -0.5)));
    // freeSlip: the tangential component of u~ (no shear), the normal one of noSlip.
    EXPECT_TRUE(velocity(WallSlip::freeSlip, 0).isApprox(RealVector<2>(3, -0.5)));
    // Navier slip: the line through (-d, u_w) and (d, u~) meets u(0) - u_p = b du/ds.
    for (double b : {0.0, 0.05, 0.2, 1.0}) {
        const RealVector<2> uw = velocity(WallSlip::navierSlip, b);
        const double u0 = 0.5 * (uw.x() + extrapolated.x());
        const double slope = (extrapolated.x() - uw.x()) / (2 * d);
        // Round-off of velocities of order 1: 8 ulps in float, the literal in double.
        EXPECT_NEAR(u0 - prescribed.x(), b * slope, test::roundOffFloor(1e-12, 8)) << "b = " << b;
        EXPECT_NEAR(uw.y(), -0.5, test::roundOffFloor(1e-12, 8)) << "the normal component is noSlip's";
    }
    EXPECT_TRUE(velocity(WallSlip::navierSlip, 0).isApprox(velocity(WallSlip::noSlip, 0)));
    EXPECT_NEAR(velocity(WallSlip::navierSlip, 1e12).x(), 3.0, 1e-9) << "b -> infinity is freeSlip";
}

TEST(BoundaryProperties, TableAndOscillatingMotionsIntegrateExactly) {
    Domain domain;
    domain.groups = {{"water", 0, GroupKind::Fluid}, {"belt", 1, GroupKind::Wall}, {"piston", 2, GroupKind::Wall}};
    const Dictionary dict = Dictionary::parse(
        "belt { motion { type table; times (0 1 3); U ((0 0 0) (2 0 0) (2 -4 0)); } }"
        "piston { motion { type oscillating; amplitude (0 1e-3 0); frequency 5; } }",
        "constant/boundaryProperties");
    const BoundaryProperties properties = readBoundaryProperties(dict, domain);
    const WallMotion& belt = properties.motions[1];
    EXPECT_TRUE(belt.velocityAt(0.5).isApprox(Eigen::Vector3d(1, 0, 0)));
    EXPECT_TRUE(belt.velocityAt(2.0).isApprox(Eigen::Vector3d(2, -2, 0)));
    EXPECT_EQ(belt.velocityAt(-1.0), Eigen::Vector3d(0, 0, 0)) << "the first value before the table";
    EXPECT_EQ(belt.velocityAt(9.0), Eigen::Vector3d(2, -4, 0)) << "the last value after it";
    EXPECT_TRUE(belt.accelerationAt(0.5).isApprox(Eigen::Vector3d(2, 0, 0)));
    EXPECT_TRUE(belt.accelerationAt(2.0).isApprox(Eigen::Vector3d(0, -2, 0)));
    // The integral of the piecewise linear velocity, across a breakpoint: from 0.5 to 2,
    // x: int_0.5^1 2t dt + 2 * 1 = 0.75 + 2; y: int_1^2 -2 (t - 1) dt = -1.
    EXPECT_TRUE(belt.displacement(0.5, 2.0).isApprox(Eigen::Vector3d(2.75, -1, 0)));
    // Many small steps add up to the whole (positions follow the motion without drift).
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int k = 0; k < 400; ++k) sum += belt.displacement(k * 0.01, (k + 1) * 0.01);
    EXPECT_TRUE(sum.isApprox(belt.displacement(0.0, 4.0), 1e-12));
    const WallMotion& piston = properties.motions[2];
    const double omega = 2 * 3.141592653589793 * 5;
    EXPECT_NEAR(piston.velocityAt(0.0).y(), omega * 1e-3, 1e-15);
    EXPECT_NEAR(piston.displacement(0.0, 0.05).y(), 1e-3, 1e-15) << "a quarter period: the full amplitude";
    EXPECT_NEAR(piston.accelerationAt(0.05).y(), -omega * omega * 1e-3, 1e-12);

    // surfaceVelocity (a lid): the fluid sees U, the particles stay.
    const Dictionary lid = Dictionary::parse("belt { motion { type surfaceVelocity; U (1 0 0); } }",
                                             "constant/boundaryProperties");
    const BoundaryProperties lidProperties = readBoundaryProperties(lid, domain);
    const WallMotion& surface = lidProperties.motions[1];
    EXPECT_EQ(surface.velocityAt(5.0), Eigen::Vector3d(1, 0, 0));
    EXPECT_EQ(surface.displacement(0.0, 5.0), Eigen::Vector3d::Zero());
    EXPECT_TRUE(surface.moves());

    const Dictionary unordered = Dictionary::parse("belt { motion { type table; times (0 2 1); U ((0 0 0) (1 0 0) (2 0 0)); } }",
                                                   "constant/boundaryProperties");
    EXPECT_THROW(readBoundaryProperties(unordered, domain), FatalError);
    const Dictionary mismatched = Dictionary::parse("belt { motion { type table; times (0 1); U ((0 0 0)); } }",
                                                    "constant/boundaryProperties");
    EXPECT_THROW(readBoundaryProperties(mismatched, domain), FatalError);
}

TEST(BoundaryProperties, UnknownGroupIsAnErrorNamingTheWallGroups) {
    Domain domain;
    domain.groups = {{"water", 0, GroupKind::Fluid}, {"bottom", 1, GroupKind::Wall}, {"top", 2, GroupKind::Wall}};
    const Dictionary good = Dictionary::parse(
        "top { motion { type constantVelocity; U (2 0 0); } } bottom { condition navierSlip; slipLength 1e-4; }",
        "constant/boundaryProperties");
    const BoundaryProperties properties = readBoundaryProperties(good, domain);
    EXPECT_EQ(properties.motions[2].type, WallMotionType::constantVelocity);
    EXPECT_EQ(properties.motions[2].velocityAt(3.0), Eigen::Vector3d(2, 0, 0));
    EXPECT_EQ(properties.motions[2].displacement(1.0, 1.5), Eigen::Vector3d(1, 0, 0));
    EXPECT_EQ(properties.conditions[1].slip, WallSlip::navierSlip);
    EXPECT_EQ(properties.conditions[1].slipLength, Real(1e-4));  // the dictionary's value as particle data
    EXPECT_TRUE(properties.anyMotion());

    const Dictionary bad = Dictionary::parse("lid { motion { type constantVelocity; U (1 0 0); } }",
                                             "constant/boundaryProperties");
    try {
        readBoundaryProperties(bad, domain);
        FAIL() << "an unknown group must be an error";
    } catch (const FatalError& error) {
        const std::string report = error.report();
        EXPECT_NE(report.find("lid"), std::string::npos) << report;
        EXPECT_NE(report.find("bottom"), std::string::npos) << report;
        EXPECT_NE(report.find("top"), std::string::npos) << report;
        EXPECT_EQ(report.find("water"), std::string::npos) << "a fluid group is not a valid choice: " << report;
    }
    const Dictionary fluid = Dictionary::parse("water { condition freeSlip; }", "constant/boundaryProperties");
    EXPECT_THROW(readBoundaryProperties(fluid, domain), FatalError);
    const Dictionary slipWithoutLength = Dictionary::parse("bottom { condition navierSlip; }", "constant/boundaryProperties");
    EXPECT_THROW(readBoundaryProperties(slipWithoutLength, domain), FatalError);
}

// type rotation: the rigid motion about an axis (sph/BoundaryProperties.hpp).
TEST(BoundaryProperties, RotationTurnsRigidlyWithOmegaCrossR) {
    Domain domain;
    domain.dimensions = 3;
    domain.groups = {{"water", 0, GroupKind::Fluid}, {"rotor", 1, GroupKind::Wall}, {"spinner", 2, GroupKind::Wall}};
    const Dictionary dict = Dictionary::parse(
        "rotor { motion { type rotation; origin (1 2 0); axis (0 0 2); omega 3; } }"
        "spinner { motion { type rotation; origin (0 0 0); axis (1 0 0); times (0 1 2); omega (0 2 2); } }",
        "constant/boundaryProperties");
    const BoundaryProperties properties = readBoundaryProperties(dict, domain);
    const WallMotion& rotor = properties.motions[1];
    EXPECT_EQ(rotor.type, WallMotionType::rotation);
    EXPECT_EQ(rotor.axis, Eigen::Vector3d(0, 0, 1)) << "the axis is normalised";
    const double pi = 3.141592653589793;
    // A quarter turn (omega t = pi/2) takes the point 1 m along +x from the axis to +y.
    const Eigen::Vector3d x0(2, 2, 0.5);
    const Eigen::Vector3d quarter = rotor.positionAfter(x0, 0.0, pi / 6);
    EXPECT_NEAR((quarter - Eigen::Vector3d(1, 3, 0.5)).norm(), 0.0, 1e-15);
    // Many small steps: the same place, the distance from the axis kept.
    Eigen::Vector3d x = x0;
    for (int k = 0; k < 1000; ++k) x = rotor.positionAfter(x, k * pi / 6000, (k + 1) * pi / 6000);
    EXPECT_NEAR((x - Eigen::Vector3d(1, 3, 0.5)).norm(), 0.0, 1e-13);
    // u = omega x r, a = omega x (omega x r): 3 m/s along +y at x0, 9 m/s^2 towards the axis.
    EXPECT_NEAR((rotor.velocityAt(7.0, x0) - Eigen::Vector3d(0, 3, 0)).norm(), 0.0, 1e-15);
    EXPECT_NEAR((rotor.velocityAt(0.0, quarter) - Eigen::Vector3d(-3, 0, 0)).norm(), 0.0, 1e-14);
    EXPECT_NEAR((rotor.accelerationAt(7.0, x0) - Eigen::Vector3d(-9, 0, 0)).norm(), 0.0, 1e-14);
    EXPECT_EQ(rotor.velocityAt(1.0, Eigen::Vector3d(1, 2, 5)), Eigen::Vector3d::Zero()) << "on the axis";
    EXPECT_EQ(rotor.displacement(0.0, 1.0), Eigen::Vector3d::Zero()) << "no translation";

    // omega from a table (0 to 2 rad/s over 1 s, then 2): theta(0..1.5) = 1 + 1 = 2 rad;
    // at t = 0.5 omega = 1 and domega/dt = 2: a = -omega^2 r + 2 axis x r.
    const WallMotion& spinner = properties.motions[2];
    EXPECT_NEAR(spinner.angleBetween(0.0, 1.5), 2.0, 1e-15);
    EXPECT_NEAR(spinner.angleBetween(1.5, 0.0), -2.0, 1e-15);
    const Eigen::Vector3d y(0, 1, 0);
    EXPECT_NEAR((spinner.positionAfter(y, 0.0, 1.5) - Eigen::Vector3d(0, std::cos(2.0), std::sin(2.0))).norm(), 0.0, 1e-15);
    EXPECT_NEAR((spinner.velocityAt(0.5, y) - Eigen::Vector3d(0, 0, 1)).norm(), 0.0, 1e-15);
    EXPECT_NEAR((spinner.accelerationAt(0.5, y) - Eigen::Vector3d(0, -1, 2)).norm(), 0.0, 1e-15);
    EXPECT_NEAR((spinner.accelerationAt(1.5, y) - Eigen::Vector3d(0, -4, 0)).norm(), 0.0, 1e-15) << "constant omega";
}

// The no-slip velocity of a rotating wall is taken at the wall face (GeneralizedWall.hpp):
// the rigid velocity u + Omega x offset, here a rotor turning at 2 rad/s about z.
TEST(WallVelocity, RigidVelocityAtTheFaceOfARotatingWall) {
    const RealVector<3> omega(0, 0, 2);
    // A wall particle at (0.9, 0) of a rotor about the origin moves at (0, 1.8); the point
    // 0.05 further out, (0.95, 0), at (0, 1.9); one 0.05 along y, (0.9, 0.05), at (-0.1, 1.8).
    const RealVector<2> u(0, 1.8);
    EXPECT_NEAR((rigidVelocityAt<2>(u, omega, RealVector<2>(0.05, 0)) - RealVector<2>(0, 1.9)).norm(), 0.0, 1e-15);
    EXPECT_NEAR((rigidVelocityAt<2>(u, omega, RealVector<2>(0, 0.05)) - RealVector<2>(-0.1, 1.8)).norm(), 0.0, 1e-15);
    EXPECT_EQ(rigidVelocityAt<2>(u, RealVector<3>::Zero(), RealVector<2>(0.05, 0)), u) << "a translating wall";
    // 3D, Omega along x: the point 0.1 along y moves at 0.1 * 3 along z.
    const RealVector<3> v = rigidVelocityAt<3>(RealVector<3>::Zero(), RealVector<3>(3, 0, 0), RealVector<3>(0, 0.1, 0));
    EXPECT_NEAR((v - RealVector<3>(0, 0, 0.3)).norm(), 0.0, 1e-15);
}

TEST(BoundaryProperties, RotationInputErrorsNameTheKeyword) {
    Domain domain;  // 2D
    domain.groups = {{"water", 0, GroupKind::Fluid}, {"rotor", 1, GroupKind::Wall}};
    const auto errorOf = [&](const std::string& motion) {
        try {
            readBoundaryProperties(Dictionary::parse("rotor { motion { " + motion + " } }", "constant/boundaryProperties"),
                                   domain);
        } catch (const FatalError& error) {
            return error.report();
        }
        return std::string("no error");
    };
    const std::string zeroAxis = errorOf("type rotation; origin (0 0 0); axis (0 0 0); omega 1;");
    EXPECT_NE(zeroAxis.find("axis"), std::string::npos) << zeroAxis;
    EXPECT_NE(zeroAxis.find("must not be zero"), std::string::npos) << zeroAxis;
    const std::string tilted = errorOf("type rotation; origin (0 0 0); axis (1 0 0); omega 1;");
    EXPECT_NE(tilted.find("2D"), std::string::npos) << tilted;
    const std::string unknown = errorOf("type rotation; origin (0 0 0); omega 1; omgea 2;");
    EXPECT_NE(unknown.find("omgea"), std::string::npos) << unknown;
    const std::string noOmega = errorOf("type rotation; origin (0 0 0);");
    EXPECT_NE(noOmega.find("omega"), std::string::npos) << noOmega;
    const std::string table = errorOf("type rotation; origin (0 0 0); times (0 1); omega (1);");
    EXPECT_NE(table.find("one omega per time"), std::string::npos) << table;
    const std::string badType = errorOf("type rotating; origin (0 0 0); omega 1;");
    EXPECT_NE(badType.find("rotation"), std::string::npos) << "the valid names are listed: " << badType;
    EXPECT_EQ(errorOf("type rotation; origin (0 0 0); omega 1;"), "no error") << "axis defaults to z";
}

}  // namespace
}  // namespace meniscus

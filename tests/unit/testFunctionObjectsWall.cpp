// contactAngle and wallForce against known answers: lattice caps of 60 and 120 degrees on
// a flat wall, and a 2D tank of water at rest whose floor carries its weight.

#include "post/ContactAngle.hpp"
#include "post/FunctionObjectList.hpp"
#include "post/WallForce.hpp"
#include "support/PostScene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace meniscus {
namespace {

using test::addLattice;
using test::PostCase;

constexpr double rho0 = 1000, g = 9.81;

struct CapScene {
    Snapshot snapshot;
    std::vector<std::size_t> drop, wall;
};

// The cap of a circle of radius R whose centre lies R cos(theta) below the wall's surface
// y = 0 (so it meets the wall at theta inside the liquid), on a wall 3 dx thick, its centre
// `offset` spacings along x from the lattice's symmetry.
CapScene cap(double thetaDegrees, double R, double dx, double offset = 0.3) {
    CapScene scene{test::emptySnapshot(2, dx), {}, {}};
    const double theta = thetaDegrees * std::numbers::pi / 180;
    const Eigen::Vector3d middle(offset * dx, -R * std::cos(theta), 0);
    addLattice(scene.snapshot, test::vec(-2 * R, 0, 0), test::vec(2 * R, 2 * R, 0),
               [&](const Eigen::Vector3d& x) { return (x - middle).norm() <= R; }, 0, true, rho0);
    addLattice(scene.snapshot, test::vec(-3 * R, -3 * dx, 0), test::vec(3 * R, 0, 0), [](const auto&) { return true; }, 1, false,
               rho0);
    for (std::size_t i = 0; i < scene.snapshot.size(); ++i)
        (scene.snapshot.isFluid[i] ? scene.drop : scene.wall).push_back(i);
    return scene;
}

ContactAngle::Result measureCap(double theta, double R, double dx) {
    const CapScene scene = cap(theta, R, dx);
    return ContactAngle::measure(scene.snapshot, scene.drop, scene.wall, KernelFunction("wendlandC2", 2, 1.3 * dx),
                                 ContactAngle::Settings{});
}

// Caps of radius 30 dx and 60 dx. The fit: within 1 degree at both (measured at most 0.35
// degrees from 60 to 150 degrees; a 30-degree cap is too shallow for a fit at 30 dx), its
// radius within 0.35 dx of R (measured 0.28 dx). The cap formula, whose base is the bottom
// layer's half width at dx/2 above the wall, errs by O(dx / R): within 2 degrees at 30 dx
// and 1 degree at 60 dx (measured 1.34 and 0.70 at 120 degrees), smaller at 60 dx.
TEST(ContactAngle, GeneratedCapsOf60And120Degrees) {
    for (const double theta : {60.0, 120.0}) {
        double previousCapError = 1e300;
        for (const double cells : {30.0, 60.0}) {
            const double dx = 1e-4, R = cells * dx;
            const auto result = measureCap(theta, R, dx);
            EXPECT_NEAR(result.thetaFit, theta, 1.0) << "R = " << cells << " dx";
            EXPECT_NEAR(result.thetaCap, theta, cells == 30 ? 2.0 : 1.0) << "R = " << cells << " dx";
            EXPECT_NEAR(result.radius, R, 0.35 * dx) << "R = " << cells << " dx";
            EXPECT_NEAR(result.wallSurface, 0, 1e-15);
            EXPECT_NEAR(result.height, R * (1 - std::cos(theta * std::numbers::pi / 180)), dx);
            EXPECT_GT(result.fitCount, static_cast<std::size_t>(cells)) << "the arc above two layers, about R theta / dx";
            const double capError = std::abs(result.thetaCap - theta);
            EXPECT_LT(capError, previousCapError) << "R = " << cells << " dx";
            previousCapError = capError;
        }
    }
}

// 3D: a spherical cap of radius 16 dx on a plate normal to z, fitted by a sphere. Measured:
// fit 60.20 and 120.01 degrees, cap formula 59.32 and 117.28, radius +0.12 and +0.08 dx.
// Tolerances: those of the 2D caps at 30 dx doubled for the coarser drop.
TEST(ContactAngle, SphericalCapIn3D) {
    const double dx = 1e-4, R = 16 * dx;
    for (const double thetaDegrees : {60.0, 120.0}) {
        Snapshot snapshot = test::emptySnapshot(3, dx);
        const double theta = thetaDegrees * std::numbers::pi / 180;
        const Eigen::Vector3d middle(0.3 * dx, -0.2 * dx, -R * std::cos(theta));
        addLattice(snapshot, test::vec(-R, -R, 0), test::vec(R, R, 2 * R),
                   [&](const Eigen::Vector3d& x) { return (x - middle).norm() <= R; }, 0, true, rho0);
        addLattice(snapshot, test::vec(-1.5 * R, -1.5 * R, -3 * dx), test::vec(1.5 * R, 1.5 * R, 0),
                   [](const auto&) { return true; }, 1, false, rho0);
        std::vector<std::size_t> drop, wall;
        for (std::size_t i = 0; i < snapshot.size(); ++i) (snapshot.isFluid[i] ? drop : wall).push_back(i);
        ContactAngle::Settings settings;
        settings.normal = Eigen::Vector3d(0, 0, 1);
        const auto result = ContactAngle::measure(snapshot, drop, wall, KernelFunction("wendlandC2", 3, 1.3 * dx), settings);
        std::cout << "3D cap " << thetaDegrees << ": fit " << result.thetaFit << ", cap " << result.thetaCap
                  << ", radius " << result.radius / dx << " dx, " << result.fitCount << " points\n";
        EXPECT_NEAR(result.thetaFit, thetaDegrees, 2.0);
        EXPECT_NEAR(result.thetaCap, thetaDegrees, 4.0);
        EXPECT_NEAR(result.radius, R, 0.7 * dx);
        EXPECT_NEAR(result.wallSurface, 0, 1e-15);
    }
}

// The sessile drops' caps (the area of a half disc of R0, as tutorials/wetting/sessileDrop2D)
// at R0/dx 10, 15, 20 and 30, cut from the lattice at eight offsets across it, in a case at
// hOverDx 2.0: the function object finds the surface at h = 1.3 dx, where the kernel sum's
// threshold flags the outer layer. Measured, the mean fit's error: 60 degrees +0.29, +0.06,
// -0.04, -0.06; 120: +1.26, +0.46, +0.27, -0.13; 150: -0.86, -0.15, -0.19, -0.18. With the
// case's h = 2.0 dx the kernel sum flagged part of the second layer too and the fit read
// high by a bias falling with resolution (150: +3.10, +2.17, +1.43, +0.98; 60: +2.30, +1.06,
// +0.61, +0.31), which made the drops' errors look as if they grew with resolution
// (doc/validation.md, "Sessile drops: the receding angles' drift (session 12)").
// Tolerances: 1.5 degrees at R0/dx 10, 0.6 from 15 on.
TEST(ContactAngle, SessileCapsInACaseAtHOverDx2) {
    const double dx = 1e-4;
    PostCase postCase(2, dx, {{"drop", 0, GroupKind::Fluid}, {"plate", 1, GroupKind::Wall}},
                      "kernel wendlandC2;\nhOverDx 2.0;\n");
    const Dictionary functions = test::functionDict("angle { type contactAngle; walls (plate); }");
    FunctionObjectList list(&functions, postCase.context);
    const KernelFunction surfaceKernel("wendlandC2", 2, surfaceThresholdsHOverDx * dx);
    int written = 0;
    for (const double thetaDegrees : {60.0, 120.0, 150.0}) {
        for (const double cells : {10.0, 15.0, 20.0, 30.0}) {
            const double t = thetaDegrees * std::numbers::pi / 180, R0 = cells * dx;
            const double R = R0 * std::sqrt(0.5 * std::numbers::pi / (t - std::sin(t) * std::cos(t)));
            double sum = 0, last = 0;
            const int offsets = 8;
            for (int k = 0; k < offsets; ++k) {
                CapScene scene = cap(thetaDegrees, R, dx, (k + 0.5) / offsets);
                scene.snapshot.time = ++written;
                list.executeAll(scene.snapshot);
                last = ContactAngle::measure(scene.snapshot, scene.drop, scene.wall, surfaceKernel,
                                             ContactAngle::Settings{}).thetaFit;
                sum += last;
            }
            const auto table = test::readDat(postCase.dir() / "postProcessing/angle/0/angle.dat");
            // The .dat holds 10 significant digits: 1e-6 degree.
            EXPECT_NEAR(table.at(table.rows.size() - 1, "thetaFit"), last, 1e-6)
                << "the function object finds the surface at h = 1.3 dx";
            const double error = sum / offsets - thetaDegrees;
            std::cout << "cap " << thetaDegrees << " at R0/dx " << cells << ": mean fit error " << error << "\n";
            EXPECT_LT(std::abs(error), cells == 10 ? 1.5 : 0.6) << thetaDegrees << " at R0/dx " << cells;
        }
    }
}

// A drop held above the wall touches nothing: no cap (nan), and the fit's centre lies more
// than a radius above the wall, which reads as 180 degrees.
TEST(ContactAngle, ADetachedDropHasNoCap) {
    const double dx = 1e-4, R = 30 * dx;
    CapScene scene = cap(90, R, dx);
    for (const std::size_t i : scene.drop) scene.snapshot.position[i].y() += 2 * R;
    const auto result = ContactAngle::measure(scene.snapshot, scene.drop, scene.wall,
                                              KernelFunction("wendlandC2", 2, 1.3 * dx), ContactAngle::Settings{});
    EXPECT_TRUE(std::isnan(result.thetaCap));
    EXPECT_TRUE(std::isnan(result.baseRadius));
    EXPECT_NEAR(result.thetaFit, 180, 1e-9);
}

TEST(ContactAngle, FunctionObjectOnAWallGroup) {
    const double dx = 1e-4;
    PostCase postCase(2, dx, {{"drop", 0, GroupKind::Fluid}, {"plate", 1, GroupKind::Wall}});
    const Dictionary functions = test::functionDict("angle { type contactAngle; walls (plate); }");
    FunctionObjectList list(&functions, postCase.context);
    list.executeAll(cap(60, 30 * dx, dx).snapshot);
    const auto table = test::readDat(postCase.dir() / "postProcessing/angle/0/angle.dat");
    EXPECT_EQ(table.columns,
              (std::vector<std::string>{"time", "thetaFit", "thetaCap", "radius", "baseRadius", "height"}));
    EXPECT_NEAR(table.at(0, "thetaFit"), 60, 2);
    EXPECT_NEAR(table.at(0, "baseRadius"), 30 * dx * std::sin(std::numbers::pi / 3), dx);

    const Dictionary noWall = test::functionDict("angle { type contactAngle; walls (drop); }");
    EXPECT_THROW(FunctionObjectList(&noWall, postCase.context), FatalError);
}

struct Tank {
    Snapshot snapshot;
    std::vector<std::size_t> fluid, floor, sides;
};

// Water [0, L] x [0, H] at the hydrostatic pressure in a tank of three layers: the floor
// (group 1) under the water and the side walls beside it (group 2, corners included),
// their pressure the hydrostatic line continued, as the generalized wall extrapolates it
// for a fluid at rest (Adami, Hu & Adams 2012, eq. 27), 0 above the water.
Tank tank(double dx) {
    constexpr double L = 0.2, H = 0.1;
    Tank tank{test::emptySnapshot(2, dx), {}, {}, {}};
    auto hydrostatic = [](const Eigen::Vector3d& x) { return std::max(0.0, rho0 * g * (H - x.y())); };
    const double t = 3 * dx;
    addLattice(tank.snapshot, test::vec(0, 0, 0), test::vec(L, H, 0), [](const auto&) { return true; }, 0, true, rho0, hydrostatic);
    addLattice(tank.snapshot, test::vec(0, -t, 0), test::vec(L, 0, 0), [](const auto&) { return true; }, 1, false, rho0, hydrostatic);
    addLattice(tank.snapshot, test::vec(-t, -t, 0), test::vec(L + t, 1.5 * H, 0),
               [&](const Eigen::Vector3d& x) { return x.x() < 0 || x.x() > L; }, 2, false, rho0, hydrostatic);
    for (std::size_t i = 0; i < tank.snapshot.size(); ++i) {
        const int group = tank.snapshot.group[i];
        (group == 0 ? tank.fluid : group == 1 ? tank.floor : tank.sides).push_back(i);
    }
    return tank;
}

// On a lattice that has not relaxed, the SPH pair sum against a wall is the continuum's
// p L (exact for a linear pressure, integrating the kernel's gradient over the two half
// planes) times the lattice's quadrature of that double integral: measured 0.974 at
// h = 1.3 dx (Wendland C2), for a constant and a hydrostatic pressure alike and at every
// spacing (it depends on h/dx only). So: the whole tank carries the weight rho0 g H L
// within 3%, the floor within 5% (the corners under the side walls take the rest), each
// side wall the thrust rho0 g H^2 / 2 within 4%, with the same ratios at dx and dx/2; the
// horizontal forces cancel by symmetry. In a relaxed state Newton's third law makes the
// walls carry the weight exactly: testFunctionObjectsInRun checks that on a solver run.
TEST(WallForce, HydrostaticTankCarriesTheWeight) {
    constexpr double L = 0.2, H = 0.1;
    const double weight = rho0 * g * H * L, thrust = 0.5 * rho0 * g * H * H;
    std::vector<double> tankRatios;
    for (const double dx : {0.01, 0.005}) {
        const Tank t = tank(dx);
        const KernelFunction kernel("wendlandC2", 2, 1.3 * dx);
        const Eigen::Vector3d floor = WallForce::measure(t.snapshot, t.fluid, t.floor, kernel);
        const Eigen::Vector3d sides = WallForce::measure(t.snapshot, t.fluid, t.sides, kernel);
        EXPECT_NEAR(-floor.y(), weight, 0.05 * weight) << "dx " << dx;
        EXPECT_NEAR(floor.x(), 0, 1e-9 * weight);
        std::vector<std::size_t> left;
        for (const std::size_t j : t.sides)
            if (t.snapshot.position[j].x() < 0) left.push_back(j);
        const Eigen::Vector3d leftForce = WallForce::measure(t.snapshot, t.fluid, left, kernel);
        EXPECT_NEAR(-leftForce.x(), thrust, 0.04 * thrust) << "dx " << dx << ": pushed outwards, along -x";
        EXPECT_NEAR(sides.x(), 0, 1e-9 * weight);
        EXPECT_NEAR(-(floor + sides).y(), weight, 0.03 * weight) << "dx " << dx;
        tankRatios.push_back(-(floor + sides).y() / weight);
    }
    EXPECT_NEAR(tankRatios[0], tankRatios[1], 0.002) << "the quadrature ratio depends on h/dx only";
}

TEST(WallForce, FunctionObjectColumnsAndWallsOnly) {
    const double dx = 0.01;
    PostCase postCase(2, dx, {{"water", 0, GroupKind::Fluid}, {"floor", 1, GroupKind::Wall},
                              {"sides", 2, GroupKind::Wall}});
    const Dictionary functions = test::functionDict("floor { type wallForce; walls (floor); }");
    FunctionObjectList list(&functions, postCase.context);
    list.executeAll(tank(dx).snapshot);
    const auto table = test::readDat(postCase.dir() / "postProcessing/floor/0/floor.dat");
    EXPECT_EQ(table.columns, (std::vector<std::string>{"time", "F_x", "F_y"}));
    EXPECT_NEAR(-table.at(0, "F_y"), rho0 * g * 0.1 * 0.2, 0.05 * rho0 * g * 0.1 * 0.2);
    EXPECT_NEAR(table.at(0, "F_x"), 0, 1e-9);

    const Dictionary fluidAsWall = test::functionDict("f { type wallForce; walls (water); }");
    EXPECT_THROW(FunctionObjectList(&fluidAsWall, postCase.context), FatalError);
}

}  // namespace
}  // namespace meniscus

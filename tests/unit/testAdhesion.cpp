// Wetting (sph/Adhesion.hpp, AdhesionCalibration.hpp, AdhesionSettings.hpp): the adhesion
// kernel's flat-wall integral k_A in closed form against quadrature, the work of adhesion of
// a lattice half-space on a lattice wall against the continuum relation behind Young-Dupre,
// the Young-Dupre conversion and its inverse, the adhesion force (towards the wall, a force
// proportional to m_i, per group), the calibration table, the settings' errors, and the
// colour-gradient surface of contactAngle (for akinci drops, whose packed surface the kernel
// sum misses).

#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "post/ContactAngle.hpp"
#include "post/FreeSurface.hpp"
#include "sph/Adhesion.hpp"
#include "sph/AdhesionCalibration.hpp"
#include "sph/AdhesionSettings.hpp"
#include "sph/SurfaceTension.hpp"
#include "support/ParticleScene.hpp"
#include "support/RoundOff.hpp"
#include "support/WettingInput.hpp"
#include "support/PostScene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

namespace meniscus {
namespace {

using Vector = RealVector<2>;
constexpr double pi = std::numbers::pi;

TEST(AdhesionKernel, FlatWallIntegralInClosedFormMatchesQuadrature) {
    // k_A = sigma-like integral / (beta rho0^2 h_c^2): flatSurfaceTension evaluates the
    // Kirkwood-Buff integral of any pair force by Simpson's rule.
    for (const double hc : {0.01, 1.0, 3.0}) {
        const AkinciAdhesionKernel<3> a3(hc);
        const AkinciAdhesionKernel<2> a2(hc);
        const double rho0 = 1000, beta = 2.0, scale = beta * rho0 * rho0 * hc * hc;
        const double k3 =
            flatSurfaceTension<3>([&](double r) { return beta * a3.value(r); }, rho0, hc) / scale;
        const double k2 =
            flatSurfaceTension<2>([&](double r) { return beta * a2.value(r); }, rho0, hc) / scale;
        // Simpson converges slowly at the root's edges (the integrand ~ (r - h_c/2)^(1/4)).
        EXPECT_NEAR(k3, akinciAdhesionContinuumFactor(3), 2e-4 * k3) << "h_c " << hc;
        EXPECT_NEAR(k2, akinciAdhesionContinuumFactor(2), 2e-4 * k2) << "h_c " << hc;
    }
    EXPECT_NEAR(akinciAdhesionContinuumFactor(3), 3.2048004e-4, 1e-10);
    EXPECT_NEAR(akinciAdhesionContinuumFactor(2), 5.1559554e-4, 1e-10);
}

// Phi(r) = int_r^h_c A(s) ds: the adhesion's pair potential per beta m_i Psi_k (U = -beta m Psi
// Phi).
double adhesionPotential(const AkinciAdhesionKernel<2>& A, double r) {
    const double lower = std::max(r, 0.5 * A.supportRadius), upper = A.supportRadius;
    if (lower >= upper) return 0.0;
    const int intervals = 2000;
    const double step = (upper - lower) / intervals;
    double sum = 0;
    for (int k = 0; k <= intervals; ++k)
        sum += (k == 0 || k == intervals ? 1.0 : (k % 2 ? 4.0 : 2.0)) * A.value(lower + k * step);
    return sum * step / 3.0;
}

// The work to part a 2D lattice liquid (spacing dx, mass rho0 dx^2) from a lattice wall
// (Psi = rho0 dx^2) per unit length: the sum of the pair potentials of one column of liquid
// with every wall particle, over dx.
double latticeWorkOfAdhesion(double hc, double dx, double beta, double rho0) {
    const AkinciAdhesionKernel<2> A(hc);
    const int layers = static_cast<int>(std::ceil(hc / dx)) + 1;
    const double m = rho0 * dx * dx, psi = rho0 * dx * dx;
    double energy = 0;
    for (int j = 0; j < layers; ++j)      // the liquid column at x = 0
        for (int l = 0; l < layers; ++l)  // the wall's rows below y = 0
            for (int i = -layers; i <= layers; ++i) {
                const double r = std::hypot(i * dx, (j + 0.5) * dx + (l + 0.5) * dx);
                energy += beta * m * psi * adhesionPotential(A, r);
            }
    return energy / dx;
}

TEST(AdhesionKernel, LatticeWorkOfAdhesionConvergesToTheContinuumRelation) {
    // Young-Dupre's W_a = 2 k_A beta rho0^2 h_c^2 (AdhesionCalibration.hpp) is the continuum
    // limit of the lattice sum: within 1% at h_c = 20 dx, and the lattice error falls with dx.
    const double hc = 1.0, beta = 1.5, rho0 = 1000;
    const double continuum = 2 * akinciAdhesionContinuumFactor(2) * beta * rho0 * rho0 * hc * hc;
    const double fine = latticeWorkOfAdhesion(hc, hc / 20, beta, rho0);
    const double coarse = latticeWorkOfAdhesion(hc, hc / 5, beta, rho0);
    EXPECT_NEAR(fine, continuum, 0.01 * continuum);
    EXPECT_LT(std::abs(fine - continuum), std::abs(coarse - continuum));
    // At the solver's h_c = 2.6 dx (wendlandC2, hOverDx 1.3) the lattice sum is what the
    // sessile-drop correction absorbs with the curvature term: reported, not judged.
    const double solver = latticeWorkOfAdhesion(hc, hc / 2.6, beta, rho0);
    std::cout << "lattice W_a / continuum: h_c = 2.6 dx " << solver / continuum << ", 5 dx "
              << coarse / continuum << ", 20 dx " << fine / continuum << "\n";
}

TEST(YoungDupre, BetaFromTheContactAngleAndBack) {
    const double sigma = 0.0728, rho0 = 1000, hc = 1.3e-4;
    for (const int dims : {2, 3}) {
        const double kA = akinciAdhesionContinuumFactor(dims);
        // 90 degrees: W_a = sigma; 180: no adhesion; 0: W_a = 2 sigma, the cohesion's work.
        EXPECT_NEAR(youngDupreBeta(90, sigma, rho0, hc, dims),
                    sigma / (2 * kA * rho0 * rho0 * hc * hc), 1e-9);
        EXPECT_NEAR(youngDupreBeta(180, sigma, rho0, hc, dims), 0, 1e-12);
        EXPECT_NEAR(youngDupreBeta(0, sigma, rho0, hc, dims),
                    2 * youngDupreBeta(90, sigma, rho0, hc, dims), 1e-9);
        EXPECT_NEAR(youngDupreBeta(60, sigma, rho0, hc, dims),
                    1.5 * youngDupreBeta(90, sigma, rho0, hc, dims), 1e-9);
        for (const double theta : {10.0, 30.0, 60.0, 90.0, 120.0, 150.0, 170.0})
            EXPECT_NEAR(youngDupreContactAngle(youngDupreBeta(theta, sigma, rho0, hc, dims), sigma,
                                               rho0, hc, dims),
                        theta, 1e-9);
        // Adhesion stronger than the cohesion's work cannot be expressed: complete wetting.
        EXPECT_DOUBLE_EQ(youngDupreContactAngle(3 * youngDupreBeta(90, sigma, rho0, hc, dims),
                                                sigma, rho0, hc, dims),
                         0);
    }
}

TEST(AkinciAdhesionForce, PullsTowardsTheWallAsAForcePerGroup) {
    // A wall of two groups side by side (group 1 on x < 0, group 2 on x > 0), three rows
    // deep, and fluid particles above it; beta only on group 1.
    const double dx = 0.01;
    test::ParticleScene2D scene(dx, 1000);
    for (int i = -20; i < 20; ++i)
        for (int l = 0; l < 3; ++l) {
            scene.add(Vector((i + 0.5) * dx, -(l + 0.5) * dx), false);
            scene.particles.group.back() = i < 0 ? 1 : 2;
        }
    const std::size_t onFirst = scene.particles.size();
    scene.add(Vector(-10.5 * dx, 0.5 * dx), true);  // above group 1
    const std::size_t onSecond = scene.particles.size();
    scene.add(Vector(10.5 * dx, 0.5 * dx), true);  // above group 2
    const std::size_t heavy = scene.particles.size();
    scene.add(Vector(-5.5 * dx, 0.5 * dx), true);
    scene.particles.mass.back() *= 3;  // the force scales with m_i (a = F / m)
    const std::size_t light = scene.particles.size();
    scene.add(Vector(-15.5 * dx, 0.5 * dx), true);
    scene.search();
    const double beta = 7.0, hc = scene.kernel.support();
    const AkinciAdhesion<2> adhesion({0.0, beta, 0.0}, hc);

    const Vector F = adhesion.forceOn(scene.particles, onFirst, scene.neighbours.of(onFirst));
    // By hand: -beta m_i sum_k m_k A(r) r^_ik over the wall particles in reach.
    Vector expected = Vector::Zero();
    const AkinciAdhesionKernel<2> A(hc);
    for (std::size_t k = 0; k < onFirst; ++k) {
        const Vector r = scene.particles.position[onFirst] - scene.particles.position[k];
        if (r.norm() > 0)
            expected -= Real(beta * scene.particles.mass[onFirst] * scene.particles.mass[k] *
                             A.value(r.norm()) / r.norm()) * r;
    }
    // Sums of the wall terms in another order: round-off, in float 8 ulps of the force
    // (measured 1.5 ulps for F.x, 1.1 for F - expected, 0.7 for the mass scaling).
    constexpr double sumTolerance = test::roundOffFloor(1e-12, 8);
    EXPECT_LT(F.y(), 0);                                     // towards the wall
    EXPECT_NEAR(F.x(), 0, sumTolerance * std::abs(F.y()));  // symmetric above the wall
    EXPECT_NEAR((F - expected).norm(), 0, sumTolerance * expected.norm());
    EXPECT_GT(expected.norm(), 0);
    EXPECT_EQ(adhesion.forceOn(scene.particles, onSecond, scene.neighbours.of(onSecond)).norm(),
              0);  // no beta
    const Vector Fheavy = adhesion.forceOn(scene.particles, heavy, scene.neighbours.of(heavy));
    const Vector Flight = adhesion.forceOn(scene.particles, light, scene.neighbours.of(light));
    EXPECT_NEAR(Fheavy.y(), 3 * Flight.y(), sumTolerance * std::abs(Fheavy.y()));
    // Fluid neighbours take no part: the fluid particles' mutual distances are within reach
    // of nothing here, and a particle far from the wall feels nothing.
    test::ParticleScene2D far(dx, 1000);
    far.add(Vector(0, -0.5 * dx), false);
    far.particles.group.back() = 1;
    far.add(Vector(0, -0.5 * dx + 1.01 * hc), true);
    far.add(Vector(0, -0.5 * dx + 0.49 * hc), true);  // inside h_c / 2: A = 0 (eq. 7)
    far.search();
    EXPECT_EQ(adhesion.forceOn(far.particles, 1, far.neighbours.of(1)).norm(), 0);
    EXPECT_EQ(adhesion.forceOn(far.particles, 2, far.neighbours.of(2)).norm(), 0);
}

TEST(AdhesionCalibration, InterpolatesTheMeasuredFactorsInTheAngle) {
    const Dictionary table = Dictionary::parse(
        "a { kernel wendlandC2; dimensions 2; hOverDx 1.3; contactAngle (30 60 90); factor (1.0 "
        "2.0 4.0); note \"x\"; }\n"
        "b { kernel wendlandC2; dimensions 3; hOverDx 1.3; contactAngle (90); factor (0.5); }\n",
        "akinciAdhesionCalibration");
    EXPECT_DOUBLE_EQ(findAdhesionCorrection(table, "wendlandC2", 2, 1.3, 60).factor, 2.0);
    EXPECT_DOUBLE_EQ(findAdhesionCorrection(table, "wendlandC2", 2, 1.3, 45).factor, 1.5);
    EXPECT_DOUBLE_EQ(findAdhesionCorrection(table, "wendlandC2", 2, 1.3, 75).factor, 3.0);
    const AdhesionCorrection above = findAdhesionCorrection(table, "wendlandC2", 2, 1.3, 120);
    EXPECT_DOUBLE_EQ(above.factor, 4.0);
    EXPECT_NE(above.note.find("outside the measured range"), std::string::npos) << above.note;
    EXPECT_DOUBLE_EQ(findAdhesionCorrection(table, "wendlandC2", 2, 1.3, 10).factor, 1.0);
    EXPECT_TRUE(findAdhesionCorrection(table, "wendlandC2", 2, 1.3, 60).measured);
    EXPECT_DOUBLE_EQ(findAdhesionCorrection(table, "wendlandC2", 3, 1.3, 150).factor, 0.5);
    const AdhesionCorrection missing = findAdhesionCorrection(table, "cubicSpline", 2, 1.3, 60);
    EXPECT_FALSE(missing.measured);
    EXPECT_DOUBLE_EQ(missing.factor, 1.0);
    const Dictionary bad = Dictionary::parse(
        "a { kernel wendlandC2; dimensions 2; hOverDx 1.3; contactAngle (30 60); factor (1.0); }\n",
        "table");
    EXPECT_THROW(findAdhesionCorrection(bad, "wendlandC2", 2, 1.3, 45), FatalError);
    // The shipped table reads.
    EXPECT_NO_THROW(readAdhesionCorrection("wendlandC2", 2, 1.3, 60));
    EXPECT_NO_THROW(readAdhesionCorrection("wendlandC2", 3, 1.3, 60));
}

using test::plateDomain;
using test::wettingError;

TEST(WettingSettings, ReadsTheGroupsAndRejectsWhatCannotBeMeant) {
    const Dictionary dict = Dictionary::parse(
        "surfaceTension { model akinci; sigma 0.07; }\nwetting { plate { contactAngle 60; } lid { "
        "beta 2; } }",
        "constant/surfaceProperties");
    const WettingSettings wetting =
        readWettingSettings(dict, plateDomain(), readSurfaceTensionSettings(dict));
    ASSERT_EQ(wetting.walls.size(), 2u);
    EXPECT_EQ(wetting.walls[0].group, "plate");
    EXPECT_EQ(wetting.walls[0].groupIndex, 1);
    EXPECT_DOUBLE_EQ(*wetting.walls[0].contactAngle, 60);
    EXPECT_DOUBLE_EQ(*wetting.walls[1].beta, 2);
    EXPECT_EQ(wetting.groupCount, 3u);
    EXPECT_FALSE(readWettingSettings(Dictionary::parse("", "s"), plateDomain(), {}).enabled());
    EXPECT_FALSE(readCaseWetting("/nonexistent/case", plateDomain()).enabled());

    // A group that does not exist, or is fluid: the valid wall groups, the file, the line.
    const std::string unknown =
        wettingError("wetting\n{\n    bottomWall { contactAngle 60; }\n}\n");
    EXPECT_NE(unknown.find("'bottomWall' is not a wall group"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("plate or lid"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("line: 4"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("constant/surfaceProperties"), std::string::npos) << unknown;
    EXPECT_NE(wettingError("wetting { plat { contactAngle 60; } }").find("did you mean 'plate'"),
              std::string::npos);
    EXPECT_NE(wettingError("wetting { water { contactAngle 60; } }").find("not a wall group"),
              std::string::npos);
    // Angles outside 0..180 degrees.
    const std::string wide = wettingError("wetting { plate { contactAngle 200; } }");
    EXPECT_NE(wide.find("between 0 and 180 degrees"), std::string::npos) << wide;
    EXPECT_NE(wide.find("keyword: contactAngle"), std::string::npos) << wide;
    EXPECT_NE(wettingError("wetting { plate { contactAngle -5; } }").find("between 0 and 180"),
              std::string::npos);
    EXPECT_EQ(wettingError("wetting { plate { contactAngle 180; } }"), "");
    // Both, neither, a negative beta, a misspelt keyword, a contact angle without akinci or csf.
    EXPECT_NE(wettingError("wetting { plate { contactAngle 60; beta 1; } }").find("not both"),
              std::string::npos);
    EXPECT_NE(wettingError("wetting { plate { } }").find("needs contactAngle"), std::string::npos);
    EXPECT_NE(wettingError("wetting { plate { beta -1; } }").find("must not be negative"),
              std::string::npos);
    EXPECT_NE(wettingError("wetting { plate { contactangle 60; } }").find("contactAngle"),
              std::string::npos);
    // With csf a contact angle is the wall condition (testWallContactAngle), with no model an error.
    EXPECT_EQ(wettingError("wetting { plate { contactAngle 60; } }", "csf"), "");
    EXPECT_NE(wettingError("wetting { plate { contactAngle 60; } }", "none").find("model akinci"),
              std::string::npos);
    EXPECT_EQ(wettingError("wetting { plate { beta 3; } }", "csf"), "");
    EXPECT_NE(wettingError("wetting { plate 60; }").find("must be a dictionary"),
              std::string::npos);
}

// A lattice cap of 120 degrees (radius 20 dx) on a wall; its outer ring packed to 0.65 dx
// along the surface as akinci's cohesion packs it (extra particles between the ring's).
TEST(ContactAngleSurface, ColourGradientFindsThePackedSurfaceOfACap) {
    const double dx = 1e-4, R = 20 * dx, theta = 120 * pi / 180;
    Snapshot snapshot = test::emptySnapshot(2, dx);
    const Eigen::Vector3d centre(0.3 * dx, -R * std::cos(theta), 0);
    test::addLattice(
        snapshot, test::vec(-2 * R, 0, 0), test::vec(2 * R, 2 * R, 0),
        [&](const Eigen::Vector3d& x) { return (x - centre).norm() <= R - dx; }, 0, true, 1000);
    // The packed surface ring at R - dx/2, spacing 0.65 dx, above the wall.
    const int ring = static_cast<int>(2 * pi * (R - 0.5 * dx) / (0.65 * dx));
    for (int k = 0; k < ring; ++k) {
        const double a = 2 * pi * k / ring;
        const Eigen::Vector3d x =
            centre + (R - 0.5 * dx) * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
        if (x.y() < 0.5 * dx) continue;
        snapshot.position.push_back(x);
        snapshot.velocity.push_back(Eigen::Vector3d::Zero());
        snapshot.density.push_back(1000);
        snapshot.pressure.push_back(0);
        snapshot.mass.push_back(1000 * dx * dx);
        snapshot.group.push_back(0);
        snapshot.isFluid.push_back(1);
    }
    std::vector<std::size_t> drop, wall;
    const std::size_t fluidCount = snapshot.size();
    test::addLattice(
        snapshot, test::vec(-3 * R, -3 * dx, 0), test::vec(3 * R, 0, 0),
        [](const auto&) { return true; }, 1, false, 1000);
    for (std::size_t i = 0; i < snapshot.size(); ++i) (i < fluidCount ? drop : wall).push_back(i);
    const KernelFunction kernel("wendlandC2", 2, 1.3 * dx);
    // Above the layers on the wall (excludeLayers), every flagged particle lies within 2 dx
    // of the circle, and most of the ring is flagged.
    const std::vector<std::size_t> surface = colourGradientSurfaceParticles(snapshot, kernel, drop);
    std::size_t ringFlagged = 0;
    for (const std::size_t i : surface) {
        if (snapshot.position[i].y() < 2 * dx)
            continue;  // the layer on the wall (fluid-only gradient)
        const double depth = R - (snapshot.position[i] - centre).norm();
        EXPECT_LT(depth, 2.0 * dx) << "particle at depth " << depth / dx << " dx";
        if (depth < dx && snapshot.position[i].y() > 3 * dx) ++ringFlagged;
    }
    EXPECT_GT(ringFlagged, static_cast<std::size_t>(0.5 * ring));
    ContactAngle::Settings settings;
    settings.colourGradient = true;
    const ContactAngle::Result result =
        ContactAngle::measure(snapshot, drop, wall, kernel, settings);
    EXPECT_NEAR(result.thetaFit, 120, 2.0);
}

}  // namespace
}  // namespace meniscus

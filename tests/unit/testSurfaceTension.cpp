// Surface tension (sph/SurfaceTension.hpp, SurfaceSettings.hpp, SurfaceCalibration.hpp,
// TimeStepLimit.hpp): the Akinci kernels' normalisations in 2D and 3D and their continuum
// relations, the normals of a flat free surface, momentum conservation of the pair forces,
// zero net force on a disc, the direction of the curvature force, the CSF curvature of a
// disc, csf's corrected colour gradient, the settings' errors (csf's curvature options among
// them) and the calibration table.

#include "core/Dictionary.hpp"
#include "sph/KernelCorrection.hpp"
#include "sph/Kernels.hpp"
#include "sph/SurfaceCalibration.hpp"
#include "sph/SurfaceSettings.hpp"
#include "sph/SurfaceTension.hpp"
#include "sph/TimeStepLimit.hpp"
#include "support/ParticleScene.hpp"
#include "support/RoundOff.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

namespace meniscus {
namespace {

using Vector = RealVector<2>;
using Matrix = Eigen::Matrix<Real, 2, 2>;  // kernelGradientCorrections' L_i
constexpr double pi = std::numbers::pi;

// int_0^support r^power f(r) dr, Simpson over 4000 intervals (kinks at support/2 on a node).
template <class F>
double moment(F f, int power, double support) {
    const int intervals = 4000;
    const double step = support / intervals;
    double sum = 0;
    for (int k = 0; k <= intervals; ++k) {
        const double r = k * step;
        sum += (k == 0 || k == intervals ? 1.0 : (k % 2 ? 4.0 : 2.0)) * std::pow(r, power) * f(r);
    }
    return sum * step / 3.0;
}

TEST(AkinciKernels, CohesionIntegralsAndContinuumRelations) {
    const double hc = 0.37, rho0 = 1000;
    const AkinciCohesionKernel<3> c3(hc);
    const AkinciCohesionKernel<2> c2(hc);
    const auto f3 = [&](double r) { return c3.value(r); };
    const auto f2 = [&](double r) { return c2.value(r); };
    // The paper's 3D constant: integral over space 79/336; the derived 2D one: the same over the plane.
    // In float the kernel's values are Real: its constant rounded once (up to half an ulp, the
    // same sign at every r) and each of the 4001 values rounded; one ulp of 1 is 4 ulps of the
    // integral 0.235 (measured 9.6e-9 and 9.0e-9, 0.08 of the floor).
    constexpr double integralRoundOff = test::roundOffFloor(1e-9, 1);
    EXPECT_NEAR(4 * pi * moment(f3, 2, hc), 79.0 / 336.0, integralRoundOff);
    EXPECT_NEAR(2 * pi * moment(f2, 1, hc), 79.0 / 336.0, integralRoundOff);
    // Continuous at h_c/2 (both branches give c h_c^6 / 64).
    EXPECT_NEAR(c3.value(0.5 * hc * (1 - 1e-12)), c3.value(0.5 * hc * (1 + 1e-12)), 1e-9 * c3.value(0.5 * hc));
    // Repulsive below 0.2729 h_c, attractive above, zero beyond the support.
    EXPECT_LT(c3.value(0.27 * hc), 0);
    EXPECT_GT(c3.value(0.275 * hc), 0);
    EXPECT_EQ(c3.value(1.0001 * hc), 0);
    // sigma = k gamma rho0^2 h_c^2: 21/7040 in 3D (issue 5), 395/(25536 pi) in 2D, from the
    // pair-potential integral (flatSurfaceTension) of the kernel.
    const double gamma = 2.5;
    EXPECT_NEAR(flatSurfaceTension<3>([&](double r) { return gamma * f3(r); }, rho0, hc),
                21.0 / 7040.0 * gamma * rho0 * rho0 * hc * hc, 1e-9 * gamma * rho0 * rho0 * hc * hc);
    EXPECT_NEAR(flatSurfaceTension<2>([&](double r) { return gamma * f2(r); }, rho0, hc),
                395.0 / (25536.0 * pi) * gamma * rho0 * rho0 * hc * hc, 1e-9 * gamma * rho0 * rho0 * hc * hc);
    // The factors are Real constants: the fractions rounded to Real once (the identity in double).
    EXPECT_DOUBLE_EQ(AkinciCohesionKernel<3>::continuumFactor, Real(21.0 / 7040.0));
    EXPECT_DOUBLE_EQ(AkinciCohesionKernel<2>::continuumFactor, Real(395.0 / (25536.0 * pi)));
}

TEST(AkinciKernels, AdhesionIntegrals) {
    // 0.007 / h^3.25 in 3D (the paper), 13/1200 / h^2.25 in 2D: the same integral 0.0157754.
    for (const double hc : {0.1, 1.0, 2.3}) {
        const AkinciAdhesionKernel<3> a3(hc);
        const AkinciAdhesionKernel<2> a2(hc);
        const double space = 4 * pi * moment([&](double r) { return a3.value(r); }, 2, hc);
        const double plane = 2 * pi * moment([&](double r) { return a2.value(r); }, 1, hc);
        EXPECT_NEAR(space, 0.0157753575, 1e-6) << "h_c " << hc;  // the root's edges converge slowly
        EXPECT_NEAR(plane, space, 1e-6) << "h_c " << hc;
        EXPECT_EQ(a3.value(0.49 * hc), 0);
        EXPECT_GT(a3.value(0.75 * hc), 0);
    }
}

// A block of nx x ny particles at spacing dx, lower left at the origin.
test::ParticleScene2D block(int nx, int ny, double dx) {
    test::ParticleScene2D scene(dx, 1000);
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j) scene.add(Vector((i + 0.5) * dx, (j + 0.5) * dx), true);
    scene.search();
    return scene;
}

// The lattice points of a disc of radius R (R/dx = radiusInSpacings) centred at the origin;
// positions optionally jittered by `jitter` dx, densities by `densityJitter` rho0.
test::ParticleScene2D disc(double radiusInSpacings, double dx, double jitter = 0, double densityJitter = 0) {
    test::ParticleScene2D scene(dx, 1000);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> unit(-1, 1);
    const int n = static_cast<int>(radiusInSpacings) + 1;
    for (int i = -n; i < n; ++i)
        for (int j = -n; j < n; ++j) {
            const Vector x((i + 0.5) * dx, (j + 0.5) * dx);
            if (x.norm() > radiusInSpacings * dx) continue;
            scene.add(x + jitter * dx * Vector(unit(random), unit(random)), true);
            scene.particles.density.back() *= 1 + densityJitter * unit(random);
        }
    scene.search();
    return scene;
}

TEST(AkinciNormals, FlatSurfacePointsOutwardWithTheExpectedMagnitude) {
    const double dx = 0.01;
    test::ParticleScene2D scene = block(40, 20, dx);
    AkinciSurfaceTension<2> model(1.0, 1000, scene.kernel.support());
    model.prepare(scene.particles, scene.neighbours);
    // Continuum value at a particle dx/2 below the surface: |grad c| = int W(x, dx/2) dx
    // along the surface, n = h_c |grad c|, pointing out (+y).
    const double hc = scene.kernel.support();
    double line = 0;
    const int steps = 4000;
    for (int k = -steps; k <= steps; ++k) line += scene.kernel.value(std::hypot(k * hc / steps, 0.5 * dx)) * hc / steps;
    const double expected = hc * line;
    // What cancels (n.x on the top row, all of n in the bulk) cancels to round-off. In float
    // the lattice is not one: the positions are rounded to Real, half an ulp at 0.1-0.25 m is
    // 7.5e-9 m = 7.5e-7 dx, about 6 ulps of each pair's r_ij, carried into some 30 terms of
    // several times n's size each (n ~ 1). Measured in float: n.x 7.1e-7 (6 ulps of 1), the
    // bulk's |n| 1.8e-6 of `expected` (15.7 ulps); the floors are about 5 and 4 times those.
    constexpr double rowRoundOff = test::roundOffFloor(1e-12, 32);
    constexpr double bulkRoundOff = test::roundOffFloor(1e-10, 64);
    for (std::size_t i = 0; i < scene.particles.size(); ++i) {
        const Vector x = scene.particles.position[i];
        if (x.x() < 10 * dx || x.x() > 30 * dx) continue;  // away from the side faces
        const Vector n = model.normal[i];
        if (x.y() > 19 * dx) {  // the top row
            EXPECT_NEAR(n.x(), 0, rowRoundOff) << "x " << x.transpose();
            EXPECT_GT(n.y(), 0);
            EXPECT_NEAR(n.y(), expected, 0.03 * expected) << "x " << x.transpose();
        } else if (x.y() > 5 * dx && x.y() < 15 * dx) {  // more than a support inside
            EXPECT_LT(n.norm(), bulkRoundOff * expected) << "x " << x.transpose();
        }
    }
}

// Sum_i F_i and sum_i |F_i| of a model over the fluid particles, summed in double (in the
// float build too: what is left is the forces' own round-off, not the test's sum's).
template <class Model>
std::pair<Eigen::Vector2d, double> netForce(const test::ParticleScene2D& scene, Model& model) {
    model.prepare(scene.particles, scene.neighbours);
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    double magnitude = 0;
    for (std::size_t i = 0; i < scene.particles.size(); ++i) {
        const Vector F = model.forceOn(scene.particles, i, scene.neighbours.of(i));
        sum += toDouble(F);
        magnitude += F.norm();
    }
    return {sum, magnitude};
}

TEST(SurfaceForcesMomentum, PairForcesAreAntisymmetric) {
    // A jittered disc with scattered densities (K_ij differs from 1): F_ji = -F_ij pair by pair.
    test::ParticleScene2D scene = disc(8, 0.01, 0.2, 0.02);
    AkinciSurfaceTension<2> akinci(3.0, 1000, scene.kernel.support());
    PairwiseCohesion<2, WendlandC2<2>> pairwise(5.0, scene.kernel);
    akinci.prepare(scene.particles, scene.neighbours);
    double largest = 0, worst = 0;
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < scene.particles.size(); ++i) {
        const auto list = scene.neighbours.of(i);
        for (std::uint32_t k = 0; k < list.count; ++k) {
            const std::size_t j = list.index[k];
            const Vector rij = scene.particles.position[i] - scene.particles.position[j];
            for (const auto& [Fij, Fji] :
                 {std::pair{akinci.pairForce(scene.particles, i, j, rij), akinci.pairForce(scene.particles, j, i, -rij)},
                  std::pair{pairwise.pairForce(scene.particles, i, j, rij), pairwise.pairForce(scene.particles, j, i, -rij)}}) {
                largest = std::max(largest, double(Fij.norm()));
                worst = std::max(worst, double((Fij + Fji).norm()));
            }
            ++pairs;
        }
    }
    ASSERT_GT(pairs, 1000u);
    EXPECT_GT(largest, 0);
    EXPECT_LT(worst, 1e-14 * largest);
    // And so the net force on the whole set vanishes to round-off: each F_i's own, a Real sum
    // of some 30 pair terms that cancel in the bulk (in float measured 0.12 and 0.08 ulp of
    // sum |F_i|; the floor 4 ulps).
    for (const auto& [sum, magnitude] : {netForce(scene, akinci), netForce(scene, pairwise)})
        EXPECT_LT(sum.norm(), test::roundOffFloor(1e-13, 4) * magnitude);
}

TEST(SurfaceForcesMomentum, DiscHasZeroNetForce) {
    test::ParticleScene2D scene = disc(15, 0.01);
    AkinciSurfaceTension<2> akinci(3.0, 1000, scene.kernel.support());
    PairwiseCohesion<2, WendlandC2<2>> pairwise(5.0, scene.kernel);
    ContinuumSurfaceForce<2> csf(0.07, scene.kernel.h);
    for (const auto& [sum, magnitude] : {netForce(scene, akinci), netForce(scene, pairwise), netForce(scene, csf)}) {
        EXPECT_GT(magnitude, 0);
        // The forces' round-off, as above (in float 0.26, 0.26 and 0.08 ulp; the floor 4 ulps).
        EXPECT_LT(sum.norm(), test::roundOffFloor(1e-12, 4) * magnitude);
    }
}

// The radial force on the particles of the outer ring (r > R - dx), summed.
template <class Model>
double outerRingRadialForce(const test::ParticleScene2D& scene, Model& model, double R) {
    model.prepare(scene.particles, scene.neighbours);
    double radial = 0;
    for (std::size_t i = 0; i < scene.particles.size(); ++i) {
        const Vector x = scene.particles.position[i];
        if (x.norm() < R - scene.spacing) continue;
        radial += toDouble(model.forceOn(scene.particles, i, scene.neighbours.of(i))).dot(toDouble(x.normalized()));
    }
    return radial;
}

TEST(AkinciCurvature, PullsTheSurfaceOfADiscInward) {
    const double dx = 0.01, R = 15 * dx;
    test::ParticleScene2D scene = disc(15, dx);
    // The curvature term alone: the model with the cohesion of the pair removed.
    struct CurvatureOnly : AkinciSurfaceTension<2> {
        using AkinciSurfaceTension<2>::AkinciSurfaceTension;
        Vector forceOn(const ParticleSet<2>& p, std::size_t i, const NeighbourList::Neighbours& list) const {
            Vector force = Vector::Zero();
            for (std::uint32_t k = 0; k < list.count; ++k) {
                const std::uint32_t j = list.index[k];
                force -= 2 * rho0 / (p.density[i] + p.density[j]) * gamma * p.mass[i] * (normal[i] - normal[j]);
            }
            return force;
        }
    };
    CurvatureOnly curvature(1.0, 1000, scene.kernel.support());
    AkinciSurfaceTension<2> akinci(1.0, 1000, scene.kernel.support());
    EXPECT_LT(outerRingRadialForce(scene, curvature, R), 0);
    EXPECT_LT(outerRingRadialForce(scene, akinci, R), 0);
    ContinuumSurfaceForce<2> csf(0.07, scene.kernel.h);
    EXPECT_LT(outerRingRadialForce(scene, csf, R), 0);
}

TEST(ContinuumSurfaceForce, CurvatureOfADisc) {
    // The curvature of the outer ring of a ring disc (the only one with |grad c| > 0.1 / h), against 1/R: within 8% at
    // R/dx = 10, 4% at 20, 2% at 40 (measured 5.7%, 2.7%, 1.3%), falling with dx.
    double previous = 1;
    for (const auto& [radius, tolerance] : {std::pair{10.0, 0.08}, std::pair{20.0, 0.04}, std::pair{40.0, 0.02}}) {
        const double dx = 0.01, R = radius * dx;
        test::ParticleScene2D scene = test::ringDisc(radius, dx);
        ContinuumSurfaceForce<2> csf(0.07, scene.kernel.h);
        csf.prepare(scene.particles, scene.neighbours);
        double sum = 0;
        int count = 0;
        for (std::size_t i = 0; i < scene.particles.size(); ++i) {
            if (scene.particles.position[i].norm() < R - dx) continue;
            ASSERT_TRUE(csf.hasNormal[i]);
            sum += csf.curvature[i];
            ++count;
        }
        const double error = std::abs(sum / count * R - 1);
        EXPECT_LT(error, tolerance) << "R/dx " << radius;
        EXPECT_LT(error, previous) << "R/dx " << radius;
        previous = error;
    }
}

// The colour that the grad c of a flat surface's layer adds up to, per unit length of the
// surface: sum of V_i (grad c_i)_y over the column 19 dx < x < 20 dx of block(40, 20) above
// the plane y = 10 dx, over the column's width. The column's pairs above the plane cancel
// (the sum is antisymmetric), so it is the flux of the pairs through the plane, in the bulk:
// half the first moment of the kernel gradient, -M_yy / 2 with the plain sum (the lattice's
// M_yy = 0.974), -1/2 with the corrected one, the continuum's c(bulk) - c(surface) = 1/2.
double colourJumpAcrossTheTop(const test::ParticleScene2D& scene, const std::vector<Vector>& gradient, double dx) {
    double sum = 0;
    for (std::size_t i = 0; i < scene.particles.size(); ++i) {
        const Vector x = scene.particles.position[i];
        if (x.x() > 19 * dx && x.x() < 20 * dx && x.y() > 10 * dx)
            sum += scene.particles.mass[i] / scene.particles.density[i] * gradient[i].y();
    }
    return sum / dx;
}

TEST(ContinuumSurfaceForce, TheCorrectedColourGradientAddsUpToTheContinuumJumpAcrossASurface) {
    // csf's force is 2 sigma kappa grad c V: its total across the surface is 2 sigma kappa
    // times the colour jump above. The plain sum gives M_yy = 0.974 of it, as the plain
    // pressure force of the bulk gives 0.974 grad p (testKernelCorrection); with
    // (L_i + L_j) / 2 both are exact.
    const double dx = 0.01;
    test::ParticleScene2D scene = block(40, 20, dx);
    std::vector<Matrix> correction;
    kernelGradientCorrections(scene.particles, scene.neighbours, correction);
    const double bulkMoment = 1 / correction[20 * 20 + 10](1, 1);  // the particle at (20.5, 10.5) dx
    ASSERT_NEAR(bulkMoment, 0.974, 0.001);
    // The column's 10 gradients, each a Real sum of some 25 pair terms that cancel to the
    // flux, with the positions' rounding (7.5e-7 dx at 0.2 m) in each term: in float 1.65 ulps
    // of 1 from the plain moment (whose 1 / L_yy is itself rounded), 1.0 from -1/2; the floor
    // 16 ulps.
    constexpr double jumpRoundOff = test::roundOffFloor(1e-10, 16);
    std::vector<Vector> plain, corrected;
    colourGradients(scene.particles, scene.neighbours, plain);
    colourGradients(scene.particles, scene.neighbours, corrected, correction.data());
    EXPECT_NEAR(colourJumpAcrossTheTop(scene, plain, dx), -bulkMoment / 2, jumpRoundOff);
    EXPECT_NEAR(colourJumpAcrossTheTop(scene, corrected, dx), -0.5, jumpRoundOff);

    // The csf model's own pass (correctedColourGradient) gives the corrected one.
    ContinuumSurfaceForce<2> csf(0.07, scene.kernel.h);
    csf.correctedColourGradient = true;
    csf.prepare(scene.particles, scene.neighbours);
    EXPECT_NEAR(colourJumpAcrossTheTop(scene, csf.gradient, dx), -0.5, jumpRoundOff);
}

TEST(ContinuumSurfaceForce, TheCorrectedColourGradientStaysAntisymmetric) {
    // A jittered disc, each L_i its own: with the pair's mean (L_i + L_j) / 2 the terms of a
    // pair cancel, sum_i V_i grad c_i = 0 (a closed surface); L_i alone would not.
    for (PairStorage storage : {PairStorage::bothSides, PairStorage::once}) {
        test::ParticleScene2D scene = disc(12, 0.01, 0.2, 0.02);
        if (storage == PairStorage::once)
            scene.neighbours.build(scene.cells, scene.particles.position, scene.kernel.support(),
                                   scene.particles.isFluid.data(), gradientWeight(scene.kernel), 0, PairStorage::once);
        std::vector<Matrix> correction;
        kernelGradientCorrections(scene.particles, scene.neighbours, correction);
        std::vector<Vector> gradient;
        colourGradients(scene.particles, scene.neighbours, gradient, correction.data());
        Eigen::Vector2d sum = Eigen::Vector2d::Zero();  // in double: the gradients' round-off, not the sum's
        double magnitude = 0, changed = 0;
        std::vector<Vector> plain;
        colourGradients(scene.particles, scene.neighbours, plain);
        for (std::size_t i = 0; i < scene.particles.size(); ++i) {
            const double volume = scene.particles.mass[i] / scene.particles.density[i];
            sum += volume * toDouble(gradient[i]);
            magnitude += volume * gradient[i].norm();
            changed = std::max(changed, double((gradient[i] - plain[i]).norm() / plain[i].norm()));
        }
        // The gradients' own round-off (in float 0.07 and 0.12 ulp of the sum of magnitudes).
        EXPECT_LT(sum.norm(), test::roundOffFloor(1e-12, 4) * magnitude);
        EXPECT_GT(changed, 0.01);  // the correction does act on the disordered disc
    }
}

Dictionary parse(const std::string& text) { return Dictionary::parse(text, "constant/surfaceProperties"); }

std::string errorOf(const std::string& text) {
    try {
        readSurfaceTensionSettings(parse(text));
    } catch (const FatalError& error) {
        return error.report();
    }
    return "";
}

TEST(SurfaceSettings, ReadsTheModelsAndRejectsWhatCannotBeMeant) {
    const SurfaceTensionSettings akinci = readSurfaceTensionSettings(parse("surfaceTension { model akinci; sigma 0.0728; }"));
    EXPECT_EQ(akinci.model, SurfaceTensionModel::akinci);
    EXPECT_DOUBLE_EQ(*akinci.sigma, 0.0728);
    EXPECT_FALSE(akinci.gamma);
    EXPECT_EQ(readSurfaceTensionSettings(parse("surfaceTension { model pairwise; gamma 3; }")).model,
              SurfaceTensionModel::pairwise);
    EXPECT_EQ(readSurfaceTensionSettings(parse("surfaceTension { model none; }")).model, SurfaceTensionModel::none);
    EXPECT_EQ(readSurfaceTensionSettings(parse("")).model, SurfaceTensionModel::none);
    EXPECT_EQ(readSurfaceProperties("/nonexistent/case").model, SurfaceTensionModel::none);

    const std::string unknown = errorOf("surfaceTension\n{\n    model akinchi;\n    sigma 0.07;\n}\n");
    EXPECT_NE(unknown.find("none, akinci, pairwise, csf, surfaceStress or surfaceEnergy"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("line: 3"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("keyword: model"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("constant/surfaceProperties"), std::string::npos) << unknown;
    EXPECT_NE(errorOf("surfaceTension { model akinci; sigma 0.07; gamma 2; }").find("not both"), std::string::npos);
    EXPECT_NE(errorOf("surfaceTension { model akinci; }").find("needs sigma"), std::string::npos);
    EXPECT_NE(errorOf("surfaceTension { model csf; sigma -1; }").find("positive"), std::string::npos);
    EXPECT_NE(errorOf("surfaceTension { model csf; gamma 1; }").find("keyword: gamma"), std::string::npos);
    EXPECT_NE(errorOf("surfaceTension { model pairwise; sigma 0.07; }").find("keyword: sigma"), std::string::npos);
    EXPECT_NE(errorOf("surfaceTension { model akinci; sigam 0.07; }").find("sigma"), std::string::npos);
    // csf's corrected colour gradient: none by default, kernelGradient on request, an error
    // naming the choices for anything else and for the other models.
    EXPECT_FALSE(readSurfaceTensionSettings(parse("surfaceTension { model csf; sigma 0.07; }")).correctedColourGradient);
    EXPECT_TRUE(readSurfaceTensionSettings(parse("surfaceTension { model csf; sigma 0.07; correction kernelGradient; }"))
                    .correctedColourGradient);
    EXPECT_NE(errorOf("surfaceTension { model csf; sigma 0.07; correction kernel; }").find("none or kernelGradient"),
              std::string::npos);
    EXPECT_NE(errorOf("surfaceTension { model akinci; sigma 0.07; correction kernelGradient; }").find("csf's only"),
              std::string::npos);
    // The wetting entry is read by sph/AdhesionSettings.hpp (testAdhesion).
    EXPECT_EQ(errorOf("wetting { tank { contactAngle 60; } }"), "");
}

// csf's curvature options (testCsfInterfaceCurvature): off by default, on when asked, an error
// naming the choices, and for the other models.
TEST(SurfaceSettings, ReadsCsfsCurvatureOptionsAndRejectsThemForTheOtherModels) {
    const SurfaceTensionSettings plain = readSurfaceTensionSettings(parse("surfaceTension { model csf; sigma 0.07; }"));
    EXPECT_FALSE(plain.interfaceCurvature);
    EXPECT_FALSE(plain.extendCurvature);
    const SurfaceTensionSettings both = readSurfaceTensionSettings(
        parse("surfaceTension { model csf; sigma 0.07; curvature interface; extendCurvature yes; }"));
    EXPECT_TRUE(both.interfaceCurvature);
    EXPECT_TRUE(both.extendCurvature);
    EXPECT_FALSE(readSurfaceTensionSettings(parse("surfaceTension { model csf; sigma 0.07; curvature particle; }"))
                     .interfaceCurvature);
    const std::string choice = errorOf("surfaceTension\n{\n    model csf;\n    sigma 0.07;\n    curvature surface;\n}\n");
    EXPECT_NE(choice.find("particle or interface"), std::string::npos) << choice;
    EXPECT_NE(choice.find("line: 5"), std::string::npos) << choice;
    EXPECT_NE(choice.find("keyword: curvature"), std::string::npos) << choice;
    EXPECT_NE(errorOf("surfaceTension { model csf; sigma 0.07; extendCurvature maybe; }").find("yes/no"),
              std::string::npos);
    const std::string akinci = errorOf("surfaceTension { model akinci; sigma 0.07; extendCurvature yes; }");
    EXPECT_NE(akinci.find("csf's curvature option only"), std::string::npos) << akinci;
    EXPECT_NE(akinci.find("keyword: extendCurvature"), std::string::npos) << akinci;
}

TEST(SurfaceCalibration, FindsTheEntryOfTheKernelDimensionAndHOverDx) {
    const Dictionary table = Dictionary::parse(
        "a { kernel wendlandC2; dimensions 2; hOverDx 1.3; factor 0.8; note \"R/dx 20\"; }\n"
        "b { kernel wendlandC2; dimensions 3; hOverDx 1.3; factor 0.7; }\n",
        "akinciCalibration");
    const AkinciCorrection two = findAkinciCorrection(table, "wendlandC2", 2, 1.3);
    EXPECT_TRUE(two.measured);
    EXPECT_DOUBLE_EQ(two.factor, 0.8);
    EXPECT_NE(two.note.find("R/dx 20"), std::string::npos);
    EXPECT_DOUBLE_EQ(findAkinciCorrection(table, "wendlandC2", 3, 1.3).factor, 0.7);
    const AkinciCorrection missing = findAkinciCorrection(table, "cubicSpline", 2, 1.3);
    EXPECT_FALSE(missing.measured);
    EXPECT_DOUBLE_EQ(missing.factor, 1.0);
    EXPECT_FALSE(findAkinciCorrection(table, "wendlandC2", 2, 1.5).measured);
    // The shipped table reads.
    EXPECT_NO_THROW(readAkinciCorrection("wendlandC2", 2, 1.3));
}

TEST(CapillaryTimeStep, LimitsWhenSmallerAndSaysSo) {
    const double h = 1e-4, rho0 = 1000, sigma = 0.0728;
    const double expected = 0.25 * std::sqrt(rho0 * h * h * h / (2 * pi * sigma));
    const TimeStepLimit limited = withCapillaryLimit({1.0, "courant"}, h, rho0, sigma, 0.25);
    EXPECT_DOUBLE_EQ(limited.deltaT, expected);
    EXPECT_STREQ(limited.limitedBy, "capillary");
    const TimeStepLimit kept = withCapillaryLimit({1e-9, "courant"}, h, rho0, sigma, 0.25);
    EXPECT_STREQ(kept.limitedBy, "courant");
}

}  // namespace
}  // namespace meniscus

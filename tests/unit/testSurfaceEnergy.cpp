// The momentum-conserving surface-tension models of a fluid in void (sph/SurfaceEnergy.hpp,
// sph/SurfaceStress.hpp): surfaceEnergy's force is minus the gradient of its energy (finite
// differences), both models' forces sum to zero on a random cloud (round-off), the net
// radial force on a disc gives the Laplace jump sigma / R, and it points inward.

#include "core/Dictionary.hpp"
#include "sph/Kernels.hpp"
#include "sph/SurfaceEnergy.hpp"
#include "sph/SurfaceSettings.hpp"
#include "sph/SurfaceStress.hpp"
#include "support/ParticleScene.hpp"
#include "support/RoundOff.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace meniscus {
namespace {

using Vector = RealVector<2>;
using EnergyModel = SurfaceEnergyTension<2, WendlandC2<2>>;
constexpr double pi = std::numbers::pi;
constexpr double sigma = 0.0728;

// A jittered lattice disc with scattered densities (a random cloud; the ring disc is
// test::ringDisc, support/ParticleScene.hpp).
test::ParticleScene2D randomCloud(double radiusInSpacings, double dx) {
    test::ParticleScene2D scene(dx, 1000);
    std::mt19937 random(11);
    std::uniform_real_distribution<double> unit(-1, 1);
    const int n = static_cast<int>(radiusInSpacings) + 1;
    for (int i = -n; i < n; ++i)
        for (int j = -n; j < n; ++j) {
            const Vector x((i + 0.5) * dx, (j + 0.5) * dx);
            if (x.norm() > radiusInSpacings * dx) continue;
            scene.add(x + 0.3 * dx * Vector(unit(random), unit(random)), true);
            scene.particles.density.back() *= 1 + 0.02 * unit(random);
        }
    scene.search();
    return scene;
}

// E = 2 sigma sum_i V_i phi(g_i) of the scene as it is (the model's own energy, with its own
// summation density).
double surfaceEnergy(test::ParticleScene2D& scene) {
    scene.search();
    EnergyModel model(sigma, scene.kernel);
    model.prepare(scene.particles, scene.neighbours);
    return model.energy();
}

template <class Model>
std::vector<Vector> forces(const test::ParticleScene2D& scene, Model& model) {
    model.prepare(scene.particles, scene.neighbours);
    std::vector<Vector> F(scene.particles.size());
    for (std::size_t i = 0; i < F.size(); ++i)
        F[i] = model.forceOn(scene.particles, i, scene.neighbours.of(i));
    return F;
}

TEST(SurfaceEnergy, ForceIsMinusTheGradientOfTheEnergy) {
    test::ParticleScene2D scene = randomCloud(6, 0.01);
    EnergyModel model(sigma, scene.kernel);
    const std::vector<Vector> F = forces(scene, model);
    // In double: the second-order central difference at 1e-6 dx, to 1e-6 of the largest
    // force. In float a step of 1e-6 dx is 3 ulps of the positions and the energy's round-off
    // (eps E = 4.6e-9 J/m) over the step is larger than the forces: the float check takes the
    // fourth-order difference at 0.02 dx (its truncation, (0.02 dx / h)^4, below 1e-6) and
    // the energy's round-off over that step as its floor, eps E / (step largest) = 740 ulps
    // of the largest force: 2048 ulps (2.4e-4). Measured in float: 2.0e-3, a float defect of
    // the model (its W'' by a central difference at 1e-5 h keeps 2 of float's 7 digits,
    // benchmarks/results/singlePrecision.md, session 11), and 6.4e-5 with that step at
    // eps^(1/3) h.
    const double step = (test::realIsFloat ? 0.02 : 1e-6) * scene.spacing;
    double largest = 0;
    for (const Vector& f : F) largest = std::max(largest, double(f.norm()));
    // A surface particle, one half-way in and the centre's; both axes (central differences).
    for (const std::size_t i : {std::size_t{0}, F.size() / 4, F.size() / 2}) {
        for (int axis = 0; axis < 2; ++axis) {
            const Vector start = scene.particles.position[i];
            const auto energyAt = [&](double shift) {
                scene.particles.position[i][axis] = start[axis] + shift;
                const double energy = surfaceEnergy(scene);
                scene.particles.position[i] = start;
                return energy;
            };
            const double plus = energyAt(step), minus = energyAt(-step);
            const double gradient =
                test::realIsFloat
                    ? (-energyAt(2 * step) + 8 * plus - 8 * minus + energyAt(-2 * step)) / (12 * step)
                    : (plus - minus) / (2 * step);
            EXPECT_NEAR(F[i][axis], -gradient, test::roundOffFloor(1e-6, 2048) * largest)
                << "particle " << i << " axis " << axis;
        }
    }
    scene.search();
}

TEST(SurfaceEnergy, ForcesOfARandomCloudSumToZero) {
    test::ParticleScene2D scene = randomCloud(8, 0.01);
    EnergyModel energy(sigma, scene.kernel);
    SurfaceStressTension<2> stress(sigma);
    for (const std::vector<Vector>& F : {forces(scene, energy), forces(scene, stress)}) {
        Vector sum = Vector::Zero();
        double magnitude = 0;
        for (const Vector& f : F) {
            sum += f;
            magnitude += f.norm();
        }
        EXPECT_GT(magnitude, 0);
        // Round-off of the pair terms' sum: 4 ulps of the magnitude in float (measured 0.07
        // and 0.33 ulp, surfaceEnergy and surfaceStress).
        EXPECT_LT(sum.norm(), test::roundOffFloor(1e-13, 4) * magnitude);
    }
}

// The net inward force on a disc's particles over its circumference 2 pi R is the jump
// sigma / R that the pressure must balance (a force per unit length of surface in 2D).
template <class Model>
double jumpOverLaplace(const test::ParticleScene2D& scene, Model& model, double R) {
    const std::vector<Vector> F = forces(scene, model);
    double inward = 0;
    for (std::size_t i = 0; i < F.size(); ++i) {
        const Vector x = scene.particles.position[i];
        if (x.norm() > 0) inward -= F[i].dot(x.normalized());
    }
    return inward / (2 * pi * R) / (sigma / R);
}

TEST(SurfaceEnergy, DiscGivesTheLaplaceJumpInward) {
    for (const double radius : {10.0, 20.0, 40.0}) {
        const double dx = 1e-5, R = radius * dx;
        test::ParticleScene2D scene = test::ringDisc(radius, dx);
        EnergyModel model(sigma, scene.kernel);
        const double ratio = jumpOverLaplace(scene, model, R);
        std::printf("R/dx %g: surfaceEnergy jump / (sigma/R) = %.4f\n", radius, ratio);
        // Inward, within 7% of sigma / R (measured 4.5%, 6.2%, 5.0% at R/dx = 10, 20, 40).
        EXPECT_NEAR(ratio, 1.0, 0.07) << "R/dx " << radius;
    }
}

TEST(SurfaceEnergy, SettingsTakeSigmaAndListTheModels) {
    const auto read = [](const std::string& text) {
        return readSurfaceTensionSettings(Dictionary::parse(text, "constant/surfaceProperties"));
    };
    EXPECT_EQ(read("surfaceTension { model surfaceEnergy; sigma 0.07; }").model,
              SurfaceTensionModel::surfaceEnergy);
    EXPECT_EQ(read("surfaceTension { model surfaceStress; sigma 0.07; }").model,
              SurfaceTensionModel::surfaceStress);
    for (const std::string text : {"surfaceTension { model surfaceEnergy; gamma 3; }",
                                   "surfaceTension { model surfaceStress; }"}) {
        try {
            read(text);
            ADD_FAILURE() << "accepted: " << text;
        } catch (const FatalError& error) {
            EXPECT_NE(error.report().find("takes sigma in N/m"), std::string::npos)
                << error.report();
        }
    }
    try {
        read("surfaceTension { model surface; sigma 0.07; }");
        ADD_FAILURE() << "accepted an unknown model";
    } catch (const FatalError& error) {
        EXPECT_NE(error.report().find("surfaceEnergy"), std::string::npos) << error.report();
    }
}

}  // namespace
}  // namespace meniscus

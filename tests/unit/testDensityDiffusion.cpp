// Density diffusion (sph/DensityDiffusion.hpp) on hand-built particle sets at rest, so
// that the continuity term is zero and densityRates returns the diffusion alone:
//  * fourtakas vanishes for the exact hydrostatic density (it diffuses only the dynamic
//    part), where molteniColagrossi does not;
//  * antuono vanishes for any linear density field (the renormalised gradient is exact for
//    it), on a jittered lattice, where molteniColagrossi does not;
//  * every model diffuses a bump: the bump's density falls and its neighbours' rise.

#include "core/Dictionary.hpp"
#include "particles/ParticleSet.hpp"
#include "search/CellList.hpp"
#include "search/NeighbourList.hpp"
#include "sph/DensityDiffusion.hpp"
#include "sph/EquationOfState.hpp"
#include "sph/Interaction.hpp"
#include "sph/Kernels.hpp"
#include "sph/SphSettings.hpp"

#include "support/ParticleScene.hpp"
#include "support/RoundOff.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace meniscus {
namespace {

using Vector = RealVector<2>;
using Model = DensityDiffusionModel;

constexpr double dx = 0.05;
constexpr double rho0 = 1000;
constexpr double g = 9.81;
constexpr double depth = 1.0;  // H: the free surface at y = H
constexpr double delta = 0.1;
// Round-off floors (support/RoundOff.hpp). A density of 1000 kg/m^3 carries float's spacing
// 6e-5 kg/m^3, which the diffusion term's differences rho_j - rho_i (0.5 to a few kg/m^3
// between neighbours here) see as a relative error of up to 1e-4 a pair: the rates that
// vanish in exact arithmetic are that round-off of molteniColagrossi's or of a pair's term,
// summed over the ~30 pairs (measured in float: 1e-6 and 1.3e-4 of them). In the double
// build each floor is its literal.
constexpr double vanishingRateRoundOff = test::roundOffFloor(1e-12, 64);
constexpr double pairTermRoundOff = test::roundOffFloor(1e-10, 4096);

struct Scene : test::ParticleScene2D {
    Scene() : ParticleScene2D(dx, rho0) {}
    std::vector<Vector> gradient;
    // The diffusion rates of one model; velocities are 0, so continuity adds nothing.
    template <Model M, WallDensity Walls>
    std::vector<Real> rates(const EquationOfState& eos, const Vector& gravity) {
        InteractionParameters parameters;
        parameters.h = kernel.h;
        parameters.c0 = eos.c0;
        parameters.diffusionDelta = delta;
        DensityDiffusionInputs<2> inputs;
        inputs.eos = &eos;
        inputs.gravity = gravity;
        if constexpr (M == Model::antuono) {
            renormalisedDensityGradients<2, Walls>(particles, neighbours, gradient);
            inputs.densityGradient = gradient.data();
        }
        densityRates<2, M, Walls>(particles, neighbours, parameters, inputs);
        return particles.densityRate;
    }
    double largestFluidRate(const std::vector<Real>& rates) const {
        double largest = 0;
        for (std::size_t i = 0; i < rates.size(); ++i)
            if (particles.isFluid[i]) largest = std::max(largest, double(std::abs(rates[i])));
        return largest;
    }
};

// Water 0 < x < 2, 0 < y < H on the lattice, over a bottom wall of three layers; the sides
// and the top are free (truncated supports, where molteniColagrossi errs most).
Scene hydrostaticTank(const EquationOfState& eos) {
    Scene scene;
    const int columns = 40, rows = 20;
    for (int i = 0; i < columns; ++i)
        for (int j = 0; j < rows; ++j) scene.add({(i + 0.5) * dx, (j + 0.5) * dx}, true);
    for (int i = -3; i < columns + 3; ++i)
        for (int layer = 0; layer < 3; ++layer)
            scene.add({(i + 0.5) * dx, -(layer + 0.5) * dx}, false);
    // The exact hydrostatic state, walls included (as the generalized wall continues it):
    // p = p(rho0) + rho0 g (H - y), rho from the inverse equation of state.
    ParticleSet<2>& p = scene.particles;
    for (std::size_t i = 0; i < p.size(); ++i) {
        p.pressure[i] = eos.backgroundPressure() + rho0 * g * (depth - p.position[i].y());
        p.density[i] = eos.density(p.pressure[i]);
    }
    scene.search();
    return scene;
}

TEST(DensityDiffusion, FourtakasVanishesAtHydrostaticRestAndMolteniColagrossiDoesNot) {
    const Vector gravity(0, -g);
    const double c0 = 10 * std::sqrt(g * depth);
    // Linear and ideal-gas laws: the hydrostatic density is linear in y and the trapezoidal
    // rho^H difference is exact, so fourtakas is zero to round-off (measured 2e-15 of
    // molteniColagrossi). Tait: curved profile; the rule errs by about
    // (dp/B)^2 (1 - 1/gamma)(2 - 1/gamma)/12 = 1e-5 of each pair's hydrostatic difference
    // (dp = rho0 g 2h, B = rho0 c0^2 / gamma); measured 7e-5 of molteniColagrossi's largest
    // rate. (The form taken from zero pressure errs by (1 - 1/gamma) p_i / B instead: 6% of
    // the hydrostatic difference at the bottom here.)
    struct Case {
        EquationOfStateModel model;
        double tolerance;  // of max |fourtakas| / max |molteniColagrossi|
    };
    for (const Case c :
         {Case{EquationOfStateModel::linear, vanishingRateRoundOff},
          Case{EquationOfStateModel::idealGas, vanishingRateRoundOff},
          // The rule's 2e-4, and in float the densities' round-off on top of it.
          Case{EquationOfStateModel::tait, 2e-4 + (test::realIsFloat ? 1024 * test::realEpsilon : 0.0)}}) {
        const EquationOfState eos(c.model, rho0, c0, 7);
        Scene scene = hydrostaticTank(eos);
        const double molteni = scene.largestFluidRate(
            scene.rates<Model::molteniColagrossi, WallDensity::extrapolated>(eos, gravity));
        const double fourtakas = scene.largestFluidRate(
            scene.rates<Model::fourtakas, WallDensity::extrapolated>(eos, gravity));
        // molteniColagrossi's rate at the free surface is of the order delta h c0 times the
        // hydrostatic density gradient rho0 g / c0^2 over h: it pushes the state away from rest.
        const double scale = delta * c0 * rho0 * g / (c0 * c0);
        EXPECT_GT(molteni, 0.1 * scale) << toString(c.model);
        EXPECT_LE(fourtakas, c.tolerance * molteni)
            << toString(c.model) << ": molteniColagrossi " << molteni;
        // Gravity the other way round: the subtraction has the wrong sign and doubles the error.
        const double wrongSign = scene.largestFluidRate(
            scene.rates<Model::fourtakas, WallDensity::extrapolated>(eos, -gravity));
        EXPECT_GT(wrongSign, molteni) << toString(c.model);
    }
}

TEST(DensityDiffusion, AntuonoVanishesForALinearDensityField) {
    // A jittered lattice (no symmetry to cancel anything), fluid only, and
    // rho = rho0 (1 + a . x): the renormalised gradient is a, and psi_ij . grad W cancels
    // pair by pair; molteniColagrossi's Laplacian of a linear field is only zero on a
    // symmetric support, so here it is not.
    Scene scene;
    std::mt19937 random(5);
    std::uniform_real_distribution<double> jitter(-0.2 * dx, 0.2 * dx);
    for (int i = 0; i < 30; ++i)
        for (int j = 0; j < 30; ++j)
            scene.add({(i + 0.5) * dx + jitter(random), (j + 0.5) * dx + jitter(random)}, true);
    const Vector a(0.02, -0.03);  // per metre
    for (std::size_t i = 0; i < scene.particles.size(); ++i)
        scene.particles.density[i] = rho0 * (1.0 + a.dot(scene.particles.position[i]));
    scene.search();
    const EquationOfState eos(EquationOfStateModel::tait, rho0, 30.0, 7);
    const std::vector<Real> molteni =
        scene.rates<Model::molteniColagrossi, WallDensity::continuity>(eos, Vector::Zero());
    const std::vector<Real> antuono =
        scene.rates<Model::antuono, WallDensity::continuity>(eos, Vector::Zero());

    // The renormalised gradient itself: exact wherever L is used (everywhere here, corners too).
    for (std::size_t i = 0; i < scene.particles.size(); ++i)
        EXPECT_NEAR((scene.gradient[i] - rho0 * a).norm(), 0.0, test::roundOffFloor(1e-9, 512) * rho0 * a.norm())
            << "particle " << i;

    const double margin = scene.kernel.support();
    double interiorMolteni = 0, largestAntuono = 0;
    for (std::size_t i = 0; i < scene.particles.size(); ++i) {
        const Vector x = scene.particles.position[i];
        largestAntuono = std::max(largestAntuono, double(std::abs(antuono[i])));
        if ((x.array() > margin).all() && (x.array() < 30 * dx - margin).all())
            interiorMolteni = std::max(interiorMolteni, double(std::abs(molteni[i])));
    }
    // A single pair's term is delta h c0 |F| 2 |rho_j - rho_i| V_j ~ delta c0 rho0 |a| (order 1
    // here).
    const double pairScale = delta * eos.c0 * rho0 * a.norm();
    EXPECT_GT(interiorMolteni, 1e-3 * pairScale);
    EXPECT_LE(largestAntuono, pairTermRoundOff * pairScale)
        << "molteniColagrossi in the interior: " << interiorMolteni;
}

TEST(DensityDiffusion, AntuonoWithGeneralizedWallsVanishesForTheLinearHydrostaticField) {
    // The wall pairs take the fluid particle's gradient, so the field continued into the wall
    // is diffused no more than the fluid's own.
    const EquationOfState eos(EquationOfStateModel::linear, rho0, 10 * std::sqrt(g * depth));
    Scene scene = hydrostaticTank(eos);
    const double molteni = scene.largestFluidRate(
        scene.rates<Model::molteniColagrossi, WallDensity::extrapolated>(eos, Vector(0, -g)));
    const double antuono = scene.largestFluidRate(
        scene.rates<Model::antuono, WallDensity::extrapolated>(eos, Vector(0, -g)));
    EXPECT_LE(antuono, vanishingRateRoundOff * molteni) << "molteniColagrossi: " << molteni;
}

TEST(DensityDiffusion, EveryModelDiffusesABump) {
    // A regular lattice at rho0 with one particle 1% denser: its rate is negative, and the
    // density it loses goes to its nearest neighbours. With gravity on, fourtakas still
    // diffuses the bump (it only removes the hydrostatic part).
    Scene scene;
    const int n = 15;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) scene.add({(i + 0.5) * dx, (j + 0.5) * dx}, true);
    scene.search();
    const std::size_t bump = (n / 2) * n + n / 2;
    const EquationOfState eos(EquationOfStateModel::tait, rho0, 30.0, 7);
    const auto check = [&](const std::vector<Real>& rates, const char* name) {
        EXPECT_LT(rates[bump], 0.0) << name;
        double gained = 0;
        for (std::size_t i = 0; i < scene.particles.size(); ++i) {
            const double distance =
                (scene.particles.position[i] - scene.particles.position[bump]).norm();
            if (i != bump && distance < 1.01 * dx) {
                EXPECT_GT(rates[i], 0.0) << name << " nearest neighbour " << i;
            }
            if (i != bump) gained += rates[i];
        }
        // Equal volumes on the lattice: what the bump loses the others gain, to first order
        // in the 1% bump (V_j = m / rho_j differs by 1% at the bump).
        EXPECT_NEAR(gained, -rates[bump], 0.03 * std::abs(rates[bump])) << name;
    };
    for (std::size_t i = 0; i < scene.particles.size(); ++i) {
        scene.particles.density[i] = i == bump ? 1.01 * rho0 : rho0;
        scene.particles.pressure[i] = eos.pressure(scene.particles.density[i]);
    }
    check(scene.rates<Model::molteniColagrossi, WallDensity::continuity>(eos, Vector::Zero()),
          "molteniColagrossi");
    check(scene.rates<Model::antuono, WallDensity::continuity>(eos, Vector::Zero()), "antuono");
    const std::vector<Real> fourtakas =
        scene.rates<Model::fourtakas, WallDensity::continuity>(eos, Vector::Zero());
    check(fourtakas, "fourtakas");
    // The same bump on top of the hydrostatic state: fourtakas sees only the bump, so the
    // bump's rate is that of the bump at rest without gravity (to the 1% of rho^H / rho0 and
    // the volumes). The sign of g is tested at the free surface above, where it matters.
    for (std::size_t i = 0; i < scene.particles.size(); ++i) {
        const double p = rho0 * g * (n * dx - scene.particles.position[i].y());
        scene.particles.density[i] = eos.density(p) * (i == bump ? 1.01 : 1.0);
        scene.particles.pressure[i] = eos.pressure(scene.particles.density[i]);
    }
    const std::vector<Real> withGravity =
        scene.rates<Model::fourtakas, WallDensity::continuity>(eos, Vector(0, -g));
    EXPECT_NEAR(withGravity[bump], fourtakas[bump], 0.05 * std::abs(fourtakas[bump]));
}

TEST(DensityDiffusion, NamesAndSettings) {
    const SchemeSettings settings = readSchemeSettings(Dictionary::parse(
        "densityDiffusion { model antuono; delta 0.05; }\n", "system/sphSchemes"));
    EXPECT_EQ(settings.densityDiffusion, "antuono");
    EXPECT_EQ(settings.densityDiffusionDelta, 0.05);
    try {
        readSchemeSettings(
            Dictionary::parse("kernel wendlandC2;\ndensityDiffusion\n{\n    model marrone;\n}\n",
                              "system/sphSchemes"));
        FAIL() << "an unknown model was accepted";
    } catch (const FatalError& error) {
        EXPECT_EQ(error.where().file, "system/sphSchemes");
        EXPECT_EQ(error.where().line, 4);
        EXPECT_EQ(error.keyword(), "model");
        EXPECT_NE(error.message().find("fourtakas"), std::string::npos) << error.message();
    }
    EXPECT_EQ(densityDiffusionModel("antuono"), Model::antuono);
    EXPECT_EQ(densityDiffusionModel("fourtakas"), Model::fourtakas);
    try {
        densityDiffusionModel("marrone");
        FAIL() << "an unknown model was accepted";
    } catch (const FatalError& error) {
        for (const char* name : {"none", "molteniColagrossi", "antuono", "fourtakas"})
            EXPECT_NE(error.message().find(name), std::string::npos) << error.message();
    }
}

}  // namespace
}  // namespace meniscus

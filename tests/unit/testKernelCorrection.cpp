// The kernel-gradient correction of the pressure term (sph/KernelCorrection.hpp, Bonet & Lok
// 1999): on a square lattice of Wendland C2 at h = 1.3 dx the plain SPH pressure force of a
// linear pressure field is short by the lattice's kernel moment (0.974), the corrected one
// is exact in the bulk; at a free surface the correction is blended back to none; with either
// neighbour storage the pair forces stay antisymmetric (the total force of a closed set of
// particles vanishes), on a lattice and on a disordered one. The continuity equation takes
// the same corrected gradient: exact for a linear velocity field in the bulk, and the
// pressure's work then balances the compression's, as without the correction.
#include "sph/KernelCorrection.hpp"

#include "support/ParticleScene.hpp"
#include "support/RoundOff.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <type_traits>
#include <vector>

namespace meniscus {
namespace {

constexpr double dx = 0.1;
constexpr double rho0 = 1000;
// Round-off floors (support/RoundOff.hpp): a few ulps of an entry or of a sum's largest
// term; and for the exact-in-the-bulk sums, whose ~30 terms are each of the size of the
// field (p ~ 5000 Pa) while the result is that of its differences over a spacing (G dx
// ~ 100 Pa), the 50-fold cancellation times the terms: 1024 ulps.
constexpr double entryRoundOff = test::roundOffFloor(1e-12, 4);
constexpr double exactSumRoundOff = test::roundOffFloor(1e-10, 1024);
using Matrix = Eigen::Matrix<Real, 2, 2>;
using Vector = RealVector<2>;

// A block of (2 n + 1)^2 fluid particles centred on the origin; jitter: each coordinate moved
// by up to jitter dx (a disordered lattice, as a flow leaves it).
test::ParticleScene2D block(int n, double jitter, PairStorage storage) {
    test::ParticleScene2D scene(dx, rho0);
    std::mt19937 random(3);
    std::uniform_real_distribution<double> offset(-jitter * dx, jitter * dx);
    for (int i = -n; i <= n; ++i)
        for (int j = -n; j <= n; ++j) scene.add(Vector(i * dx + offset(random), j * dx + offset(random)), true);
    scene.search();
    if (storage == PairStorage::once)
        scene.neighbours.build(scene.cells, scene.particles.position, scene.kernel.support(),
                               scene.particles.isFluid.data(), gradientWeight(scene.kernel), 0, PairStorage::once);
    return scene;
}

// p = p0 + G . x on every particle (density rho0: the equation of state is not involved).
const Vector pressureGradient(300, -1000);
void setLinearPressure(test::ParticleScene2D& scene) {
    for (std::size_t i = 0; i < scene.particles.size(); ++i)
        scene.particles.pressure[i] = 5000 + pressureGradient.dot(scene.particles.position[i]);
}

std::vector<Vector> accelerationsOf(test::ParticleScene2D& scene, bool corrected) {
    InteractionParameters parameters;
    parameters.h = scene.kernel.h;
    std::vector<Matrix> correction;
    if (corrected) {
        kernelGradientCorrections(scene.particles, scene.neighbours, correction);
        accelerations<2, false, false, true>(scene.particles, scene.neighbours, parameters, Vector::Zero(), nullptr,
                                             correction.data());
    } else {
        accelerations<2, false>(scene.particles, scene.neighbours, parameters, Vector::Zero());
    }
    return scene.particles.acceleration;
}

bool inBulk(const Vector& x, double support) { return x.cwiseAbs().maxCoeff() < 10 * dx - support - 0.5 * dx; }

// max |value_i - exact| / |exact| over the bulk of the block of block(10, ...).
template <class T>
double largestBulkError(const test::ParticleScene2D& scene, const std::vector<T>& values, const T& exact) {
    const auto norm = [](const T& v) {
        if constexpr (std::is_arithmetic_v<T>) return std::abs(v);
        else return v.norm();
    };
    double largest = 0;
    for (std::size_t i = 0; i < scene.particles.size(); ++i)
        if (inBulk(scene.particles.position[i], scene.kernel.support()))
            largest = std::max(largest, double(norm(T(values[i] - exact)) / norm(exact)));
    return largest;
}

TEST(KernelCorrection, TheLatticeMomentIsShortAndTheCorrectionItsInverse) {
    test::ParticleScene2D scene = block(10, 0, PairStorage::bothSides);
    std::vector<Matrix> correction;
    kernelGradientCorrections(scene.particles, scene.neighbours, correction);
    int bulk = 0;
    for (std::size_t i = 0; i < scene.particles.size(); ++i) {
        if (!inBulk(scene.particles.position[i], scene.kernel.support())) continue;
        ++bulk;
        // L = M^-1 with M = m I, m = 0.974 (Wendland C2, 2D, h = 1.3 dx; testSolverWalls).
        const Matrix& L = correction[i];
        EXPECT_NEAR(1 / L(0, 0), 0.974, 0.001);
        EXPECT_NEAR(L(0, 0), L(1, 1), entryRoundOff);
        EXPECT_NEAR(L(0, 1), 0, entryRoundOff);
    }
    EXPECT_GT(bulk, 25);
}

TEST(KernelCorrection, TheCorrectedPressureForceOfALinearFieldIsExactInTheBulk) {
    for (PairStorage storage : {PairStorage::bothSides, PairStorage::once}) {
        test::ParticleScene2D scene = block(10, 0, storage);
        setLinearPressure(scene);
        const std::vector<Vector> plain = accelerationsOf(scene, false);
        const std::vector<Vector> corrected = accelerationsOf(scene, true);
        const Vector exact = -pressureGradient / rho0;  // du/dt = -grad p / rho
        // The plain force is 2.6% short; the corrected one exact to round-off.
        EXPECT_NEAR(largestBulkError(scene, plain, exact), 0.026, 0.002);
        EXPECT_LT(largestBulkError(scene, corrected, exact), exactSumRoundOff);
    }
}

TEST(KernelCorrection, NoCorrectionAtAFreeSurfaceTheFullOneBelowIt) {
    // The top rows of the block: lambda(M) falls below 0.75 on the surface row.
    test::ParticleScene2D scene = block(10, 0, PairStorage::bothSides);
    std::vector<Matrix> correction;
    kernelGradientCorrections(scene.particles, scene.neighbours, correction);
    const double support = scene.kernel.support();
    int surface = 0, full = 0;
    for (std::size_t i = 0; i < scene.particles.size(); ++i) {
        const Vector x = scene.particles.position[i];
        // Away from the sides, and the upper half only (the bottom row is a surface too).
        if (std::abs(x.x()) > 10 * dx - support - 0.5 * dx || x.y() < 0) continue;
        const double depth = 10 * dx - x.y();
        if (depth < 0.5 * dx) {
            ++surface;
            EXPECT_LT((correction[i] - Matrix::Identity()).norm(), 1e-15) << "surface particle at " << x.transpose();
        } else if (depth > support + 0.5 * dx) {
            ++full;
            EXPECT_NEAR(1 / correction[i](1, 1), 0.974, 0.001) << "at depth " << depth / dx << " dx";
        } else {
            // Between: a blend, no larger than the full correction and no smaller than none.
            EXPECT_GE(correction[i](1, 1), 1 - 1e-12);
            EXPECT_LE(correction[i](1, 1), 1 / 0.9 + 1e-12);
        }
    }
    EXPECT_GT(surface, 5);
    EXPECT_GT(full, 5);
}

TEST(KernelCorrection, PairForcesStayAntisymmetric) {
    // A disordered block: L_i differs from particle to particle, (L_i + L_j) / 2 keeps each
    // pair's forces equal and opposite, so the total force m_i a_i sums to zero.
    for (PairStorage storage : {PairStorage::bothSides, PairStorage::once}) {
        test::ParticleScene2D scene = block(8, 0.2, storage);
        setLinearPressure(scene);
        const std::vector<Vector> corrected = accelerationsOf(scene, true);
        Vector total = Vector::Zero();
        double scale = 0;
        for (std::size_t i = 0; i < scene.particles.size(); ++i) {
            total += scene.particles.mass[i] * corrected[i];
            scale += scene.particles.mass[i] * corrected[i].norm();
        }
        EXPECT_LT(total.norm(), entryRoundOff * scale);
        EXPECT_GT(scale, 0);
    }
}

std::vector<Real> densityRatesOf(test::ParticleScene2D& scene, bool corrected) {
    InteractionParameters parameters;
    parameters.h = scene.kernel.h;
    std::vector<Matrix> correction;
    if (corrected) {
        kernelGradientCorrections(scene.particles, scene.neighbours, correction);
        densityRates<2, DensityDiffusionModel::none, WallDensity::continuity, true>(scene.particles, scene.neighbours,
                                                                                   parameters, {}, correction.data());
    } else {
        densityRates<2, DensityDiffusionModel::none>(scene.particles, scene.neighbours, parameters);
    }
    return scene.particles.densityRate;
}

TEST(KernelCorrection, TheCorrectedContinuityRateOfALinearVelocityIsExactInTheBulk) {
    // u = A x, div u = trace A: drho/dt = -rho0 trace A.
    Matrix velocityGradient;
    velocityGradient << 0.3, -0.2, 0.5, 0.1;
    for (PairStorage storage : {PairStorage::bothSides, PairStorage::once}) {
        test::ParticleScene2D scene = block(10, 0, storage);
        for (std::size_t i = 0; i < scene.particles.size(); ++i)
            scene.particles.velocity[i] = velocityGradient * scene.particles.position[i];
        const std::vector<Real> plain = densityRatesOf(scene, false);
        const std::vector<Real> corrected = densityRatesOf(scene, true);
        const Real exact = Real(-rho0) * velocityGradient.trace();
        EXPECT_NEAR(largestBulkError(scene, plain, exact), 0.026, 0.002);
        EXPECT_LT(largestBulkError(scene, corrected, exact), exactSumRoundOff);
    }
}

TEST(KernelCorrection, ThePressureWorkBalancesTheCompressionWork) {
    // Semi-discrete energy: d/dt [sum m u^2 / 2] from the pressure force plus
    // d/dt [sum m e(rho)] = sum m p / rho^2 drho/dt cancel pair by pair when both equations
    // take the same antisymmetric gradient; with the correction in the momentum equation
    // alone they do not. A disordered block, random velocities and pressures.
    std::mt19937 random(11);
    std::uniform_real_distribution<double> unit(-1, 1);
    test::ParticleScene2D scene = block(8, 0.2, PairStorage::once);
    for (std::size_t i = 0; i < scene.particles.size(); ++i) {
        scene.particles.velocity[i] = Vector(unit(random), unit(random));
        scene.particles.pressure[i] = 1000 * (1 + 0.5 * unit(random));
        scene.particles.density[i] = rho0 * (1 + 0.01 * unit(random));
    }
    const auto balance = [&](bool correctedContinuity) {
        const std::vector<Vector> a = accelerationsOf(scene, true);
        const std::vector<Real> rate = densityRatesOf(scene, correctedContinuity);
        double kinetic = 0, internal = 0, scale = 0;
        for (std::size_t i = 0; i < scene.particles.size(); ++i) {
            const double m = scene.particles.mass[i], rho = scene.particles.density[i];
            kinetic += m * scene.particles.velocity[i].dot(a[i]);
            internal += m * scene.particles.pressure[i] / (rho * rho) * rate[i];
            scale += std::abs(m * scene.particles.velocity[i].dot(a[i]));
        }
        return std::abs(kinetic + internal) / scale;
    };
    EXPECT_LT(balance(true), entryRoundOff);
    EXPECT_GT(balance(false), 1e-4) << "the test would not see a continuity equation left uncorrected";
}

}  // namespace
}  // namespace meniscus

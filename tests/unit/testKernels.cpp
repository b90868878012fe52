// Kernels, all four in 2D and 3D: the integral of W over its support is 1 (a fine midpoint
// quadrature in polar/spherical shells), dW/dr matches a central finite difference, W and
// dW/dr vanish at the support radius and are continuous where the pieces meet, W is positive
// and decreasing inside the support, and on a square lattice of spacing dx with h = 1.3 dx
// the discrete sums sum_j V_j W_ij and sum_j V_j grad W_ij are close to 1 and 0.
#include "sph/Kernels.hpp"
#include "support/RoundOff.hpp"

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

using namespace meniscus;

namespace {

template <class Kernel, int Dim>
double integral(const Kernel& kernel) {
    const int shells = 200000;
    const double dr = kernel.support() / shells;
    double sum = 0;
    for (int k = 0; k < shells; ++k) {
        const double r = (k + 0.5) * dr;
        const double measure = Dim == 2 ? 2 * std::numbers::pi * r : 4 * std::numbers::pi * r * r;
        sum += kernel.value(r) * measure * dr;
    }
    return sum;
}

// The q where the polynomial pieces of a kernel meet (the support excluded).
template <class Kernel>
std::vector<double> pieceBoundaries() {
    if constexpr (std::is_same_v<Kernel, CubicSpline<2>> || std::is_same_v<Kernel, CubicSpline<3>>)
        return {1.0};
    else if constexpr (std::is_same_v<Kernel, QuinticSpline<2>> || std::is_same_v<Kernel, QuinticSpline<3>>)
        return {1.0, 2.0};
    else
        return {};  // Wendland kernels are one polynomial up to the support
}

// The distance in q from q to the nearest end of its polynomial piece (a piece boundary or the
// support), at most 0.5: the scale on which the piece's polynomial varies there.
template <class Kernel>
double pieceScale(double q) {
    double scale = std::min(0.5, Kernel::supportFactor - q);
    for (double boundary : pieceBoundaries<Kernel>()) scale = std::min(scale, std::abs(q - boundary));
    return scale;
}

template <class Kernel>
void checkDerivative(const Kernel& kernel) {
    // Inside each piece of every kernel (pieces meet at q = 1, 2; supports are 2 and 3).
    for (double q : {0.1, 0.5, 0.9, 1.1, 1.5, 1.9, 2.1, 2.5, 2.9}) {
        if (q >= Kernel::supportFactor) continue;
        const double r = q * kernel.h;
        // The fourth-order central difference (-W(r+2s) + 8 W(r+s) - 8 W(r-s) + W(r-2s)) / 12s,
        // truncation s^4/30 W^(5). The step: 1e-6 h in double (truncation and round-off both
        // far below the 1e-6 tolerance). In float, whose spacing at r = h is 1.2e-7 h, 1e-6 h
        // is not a step; there s = 0.05 pieceScale h: the truncation goes as (s/pieceScale)^4
        // near a piece's end (W ~ (q_end - q)^n there) and the round-off as eps W/(s W'), so
        // both stay small against the slope at every q; measured in float (all kernels, 2D
        // and 3D, -O3 -march=native and -O1): at most 2.9e-5 of the slope (243 ulps, quintic
        // at q = 0.1, round-off), within the floor of 2048 ulps. (The second-order difference
        // at eps^(1/3) h gave 1e-3..5e-3 near the support: its truncation.)
        const double step = (test::realIsFloat ? 0.05 * pieceScale<Kernel>(q) : 1e-6) * kernel.h;
        const auto w = [&](double x) { return static_cast<double>(kernel.value(x)); };
        const double difference = (-w(r + 2 * step) + 8 * w(r + step) - 8 * w(r - step) + w(r - 2 * step)) / (12 * step);
        EXPECT_NEAR(kernel.derivative(r), difference, test::roundOffFloor(1e-6, 2048) * std::abs(difference) + 1e-9)
            << Kernel::name << " at q = " << q;
    }
}

// W and dW/dr at the support radius and just outside it are zero; just inside they are
// small on the scale of W(0) and W(0)/h (the kernel goes to zero, it does not jump).
template <class Kernel>
void checkSupport(const Kernel& kernel) {
    const double scale = kernel.value(0), slopeScale = scale / kernel.h;
    EXPECT_NEAR(kernel.value(kernel.support()), 0.0, 1e-14 * scale) << Kernel::name;
    EXPECT_NEAR(kernel.derivative(kernel.support()), 0.0, 1e-14 * slopeScale) << Kernel::name;
    EXPECT_EQ(kernel.value(kernel.support() * (1 + 1e-12)), 0.0) << Kernel::name;
    EXPECT_EQ(kernel.derivative(kernel.support() * (1 + 1e-12)), 0.0) << Kernel::name;
    EXPECT_LT(kernel.value(kernel.support() * (1 - 1e-6)), 1e-9 * scale) << Kernel::name;
    EXPECT_LT(std::abs(kernel.derivative(kernel.support() * (1 - 1e-6))), 1e-9 * slopeScale) << Kernel::name;
}

template <class Kernel>
void checkContinuity(const Kernel& kernel) {
    const double scale = kernel.value(0), slopeScale = scale / kernel.h;
    for (double q : pieceBoundaries<Kernel>()) {
        const double below = q * kernel.h * (1 - 1e-12), above = q * kernel.h * (1 + 1e-12);
        EXPECT_NEAR(kernel.value(below), kernel.value(above), 1e-10 * scale) << Kernel::name << " at q = " << q;
        EXPECT_NEAR(kernel.derivative(below), kernel.derivative(above), 1e-10 * slopeScale)
            << Kernel::name << " at q = " << q;
    }
}

template <class Kernel>
void checkPositiveAndDecreasing(const Kernel& kernel) {
    const int samples = 3000;
    double previous = kernel.value(0);
    EXPECT_GT(previous, 0) << Kernel::name;
    EXPECT_EQ(kernel.derivative(0), 0.0) << Kernel::name;  // smooth at the centre
    for (int k = 1; k < samples; ++k) {
        const double r = kernel.support() * k / samples;
        const double w = kernel.value(r);
        EXPECT_GT(w, 0) << Kernel::name << " at q = " << r / kernel.h;
        EXPECT_LT(w, previous) << Kernel::name << " at q = " << r / kernel.h;
        EXPECT_LT(kernel.derivative(r), 0) << Kernel::name << " at q = " << r / kernel.h;
        previous = w;
    }
}

template <class Kernel>
void checkAll(double h) {
    const Kernel kernel(h);
    checkDerivative(kernel);
    checkSupport(kernel);
    checkContinuity(kernel);
    checkPositiveAndDecreasing(kernel);
}

struct LatticeSums {
    double sum;                // sum_j V_j W_ij
    Eigen::Vector2d gradient;  // sum_j V_j grad_i W_ij
    double gradientScale;      // sum_j V_j |grad_i W_ij|, the scale gradient is small against
};

// Sums over all nodes of the square lattice dx Z^2 within the support of the point x.
template <class Kernel>
LatticeSums latticeSums(const Kernel& kernel, double dx, const Eigen::Vector2d& x) {
    const int reach = static_cast<int>(std::ceil(kernel.support() / dx)) + 1;
    LatticeSums sums{0, Eigen::Vector2d::Zero(), 0};
    for (int i = -reach; i <= reach; ++i)
        for (int j = -reach; j <= reach; ++j) {
            const Eigen::Vector2d rij = x - dx * Eigen::Vector2d(i, j);
            const double r = rij.norm();
            sums.sum += dx * dx * kernel.value(r);
            if (r > 0) {
                const double derivative = kernel.derivative(r);
                sums.gradient += dx * dx * derivative / r * rij;
                sums.gradientScale += dx * dx * std::abs(derivative);
            }
        }
    return sums;
}

// Partition of unity on a lattice with h = 1.3 dx, at a lattice node (the particle's own
// position, self term included) and at points between nodes. The tolerances hold with a
// margin over what the kernels give (worst over a 0.05 dx scan of the unit cell, sum - 1 and
// |gradient| / gradientScale): cubic 0.11% and 0.3%, quintic 0.006% and 0.02%,
// wendlandC2 1.05% (at a node) and 2.1%, wendlandC4 0.85% and 1.6%. Wendland kernels
// are known to need more neighbours for a small density error (Dehnen & Aly 2012), so
// wendlandC2 gets 1.5% where the others get 1%.
template <class Kernel>
void checkLattice(double sumTolerance) {
    const double dx = 0.01;
    const Kernel kernel(1.3 * dx);
    const LatticeSums node = latticeSums(kernel, dx, Eigen::Vector2d::Zero());
    EXPECT_NEAR(node.sum, 1.0, sumTolerance) << Kernel::name << " at a node";
    // At a node the lattice is symmetric: the gradient cancels to rounding.
    EXPECT_LT(node.gradient.norm(), 1e-12 * node.gradientScale) << Kernel::name << " at a node";
    for (const auto& [a, b] : {std::pair{0.5, 0.0}, std::pair{0.5, 0.5}, std::pair{0.3, 0.17},
                               std::pair{0.25, 0.4}}) {
        const LatticeSums between = latticeSums(kernel, dx, dx * Eigen::Vector2d(a, b));
        EXPECT_NEAR(between.sum, 1.0, sumTolerance) << Kernel::name << " at (" << a << ", " << b << ") dx";
        EXPECT_LT(between.gradient.norm(), 0.03 * between.gradientScale)
            << Kernel::name << " at (" << a << ", " << b << ") dx";
    }
}

}  // namespace

// The quadrature's sum of W: 1e-8 in double, a few of float's ulps of 1 (the sum's round-off).
constexpr double normalisationTolerance = test::roundOffFloor(1e-8, 4);

TEST(Kernels, AllAreNormalisedIn2DAnd3D) {
    EXPECT_NEAR((integral<CubicSpline<2>, 2>(CubicSpline<2>(0.013))), 1.0, normalisationTolerance);
    EXPECT_NEAR((integral<CubicSpline<3>, 3>(CubicSpline<3>(0.7))), 1.0, normalisationTolerance);
    EXPECT_NEAR((integral<QuinticSpline<2>, 2>(QuinticSpline<2>(0.013))), 1.0, normalisationTolerance);
    EXPECT_NEAR((integral<QuinticSpline<3>, 3>(QuinticSpline<3>(0.7))), 1.0, normalisationTolerance);
    EXPECT_NEAR((integral<WendlandC2<2>, 2>(WendlandC2<2>(0.013))), 1.0, normalisationTolerance);
    EXPECT_NEAR((integral<WendlandC2<3>, 3>(WendlandC2<3>(0.7))), 1.0, normalisationTolerance);
    EXPECT_NEAR((integral<WendlandC4<2>, 2>(WendlandC4<2>(0.013))), 1.0, normalisationTolerance);
    EXPECT_NEAR((integral<WendlandC4<3>, 3>(WendlandC4<3>(0.7))), 1.0, normalisationTolerance);
}

TEST(Kernels, DerivativeSupportContinuityAndShape) {
    checkAll<CubicSpline<2>>(0.02);
    checkAll<CubicSpline<3>>(0.02);
    checkAll<QuinticSpline<2>>(0.02);
    checkAll<QuinticSpline<3>>(0.02);
    checkAll<WendlandC2<2>>(0.02);
    checkAll<WendlandC2<3>>(0.02);
    checkAll<WendlandC4<2>>(0.02);
    checkAll<WendlandC4<3>>(0.02);
}

TEST(Kernels, LatticeSumsAreOneAndZeroIn2D) {
    checkLattice<CubicSpline<2>>(0.01);
    checkLattice<QuinticSpline<2>>(0.01);
    checkLattice<WendlandC2<2>>(0.015);
    checkLattice<WendlandC4<2>>(0.01);
}

TEST(Kernels, NamesSupportFactorsAndDispatch) {
    EXPECT_EQ(kernelNames(), (std::vector<std::string>{"cubicSpline", "quinticSpline", "wendlandC2", "wendlandC4"}));
    EXPECT_EQ(kernelSupportFactor("cubicSpline"), 2.0);
    EXPECT_EQ(kernelSupportFactor("quinticSpline"), 3.0);
    EXPECT_EQ(kernelSupportFactor("wendlandC2"), 2.0);
    EXPECT_EQ(kernelSupportFactor("wendlandC4"), 2.0);
    EXPECT_THROW(kernelSupportFactor("gaussian"), FatalError);
    for (const std::string& name : kernelNames()) {
        const std::string found2 = visitKernel<2>(name, []<class K>(std::type_identity<K>) { return std::string(K::name); });
        const std::string found3 = visitKernel<3>(name, []<class K>(std::type_identity<K>) { return std::string(K::name); });
        EXPECT_EQ(found2, name);
        EXPECT_EQ(found3, name);
    }
    // The wall-layer count meniscusGen derives: ceil(supportFactor hOverDx), 1.3 -> 3 and 4;
    // an exact 2 x 1.5 = 3 stays 3.
    EXPECT_EQ(std::ceil(kernelSupportFactor("wendlandC2") * 1.3 - 1e-9), 3.0);
    EXPECT_EQ(std::ceil(kernelSupportFactor("quinticSpline") * 1.3 - 1e-9), 4.0);
    EXPECT_EQ(std::ceil(kernelSupportFactor("cubicSpline") * 1.5 - 1e-9), 3.0);
}

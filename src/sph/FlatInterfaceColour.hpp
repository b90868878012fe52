#pragma once
// The smoothed colour of a flat interface, c(d) = integral over the fluid half-space of
// W(|x - y|) dy at the depth d of x below the interface, and its inverse: how deep below
// the interface a particle is whose kernel sum sum_j V_j W_ij is c.
//
// With the fluid on one side of a plane, c(d) = 1/2 + integral_0^d W1(t) dt, where
// W1(t) = integral of W over the plane at distance t (the kernel projected on the
// normal; c(0) = 1/2 for a symmetric kernel, c(d) = 1 from the support radius on). csf's
// interface curvature (sph/SurfaceTension.hpp) uses the inverse: a particle's curvature is
// that of the level surface through it, and the interface's is found one depth further out.
// The table is built once from the kernel by quadrature and normalised so that c(support)
// is exactly 1 (the kernel's own normalisation is checked in testCsfInterfaceCurvature).

#include "core/Real.hpp"
#include "core/Simpson.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

namespace meniscus {

template <int Dim>
class FlatInterfaceColour {
public:
    static constexpr int intervals = 400;  // of the depth table, and of each projection's quadrature

    template <class Kernel>
    explicit FlatInterfaceColour(const Kernel& kernel) : support_(kernel.support()), step_(support_ / intervals) {
        // W1 at the table's depths, by Simpson's rule over the plane's radius rho:
        // 2D: 2 int_0^a W(sqrt(t^2 + rho^2)) drho; 3D: 2 pi int_0^a W(sqrt(t^2 + rho^2)) rho drho,
        // a = sqrt(support^2 - t^2).
        std::vector<double> projected(intervals + 1);
        for (int k = 0; k <= intervals; ++k) {
            const double t = k * double(step_);
            const double reach = std::sqrt(std::max(0.0, double(support_) * double(support_) - t * t));
            const auto integrand = [&](double rho) {
                const double w = double(kernel.value(Real(std::sqrt(t * t + rho * rho))));
                return Dim == 2 ? w : w * rho;
            };
            projected[k] = (Dim == 2 ? 2.0 : 2.0 * std::numbers::pi) * simpsonIntegral(integrand, 0.0, reach, intervals);
        }
        // c(d) - 1/2 by the trapezoidal rule on the table (W1 is smooth and the step is
        // support / 400: its error is far below the particles' own).
        std::vector<double> half(intervals + 1, 0.0);
        for (int k = 1; k <= intervals; ++k)
            half[k] = half[k - 1] + 0.5 * double(step_) * (projected[k - 1] + projected[k]);
        unnormalisedHalf_ = half[intervals];
        colour_.resize(intervals + 1);
        for (int k = 0; k <= intervals; ++k) colour_[k] = Real(0.5 + 0.5 * half[k] / half[intervals]);
    }

    // c(d) for a depth d >= 0 below the interface (1 from the support on).
    Real colour(Real depth) const {
        if (depth >= support_) return Real(1);
        if (depth < 0) return Real(1) - colour(-depth);
        const Real position = depth / step_;
        const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(position), intervals - 1);
        const Real fraction = position - Real(k);
        return colour_[k] + fraction * (colour_[k + 1] - colour_[k]);
    }

    // The signed depth below a flat interface at which the colour is c: 0 at 1/2, the support
    // radius at 1 and beyond, negative (outside) below 1/2, down to minus the support.
    Real depth(Real c) const {
        if (c < Real(0.5)) return -depth(Real(1) - c);
        if (c >= Real(1)) return support_;
        const auto above = std::upper_bound(colour_.begin(), colour_.end(), c);
        const std::size_t k = static_cast<std::size_t>(above - colour_.begin()) - 1;  // colour_[k] <= c
        if (k >= intervals) return support_;
        const Real fraction = (c - colour_[k]) / (colour_[k + 1] - colour_[k]);
        return (Real(k) + fraction) * step_;
    }

    // 2 int_0^support W1: 1 for a kernel normalised to 1 (before this table's normalisation).
    double projectedIntegral() const { return 2 * unnormalisedHalf_; }

private:
    Real support_, step_;
    std::vector<Real> colour_;
    double unnormalisedHalf_ = 0;
};

}  // namespace meniscus

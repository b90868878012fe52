#pragma once
// The smallest eigenvalue of a kernel moment matrix: the free-surface detection of particle
// shifting (sph/ParticleShifting.hpp) and the blend of the kernel-gradient correction
// (sph/KernelCorrection.hpp) both read it.

#include "core/Real.hpp"

#include <Eigen/Dense>  // determinant

#include <algorithm>
#include <cmath>
#include <numbers>

namespace meniscus {

// The smallest eigenvalue of a symmetric 2x2 or 3x3 matrix, in closed form (3D: the
// trigonometric solution of the characteristic cubic, Smith 1961, Commun. ACM 4:168).
// Not Eigen's SelfAdjointEigenSolver: its AVX-512 path trips gcc 12's maybe-uninitialized
// warning, an error in this build.
template <int Dim>
Real smallestEigenvalue(const Eigen::Matrix<Real, Dim, Dim>& a) {
    if constexpr (Dim == 1) {
        return a(0, 0);
    } else if constexpr (Dim == 2) {
        const Real mean = Real(0.5) * (a(0, 0) + a(1, 1)), half = Real(0.5) * (a(0, 0) - a(1, 1));
        const Real offDiagonal = Real(0.5) * (a(0, 1) + a(1, 0));
        return mean - std::sqrt(half * half + offDiagonal * offDiagonal);
    } else {
        const Eigen::Matrix<Real, 3, 3> s = Real(0.5) * (a + a.transpose());
        const Real offDiagonal = s(0, 1) * s(0, 1) + s(0, 2) * s(0, 2) + s(1, 2) * s(1, 2);
        const Real q = s.trace() / Real(3);
        const Real p2 = (s(0, 0) - q) * (s(0, 0) - q) + (s(1, 1) - q) * (s(1, 1) - q) +
                          (s(2, 2) - q) * (s(2, 2) - q) + Real(2) * offDiagonal;
        if (!(p2 > 0)) return q;  // a multiple of the identity
        const Real p = std::sqrt(p2 / Real(6));
        const Real r = std::clamp(((s - q * Eigen::Matrix<Real, 3, 3>::Identity()) / p).determinant() / Real(2), Real(-1), Real(1));
        const Real phi = std::acos(r) / Real(3);
        return q + Real(2) * p * std::cos(phi + Real(2.0 * std::numbers::pi / 3.0));
    }
}

}  // namespace meniscus

#pragma once
// The free-surface particles of a set: those whose kernel sum over the set,
// sum_j V_j W_ij (V_j = m_j / rho_j, j = i included), falls below a threshold. The sum is 1
// in the bulk of a lattice (1.0105 for Wendland C2 at h = 1.3 dx: the lattice's quadrature)
// and drops towards 1/2 where the support is cut by the surface (the summation-density
// deficit of SummationDensity.hpp). Measured on a lattice disc of radius 20 dx (Wendland C2,
// h = 1.3 dx): 0.67 to 0.96 for the particles within dx of the rim, 0.956 or more further
// in, so the default 0.9 flags most of the outer layer and nothing inside it. Counting
// only the set's own particles, the layer next to a wall is flagged too: contactAngle
// leaves it out by its height.

#include "post/KernelFunction.hpp"
#include "sph/Snapshot.hpp"

#include <vector>

namespace meniscus {

constexpr double defaultSurfaceThreshold = 0.9;

// The smoothing length over the spacing at which both thresholds here were measured. With a
// wider support the sums fall below them deeper in: at h = 2.0 dx the kernel sum flags part
// of the second layer too (lattice caps, tests/unit/testFunctionObjectsWall.cpp), so a fit
// through the "surface" reads a radius up to 6% small. contactAngle detects its surface with
// the case's kernel at this h/dx, whatever the case's own.
constexpr double surfaceThresholdsHOverDx = 1.3;

// The kernel sum of each particle of `particles` over `particles` (in their order).
std::vector<double> kernelSums(const Snapshot& snapshot, const KernelFunction& kernel,
                               const std::vector<std::size_t>& particles);

// The particles of `particles` whose kernel sum is below `threshold`.
std::vector<std::size_t> freeSurfaceParticles(const Snapshot& snapshot, const KernelFunction& kernel,
                                              const std::vector<std::size_t>& particles,
                                              double threshold = defaultSurfaceThreshold);

// The colour gradient over the set, grad c_i = sum_j V_j grad_i W_ij (Brackbill, Kothe &
// Zemach 1992), one per particle of `particles`: into the fluid, of magnitude the surface
// delta (one-sided at a free surface).
std::vector<Eigen::Vector3d> colourGradients(const Snapshot& snapshot, const KernelFunction& kernel,
                                             const std::vector<std::size_t>& particles);

// The particles whose colour gradient over the set, h |sum_j V_j grad_i W_ij|, exceeds
// `threshold`. The kernel sum misses the surface of a drop held by Akinci's cohesion: its
// surface layer packs to about 0.65 dx along the surface and the sum stays near 1 there.
// The gradient does not (a one-sided support): measured on a 2D akinci drop on a wall at
// R/dx = 10 (wendlandC2, h = 1.3 dx), 0.53 to 0.77 on the outer layer, 0.23 to 0.31 on the
// one inside it and below 0.12 further in, hence the default 0.4.
constexpr double defaultSurfaceGradientThreshold = 0.4;
std::vector<std::size_t> colourGradientSurfaceParticles(const Snapshot& snapshot, const KernelFunction& kernel,
                                                        const std::vector<std::size_t>& particles,
                                                        double threshold = defaultSurfaceGradientThreshold);

}  // namespace meniscus

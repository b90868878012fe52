#pragma once
// The surface of a drop as the level 1/2 of its SPH colour field
//     c(x) = sum_j V_j W(|x - x_j|, h_m),   V_j = m_j / rho_j,
// located along fixed rays from a centre: the radius of the drop in each direction, to a
// fraction of the particle spacing and independent of the case's kernel. The colour field
// of the particles and its 1/2 level as the interface is the colour function of Brackbill,
// Kothe & Zemach (1992) smoothed by the SPH kernel; Mueller, Charypar & Gross (2003,
// Particle-based fluid simulation for interactive applications, SCA) render a free surface
// as an iso-surface of the same smoothed colour field. Measuring a drop's radius
// by its crossings along rays is ours.
//
// h_m = 1.3 dx with Wendland C2 (support 2.6 dx), dx = (mean V_j)^(1/Dim) from the drop's own
// particle volumes, whatever the case's kernel and h: the project's default kernel, whose
// lattice sum is flat inside (1.0105, FreeSurface.hpp). Measured on a lattice sphere of
// R/dx 6.2 (testColourLevelSurface.cpp) at h_m = 1.0 / 1.3 / 1.6 / 2.0 dx: asphericity
// 2.4 / 1.8 / 1.5 / 1.2%, mean radius -0.06 / -0.09 / -0.13 / -0.20 dx from R: a wider kernel
// rounds the lattice more but shrinks the level by the curvature and smooths short modes.

#include "sph/Snapshot.hpp"

#include <Eigen/Core>

#include <vector>

namespace meniscus {

constexpr double colourLevelSmoothing = 1.3;  // h_m / dx
constexpr int colourLevelRays2D = 360;        // equally spaced angles
constexpr int colourLevelRays3D = 400;        // a Fibonacci sphere: equal areas

// `count` unit directions: equally spaced angles (k + 1/2) 2 pi / count in the x-y plane in
// 2D; in 3D the Fibonacci sphere z_k = 1 - (2k + 1)/count, azimuth k times the golden angle,
// each direction the centre of an equal area of the sphere.
std::vector<Eigen::Vector3d> rayDirections(int dimensions, int count);

// The radius at which c(centre + r d) falls through 1/2 for each direction d: the outermost
// crossing, found by walking in from where c is 0 (beyond every particle's support) in
// steps of dx/2 and then by bisection to 1e-5 dx. 0 for a ray with no crossing (a centre
// outside the fluid seen along that ray). `smoothing` is h_m / dx.
std::vector<double> colourLevelRadii(const Snapshot& snapshot, const std::vector<std::size_t>& particles,
                                     const Eigen::Vector3d& centre, const std::vector<Eigen::Vector3d>& directions,
                                     double smoothing = colourLevelSmoothing);

struct ColourLevelShape {
    double meanRadius = 0;
    double asphericity = 0;  // std / mean of the radii
};

// The mean and std/mean of the radii over colourLevelRays2D or colourLevelRays3D directions.
ColourLevelShape colourLevelShape(const Snapshot& snapshot, const std::vector<std::size_t>& particles,
                                  const Eigen::Vector3d& centre, double smoothing = colourLevelSmoothing);

// The mean and std/mean of a set of radii (equal weights).
ColourLevelShape radiusStatistics(const std::vector<double>& radii);

}  // namespace meniscus

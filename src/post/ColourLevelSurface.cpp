#include "post/ColourLevelSurface.hpp"

#include "post/KernelFunction.hpp"
#include "post/PointNeighbours.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace meniscus {

std::vector<Eigen::Vector3d> rayDirections(int dimensions, int count) {
    std::vector<Eigen::Vector3d> directions;
    directions.reserve(count);
    const double goldenAngle = std::numbers::pi * (3 - std::sqrt(5.0));
    for (int k = 0; k < count; ++k) {
        if (dimensions == 2) {
            const double angle = 2 * std::numbers::pi * (k + 0.5) / count;
            directions.emplace_back(std::cos(angle), std::sin(angle), 0);
        } else {
            const double z = 1 - (2.0 * k + 1) / count;
            const double ring = std::sqrt(std::max(0.0, 1 - z * z));
            const double azimuth = k * goldenAngle;
            directions.emplace_back(ring * std::cos(azimuth), ring * std::sin(azimuth), z);
        }
    }
    return directions;
}

std::vector<double> colourLevelRadii(const Snapshot& snapshot, const std::vector<std::size_t>& particles,
                                     const Eigen::Vector3d& centre, const std::vector<Eigen::Vector3d>& directions,
                                     double smoothing) {
    const int dims = snapshot.dimensions;
    const std::size_t rays = directions.size();
    std::vector<double> radii(rays, 0.0);
    if (particles.empty() || rays == 0) return radii;

    std::vector<Eigen::Vector3d> sources;
    std::vector<double> volumes;
    sources.reserve(particles.size());
    volumes.reserve(particles.size());
    double totalVolume = 0;
    for (const std::size_t i : particles) {
        sources.push_back(snapshot.position[i]);
        volumes.push_back(snapshot.mass[i] / snapshot.density[i]);
        totalVolume += volumes.back();
    }
    const double dx = std::pow(totalVolume / static_cast<double>(particles.size()), 1.0 / dims);
    const KernelFunction kernel("wendlandC2", dims, smoothing * dx);
    const double support = kernel.support();

    // c at centre + r_k d_k for the rays in `open`.
    auto colourAlong = [&](const std::vector<std::size_t>& open, const std::vector<double>& r) {
        std::vector<Eigen::Vector3d> points;
        points.reserve(open.size());
        for (std::size_t n = 0; n < open.size(); ++n) points.push_back(centre + r[n] * directions[open[n]]);
        std::vector<double> colour(open.size(), 0.0);
        forEachPairWithin(points, sources, support, dims,
                          [&](std::size_t q, std::size_t s, const Eigen::Vector3d&, double distance) {
                              colour[q] += volumes[s] * kernel.value(distance);
                          });
        return colour;
    };

    // Beyond the largest projection of a particle on d plus the support, c is 0 along d.
    std::vector<double> outside(rays, 0.0), inside(rays, 0.0);
    for (std::size_t k = 0; k < rays; ++k) {
        double reach = 0;
        for (const auto& x : sources) reach = std::max(reach, (x - centre).dot(directions[k]));
        outside[k] = reach + support;
    }

    // Walk in by dx/2 until c reaches 1/2: the outermost crossing lies in the last step.
    const double step = 0.5 * dx;
    std::vector<std::size_t> open(rays), bracketed;
    for (std::size_t k = 0; k < rays; ++k) open[k] = k;
    while (!open.empty()) {
        std::vector<double> r(open.size());
        for (std::size_t n = 0; n < open.size(); ++n) r[n] = outside[open[n]] - step;
        const std::vector<double> colour = colourAlong(open, r);
        std::vector<std::size_t> still;
        for (std::size_t n = 0; n < open.size(); ++n) {
            const std::size_t k = open[n];
            if (colour[n] >= 0.5) {
                inside[k] = r[n];
                bracketed.push_back(k);
            } else if (r[n] <= 0) {
                radii[k] = 0;  // no crossing on this ray
            } else {
                outside[k] = r[n];
                still.push_back(k);
            }
        }
        open.swap(still);
    }

    // Bisection on [inside, outside], c(inside) >= 1/2 > c(outside), to 2^-17 dx.
    for (int iteration = 0; iteration < 16 && !bracketed.empty(); ++iteration) {
        std::vector<double> middle(bracketed.size());
        for (std::size_t n = 0; n < bracketed.size(); ++n)
            middle[n] = 0.5 * (inside[bracketed[n]] + outside[bracketed[n]]);
        const std::vector<double> colour = colourAlong(bracketed, middle);
        for (std::size_t n = 0; n < bracketed.size(); ++n)
            (colour[n] >= 0.5 ? inside : outside)[bracketed[n]] = middle[n];
    }
    for (const std::size_t k : bracketed) radii[k] = 0.5 * (inside[k] + outside[k]);
    return radii;
}

ColourLevelShape radiusStatistics(const std::vector<double>& radii) {
    ColourLevelShape shape;
    if (radii.empty()) return shape;
    double sum = 0, sum2 = 0;
    for (const double r : radii) {
        sum += r;
        sum2 += r * r;
    }
    const double n = static_cast<double>(radii.size());
    shape.meanRadius = sum / n;
    if (shape.meanRadius > 0)
        shape.asphericity = std::sqrt(std::max(0.0, sum2 / n - shape.meanRadius * shape.meanRadius)) / shape.meanRadius;
    return shape;
}

ColourLevelShape colourLevelShape(const Snapshot& snapshot, const std::vector<std::size_t>& particles,
                                  const Eigen::Vector3d& centre, double smoothing) {
    const int count = snapshot.dimensions == 2 ? colourLevelRays2D : colourLevelRays3D;
    return radiusStatistics(
        colourLevelRadii(snapshot, particles, centre, rayDirections(snapshot.dimensions, count), smoothing));
}

}  // namespace meniscus

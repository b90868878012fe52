#pragma once
// Pairs of points closer than a radius: every query point against every source point, with
// the cell list of src/search. The cell list finds the neighbours of its own particles, so
// the queries are sorted in with the sources and only their source candidates are visited.
// The cells cover the sources' bounding box; a query outside it falls into a border cell,
// which stays correct (CellList.hpp), so a probe far from the fluid costs nothing extra.

#include "search/CellList.hpp"

#include <Eigen/Core>

#include <vector>

namespace meniscus {

namespace detail {

template <int Dim, class Visitor>
void forEachPairWithinDim(const std::vector<Eigen::Vector3d>& queries,
                          const std::vector<Eigen::Vector3d>& sources, double radius, Visitor& visit) {
    using Vector = Eigen::Matrix<double, Dim, 1>;
    if (sources.empty() || queries.empty()) return;
    std::vector<Vector> points;
    points.reserve(sources.size() + queries.size());
    Vector lower = sources.front().head<Dim>(), upper = lower;
    for (const auto& x : sources) {
        points.push_back(x.head<Dim>());
        lower = lower.cwiseMin(points.back());
        upper = upper.cwiseMax(points.back());
    }
    for (const auto& x : queries) points.push_back(x.head<Dim>());
    CellList<Dim, double> cells(lower, upper, radius, 1);
    cells.build(points);
    const std::size_t sourceCount = sources.size();
    const double radius2 = radius * radius;
    for (std::size_t q = 0; q < queries.size(); ++q) {
        const Vector& x = points[sourceCount + q];
        cells.forEachCandidate(sourceCount + q, [&](std::uint32_t s) {
            if (s >= sourceCount) return;
            const Vector offset = x - points[s];
            const double distance2 = offset.squaredNorm();
            if (distance2 >= radius2) return;
            Eigen::Vector3d offset3 = Eigen::Vector3d::Zero();
            offset3.head<Dim>() = offset;
            visit(q, static_cast<std::size_t>(s), offset3, std::sqrt(distance2));
        });
    }
}

}  // namespace detail

// visit(queryIndex, sourceIndex, query - source, distance) for every pair closer than
// `radius` (a query coinciding with a source is a pair at distance 0). Only the first
// `dimensions` components count.
template <class Visitor>
void forEachPairWithin(const std::vector<Eigen::Vector3d>& queries,
                       const std::vector<Eigen::Vector3d>& sources, double radius, int dimensions,
                       Visitor&& visit) {
    if (dimensions == 3) detail::forEachPairWithinDim<3>(queries, sources, radius, visit);
    else detail::forEachPairWithinDim<2>(queries, sources, radius, visit);
}

}  // namespace meniscus

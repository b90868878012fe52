#include "post/DropletShape.hpp"

#include "post/ColourLevelSurface.hpp"
#include "post/FreeSurface.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <numbers>

namespace meniscus {

DropletMeasures measureDropletBulk(const Snapshot& snapshot, const std::vector<std::size_t>& particles) {
    DropletMeasures result;
    const int dims = snapshot.dimensions;
    double mass = 0;
    for (const std::size_t i : particles) {
        const double volume = snapshot.mass[i] / snapshot.density[i];
        result.volume += volume;
        result.centroid += volume * snapshot.position[i];
        mass += snapshot.mass[i];
        result.velocity += snapshot.mass[i] * snapshot.velocity[i];
    }
    result.count = particles.size();
    if (particles.empty()) return result;
    result.centroid /= result.volume;
    result.velocity /= mass;
    result.radius = dims == 2 ? std::sqrt(result.volume / std::numbers::pi)
                              : std::cbrt(3 * result.volume / (4 * std::numbers::pi));

    Eigen::Matrix3d moment = Eigen::Matrix3d::Zero();
    for (const std::size_t i : particles) {
        const double volume = snapshot.mass[i] / snapshot.density[i];
        const Eigen::Vector3d offset = snapshot.position[i] - result.centroid;
        const double side = std::pow(volume, 1.0 / dims);
        moment += volume * (offset * offset.transpose() + side * side / 12 * Eigen::Matrix3d::Identity());
    }
    moment /= result.volume;
    // Eigenvalues in increasing order, in closed form (computeDirect); in 2D the z row and
    // column hold only the cell term and are left out.
    Eigen::Vector3d eigenvalues = Eigen::Vector3d::Zero();
    if (dims == 2) {
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver;
        solver.computeDirect(moment.topLeftCorner<2, 2>(), Eigen::EigenvaluesOnly);
        eigenvalues.head<2>() = solver.eigenvalues();
    } else {
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
        solver.computeDirect(moment, Eigen::EigenvaluesOnly);
        eigenvalues = solver.eigenvalues();
    }
    const double factor = dims == 2 ? 4.0 : 5.0;
    for (int k = 0; k < dims; ++k) result.semiAxes[k] = std::sqrt(factor * std::max(0.0, eigenvalues[dims - 1 - k]));
    return result;
}

DropletMeasures DropletShape::measure(const Snapshot& snapshot, const std::vector<std::size_t>& particles,
                                      const KernelFunction& kernel, double surfaceThreshold) {
    DropletMeasures result = measureDropletBulk(snapshot, particles);
    if (!particles.empty()) {
        const ColourLevelShape level = colourLevelShape(snapshot, particles, result.centroid);
        result.colourLevelRadius = level.meanRadius;
        result.colourLevelAsphericity = level.asphericity;
    }
    const auto surface = freeSurfaceParticles(snapshot, kernel, particles, surfaceThreshold);
    result.surfaceCount = surface.size();
    if (surface.size() < 2) return result;
    double sum = 0, sum2 = 0;
    for (const std::size_t i : surface) {
        const double r = (snapshot.position[i] - result.centroid).norm();
        sum += r;
        sum2 += r * r;
    }
    const double n = static_cast<double>(surface.size());
    const double mean = sum / n;
    result.asphericity = std::sqrt(std::max(0.0, sum2 / n - mean * mean)) / mean;
    return result;
}

DropletShape::DropletShape(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context)
    : FunctionObject(name, context), kernel_(caseKernel(context)) {
    std::vector<std::string> keys = commonFunctionObjectKeywords();
    keys.insert(keys.end(), {"groups", "surfaceThreshold"});
    dict.checkKeywords(keys);
    control_ = ExecutionControl(dict, "timeStep");
    drop_ = GroupSelection(dict, "groups", context.domain, GroupKind::Fluid);
    surfaceThreshold_ = dict.getOrDefault("surfaceThreshold", defaultSurfaceThreshold);
    if (!(surfaceThreshold_ > 0 && surfaceThreshold_ < 1))
        dict.fail("surfaceThreshold", "surfaceThreshold must lie between 0 and 1 (0.9 flags the outer layer)");

    const int dims = context.domain.dimensions;
    std::vector<std::string> columns{"time", "x", "y"};
    if (dims == 3) columns.push_back("z");
    columns.insert(columns.end(), {"volume", "radius", "a", "b"});
    if (dims == 3) columns.push_back("c");
    columns.push_back("asphericity");
    for (int d = 0; d < dims; ++d) columns.push_back(std::string("U_") + "xyz"[d]);
    columns.insert(columns.end(), {"colourLevelRadius", "colourLevelAsphericity"});
    output_.emplace(datPath(), datHeader({"dropletShape: centroid, volume, equivalent radius, semi-axes "
                                          "(largest first), asphericity (kernel-sum surface particles), "
                                          "mean velocity, mean radius and asphericity of the colour field's "
                                          "1/2 level"},
                                         columns));
}

void DropletShape::execute(const Snapshot& snapshot) {
    const int dims = context_.domain.dimensions;
    const DropletMeasures m = measure(snapshot, drop_.indices(snapshot), kernel_, surfaceThreshold_);
    std::vector<double> row{snapshot.time};
    for (int d = 0; d < dims; ++d) row.push_back(m.centroid[d]);
    row.push_back(m.volume);
    row.push_back(m.radius);
    for (int d = 0; d < dims; ++d) row.push_back(m.semiAxes[d]);
    row.push_back(m.asphericity);
    for (int d = 0; d < dims; ++d) row.push_back(m.velocity[d]);
    row.push_back(m.colourLevelRadius);
    row.push_back(m.colourLevelAsphericity);
    output_->writeRow(row);
}

}  // namespace meniscus

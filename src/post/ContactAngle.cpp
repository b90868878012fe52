#include "post/ContactAngle.hpp"

#include "post/FreeSurface.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace meniscus {

namespace {

constexpr double degrees = 180.0 / std::numbers::pi;

struct Circle {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double radius = 0;
};

// Kasa's algebraic fit, about the points' mean for a well-conditioned system: minimise
// sum (|y|^2 - 2 c.y - k)^2 over c and k (y = x - mean) through its normal equations, of
// fixed size (Dims + 1 unknowns).
template <int Dims>
Circle fitCircleDim(const std::vector<Eigen::Vector3d>& points) {
    using Matrix = Eigen::Matrix<double, Dims + 1, Dims + 1>;
    using Vector = Eigen::Matrix<double, Dims + 1, 1>;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& x : points) mean += x;
    mean /= static_cast<double>(points.size());
    Matrix normal = Matrix::Zero();
    Vector rhs = Vector::Zero();
    for (const auto& x : points) {
        const Eigen::Vector3d y = x - mean;
        Vector row;
        row.template head<Dims>() = 2 * y.head<Dims>();
        row[Dims] = 1;
        normal += row * row.transpose();
        rhs += row * y.head<Dims>().squaredNorm();
    }
    const Vector solution = normal.ldlt().solve(rhs);
    Circle circle;
    circle.centre = mean;
    circle.centre.head<Dims>() += solution.template head<Dims>();
    circle.radius = std::sqrt(std::max(0.0, solution[Dims] + solution.template head<Dims>().squaredNorm()));
    return circle;
}

Circle fitCircle(const std::vector<Eigen::Vector3d>& points, int dims) {
    return dims == 3 ? fitCircleDim<3>(points) : fitCircleDim<2>(points);
}

}  // namespace

ContactAngle::Result ContactAngle::measure(const Snapshot& snapshot, const std::vector<std::size_t>& drop,
                                           const std::vector<std::size_t>& wall, const KernelFunction& kernel,
                                           const Settings& settings) {
    Result result;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    result.thetaFit = result.thetaCap = result.radius = result.baseRadius = result.height = nan;
    if (drop.empty() || wall.empty()) return result;
    const int dims = snapshot.dimensions;
    const double dx = snapshot.spacing;
    const Eigen::Vector3d& n = settings.normal;
    auto across = [&](const Eigen::Vector3d& x) { return Eigen::Vector3d(x - x.dot(n) * n); };

    // The drop's footprint across n: its axis (the centroid's projection) and reach.
    Eigen::Vector3d axis = Eigen::Vector3d::Zero();
    for (const std::size_t i : drop) axis += across(snapshot.position[i]);
    axis /= static_cast<double>(drop.size());
    double reach = 0, top = -std::numeric_limits<double>::infinity();
    for (const std::size_t i : drop) {
        reach = std::max(reach, (across(snapshot.position[i]) - axis).norm());
        top = std::max(top, snapshot.position[i].dot(n));
    }
    double wallSurface = -std::numeric_limits<double>::infinity();
    for (const std::size_t j : wall)
        if ((across(snapshot.position[j]) - axis).norm() <= reach + 0.5 * dx)
            wallSurface = std::max(wallSurface, snapshot.position[j].dot(n) + 0.5 * dx);
    if (!std::isfinite(wallSurface)) return result;
    result.wallSurface = wallSurface;

    // Cap: height above the wall and the half width of the bottom layer.
    result.height = top + 0.5 * dx - wallSurface;
    // No particle in the layer next to the wall: the drop does not touch it, no cap.
    double base = -1;
    for (const std::size_t i : drop)
        if (snapshot.position[i].dot(n) - wallSurface < dx)
            base = std::max(base, (across(snapshot.position[i]) - axis).norm());
    if (base >= 0) {
        result.baseRadius = base + 0.5 * dx;
        result.thetaCap = 2 * std::atan(result.height / result.baseRadius) * degrees;
    }

    // Fit: the free surface above the excluded layers.
    std::vector<Eigen::Vector3d> points;
    const std::vector<std::size_t> surface =
        settings.colourGradient ? colourGradientSurfaceParticles(snapshot, kernel, drop, settings.gradientThreshold)
                                : freeSurfaceParticles(snapshot, kernel, drop, settings.surfaceThreshold);
    for (const std::size_t i : surface)
        if (snapshot.position[i].dot(n) - wallSurface > settings.excludeLayers * dx)
            points.push_back(snapshot.position[i]);
    result.fitCount = points.size();
    if (points.size() < static_cast<std::size_t>(dims + 2)) return result;
    const Circle circle = fitCircle(points, dims);
    result.radius = circle.radius + 0.5 * dx;
    const double cosine = std::clamp((wallSurface - circle.centre.dot(n)) / result.radius, -1.0, 1.0);
    result.thetaFit = std::acos(cosine) * degrees;
    return result;
}

ContactAngle::ContactAngle(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context)
    : FunctionObject(name, context), kernel_(caseKernel(context, surfaceThresholdsHOverDx)) {
    std::vector<std::string> keys = commonFunctionObjectKeywords();
    keys.insert(keys.end(), {"walls", "groups", "normal", "excludeLayers", "surfaceThreshold", "surface",
                             "gradientThreshold"});
    dict.checkKeywords(keys);
    control_ = ExecutionControl(dict, "timeStep");
    drop_ = GroupSelection(dict, "groups", context.domain, GroupKind::Fluid);
    wall_ = GroupSelection(dict, "walls", context.domain, GroupKind::Wall);
    const int dims = context.domain.dimensions;
    settings_.normal = dict.getOrDefault<Eigen::Vector3d>(
        "normal", dims == 2 ? Eigen::Vector3d(0, 1, 0) : Eigen::Vector3d(0, 0, 1));
    if (dims == 2) settings_.normal.z() = 0;
    if (settings_.normal.norm() == 0) dict.fail("normal", "normal must not be the zero vector");
    settings_.normal.normalize();
    settings_.excludeLayers = dict.getOrDefault("excludeLayers", settings_.excludeLayers);
    if (!(settings_.excludeLayers >= 0)) dict.fail("excludeLayers", "excludeLayers must not be negative");
    settings_.surfaceThreshold = dict.getOrDefault("surfaceThreshold", defaultSurfaceThreshold);
    if (!(settings_.surfaceThreshold > 0 && settings_.surfaceThreshold < 1))
        dict.fail("surfaceThreshold", "surfaceThreshold must lie between 0 and 1");
    settings_.colourGradient =
        dict.getChoiceOrDefault("surface", {"kernelSum", "colourGradient"}, "kernelSum") == "colourGradient";
    settings_.gradientThreshold = dict.getOrDefault("gradientThreshold", settings_.gradientThreshold);
    if (!(settings_.gradientThreshold > 0)) dict.fail("gradientThreshold", "gradientThreshold must be positive");
    output_.emplace(datPath(), datHeader({"contactAngle (degrees, inside the liquid): circle fit and cap "
                                          "2 atan(h/a); radius of the fit, base radius a, height h"},
                                         {"time", "thetaFit", "thetaCap", "radius", "baseRadius", "height"}));
}

void ContactAngle::execute(const Snapshot& snapshot) {
    const Result r = measure(snapshot, drop_.indices(snapshot), wall_.indices(snapshot), kernel_, settings_);
    output_->writeRow({snapshot.time, r.thetaFit, r.thetaCap, r.radius, r.baseRadius, r.height});
}

}  // namespace meniscus

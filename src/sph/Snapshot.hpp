#pragma once
// A read-only view of the particle state in three-component form, as the output and the
// function objects see it: built from the solver's ParticleSet only when somebody asks,
// or read from a time directory by the post-processing utilities.

#include "particles/ParticleSet.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <type_traits>
#include <vector>

namespace meniscus {

struct Snapshot {
    double time = 0;
    double deltaT = 0;
    long step = 0;
    int dimensions = 2;
    double spacing = 0;
    std::vector<Eigen::Vector3d> position;
    std::vector<Eigen::Vector3d> velocity;
    std::vector<double> density;
    std::vector<double> pressure;
    std::vector<double> mass;
    std::vector<std::int32_t> group;
    std::vector<std::uint8_t> isFluid;
    // Each particle's label for life (ParticleSet::id); written as the label field `id`.
    std::vector<std::int32_t> id;
    bool idsFromFileOrder = false;  // read from a time directory without `id` (an older case)
    // dU/dt of the last force evaluation: the one quantity the symplectic integrator carries
    // from step to step besides the written state (Solver.cpp). Written as `dUdt` (as
    // OpenFOAM writes the old-time fields its schemes need, U_0), read back on restart; empty
    // when a time directory has none.
    std::vector<Eigen::Vector3d> acceleration;

    std::size_t size() const { return position.size(); }
};

// The first `count` particles (the real ones: periodic ghosts follow them and are never
// written); all when count is 0.
template <int Dim>
void fillSnapshot(const ParticleSet<Dim>& particles, Snapshot& snapshot, std::size_t count = 0) {
    const std::size_t n = count > 0 ? count : particles.size();
    snapshot.dimensions = Dim;
    snapshot.position.resize(n);
    snapshot.velocity.resize(n);
    snapshot.acceleration.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        snapshot.position[i].setZero();
        snapshot.velocity[i].setZero();
        snapshot.acceleration[i].setZero();
        snapshot.position[i].template head<Dim>() = toDouble(particles.position[i]);
        snapshot.velocity[i].template head<Dim>() = toDouble(particles.velocity[i]);
        snapshot.acceleration[i].template head<Dim>() = toDouble(particles.acceleration[i]);
    }
    // The fields as the files keep them: Real converted to double (core/Real.hpp).
    const auto first = [n](const auto& values) {
        using Value = std::conditional_t<std::is_same_v<typename std::decay_t<decltype(values)>::value_type, Real>, double,
                                         typename std::decay_t<decltype(values)>::value_type>;
        return std::vector<Value>(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(n));
    };
    snapshot.density = first(particles.density);
    snapshot.pressure = first(particles.pressure);
    snapshot.mass = first(particles.mass);
    snapshot.group = first(particles.group);
    snapshot.isFluid = first(particles.isFluid);
    snapshot.id = first(particles.id);
}

// What the time loop tells its observers (the function objects) after each step. The
// snapshot is built at most once per step, and only if an observer asks for it.
class SnapshotSource {
public:
    virtual ~SnapshotSource() = default;
    virtual double time() const = 0;
    virtual long step() const = 0;
    virtual bool isWriteTime() const = 0;
    virtual const Snapshot& snapshot() const = 0;
};

class StepObserver {
public:
    virtual ~StepObserver() = default;
    virtual void start(const SnapshotSource& source) = 0;  // before the first step
    virtual void afterStep(const SnapshotSource& source) = 0;
    virtual void end(const SnapshotSource& source) = 0;
};

}  // namespace meniscus

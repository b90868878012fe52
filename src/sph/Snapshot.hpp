#pragma once
// A read-only view of the particle state in three-component form, as the output and the
// function objects see it: built from the solver's ParticleSet only when somebody asks,
// or read from a time directory by the post-processing utilities.

#include "particles/ParticleSet.hpp"

#include <Eigen/Core>

#include <cstdint>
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
// In parallel, into the snapshot's arrays as they are (their capacity kept from the last
// call): the output phase of a write is this copy and the files (benchmarks/results/
// throughput.md, session 15: 2D dam break at 1M, 0.27 s on one thread).
template <int Dim>
void fillSnapshot(const ParticleSet<Dim>& particles, Snapshot& snapshot, std::size_t count = 0) {
    const std::size_t n = count > 0 ? count : particles.size();
    snapshot.dimensions = Dim;
    snapshot.position.resize(n);
    snapshot.velocity.resize(n);
    snapshot.acceleration.resize(n);
    // The fields as the files keep them: Real converted to double (core/Real.hpp).
    snapshot.density.resize(n);
    snapshot.pressure.resize(n);
    snapshot.mass.resize(n);
    snapshot.group.resize(n);
    snapshot.isFluid.resize(n);
    snapshot.id.resize(n);
    const auto threeComponents = [](const auto& x) {
        Eigen::Vector3d y = Eigen::Vector3d::Zero();
        y.template head<Dim>() = toDouble(x);
        return y;
    };
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        snapshot.position[i] = threeComponents(particles.position[i]);
        snapshot.velocity[i] = threeComponents(particles.velocity[i]);
        snapshot.acceleration[i] = threeComponents(particles.acceleration[i]);
        snapshot.density[i] = particles.density[i];
        snapshot.pressure[i] = particles.pressure[i];
        snapshot.mass[i] = particles.mass[i];
        snapshot.group[i] = particles.group[i];
        snapshot.isFluid[i] = particles.isFluid[i];
        snapshot.id[i] = particles.id[i];
    }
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

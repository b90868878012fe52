#pragma once
// The particles of a run, as a structure of arrays: one contiguous array per quantity, so
// that the interaction pass streams through memory. Fluid and wall particles live in the
// same arrays and are told apart by `isFluid`; `group` is the region a particle came from.
// The set is re-ordered by cell from time to time (see CellList), so nothing may rely on
// particle order: `id` is each particle's label for life (meniscusGen numbers them 0..N-1 and
// writes them to 0/id; every re-ordering, periodic ghost and restart carries it along; a
// removed particle takes its id with it). A label field as OpenFOAM's (int32, label=32).

#include "core/Real.hpp"
#include "core/ScratchBuffer.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <new>
#include <numeric>
#include <type_traits>
#include <vector>

namespace meniscus {

template <int Dim>
struct ParticleSet {
    using Vector = Eigen::Matrix<Real, Dim, 1>;

    std::vector<Vector> position;
    std::vector<Vector> velocity;
    std::vector<Vector> acceleration;
    std::vector<Real> density;
    std::vector<Real> densityRate;
    std::vector<Real> pressure;
    std::vector<Real> mass;
    std::vector<std::int32_t> group;
    std::vector<std::uint8_t> isFluid;
    std::vector<std::int32_t> id;

    std::size_t size() const { return position.size(); }

    void resize(std::size_t n) {
        position.resize(n, Vector::Zero());
        velocity.resize(n, Vector::Zero());
        acceleration.resize(n, Vector::Zero());
        density.resize(n, 0.0);
        densityRate.resize(n, 0.0);
        pressure.resize(n, 0.0);
        mass.resize(n, 0.0);
        group.resize(n, 0);
        isFluid.resize(n, 1);
        id.resize(n);
        std::iota(id.begin(), id.end(), std::int32_t{0});
    }

    // Puts particle order[k] at position k in every array; scratch: memory idle meanwhile.
    void reorder(const std::vector<std::uint32_t>& order, ScratchBuffer& scratch) {
        permute(position, order, scratch);
        permute(velocity, order, scratch);
        permute(acceleration, order, scratch);
        permute(density, order, scratch);
        permute(densityRate, order, scratch);
        permute(pressure, order, scratch);
        permute(mass, order, scratch);
        permute(group, order, scratch);
        permute(isFluid, order, scratch);
        permute(id, order, scratch);
    }

    // Drops the particles with remove[i] != 0 from every array, keeping the others in their
    // order (and their ids); returns how many were dropped.
    std::size_t removeFlagged(const std::vector<std::uint8_t>& remove) {
        const std::size_t before = size();
        compact(position, remove);
        compact(velocity, remove);
        compact(acceleration, remove);
        compact(density, remove);
        compact(densityRate, remove);
        compact(pressure, remove);
        compact(mass, remove);
        compact(group, remove);
        compact(isFluid, remove);
        compact(id, remove);
        return before - size();
    }

private:
    template <class T>
    static void compact(std::vector<T>& values, const std::vector<std::uint8_t>& remove) {
        std::size_t kept = 0;
        for (std::size_t i = 0; i < values.size(); ++i)
            if (!remove[i]) values[kept++] = values[i];
        values.resize(kept);
    }

    // Through the scratch buffer, in parallel, and copied back: a fresh vector per array took
    // a page fault for every 4 KiB written, and a buffer of its own would hold 24 bytes a
    // particle (3D) for the whole run. The solver lends the neighbour list's accumulators,
    // which are idle while the particles are re-ordered and at least that large after the
    // first sweep.
    template <class T>
    static void permute(std::vector<T>& values, const std::vector<std::uint32_t>& order, ScratchBuffer& scratch) {
        const std::size_t n = order.size();
        T* const reordered = scratch.storage<T>(n);
        T* const target = values.data();
        const std::uint32_t* source = order.data();
#pragma omp parallel
        {
#pragma omp for schedule(static)
            for (std::size_t k = 0; k < n; ++k) new (reordered + k) T(target[source[k]]);
#pragma omp for schedule(static)
            for (std::size_t k = 0; k < n; ++k) target[k] = reordered[k];
        }
    }
};

}  // namespace meniscus

#pragma once
// Periodic boundaries as halo copies (DESIGN.md): along each periodic axis the domain
// [lower, upper) repeats with period L = upper - lower. Particles are kept inside it
// (wrap), and before every neighbour search each particle within one kernel support of a
// periodic face gets a ghost: a copy shifted by +-L along that axis (and, near an edge or
// a corner of several periodic axes, one for every combination of the shifts). The ghosts
// are appended after the real particles, so the sweeps see across the faces without any
// change to the pair loops: a particle's neighbour beyond the face is the ghost of a real
// particle near the opposite face.
//
// A ghost is not a particle of its own: it has no neighbour list row (NeighbourList::build
// with rows = the real count), the integrators and the output never see it, and every value
// the sweeps read from it is copied from its source (refresh) after the source's changes.
// The same mechanism will carry the halos between MPI ranks (DESIGN.md).

#include "core/Real.hpp"
#include "particles/ParticleSet.hpp"

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace meniscus {

template <int Dim>
class PeriodicHalo {
public:
    using Vector = Eigen::Matrix<Real, Dim, 1>;

    PeriodicHalo() = default;
    // periodic[d]: whether axis d is periodic, with the period upper[d] - lower[d].
    PeriodicHalo(const std::array<bool, Dim>& periodic, const Vector& lower, const Vector& upper)
        : periodic_(periodic), lower_(lower), upper_(upper) {
        for (int d = 0; d < Dim; ++d) active_ = active_ || periodic_[static_cast<std::size_t>(d)];
    }

    bool active() const { return active_; }
    std::size_t realCount() const { return realCount_; }
    std::size_t ghostCount() const { return source_.size(); }
    std::uint32_t source(std::size_t ghost) const { return source_[ghost]; }

    // x into [lower, upper) along the periodic axes (a particle moves far less than a period
    // in a step, but the loop is safe for any distance).
    void wrap(Vector& x) const {
        for (int d = 0; d < Dim; ++d) {
            if (!periodic_[static_cast<std::size_t>(d)]) continue;
            const Real period = upper_[d] - lower_[d];
            while (x[d] >= upper_[d]) x[d] -= period;
            while (x[d] < lower_[d]) x[d] += period;
        }
    }

    // Drops the ghosts of the last build, keeping the real particles: every array back to
    // the real count (ParticleSet::resize would renumber the ids).
    void removeGhosts(ParticleSet<Dim>& particles) {
        if (source_.empty()) return;
        forEachArray(particles, [&](auto& values) { values.resize(realCount_); });
        source_.clear();
        shift_.clear();
    }

    // Wraps the real particles (all of `particles`, ghosts removed first) into the domain,
    // then appends a ghost of each one within `reach` of a periodic face, every array copied
    // from its source and the position shifted by the period.
    void build(ParticleSet<Dim>& particles, Real reach) {
        removeGhosts(particles);
        realCount_ = particles.size();
        source_.clear();
        shift_.clear();
        for (std::size_t i = 0; i < realCount_; ++i) {
            wrap(particles.position[i]);
            addGhostsOf(static_cast<std::uint32_t>(i), particles.position[i], reach);
        }
        const std::size_t ghosts = source_.size();
        forEachArray(particles, [&](auto& values) {
            values.resize(realCount_ + ghosts);
            for (std::size_t k = 0; k < ghosts; ++k) values[realCount_ + k] = values[source_[k]];
        });
        for (std::size_t k = 0; k < ghosts; ++k) particles.position[realCount_ + k] += shift_[k];
    }

    // The ghosts' entries of a per-particle array (velocity, density, pressure, ...) from
    // their sources, after the sources changed.
    template <class T>
    void refresh(std::vector<T>& values) const {
        const std::size_t ghosts = source_.size();
        if (values.size() < realCount_ + ghosts) values.resize(realCount_ + ghosts);
        for (std::size_t k = 0; k < ghosts; ++k) values[realCount_ + k] = values[source_[k]];
    }

private:
    // Every non-zero combination of the shifts that the particle needs: along each periodic
    // axis +L near the lower face, -L near the upper one (both for a period under 2 reach).
    void addGhostsOf(std::uint32_t i, const Vector& x, Real reach) {
        std::array<std::array<Real, 3>, Dim> options{};
        std::array<int, Dim> optionCount{};
        for (int d = 0; d < Dim; ++d) {
            const auto a = static_cast<std::size_t>(d);
            options[a][0] = 0.0;
            optionCount[a] = 1;
            if (!periodic_[a]) continue;
            const Real period = upper_[d] - lower_[d];
            if (x[d] - lower_[d] < reach) options[a][static_cast<std::size_t>(optionCount[a]++)] = period;
            if (upper_[d] - x[d] <= reach) options[a][static_cast<std::size_t>(optionCount[a]++)] = -period;
        }
        std::array<int, Dim> choice{};
        while (true) {
            Vector shift;
            bool any = false;
            for (int d = 0; d < Dim; ++d) {
                const auto a = static_cast<std::size_t>(d);
                shift[d] = options[a][static_cast<std::size_t>(choice[a])];
                any = any || choice[a] != 0;
            }
            if (any) {
                source_.push_back(i);
                shift_.push_back(shift);
            }
            int d = 0;
            for (; d < Dim; ++d) {
                const auto a = static_cast<std::size_t>(d);
                if (++choice[a] < optionCount[a]) break;
                choice[a] = 0;
            }
            if (d == Dim) break;
        }
    }

    template <class Function>
    static void forEachArray(ParticleSet<Dim>& p, Function&& function) {
        function(p.position);
        function(p.velocity);
        function(p.acceleration);
        function(p.density);
        function(p.densityRate);
        function(p.pressure);
        function(p.mass);
        function(p.group);
        function(p.isFluid);
        function(p.id);
    }

    std::array<bool, Dim> periodic_{};
    bool active_ = false;
    Vector lower_ = Vector::Zero(), upper_ = Vector::Zero();
    std::size_t realCount_ = 0;
    std::vector<std::uint32_t> source_;
    std::vector<Vector> shift_;
};

}  // namespace meniscus

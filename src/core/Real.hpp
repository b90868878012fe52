#pragma once
// The floating-point type of the particle data and of the per-particle and per-pair
// arithmetic (ParticleSet's fields, the kernels, the neighbour search, the sweeps of sph/, the
// integrator's updates): double by default, float with cmake -DMENISCUS_REAL=float (issue 8:
// half the bytes a particle, at a cost in accuracy measured in
// benchmarks/results/singlePrecision.md).
// What stays double whatever Real is, because float would lose what the user asked for: the
// time, deltaT and their accumulation (7 digits cannot add 1e-5 s steps to 10 s), the
// dictionaries' values as read, the reductions over all particles (energies, conservation
// sums, the totals in post/), and the files (the written fields are double on disk, converted
// on write and read, so that a float run's time folders read the same everywhere).

#include <Eigen/Core>

namespace meniscus {

#if defined(MENISCUS_REAL_FLOAT)
using Real = float;
inline constexpr const char* realName = "float";
#else
using Real = double;
inline constexpr const char* realName = "double";
#endif

template <int Dim>
using RealVector = Eigen::Matrix<Real, Dim, 1>;

// A vector of the settings or the files (double) as particle data, and back; no-ops in the
// double build.
template <class Derived>
auto toReal(const Eigen::MatrixBase<Derived>& v) {
    return v.template cast<Real>();
}
template <class Derived>
auto toDouble(const Eigen::MatrixBase<Derived>& v) {
    return v.template cast<double>();
}

}  // namespace meniscus

#pragma once
// Simpson's rule: int_lower^upper f(x) dx over `intervals` (even) equal intervals, in the
// arithmetic of T. The kernels' integrals (sph/SurfaceTension.hpp's flat surface tension,
// sph/FlatInterfaceColour.hpp's projected kernel) use it; a kernel's kink at support/2
// falls on a node when `intervals` is a multiple of 4.

namespace meniscus {

template <class T, class F>
T simpsonIntegral(F&& f, T lower, T upper, int intervals) {
    const T step = (upper - lower) / intervals;
    T sum = 0;
    for (int k = 0; k <= intervals; ++k) {
        const T weight = (k == 0 || k == intervals) ? T(1) : (k % 2 == 1 ? T(4) : T(2));
        sum += weight * f(lower + k * step);
    }
    return sum * step / T(3);
}

}  // namespace meniscus

#pragma once
// The fused momentum sweep of Akinci's surface tension (sph/Interaction.hpp, accelerations
// with SurfacePairs = AkinciSurfaceTension) for a row of a pair-once list, eight pairs at a
// time (AVX-512): pressure (Monaghan 1992, eq. 3.2), Morris et al.'s laminar viscosity
// (1997, eq. 8) and Akinci et al.'s cohesion and curvature terms (2013, eqs. 1, 2, 4, 5), for
// double precision, no kernel correction and a set of fluid particles only (no walls, no
// periodic ghosts: every pair is a fluid pair, each particle's pressure term its own).
// The arithmetic is that of the scalar pair functions; the order of the additions differs
// (eight partial sums a row), and K_ij is formed as 2 gamma rho0 / (rho_i + rho_j) before
// the cohesion's 1 / r is applied, so the accelerations equal the scalar sweep's to
// round-off (tests/unit/testHalfNeighbourList.cpp, the fused sweep against the separate ones).
//
// Why by hand: the pair functions work on Eigen's 2- and 3-vectors, which GCC does not
// vectorise across pairs. The lanes are pairs: the other particles' fields are gathered and
// their terms added to the thread's copy with a gather and a scatter (a row holds each j
// once, so no two lanes write the same sum).

#include "core/VectorInstructions.hpp"

#if MENISCUS_SWEEP_AVX512

#include "search/NeighbourList.hpp"
#include "search/PairSums.hpp"

#include <Eigen/Core>
#include <immintrin.h>

#include <cstddef>
#include <cstdint>

namespace meniscus {

struct AkinciMomentumRowInputs {
    const double* position = nullptr;  // Dim a particle
    const double* velocity = nullptr;
    const double* normal = nullptr;    // Akinci's n, Dim a particle
    const double* mass = nullptr;
    const double* density = nullptr;
    const double* pressureTerm = nullptr;    // p / rho^2, every termStride doubles
    const double* inverseDensity = nullptr;  // 1 / rho, every termStride doubles
    int termStride = 0;
    double nu = 0, laminarEta2 = 0;
    double twoGammaRho0 = 0;                        // 2 gamma rho0 of K_ij
    double cohesionSupport = 0, cohesionConstant = 0, cohesionOffset = 0;  // AkinciCohesionKernel
};

// j Dim in each lane: where particle j's Dim coordinates (or sums) start.
template <int Dim>
inline __m256i timesDim(__m256i j) {
    return Dim == 2 ? _mm256_slli_epi32(j, 1) : _mm256_add_epi32(_mm256_slli_epi32(j, 1), j);
}

// Particle i's acceleration summed over its row; the pairs' terms for the other particles
// added through sink.
template <int Dim>
inline Eigen::Matrix<double, Dim, 1> akinciMomentumRowAvx512(std::size_t i, const NeighbourList::Neighbours& row,
                                                             const AkinciMomentumRowInputs& in,
                                                             const PairSink<Eigen::Matrix<double, Dim, 1>>& sink) {
    static_assert(Dim == 2 || Dim == 3);
    const __m512d zero = _mm512_setzero_pd();
    __m512d positionI[Dim], velocityI[Dim], normalI[Dim], sumI[Dim];
    for (int d = 0; d < Dim; ++d) {
        positionI[d] = _mm512_set1_pd(in.position[i * Dim + d]);
        velocityI[d] = _mm512_set1_pd(in.velocity[i * Dim + d]);
        normalI[d] = _mm512_set1_pd(in.normal[i * Dim + d]);
        sumI[d] = zero;
    }
    const std::size_t terms = static_cast<std::size_t>(in.termStride);
    const __m512d massI = _mm512_set1_pd(in.mass[i]);
    const __m512d densityI = _mm512_set1_pd(in.density[i]);
    const __m512d pressureTermI = _mm512_set1_pd(in.pressureTerm[i * terms]);
    const __m512d inverseDensityI = _mm512_set1_pd(in.inverseDensity[i * terms]);
    const __m512d nu = _mm512_set1_pd(in.nu), eta2 = _mm512_set1_pd(in.laminarEta2);
    const __m512d twoGammaRho0 = _mm512_set1_pd(in.twoGammaRho0);
    const __m512d support = _mm512_set1_pd(in.cohesionSupport);
    const __m512d cohesionConstant = _mm512_set1_pd(in.cohesionConstant);
    const __m512d cohesionOffset = _mm512_set1_pd(in.cohesionOffset);
    const __m512d one = _mm512_set1_pd(1.0), two = _mm512_set1_pd(2.0);
    const __m256i stride = _mm256_set1_epi32(static_cast<int>(terms));
    const __m256i first = _mm256_set1_epi32(static_cast<int>(sink.first));
    double* const own = sink.own->data();
    for (std::uint32_t k = 0; k < row.count; k += 8) {
        const std::uint32_t left = row.count - k;
        const __mmask8 lanes = left >= 8 ? __mmask8(0xff) : __mmask8((1u << left) - 1);
        // (The maskz forms throughout: GCC 12's unmasked ones read an undefined register,
        // which -Wmaybe-uninitialized reports.)
        const __m256i j = _mm256_maskz_loadu_epi32(lanes, row.index + k);
        const __m512d F = _mm512_maskz_cvtps_pd(0xff, _mm256_maskz_loadu_ps(lanes, row.weight + k));
        const __m256i coordinate = timesDim<Dim>(j);
        __m512d rij[Dim], uij[Dim], nij[Dim];
        __m512d r2 = zero;
        for (int d = 0; d < Dim; ++d) {
            rij[d] = _mm512_sub_pd(positionI[d], _mm512_mask_i32gather_pd(zero, lanes, coordinate, in.position + d, 8));
            uij[d] = _mm512_sub_pd(velocityI[d], _mm512_mask_i32gather_pd(zero, lanes, coordinate, in.velocity + d, 8));
            nij[d] = _mm512_sub_pd(normalI[d], _mm512_mask_i32gather_pd(zero, lanes, coordinate, in.normal + d, 8));
            r2 = _mm512_fmadd_pd(rij[d], rij[d], r2);
        }
        const __m256i term = _mm256_mullo_epi32(j, stride);
        const __m512d massJ = _mm512_mask_i32gather_pd(zero, lanes, j, in.mass, 8);
        const __m512d densityJ = _mm512_mask_i32gather_pd(one, lanes, j, in.density, 8);
        const __m512d pressureTermJ = _mm512_mask_i32gather_pd(zero, lanes, term, in.pressureTerm, 8);
        const __m512d inverseDensityJ = _mm512_mask_i32gather_pd(zero, lanes, term, in.inverseDensity, 8);
        // Pressure: toI -= m_j (p_i/rho_i^2 + p_j/rho_j^2) F r_ij, toJ += m_i (...) F r_ij.
        const __m512d pressureFactor = _mm512_mul_pd(_mm512_add_pd(pressureTermI, pressureTermJ), F);
        // Laminar: nu (1/rho_i + 1/rho_j) F r^2 / (r^2 + eta^2) u_ij; toI += m_j (.), toJ -= m_i (.).
        const __m512d laminar = _mm512_div_pd(
            _mm512_mul_pd(_mm512_mul_pd(nu, _mm512_add_pd(inverseDensityI, inverseDensityJ)), _mm512_mul_pd(F, r2)),
            _mm512_add_pd(r2, eta2));
        // Akinci: K_ij = 2 rho0 / (rho_i + rho_j); toI -= gamma K (n_i - n_j) + gamma K m_j C(r)/r r_ij,
        // toJ += gamma K (n_i - n_j) + gamma K m_i C(r)/r r_ij (C = 0 at r = 0 and beyond h_c).
        const __m512d gammaK = _mm512_div_pd(twoGammaRho0, _mm512_add_pd(densityI, densityJ));
        const __m512d r = _mm512_maskz_sqrt_pd(0xff, r2);
        const __mmask8 inside = _mm512_mask_cmp_pd_mask(lanes, r, zero, _CMP_GT_OQ) &
                                _mm512_cmp_pd_mask(r, support, _CMP_LE_OQ);
        const __m512d t = _mm512_sub_pd(support, r);
        const __m512d t3 = _mm512_mul_pd(_mm512_mul_pd(t, t), t);
        const __m512d product = _mm512_mul_pd(t3, _mm512_mul_pd(_mm512_mul_pd(r, r), r));
        const __mmask8 outerHalf = _mm512_cmp_pd_mask(_mm512_mul_pd(two, r), support, _CMP_GT_OQ);
        const __m512d bracket = _mm512_mask_blend_pd(outerHalf, _mm512_fmsub_pd(two, product, cohesionOffset), product);
        const __m512d cohesionOverR = _mm512_maskz_div_pd(inside, _mm512_mul_pd(cohesionConstant, bracket), r);
        const __m512d cohesion = _mm512_mul_pd(gammaK, cohesionOverR);  // gamma K C(r) / r
        // The radial factors of r_ij for each side, and those of u_ij and n_i - n_j.
        const __m512d radial = _mm512_add_pd(pressureFactor, cohesion);
        const __m512d radialI = _mm512_mul_pd(massJ, radial);
        const __m512d radialJ = _mm512_mul_pd(massI, radial);
        const __m512d viscousI = _mm512_mul_pd(massJ, laminar);
        const __m512d viscousJ = _mm512_mul_pd(massI, laminar);
        // j's sum in the thread's copy: Dim doubles at (j - first) Dim. (Adding the eight j's
        // terms with plain loads and stores instead ran as fast: session 14.)
        const __m256i ownSlot = timesDim<Dim>(_mm256_sub_epi32(j, first));
        for (int d = 0; d < Dim; ++d) {
            // toI = -radialI r - gammaK n + viscousI u; toJ = radialJ r + gammaK n - viscousJ u.
            const __m512d curvature = _mm512_mul_pd(gammaK, nij[d]);
            const __m512d toI = _mm512_fmsub_pd(viscousI, uij[d], _mm512_fmadd_pd(radialI, rij[d], curvature));
            const __m512d toJ = _mm512_fnmadd_pd(viscousJ, uij[d], _mm512_fmadd_pd(radialJ, rij[d], curvature));
            sumI[d] = _mm512_mask_add_pd(sumI[d], lanes, sumI[d], toI);
            const __m512d sumJ = _mm512_mask_i32gather_pd(zero, lanes, ownSlot, own + d, 8);
            _mm512_mask_i32scatter_pd(own + d, lanes, ownSlot, _mm512_add_pd(sumJ, toJ), 8);
        }
    }
    Eigen::Matrix<double, Dim, 1> total;
    alignas(64) double partial[8];
    for (int d = 0; d < Dim; ++d) {
        _mm512_store_pd(partial, sumI[d]);
        total[d] = ((partial[0] + partial[1]) + (partial[2] + partial[3])) +
                   ((partial[4] + partial[5]) + (partial[6] + partial[7]));
    }
    return total;
}

}  // namespace meniscus

#endif  // MENISCUS_SWEEP_AVX512

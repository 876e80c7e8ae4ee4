#pragma once
// Moving nodal xyz triples (3 per node) to and from lane layout ([component][lane]). With AVX2
// the four lanes' triples are gathered as masked 256-bit rows (never reading past a node's three
// values) and transposed in registers; otherwise plain scalar copies.

#include "fe/element/Lanes.hpp"

#include <cstddef>
#include <cstdint>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace koppla::fe {

// out[c][l] = base[3 idx[l] + c]
KOPPLA_FE_INLINE void gatherTriples(const double* base, const std::int32_t* idx, double (*out)[kLanes]) {
#if defined(__AVX2__)
    if constexpr (kLanes % 4 == 0) {
        const __m256i mask = _mm256_setr_epi64x(-1, -1, -1, 0);
        for (int q = 0; q < kLanes; q += 4) {
            const __m256d r0 = _mm256_maskload_pd(base + 3 * std::ptrdiff_t(idx[q + 0]), mask);
            const __m256d r1 = _mm256_maskload_pd(base + 3 * std::ptrdiff_t(idx[q + 1]), mask);
            const __m256d r2 = _mm256_maskload_pd(base + 3 * std::ptrdiff_t(idx[q + 2]), mask);
            const __m256d r3 = _mm256_maskload_pd(base + 3 * std::ptrdiff_t(idx[q + 3]), mask);
            const __m256d t0 = _mm256_unpacklo_pd(r0, r1); // x0 x1 z0 z1
            const __m256d t1 = _mm256_unpackhi_pd(r0, r1); // y0 y1 .. ..
            const __m256d t2 = _mm256_unpacklo_pd(r2, r3); // x2 x3 z2 z3
            const __m256d t3 = _mm256_unpackhi_pd(r2, r3); // y2 y3 .. ..
            _mm256_storeu_pd(out[0] + q, _mm256_permute2f128_pd(t0, t2, 0x20));
            _mm256_storeu_pd(out[1] + q, _mm256_permute2f128_pd(t1, t3, 0x20));
            _mm256_storeu_pd(out[2] + q, _mm256_permute2f128_pd(t0, t2, 0x31));
        }
        return;
    }
#endif
    for (int l = 0; l < kLanes; ++l)
        for (int c = 0; c < 3; ++c) out[c][l] = base[3 * std::size_t(idx[l]) + std::size_t(c)];
}

// base[3 idx[l] + c] += weight[l] in[c][l], one lane after the other (lanes may share a node;
// a dead lane has weight 0 and the node of lane 0). With AVX2 the three rows are transposed in
// registers and each triple is added as a 128-bit pair and a scalar: masked 256-bit stores are
// slow on some x86 cores (AMD Zen), and a full 256-bit store would touch the next node's x.
KOPPLA_FE_INLINE void scatterAddTriples(double* base, const std::int32_t* idx, const double (*in)[kLanes],
                                        const Lanes& weight) {
#if defined(__AVX2__)
    if constexpr (kLanes % 4 == 0) {
        for (int q = 0; q < kLanes; q += 4) {
            const __m256d w = _mm256_loadu_pd(weight + q);
            const __m256d fx = _mm256_mul_pd(_mm256_loadu_pd(in[0] + q), w);
            const __m256d fy = _mm256_mul_pd(_mm256_loadu_pd(in[1] + q), w);
            const __m256d fz = _mm256_mul_pd(_mm256_loadu_pd(in[2] + q), w);
            const __m256d lo = _mm256_unpacklo_pd(fx, fy); // x0 y0 x2 y2
            const __m256d hi = _mm256_unpackhi_pd(fx, fy); // x1 y1 x3 y3
            const __m128d z01 = _mm256_castpd256_pd128(fz), z23 = _mm256_extractf128_pd(fz, 1);
            const __m128d xy[4] = {_mm256_castpd256_pd128(lo), _mm256_castpd256_pd128(hi),
                                   _mm256_extractf128_pd(lo, 1), _mm256_extractf128_pd(hi, 1)};
            const __m128d z[4] = {z01, _mm_unpackhi_pd(z01, z01), z23, _mm_unpackhi_pd(z23, z23)};
            for (int l = 0; l < 4; ++l) {
                double* p = base + 3 * std::ptrdiff_t(idx[q + l]);
                _mm_storeu_pd(p, _mm_add_pd(_mm_loadu_pd(p), xy[l]));
                _mm_store_sd(p + 2, _mm_add_sd(_mm_load_sd(p + 2), z[l]));
            }
        }
        return;
    }
#endif
    for (int l = 0; l < kLanes; ++l) {
        double* p = base + 3 * std::size_t(idx[l]);
        p[0] += weight[l] * in[0][l];
        p[1] += weight[l] * in[1][l];
        p[2] += weight[l] * in[2][l];
    }
}

} // namespace koppla::fe

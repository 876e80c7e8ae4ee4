#pragma once
// Elements are computed kLanes at a time: every per-element quantity is an array over lanes and
// each step of a kernel is a short loop over the lanes that the compiler turns into SIMD
// instructions (docs/theory/fe.md, "Data layout"). Element data live in blocks of kLanes
// elements, laid out [block][component][lane].

namespace koppla::fe {

// KOPPLA_FE_LANE_COUNT comes from the build (src/fe/solver/CMakeLists.txt: 8 where the kernels
// are compiled for AVX-512, else 4); every file that sees the element layout must agree on it.
#ifndef KOPPLA_FE_LANE_COUNT
#error "KOPPLA_FE_LANE_COUNT is not defined: link koppla::fe, which defines it"
#endif
inline constexpr int kLanes = KOPPLA_FE_LANE_COUNT;
static_assert(kLanes == 4 || kLanes == 8, "the element kernels are written for 4 or 8 lanes");

using Lanes = double[kLanes];

} // namespace koppla::fe

// The kernels' helpers are always inlined: each kernel file is compiled for its SIMD target
// (KOPPLA_FE_SIMD_ARCH) and must not call an out-of-line copy that the linker took from a file
// compiled for the default target (same inline function, different code: ODR).
#define KOPPLA_FE_INLINE [[gnu::always_inline]] inline

#define KOPPLA_FE_LANES _Pragma("omp simd") for (int l = 0; l < ::koppla::fe::kLanes; ++l)

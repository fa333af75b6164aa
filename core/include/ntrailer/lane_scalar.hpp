// The lane scalar: kLaneWidth = 4 doubles evaluated together (one AVX2 register), for Monte Carlo
// runs in SIMD lanes (issue 14). Arithmetic is GCC's vector extension (+ − × with doubles
// broadcast); sin/cos are glibc's libmvec (_ZGVdN4v_sin, _ZGVdN4v_cos: within 1 ulp of the scalar
// libm, so a lane's bits may differ from the scalar run's by rounding).
// Only translation units compiled with -mavx2 may use KernelOps<Lane4> (core/CMakeLists.txt marks
// them); others see Lane4 as a type and call the lane kernels through plant_lanes.hpp.
#pragma once

#include "ntrailer/rk4_kernel.hpp"

#ifdef __AVX2__
#include <immintrin.h>
extern "C" __m256d _ZGVdN4v_sin(__m256d);
extern "C" __m256d _ZGVdN4v_cos(__m256d);
#endif

namespace ntrailer {

inline constexpr int kLaneWidth = 4;
using Lane4 = double __attribute__((vector_size(32)));

namespace kernel {
#ifdef __AVX2__
template <>
struct KernelOps<Lane4> {
  static void sin_cos(const Lane4& a, Lane4& s, Lane4& c) {
    s = reinterpret_cast<Lane4>(_ZGVdN4v_sin(reinterpret_cast<__m256d>(a)));
    c = reinterpret_cast<Lane4>(_ZGVdN4v_cos(reinterpret_cast<__m256d>(a)));
  }
  /// The stage rotates only when every lane's increment is small (one branch for all lanes).
  static bool small(const Lane4& d) {
    const auto in = (d <= kSmallAngle) & (d >= -kSmallAngle);
    return kRotateStages && _mm256_movemask_pd(reinterpret_cast<__m256d>(in)) == 0xF;
  }
};
#endif
}  // namespace kernel

}  // namespace ntrailer

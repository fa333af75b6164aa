// The lane scalar: kLaneWidth = 4 doubles evaluated together (one AVX2 register), for Monte Carlo
// runs in SIMD lanes (issue 14). Arithmetic is GCC's vector extension (+ − × with doubles
// broadcast); sin/cos are glibc's libmvec (_ZGVdN4v_sin, _ZGVdN4v_cos: within 1 ulp of the scalar
// libm, so a lane's bits may differ from the scalar run's by rounding).
// Only translation units compiled with -mavx2 may use KernelOps<Lane4> (core/CMakeLists.txt marks
// them); others see Lane4 as a type and call the lane kernels through plant_lanes.hpp.
// The laws written over a generic scalar (tracker laws, scm.hpp, estimator steps) find here what they
// need on Lane4 in any translation unit: value(), abs(), sin_cos() and the lanes' atan2, the last two
// out of line in the library's AVX2 code (lane_math.cpp; only called after lanes::available()).
// Include this header before scm.hpp: the templates there look these overloads up where they are defined.
#pragma once

#include "ntrailer/rk4_kernel.hpp"
#include "ntrailer/scalar.hpp"

#ifdef __AVX2__
#include <immintrin.h>
extern "C" __m256d _ZGVdN4v_sin(__m256d);
extern "C" __m256d _ZGVdN4v_cos(__m256d);
#endif

namespace ntrailer {

inline constexpr int kLaneWidth = 4;
using Lane4 = double __attribute__((vector_size(32)));

/// sin and cos of every lane (libmvec), and atan2(y, x) of every lane (libmvec's _ZGVdN4vv_atan2).
namespace lanes {
void sin_cos(const Lane4& a, Lane4& s, Lane4& c);
void atan2(const Lane4& y, const Lane4& x, Lane4& out);
}  // namespace lanes

// Always inlined: a Lane4 returned by value is passed differently with and without AVX (-Wpsabi),
// so no call may cross between translation units built with and without -mavx2.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"
inline const Lane4& value(const Lane4& x) { return x; }
/// |x| of every lane (exact: the sign bit cleared).
[[gnu::always_inline]] inline Lane4 abs(const Lane4& x) {
  using Bits = long long __attribute__((vector_size(32)));
  return reinterpret_cast<Lane4>(reinterpret_cast<Bits>(x) & 0x7fffffffffffffffLL);
}
[[gnu::always_inline]] inline SinCos<Lane4> sin_cos(const Lane4& x) {
  SinCos<Lane4> r;
  lanes::sin_cos(x, r.sin, r.cos);
  return r;
}
#pragma GCC diagnostic pop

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

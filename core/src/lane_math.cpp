// The lane scalar's transcendental functions (lane_scalar.hpp, lane_tracker.hpp): glibc's libmvec on
// AVX2, within a few ulp of the scalar libm. Compiled with -mavx2 (core/CMakeLists.txt); reached only
// after lanes::available().
#include <cmath>
#include <numbers>

#include "ntrailer/atan2c.hpp"
#include "ntrailer/lane_tracker.hpp"

#ifdef __AVX2__
extern "C" __m256d _ZGVdN4vv_atan2(__m256d, __m256d);
#endif

namespace ntrailer::lanes {

#ifdef __AVX2__
void sin_cos(const Lane4& a, Lane4& s, Lane4& c) { kernel::KernelOps<Lane4>::sin_cos(a, s, c); }

void atan2(const Lane4& y, const Lane4& x, Lane4& out) {
  out = reinterpret_cast<Lane4>(_ZGVdN4vv_atan2(reinterpret_cast<__m256d>(y), reinterpret_cast<__m256d>(x)));
}

// atan2_nearest of atan2c.hpp in every lane: anchor + wrap(atan2(y, x) − anchor), the wrap skipped
// when every lane's difference is already in (−π, π] (the usual case), (0, 0) → anchor.
void atan2c(const Lane4& y, const Lane4& x, Atan2cLanes& m, const Lane4& first_anchor, Lane4& out) {
  const Lane4 anchor = m.initialized ? m.last : first_anchor;
  Lane4 a;
  atan2(y, x, a);
  Lane4 d = a - anchor;
  const auto usual = (d > -std::numbers::pi) & (d <= std::numbers::pi);
  if (_mm256_movemask_pd(reinterpret_cast<__m256d>(usual)) != 0xF)
    for (int l = 0; l < kLaneWidth; ++l) d[l] = wrap_angle(d[l]);
  out = anchor + d;
  const auto origin = (y == 0.0) & (x == 0.0);
  if (_mm256_movemask_pd(reinterpret_cast<__m256d>(origin)) != 0)
    for (int l = 0; l < kLaneWidth; ++l)
      if (origin[l]) out[l] = anchor[l];
  m.last = out;
  m.initialized = true;
}
#else
void sin_cos(const Lane4& a, Lane4& s, Lane4& c) {
  for (int l = 0; l < kLaneWidth; ++l) s[l] = std::sin(a[l]), c[l] = std::cos(a[l]);
}
void atan2(const Lane4& y, const Lane4& x, Lane4& out) {
  for (int l = 0; l < kLaneWidth; ++l) out[l] = std::atan2(y[l], x[l]);
}
void atan2c(const Lane4& y, const Lane4& x, Atan2cLanes& m, const Lane4& first_anchor, Lane4& out) {
  const Lane4 anchor = m.initialized ? m.last : first_anchor;
  for (int l = 0; l < kLaneWidth; ++l) out[l] = atan2_nearest(y[l], x[l], anchor[l]);
  m.last = out;
  m.initialized = true;
}
#endif

}  // namespace ntrailer::lanes

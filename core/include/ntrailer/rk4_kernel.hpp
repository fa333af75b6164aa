// The RK4 kernel of the standard N-trailer, eqs. (2), (9), (1) with u_0 = (ω_0, v_0) held, for a
// fixed N and any scalar with + − × (double, or a SIMD lane type: see lane_scalar.hpp).
//
// The right-hand side reads the state only through the angles a_j (β_1 … β_N, and θ_N as a_N):
//   ω_i = v_{i−1} sin β_i / L_i,  v_i = v_{i−1} cos β_i  (2);  β̇_i = ω_{i−1} − ω_i  (9);
//   θ̇_N = ω_N,  ẋ_N = v_N cos θ_N,  ẏ_N = v_N sin θ_N  (1).
// A classic RK4 step evaluates it at a, a + (dt/2) k1, a + (dt/2) k2 and a + dt k3. Only the first
// stage calls sin/cos (one sincos per angle per substep); the others rotate (sin a, cos a) by the
// small stage increment δ:  sin(a+δ) = sin a cos δ + cos a sin δ,  cos(a+δ) = cos a cos δ − sin a sin δ,
// with sin δ, cos δ from their Taylor series (exact to rounding for |δ| ≤ kSmallAngle; a stage
// with a larger δ evaluates sin/cos of a + δ). The stage combination is Boost.Odeint's runge_kutta4 order:
//   x ← x + (dt/6) k1 + (dt/3) k2 + (dt/3) k3 + (dt/6) k4.
#pragma once

#include <cmath>

namespace ntrailer::kernel {

/// Beyond this |δ| the stage angles are evaluated by sin/cos directly (the series below then has
/// a truncation error above 2^−53: δ^9/9! at 1/32 is 2.5e−18 relative to δ).
inline constexpr double kSmallAngle = 1.0 / 32;

/// Stage rotation on/off (off: every stage calls sin/cos, the bits of the odeint kernel before it).
inline constexpr bool kRotateStages = true;

/// What the kernel needs beyond + − ×, on double; a lane type specialises it (lane_scalar.hpp).
template <class T>
struct KernelOps {
  static void sin_cos(const T& a, T& s, T& c) {
    s = std::sin(a);
    c = std::cos(a);
  }
  /// True when the stage may rotate by d (every lane's |d| ≤ kSmallAngle).
  static bool small(const T& d) { return kRotateStages && std::abs(d) <= kSmallAngle; }
};

/// sin δ and cos δ for |δ| ≤ kSmallAngle: Taylor series to δ^7 and δ^8 (Horner in δ²).
template <class T>
inline void small_sin_cos(const T& d, T& s, T& c) {
  const T d2 = d * d;
  s = d * (1.0 + d2 * (-1.0 / 6 + d2 * (1.0 / 120 + d2 * (-1.0 / 5040))));
  c = 1.0 + d2 * (-0.5 + d2 * (1.0 / 24 + d2 * (-1.0 / 720 + d2 * (1.0 / 40320))));
}

/// q̇ from the angles' sin and cos (S[j], C[j], j = 0..N), 1/L_i and the held input.
template <int N, class T>
inline void rhs(const T* S, const T* C, const double* invL, const T& omega0, const T& v0, T* d) {
  T w_prev = omega0, v_prev = v0;
  for (int i = 1; i <= N; ++i) {
    const T w = v_prev * S[i - 1] * invL[i - 1];  // (2)
    v_prev = v_prev * C[i - 1];
    d[i - 1] = w_prev - w;  // (9)
    w_prev = w;
  }
  d[N] = w_prev;  // (1)
  d[N + 1] = v_prev * C[N];
  d[N + 2] = v_prev * S[N];
}

/// The stage at a + h k: sin/cos of every angle rotated from the substep's (S0, C0) when every
/// increment is small (one branch per stage, a loop the compiler vectorises), else by sin/cos.
/// Always inlined: GCC's own choice for rk4_standard<1> followed the rest of plant.cpp's content
/// (+0.8 % of a whole N = 1 run when it was not; docs/performance.md, "Tenth session (offtrack10)").
template <int N, class T>
[[gnu::always_inline]] inline void stage(const T* x, const T* S0, const T* C0, const T* k, double h, const double* invL, const T& omega0,
                  const T& v0, T* d) {
  T S[N + 1], C[N + 1], delta[N + 1];
  bool small = true;
  for (int j = 0; j <= N; ++j) {
    delta[j] = h * k[j];
    small = small && KernelOps<T>::small(delta[j]);
  }
  if (small) {
    for (int j = 0; j <= N; ++j) {
      T sd, cd;
      small_sin_cos(delta[j], sd, cd);
      S[j] = S0[j] * cd + C0[j] * sd;
      C[j] = C0[j] * cd - S0[j] * sd;
    }
  } else {
    for (int j = 0; j <= N; ++j) KernelOps<T>::sin_cos(x[j] + delta[j], S[j], C[j]);
  }
  rhs<N>(S, C, invL, omega0, v0, d);
}

/// `substeps` classic RK4 steps of length dt on q = [β_1 … β_N, θ_N, x_N, y_N] (N + 3 entries).
template <int N, class T>
void rk4_standard(T* q, const double* invL, const T& omega0, const T& v0, double dt, int substeps) {
  constexpr int n = N + 3;
  const double dh = dt / 2.0, dt6 = dt / 6.0, dt3 = dt / 3.0;
  for (int step = 0; step < substeps; ++step) {
    T S0[N + 1], C0[N + 1], k1[n], k2[n], k3[n], k4[n];
    for (int j = 0; j <= N; ++j) KernelOps<T>::sin_cos(q[j], S0[j], C0[j]);
    rhs<N>(S0, C0, invL, omega0, v0, k1);
    stage<N>(q, S0, C0, k1, dh, invL, omega0, v0, k2);
    stage<N>(q, S0, C0, k2, dh, invL, omega0, v0, k3);
    stage<N>(q, S0, C0, k3, dt, invL, omega0, v0, k4);
    for (int j = 0; j < n; ++j) q[j] = q[j] + dt6 * k1[j] + dt3 * k2[j] + dt3 * k3[j] + dt6 * k4[j];
  }
}

}  // namespace ntrailer::kernel

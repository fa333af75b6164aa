// The Single Control Module SCM_i (Fig. 2): from the desired velocities (ω_di, v_di) of segment i
// and the joint angle β_i it yields the desired velocities of segment i−1.
//   v_d,i−1 = L_i ω_di sin β_i + v_di cos β_i                      (7)
//   v_d,i−1 = σ |L_i ω_di sin β_i + v_di cos β_i|                   (23, folding avoidance)
//   β_di    = Atan2c(L_i ω_di · v_d,i−1, v_di · v_d,i−1)             (8)
//   ω_d,i−1 = k_i (β_di − β_i) + β̇_di + ω_di                        (11)
// Written once over the scalar type (double, Jet, or Lane4 for runs in SIMD lanes: lane_cascade.hpp).
#pragma once

#include <cmath>

#include "ntrailer/atan2c.hpp"
#include "ntrailer/scalar.hpp"

namespace ntrailer {

/// The controller's model of one module: L_i (possibly ≠ the plant's, Fig. 6 right) and k_i.
struct ScmParameters {
  double L = 1.0;
  double k = 1.0;
};

template <class T>
struct ScmDesired {
  T v_prev;  // v_d,i−1
  T beta_d;  // β_di
};

/// Eq. (7), or (23) with folding avoidance: v_d,i−1. β may be a double where the velocities are jets
/// (β_i is a constant along the desired flow of SCM_i).
template <class T, class B>
T scm_v_prev(const ScmParameters& p, double sigma, bool folding_avoidance, const T& omega_d, const T& v_d,
             const B& beta) {
  using std::abs;
  using ntrailer::abs;  // Jet, Lane4 (lane_scalar.hpp, when included before this header)
  const auto [s, c] = sin_cos(beta);
  T v_prev = p.L * omega_d * s + v_d * c;  // (7)
  if (folding_avoidance) v_prev = sigma * abs(v_prev);    // (23)
  return v_prev;
}

/// Eqs. (7)/(23) and (8). `memory` is this module's Atan2c; on the first call β_di takes the branch
/// nearest β_i.
template <class T, class B, class Memory>
ScmDesired<T> scm_desired(const ScmParameters& p, double sigma, bool folding_avoidance, const T& omega_d,
                          const T& v_d, const B& beta, Memory& memory) {
  const T v_prev = scm_v_prev(p, sigma, folding_avoidance, omega_d, v_d, beta);
  T beta_d = atan2c(p.L * omega_d * v_prev, v_d * v_prev, memory, value(beta));  // (8)
  return {v_prev, beta_d};
}

/// Eq. (11).
template <class T>
T scm_omega_prev(const ScmParameters& p, const T& beta_d, const T& beta, const T& beta_dot_d, const T& omega_d) {
  return p.k * (beta_d - beta) + beta_dot_d + omega_d;
}

}  // namespace ntrailer

// The feasible full reference configuration q_t by flatness (Section 2, A1): given the last-trailer
// motion (ω_tN, v_tN), each preceding segment follows algebraically,
//   β_ti = atan2(σ L_i ω_ti, σ v_ti),  v_t,i−1 = σ √(v_ti² + L_i² ω_ti²),  ω_t,i−1 = ω_ti + β̇_ti,
// each step consuming one time derivative (computed exactly on jets).
#pragma once

#include <vector>

#include "ntrailer/reference.hpp"

namespace ntrailer {

struct FeasibleConfiguration {
  std::vector<double> beta;   // β_t1 … β_tN (index 0 = joint 1)
  std::vector<double> omega;  // ω_t0 … ω_tN
  std::vector<double> v;      // v_t0 … v_tN
};

FeasibleConfiguration feasible_configuration(const Reference& ref, const std::vector<double>& lengths,
                                             double t);

}  // namespace ntrailer

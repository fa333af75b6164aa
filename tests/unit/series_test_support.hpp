// Test support: two Taylor series compared coefficient by coefficient, each failure naming the
// series, the time and the order (used by the path-clock tests of gear_change and trace_reference).
#pragma once

#include <gtest/gtest.h>

#include <string_view>

#include "ntrailer/jet.hpp"

namespace ntrailer::test {

/// |a[k] − b[k]| ≤ tol for k = 0 … order.
inline void expect_same_series(const Jet& a, const Jet& b, int order, double tol, std::string_view what, double t) {
  for (int k = 0; k <= order; ++k) EXPECT_NEAR(a[k], b[k], tol) << what << " at t = " << t << ", order " << k;
}

}  // namespace ntrailer::test

// The C² interpolating cubic spline through (u_i, f_i), u increasing: per piece [u_i, u_{i+1}]
// the coefficients c of f(u_i + w) = c0 + c1 w + c2 w² + c3 w³. The second derivatives M_i at
// the knots solve the tridiagonal system (Thomas algorithm, O(n))
//   h_{i−1} M_{i−1} + 2 (h_{i−1} + h_i) M_i + h_i M_{i+1} = 6 (Δ_i / h_i − Δ_{i−1} / h_{i−1})
// with natural ends (M = 0) or given end slopes: 2 h_0 M_0 + h_0 M_1 = 6 (Δ_0 / h_0 − f'_0) at the
// start, h_{n−2} M_{n−2} + 2 h_{n−2} M_{n−1} = 6 (f'_{n−1} − Δ_{n−2} / h_{n−2}) at the end.
#pragma once

#include <array>
#include <optional>
#include <vector>

namespace ntrailer {

using CubicPiece = std::array<double, 4>;

/// At least two knots; throws std::invalid_argument unless u increases strictly.
std::vector<CubicPiece> cubic_spline(const std::vector<double>& u, const std::vector<double>& f,
                                     std::optional<double> start_slope = std::nullopt,
                                     std::optional<double> end_slope = std::nullopt);

/// The slopes at the first and at the last knot of the parabola through the first (last) three
/// knots (second-order one-sided differences; two knots: the chord's slope).
std::array<double, 2> end_slopes(const std::vector<double>& u, const std::vector<double>& f);

/// f, f', f'' of a piece at w, on T = double or Jet (Horner).
template <class T>
void evaluate(const CubicPiece& c, const T& w, T& f, T& d1, T& d2) {
  f = ((c[3] * w + c[2]) * w + c[1]) * w + c[0];
  d1 = (3.0 * c[3] * w + 2.0 * c[2]) * w + c[1];
  d2 = 6.0 * c[3] * w + 2.0 * c[2];
}

}  // namespace ntrailer

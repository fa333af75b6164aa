#include "ntrailer/cubic_spline.hpp"

#include <stdexcept>

namespace ntrailer {

std::vector<CubicPiece> cubic_spline(const std::vector<double>& u, const std::vector<double>& f,
                                     std::optional<double> start_slope, std::optional<double> end_slope) {
  const std::size_t n = u.size();
  if (n < 2 || f.size() != n) throw std::invalid_argument("a spline needs at least two knots, one value each");
  std::vector<double> h(n - 1), a(n, 0.0), b(n, 1.0), c(n, 0.0), r(n, 0.0);  // rows a M_{i−1} + b M_i + c M_{i+1} = r
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = u[i + 1] - u[i];
    if (!(h[i] > 0.0)) throw std::invalid_argument("spline knots must increase strictly");
  }
  const auto slope = [&](std::size_t i) { return (f[i + 1] - f[i]) / h[i]; };
  if (start_slope) {
    b[0] = 2 * h[0];
    c[0] = h[0];
    r[0] = 6 * (slope(0) - *start_slope);
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    a[i] = h[i - 1];
    b[i] = 2 * (h[i - 1] + h[i]);
    c[i] = h[i];
    r[i] = 6 * (slope(i) - slope(i - 1));
  }
  if (end_slope) {
    a[n - 1] = h[n - 2];
    b[n - 1] = 2 * h[n - 2];
    r[n - 1] = 6 * (*end_slope - slope(n - 2));
  }
  // Forward elimination and back substitution (diagonally dominant: no pivoting needed).
  for (std::size_t i = 1; i < n; ++i) {
    const double m = a[i] / b[i - 1];
    b[i] -= m * c[i - 1];
    r[i] -= m * r[i - 1];
  }
  std::vector<double> M(n);
  M[n - 1] = r[n - 1] / b[n - 1];
  for (std::size_t i = n - 1; i-- > 0;) M[i] = (r[i] - c[i] * M[i + 1]) / b[i];
  std::vector<CubicPiece> pieces(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i)
    pieces[i] = {f[i], slope(i) - h[i] * (2 * M[i] + M[i + 1]) / 6, M[i] / 2, (M[i + 1] - M[i]) / (6 * h[i])};
  return pieces;
}

std::array<double, 2> end_slopes(const std::vector<double>& u, const std::vector<double>& f) {
  const std::size_t n = u.size();
  if (n < 3) {
    const double s = (f[1] - f[0]) / (u[1] - u[0]);
    return {s, s};
  }
  // f'(u_a) of the parabola through a, b, c: f[a,b] + f[a,b,c] (u_a − u_b).
  const auto at = [&](std::size_t a, std::size_t b, std::size_t c) {
    const double ab = (f[b] - f[a]) / (u[b] - u[a]), bc = (f[c] - f[b]) / (u[c] - u[b]);
    return ab + (bc - ab) / (u[c] - u[a]) * (u[a] - u[b]);
  };
  return {at(0, 1, 2), at(n - 1, n - 2, n - 3)};
}

}  // namespace ntrailer

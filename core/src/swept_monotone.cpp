#include "ntrailer/swept_monotone.hpp"

#include <cstddef>
#include <vector>

namespace ntrailer {
namespace {

/// A vertex in the direction's frame: t along it, s to its left (a rotation and scaling of x, y:
/// the orientation is kept).
struct Along {
  double t, s;
};

/// Where chain c (sorted by increasing t, from the lowest vertex to the highest) is at t, for
/// c[k].t ≤ t ≤ c[k + 1].t; k moves forward.
double s_at(const std::vector<Along>& c, std::size_t& k, double t) {
  while (c[k + 1].t < t) ++k;
  const Along& a = c[k];
  const Along& b = c[k + 1];
  return a.s + (b.s - a.s) * ((t - a.t) / (b.t - a.t));
}

}  // namespace

bool monotone_simple(std::span<const std::array<double, 2>> ring, double dx, double dy) {
  const std::size_t n = ring.size();
  if (n < 3) return false;
  std::vector<Along> v(n);
  std::size_t lo = 0, hi = 0;
  for (std::size_t k = 0; k < n; ++k) {
    v[k] = {ring[k][0] * dx + ring[k][1] * dy, ring[k][1] * dx - ring[k][0] * dy};
    if (v[k].t < v[lo].t) lo = k;
    if (v[k].t > v[hi].t) hi = k;
  }
  if (!(v[hi].t > v[lo].t)) return false;  // no extent along d (or not finite)
  // counter-clockwise from the lowest vertex: the lower chain up to the highest, the upper back
  std::vector<Along> lower, upper, back;  // each at most n long: one allocation apiece
  lower.reserve(n), upper.reserve(n), back.reserve(n);
  lower.push_back(v[lo]), upper.push_back(v[lo]);
  std::size_t k = lo;
  for (; k != hi; k = (k + 1) % n) {
    if (!(v[(k + 1) % n].t > v[k].t)) return false;
    lower.push_back(v[(k + 1) % n]);
  }
  for (; k != lo; k = (k + 1) % n) {
    if (!(v[(k + 1) % n].t < v[k].t)) return false;
    back.push_back(v[k]);
  }
  upper.insert(upper.end(), back.rbegin(), back.rend());  // v[hi] last
  // s_upper − s_lower is linear between consecutive vertices' t: positive at every inner vertex
  // means positive on the whole open interval (the chains meet only at the two ends)
  std::size_t ku = 0, kl = 0;
  for (std::size_t i = 1; i + 1 < lower.size(); ++i)
    if (!(lower[i].s < s_at(upper, ku, lower[i].t))) return false;
  for (std::size_t i = 1; i + 1 < upper.size(); ++i)
    if (!(upper[i].s > s_at(lower, kl, upper[i].t))) return false;
  return true;
}

}  // namespace ntrailer

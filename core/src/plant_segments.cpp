// Plant::segments: the chain (3) of the segments' postures from the last trailer's posture and the
// joint angles, one sincos per angle; into a reused vector (the scenario metrics' per-sample form)
// or returned (the drawings' and the tests'). Its own file, apart from plant.cpp's fixed-N kernels
// (docs/performance.md, "Tenth session (offtrack10)": their inlining moves with that file's content).
#include <cmath>

#include "ntrailer/plant.hpp"

namespace ntrailer {

// One cos and one sin per angle: θ_{i−1}'s, computed for axle_{i−1}, serve the joint of step i − 1.
void Plant::segments(std::span<const double> q, std::vector<Posture<double>>& s) const {
  const int N = trailers();
  s.resize(N + 1);
  s[N] = {q[N], q[N + 1], q[N + 2]};
  double c = std::cos(s[N].theta), sn = std::sin(s[N].theta);  // of θ_i
  for (int i = N; i >= 1; --i) {
    const double th_prev = s[i].theta + q[i - 1];  // θ_{i−1} = θ_i + β_i  (3)
    const double b = hitch_offset(i), L = L_[i - 1];
    const double c_prev = std::cos(th_prev), s_prev = std::sin(th_prev);
    // joint = axle_i + L_i e_i; axle_{i−1} = joint + b_i e_{i−1}
    s[i - 1] = {th_prev, s[i].x + L * c + b * c_prev, s[i].y + L * sn + b * s_prev};
    c = c_prev, sn = s_prev;
  }
}

std::vector<Posture<double>> Plant::segments(std::span<const double> q) const {
  std::vector<Posture<double>> s;
  segments(q, s);
  return s;
}

}  // namespace ntrailer

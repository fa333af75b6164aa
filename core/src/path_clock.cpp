#include "ntrailer/path_clock.hpp"

#include <cmath>

namespace ntrailer {

ReferenceSample<double> on_path_clock(const ReferenceSample<double>& r, double lambda, double V) {
  const double sn = std::sin(r.q.theta), c = std::cos(r.q.theta);
  ReferenceSample<double> n;
  n.q = r.q;
  n.v = r.v / lambda;
  n.omega = r.omega / lambda;
  n.dq = {n.omega, r.dq.x / lambda, r.dq.y / lambda};
  const double vdot = r.ddq.x * c + r.ddq.y * sn;
  const double lambda_dot = (r.v < 0.0 ? -vdot : vdot) / V;  // λ̇ = σ v̇_t / V
  n.ddq = {(r.ddq.theta * lambda - r.omega * lambda_dot) / (lambda * lambda * lambda), -n.v * n.omega * sn,
           n.v * n.omega * c};
  return n;
}

}  // namespace ntrailer

// A reference from a recorded trace of the last trailer (plugin `csv`, docs/references.md):
// samples (t_i, x_i, y_i) interpolated by C² cubic splines x(t), y(t) in time, the end slopes
// from the parabolas through the first and last three samples. Then
//   θ = atan2(σ ẏ, σ ẋ),  v = σ √(ẋ² + ẏ²),  ω = (ẋ ÿ − ẏ ẍ) / (ẋ² + ẏ²),
// exact on each piece to any order (the pieces are cubics: x⁽⁴⁾ = 0 inside a piece; x⃛ jumps at
// the samples, so jets of order ≥ 3 are piecewise). σ is the trace's gear, one for the trace; the
// speed must not vanish at the samples. After the last sample the reference holds its posture.
#pragma once

#include <vector>

#include "ntrailer/cubic_spline.hpp"
#include "ntrailer/reference.hpp"

namespace ntrailer {

class TraceReference final : public Reference {
 public:
  /// t_0 = 0 < t_1 < … (at least 2 samples). Throws std::invalid_argument on a trace it cannot use.
  TraceReference(std::vector<double> t, const std::vector<double>& x, const std::vector<double>& y, double sigma);

  Posture<double> posture(double t) const override;
  ReferenceJets jets(double t, int order) const override;
  /// Up to Jet::kMaxOrder (std::invalid_argument beyond).
  void motion(double t, int order, std::span<double> omega, std::span<double> v) const override;
  ReferenceSample<double> sample(double t) const override;
  double sigma(double) const override { return sigma_; }
  double duration() const override { return t_.back(); }

 private:
  std::size_t piece(double t) const;
  std::vector<double> t_, theta_;  // knots and θ there (unwrapped)
  std::vector<CubicPiece> x_, y_;
  double sigma_;
};

}  // namespace ntrailer

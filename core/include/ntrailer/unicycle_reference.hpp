// The paper's reference (Section 4): the last trailer moves as the unicycle (1) driven by the
// profiles ω_t(τ), v_t(τ) (Sim1, Sim2, lines). θ_t has a closed form; x_t, y_t are integrated by
// Gauss–Legendre quadrature from precomputed checkpoints (to round-off); their Taylor series of
// any order follow exactly from ẋ = v cos θ, ẏ = v sin θ.
// Immutable after construction, so one reference can be shared by threads.
#pragma once

#include <string>
#include <vector>

#include "ntrailer/profile.hpp"
#include "ntrailer/reference.hpp"

namespace ntrailer {

class UnicycleReference final : public Reference {
 public:
  /// Quadrature pieces the construction may integrate (about a second of work) and checkpoints it
  /// keeps (16 MB): beyond kMaxCheckpoints, checkpoints are spaced several pieces apart, so the
  /// memory does not grow with the horizon.
  static constexpr double kMaxPieces = 2e7;
  static constexpr std::size_t kMaxCheckpoints = std::size_t{1} << 20;
  /// Empty if the profiles can be integrated over [0, horizon] within kMaxPieces, else the reason.
  static std::string infeasible(const Profile& omega, const Profile& v, double horizon);

  /// Throws std::invalid_argument if v_t changes sign or the reference is infeasible().
  UnicycleReference(Profile omega, Profile v, Posture<double> start, double horizon);

  Posture<double> posture(double t) const override;
  ReferenceJets jets(double t, int order) const override;
  void motion(double t, int order, std::span<double> omega, std::span<double> v) const override;
  ReferenceSample<double> sample(double t) const override;
  /// The position integrated from the cursor when t lies after it in the same checkpoint interval.
  ReferenceSample<double> sample(double t, ReferenceCursor& cursor) const override;

  /// σ = sgn(v_t), constant (v_t keeps its sign).
  double sigma(double) const override { return v_.c < 0.0 ? -1.0 : 1.0; }
  double sigma() const { return sigma(0.0); }
  /// The same profiles and start over [0, horizon].
  std::shared_ptr<const Reference> extended(double horizon) const override;
  const Profile& omega_profile() const { return omega_; }
  const Profile& v_profile() const { return v_; }

 private:
  double theta(double t) const { return start_.theta + omega_.integral(t); }
  std::size_t interval(double t) const;                         // checkpoint interval of t
  void advance(double t, ReferenceCursor& cursor) const;          // the cursor to the position at t
  ReferenceSample<double> sample_at(double t, double x, double y) const;  // the sample, given the position
  /// ∫_{t0}^{t1} (v cos θ, v sin θ) dτ by composite 8-point Gauss–Legendre.
  void integrate(double t0, double t1, double& dx, double& dy) const;

  Profile omega_, v_;
  Posture<double> start_;
  double piece_;                                 // quadrature piece: small against the fastest oscillation
  double step_;                                  // checkpoint spacing: a whole number of pieces
  std::vector<double> cx_, cy_;                  // positions at k·step_
};

}  // namespace ntrailer

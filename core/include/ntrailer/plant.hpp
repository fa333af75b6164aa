// The plant interface: an N-trailer kinematic model with state q = [β_1 … β_N, θ_N, x_N, y_N]
// (Section 2) and inputs u_0 = (ω_0, v_0). Derived plants only say how the velocities propagate
// along the chain (eq. (2) or its off-axle generalisation) and where the hitches are.
#pragma once

#include <span>
#include <vector>

#include "ntrailer/posture.hpp"

namespace ntrailer {

class Plant {
 public:
  explicit Plant(std::vector<double> lengths);
  virtual ~Plant();

  int trailers() const { return static_cast<int>(L_.size()); }
  int state_size() const { return trailers() + 3; }
  const std::vector<double>& lengths() const { return L_; }
  /// b_i: distance of joint i behind the axle of segment i−1 (0 for the standard N-trailer).
  virtual double hitch_offset(int i) const = 0;

  /// Fictitious inputs ω_i, v_i of every segment i = 0..N (eq. (2) and generalisations);
  /// omega and v have N+1 entries.
  virtual void velocities(std::span<const double> q, double omega0, double v0, std::span<double> omega,
                          std::span<double> v) const = 0;

  /// q̇ = f(q, u_0): β̇_i = ω_{i−1} − ω_i (9), and eq. (1) for the last trailer.
  void derivative(std::span<const double> q, double omega0, double v0, std::span<double> dq) const;

  /// `substeps` classic RK4 steps of length dt with u_0 held (the simulator's inner loop).
  virtual void rk4(std::span<double> q, double omega0, double v0, double dt, int substeps) const;

  /// Posture of every segment, index 0 = tractor … N = last trailer (for drawing and tests).
  std::vector<Posture<double>> segments(std::span<const double> q) const;
  /// The same into `out` (resized to N + 1; its storage reused: no allocation per sample).
  void segments(std::span<const double> q, std::vector<Posture<double>>& out) const;

 private:
  std::vector<double> L_;
};

/// The standard N-trailer: every joint on the preceding axle, eq. (2).
class StandardNTrailer final : public Plant {
 public:
  using Plant::Plant;
  double hitch_offset(int) const override { return 0.0; }
  void rk4(std::span<double> q, double omega0, double v0, double dt, int substeps) const override;
  void velocities(std::span<const double> q, double omega0, double v0, std::span<double> omega,
                  std::span<double> v) const override;
};

/// The general N-trailer with off-axle hitching (joint i a distance b_i behind axle i−1):
/// ω_i = (v_{i−1} sin β_i − b_i ω_{i−1} cos β_i)/L_i,  v_i = v_{i−1} cos β_i + b_i ω_{i−1} sin β_i.
class OffAxleNTrailer final : public Plant {
 public:
  OffAxleNTrailer(std::vector<double> lengths, std::vector<double> offsets);
  double hitch_offset(int i) const override { return b_[i - 1]; }
  void velocities(std::span<const double> q, double omega0, double v0, std::span<double> omega,
                  std::span<double> v) const override;

 private:
  std::vector<double> b_;
};

}  // namespace ntrailer

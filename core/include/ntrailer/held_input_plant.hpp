// What the sampled loop integrates between two samples: ẋ = f(x, u_0) with u_0 = (ω_0, v_0) held.
// The N-trailer (Plant, eqs. (1), (2), (9)) is one; the lone unicycle (N = 0: θ̇ = ω, ẋ = v cos θ,
// ẏ = v sin θ, on which the tracker conformance suite closes the LTPT alone) is another.
#pragma once

#include <span>

#include "ntrailer/plant.hpp"

namespace ntrailer {

class HeldInputPlant {
 public:
  virtual ~HeldInputPlant();
  virtual int state_size() const = 0;
  virtual void derivative(std::span<const double> x, double omega0, double v0, std::span<double> dx) const = 0;
  /// `substeps` classic RK4 steps of length dt.
  virtual void rk4(std::span<double> x, double omega0, double v0, double dt, int substeps) const = 0;
};

/// The N-trailer, q = [β_1 … β_N, θ_N, x_N, y_N] (the plant's own derivative() and rk4()).
class NTrailerDynamics final : public HeldInputPlant {
 public:
  explicit NTrailerDynamics(const Plant& plant) : plant_(plant) {}
  int state_size() const override { return plant_.state_size(); }
  void derivative(std::span<const double> x, double omega0, double v0, std::span<double> dx) const override {
    plant_.derivative(x, omega0, v0, dx);
  }
  void rk4(std::span<double> x, double omega0, double v0, double dt, int substeps) const override {
    plant_.rk4(x, omega0, v0, dt, substeps);
  }
  const Plant& plant() const { return plant_; }

 private:
  const Plant& plant_;
};

/// The lone unicycle (1), x = [θ, x, y].
class UnicycleDynamics final : public HeldInputPlant {
 public:
  int state_size() const override { return 3; }
  void derivative(std::span<const double> x, double omega0, double v0, std::span<double> dx) const override;
  void rk4(std::span<double> x, double omega0, double v0, double dt, int substeps) const override;
};

}  // namespace ntrailer

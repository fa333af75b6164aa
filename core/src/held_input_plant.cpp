#include "ntrailer/held_input_plant.hpp"

#include <array>
#include <boost/numeric/odeint.hpp>
#include <cmath>

namespace ntrailer {

HeldInputPlant::~HeldInputPlant() = default;

void UnicycleDynamics::derivative(std::span<const double> x, double omega0, double v0, std::span<double> dx) const {
  dx[0] = omega0;  // (1)
  dx[1] = v0 * std::cos(x[0]);
  dx[2] = v0 * std::sin(x[0]);
}

void UnicycleDynamics::rk4(std::span<double> x, double omega0, double v0, double dt, int substeps) const {
  using State = std::array<double, 3>;
  State s{x[0], x[1], x[2]};
  auto f = [&](const State& a, State& d, double) { derivative(a, omega0, v0, d); };
  boost::numeric::odeint::runge_kutta4<State> stepper;
  for (int k = 0; k < substeps; ++k) stepper.do_step(f, s, k * dt, dt);
  std::copy(s.begin(), s.end(), x.begin());
}

}  // namespace ntrailer

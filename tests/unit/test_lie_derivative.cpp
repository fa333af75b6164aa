// The exact β̇_di (analytic estimator): on the manifold β = β_d it equals a central finite
// difference of β_di along the actual plant flow, for N = 1, 2, 3, 5 and every tracker plugin found.
#include <gtest/gtest.h>

#include <cmath>

#include "ntrailer/cascade_controller.hpp"
#include "ntrailer/plant.hpp"
#include "ntrailer/plugin_registry.hpp"
#include "ntrailer/unicycle_reference.hpp"

using namespace ntrailer;

namespace {

/// One controller sample: its state and what it set.
struct Sampled {
  std::unique_ptr<ControllerState> state;
  ControlOutput u;
  std::vector<double> beta_d, beta_dot_d;  // index j = module j (0 unused)
  Sampled copy() const { return {state->clone(), u, beta_d, beta_dot_d}; }
};

struct Fixture {
  PluginRegistry reg;
  UnicycleReference ref{Profile{0.15, 0.15, 0.3, 0.0}, Profile{-0.2, 0, 0, 0}, {M_PI / 2, -1.0, 0.0}, 30.0};

  std::shared_ptr<const BetaDotEstimator> analytic() {
    auto p = reg.load<BetaDotEstimator>("analytic");
    return PluginRegistry::make<BetaDotEstimator>(p, resolve_parameters(p->descriptor->parameters, {}, "analytic"));
  }
  std::unique_ptr<CascadeController> controller(const std::shared_ptr<const LoadedPlugin>& tracker, int N) {
    ControllerModel m;
    for (int i = 0; i < N; ++i) m.modules.push_back({0.25 + 0.02 * i, 10.0 + 5.0 * i});
    m.sigma = ref.sigma();
    std::vector<std::shared_ptr<const BetaDotEstimator>> est(N, analytic());
    return std::make_unique<CascadeController>(
        m, PluginRegistry::make<Tracker>(tracker, resolve_parameters(tracker->descriptor->parameters, {}, "t")), est);
  }
  /// A fresh controller sample (memories anchored at the measured β).
  Sampled sample(const CascadeController& c, double t, const std::vector<double>& q) {
    Sampled r{c.make_state(), {}, {}, {}};
    step(c, r, t, q);
    return r;
  }
  /// The next sample of r's state at t (the tracker states move by h·ẋ_c).
  void step(const CascadeController& c, Sampled& r, double t, const std::vector<double>& q) {
    const ReferenceSample<Jet> rj = ref.sample_jet(t, std::max(c.lie_order(), 0));
    const ReferenceSample<double> rs = ref.sample(t);
    std::vector<double> signals(c.signal_names().size());
    r.u = c.step(*r.state, {t, q, rs, &rj, signals});
    const std::span<const double> bd = c.beta_desired(*r.state);
    r.beta_d.assign(1, 0.0);  // index j = module j
    r.beta_d.insert(r.beta_d.end(), bd.begin(), bd.end());
    r.beta_dot_d.assign(1, 0.0);  // the signals beta_dot_d_1 … beta_dot_d_N follow omega_d_N, v_d_N
    r.beta_dot_d.insert(r.beta_dot_d.end(), signals.begin() + 2, signals.begin() + 2 + c.trailers());
  }
};

std::vector<double> flow(const Plant& p, std::vector<double> q, double w0, double v0, double T) {
  const int n = 200;
  const double dt = T / n;
  std::vector<double> k1(q.size()), k2(q.size()), k3(q.size()), k4(q.size()), x(q.size());
  for (int s = 0; s < n; ++s) {
    p.derivative(q, w0, v0, k1);
    for (std::size_t i = 0; i < q.size(); ++i) x[i] = q[i] + dt / 2 * k1[i];
    p.derivative(x, w0, v0, k2);
    for (std::size_t i = 0; i < q.size(); ++i) x[i] = q[i] + dt / 2 * k2[i];
    p.derivative(x, w0, v0, k3);
    for (std::size_t i = 0; i < q.size(); ++i) x[i] = q[i] + dt * k3[i];
    p.derivative(x, w0, v0, k4);
    for (std::size_t i = 0; i < q.size(); ++i) q[i] += dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  return q;
}

}  // namespace

TEST(Analytic, EqualsFiniteDifferenceAlongThePlantFlowOnTheManifold) {
  Fixture f;
  int trackers = 0;
  for (const auto& plugin : f.reg.discover().plugins) {
    if (plugin->descriptor->interface != kind_of<Tracker>().interface) continue;
    ++trackers;
    for (int N : {1, 2, 3, 5}) {
      const auto c = f.controller(plugin, N);
      ASSERT_EQ(c->lie_order(), N);
      std::vector<double> L;
      for (const auto& m : c->model().modules) L.push_back(m.L);
      StandardNTrailer plant(L);
      const double t0 = 7.3;
      const Posture<double> r = f.ref.posture(t0);
      std::vector<double> q(N + 3, 0.0);
      q[N] = r.theta + 0.05;  // off the reference: the tracker is active
      q[N + 1] = r.x - 0.04;
      q[N + 2] = r.y + 0.03;
      // β := β_d from SCM_N down (β_dj depends on β_{j+1..N} only).
      for (int j = N; j >= 1; --j) q[j - 1] = f.sample(*c, t0, q).beta_d[j];
      const auto s0 = f.sample(*c, t0, q);
      for (int j = 1; j <= N; ++j) ASSERT_NEAR(s0.beta_d[j], q[j - 1], 1e-12) << "not on the manifold";
      // Fourth-order central difference along the plant flow with u_0 held (the flow at t0).
      const double d = 1e-4;
      auto beta_d_at = [&](double dt) {
        const auto qd = flow(plant, q, s0.u.omega0, s0.u.v0, dt);
        // Continue from s0: the tracker states move by dt·ẋ_c (the step adds h·ẋ_c, so (dt − h)·ẋ_c
        // first), the memories stay on their branch.
        Sampled sd = s0.copy();
        const StatePart& x = part(c->discrete_layout(), "tracker_x");
        const StatePart& xdot = part(c->discrete_layout(), "tracker_xdot");
        const std::span<double> xd = sd.state->discrete();
        for (std::size_t i = 0; i < x.size; ++i) xd[x.offset + i] += (dt - c->sample_period()) * xd[xdot.offset + i];
        f.step(*c, sd, t0 + dt, qd);
        return sd.beta_d;
      };
      const auto p1 = beta_d_at(d), m1 = beta_d_at(-d), p2 = beta_d_at(2 * d), m2 = beta_d_at(-2 * d);
      for (int j = 1; j <= N; ++j) {
        const double fd = (8 * (p1[j] - m1[j]) - (p2[j] - m2[j])) / (12 * d);
        EXPECT_NEAR(s0.beta_dot_d[j], fd, 1e-6 * std::max(1.0, std::abs(fd)))
            << plugin->descriptor->name << " N=" << N << " module " << j;
      }
    }
  }
  EXPECT_GE(trackers, 1);
}

TEST(Analytic, OrderFollowsTheLowestExactModule) {
  Fixture f;
  auto vfo = f.reg.load<Tracker>("vfo");
  auto zp = f.reg.load<BetaDotEstimator>("zero");
  auto zero = PluginRegistry::make<BetaDotEstimator>(zp, {});
  ControllerModel m;
  for (int i = 0; i < 10; ++i) m.modules.push_back({0.25, 5.0});
  m.sigma = -1;
  std::vector<std::shared_ptr<const BetaDotEstimator>> est(10, zero);
  est[6] = f.analytic();  // module 7 exact, the rest zero: order N − 7 + 1 = 4
  CascadeController c(m, PluginRegistry::make<Tracker>(vfo, resolve_parameters(vfo->descriptor->parameters, {}, "t")), est);
  EXPECT_EQ(c.lie_order(), 4);
  est[0] = f.analytic();  // module 1 exact: order 10 (N up to 10 must work)
  CascadeController c10(m, PluginRegistry::make<Tracker>(vfo, resolve_parameters(vfo->descriptor->parameters, {}, "t")), est);
  EXPECT_EQ(c10.lie_order(), 10);
  std::vector<double> q(13, 0.0);
  q[10] = M_PI / 2;
  const auto s = f.sample(c10, 1.0, q);
  for (double b : s.beta_dot_d) EXPECT_TRUE(std::isfinite(b));
}

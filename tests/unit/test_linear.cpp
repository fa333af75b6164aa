// The sampled linearisation (ntrailer stability) and the LQR design realised in the cascade
// (ntrailer design), checked against the simulation and against the closed-form linear model.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "config.hpp"
#include "ntrailer/gain_design.hpp"
#include "ntrailer/linearization.hpp"

using namespace ntrailer;

namespace {
Config config(const std::string& file, const std::vector<std::string>& sets = {}) {
  return load_config(std::string(NTRAILER_SOURCE_DIR) + "/configs/" + file, sets, {});
}
SampledLinearization linearize(const Config& c, double omega_t) {
  const RunSetup s = instantiate(c);
  return linearize_sampled(*s.plant, *s.controller, omega_t, c.v_t(0.0), s.options);
}
/// ‖ē‖ at the given instants of a simulated run.
std::map<double, double> e_norm_at(const Config& c, std::vector<double> t) {
  const RunSetup s = instantiate(c);
  std::map<double, double> out;
  const RunSummary r = simulate(s.loop(), [&](const LogRecord& rec) {
    for (double ti : t)
      if (std::abs(rec.t - ti) < 1e-9) out[ti] = std::hypot(rec.e.theta, rec.e.x, rec.e.y);
  });
  EXPECT_EQ(r.status, "ok");
  return out;
}
}  // namespace

TEST(Linearization, Sim2RateMatchesTheSimulatedDecay) {
  const Config c = config("paper/sim2.yaml");
  const SampledLinearization L = linearize(c, 0.15);
  ASSERT_TRUE(L.stable());
  auto e = e_norm_at(c, {15.0, 25.0});
  const double measured = -std::log(e[15.0] / e[25.0]) / 10.0;  // in the linear regime, above round-off
  EXPECT_NEAR(measured, L.rate, 0.03 * std::abs(L.rate));
}

TEST(Linearization, StraightLineMatchesTheClosedFormModel) {
  // Paper gains with VFO (outer poles −k_a, −k_p) and with Kanayama (s² + k_θ|v|s + k_y v²), β̇_d := 0.
  const double v = -0.2;
  const std::vector<double> L(3, 0.25);
  struct Case {
    std::string tracker;
    double c_theta, c_y;
  };
  for (const Case& k : {Case{"{plugin: vfo, params: {k_a: 2, k_p: 1}}", 3.0, 2.0 / v},
                        Case{"{plugin: kanayama, params: {k_x: 1, k_y: 4, k_theta: 3}}", 3.0 * 0.2, 4.0 * v}}) {
    const Config c = config("paper/sim2.yaml", {"controller.tracker=" + k.tracker, "controller.estimators={plugin: zero}"});
    const SampledLinearization S = linearize(c, 0.0);
    const StraightLineModel m = straight_line_model(L, v);
    const Eigen::VectorXd K = cascade_state_feedback({{50, 20, 5}, k.c_theta, k.c_y}, L, v);
    const Eigen::VectorXcd p = (m.A - m.B * K.transpose()).eigenvalues();
    for (int i = 0; i < p.size(); ++i) {  // every pole of the model is a pole of the sampled loop (ZOH: ≈ 1 %)
      double best = INFINITY;
      for (int j = 0; j < S.eigenvalues.size(); ++j)
        best = std::min(best, std::abs(std::log(S.eigenvalues[j]) / c.simulation.sample_period - p[i]));
      EXPECT_LT(best, 0.03 * std::abs(p[i]) + 1e-3) << k.tracker << " pole " << p[i];
    }
  }
}

TEST(Linearization, DetectsANonDifferentiableLoop) {
  // Levant's differentiator has |z − β_d|^(1/2) terms: no Jacobian at the steady motion.
  const SampledLinearization levant = linearize(config("paper/sim2.yaml", {"controller.estimators={plugin: levant}"}), 0.15);
  EXPECT_FALSE(levant.differentiable());
  EXPECT_FALSE(levant.stable());
  const SampledLinearization filtered = linearize(config("paper/sim1.yaml"), 0.3);
  EXPECT_TRUE(filtered.differentiable()) << filtered.inconsistency;
  EXPECT_TRUE(filtered.stable());
}

TEST(Linearization, RefusesLoopsWithoutTheFlatnessSteadyMotion) {
  EXPECT_THROW(linearize(config("paper/sim1-L105.yaml"), 0.15), std::invalid_argument);
  EXPECT_THROW(linearize(config("paper/fig7.yaml"), 0.15), std::invalid_argument);
}

TEST(GainDesign, CascadeRealisesEveryStateFeedback) {
  const std::vector<double> L{0.25, 0.3, 0.2, 0.25};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.5, 40.0);
  for (double v : {-0.2, 0.3}) {
    CascadeGains g{{u(rng), u(rng), u(rng), u(rng)}, u(rng), -u(rng)};
    const CascadeGains back = realize_in_cascade(cascade_state_feedback(g, L, v), L, v);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(back.k[i], g.k[i], 1e-12 * g.k[i]);
    EXPECT_NEAR(back.c_theta, g.c_theta, 1e-12 * g.c_theta);
    EXPECT_NEAR(back.c_y, g.c_y, 1e-12 * std::abs(g.c_y));
  }
}

TEST(GainDesign, LqrIsStabilisingOptimalAndRealisableForTenTrailers) {
  const std::vector<double> L(10, 0.25);
  const double v = -0.2, q = 100;
  const StraightLineModel m = straight_line_model(L, v);
  const Eigen::MatrixXd Q = q * Eigen::MatrixXd::Identity(12, 12);
  const Eigen::VectorXd K = lqr_gain(m, Q, 1.0);
  const Eigen::MatrixXd Acl = m.A - m.B * K.transpose();
  EXPECT_LT(Acl.eigenvalues().real().maxCoeff(), -0.2);
  // Optimal: the cost matrix P_K of K (Aclᵀ P + P Acl + Q + K Kᵀ = 0, solved here through Kronecker
  // products, independently of the Hamiltonian) satisfies the stationarity condition K = Bᵀ P_K / r.
  const int n = 12;
  const Eigen::MatrixXd W = Q + K * K.transpose();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n * n, n * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      M.block(i * n, j * n, n, n) += Acl(j, i) * Eigen::MatrixXd::Identity(n, n);  // P Acl
      if (i == j) M.block(i * n, j * n, n, n) += Acl.transpose();                  // Aclᵀ P
    }
  const Eigen::VectorXd p = M.fullPivLu().solve(-Eigen::Map<const Eigen::VectorXd>(W.data(), n * n));
  const Eigen::MatrixXd P = Eigen::Map<const Eigen::MatrixXd>(p.data(), n, n);
  EXPECT_LT((m.B.transpose() * P - K.transpose()).norm(), 1e-6 * K.norm());
  const CascadeGains g = realize_in_cascade(K, L, v);
  for (double k : g.k) EXPECT_GT(k, 0.0);       // the paper's k_i > 0
  EXPECT_GT(g.c_theta, 0.0);                    // Kanayama's k_θ = c_θ/|v| > 0
  EXPECT_GT(g.c_y / v, 0.0);                    // and k_y = c_y/v > 0
  EXPECT_LT(g.c_theta * g.c_theta - 4 * g.c_y * v, 0.0);  // complex outer poles: VFO cannot realise it
}

TEST(GainDesign, TenTrailersTrackTheCircleAtThePredictedRate) {
  const Config c = config("scale/n10.yaml");
  const SampledLinearization L = linearize(c, c.omega_t(0.0));
  ASSERT_TRUE(L.stable());
  auto e = e_norm_at(c, {120.0, 160.0});
  EXPECT_LT(e[160.0], 1e-7);
  const double measured = -std::log(e[120.0] / e[160.0]) / 40.0;
  EXPECT_NEAR(measured, L.rate, 0.05 * std::abs(L.rate));
}

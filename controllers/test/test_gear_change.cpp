// The baselines through a gear change: reverse docking (configs/scenarios/reverse-docking.yaml:
// forward on a straight line, a cusp at 26.18 s, backward into the bay). The full reference is a
// trajectory of the model right through the cusp (σ per segment, β_t held continuous near rest,
// full_reference.hpp), and NMPC and TV-LQR complete the path with modest inputs; on the off-axle
// plant too, with the off-axle reference integrated per gear segment (off_axle_reference.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "config.hpp"
#include "ntrailer/baselines/full_model.hpp"
#include "ntrailer/baselines/full_reference.hpp"

namespace ntrailer::baselines {
namespace {

const std::string kDocking = std::string(NTRAILER_SOURCE_DIR) + "/configs/scenarios/reverse-docking.yaml";

/// The cusp: where σ switches (bisection to 1e-9 s).
double cusp_time(const Reference& ref, double a, double b) {
  while (b - a > 1e-9) {
    const double m = 0.5 * (a + b);
    (ref.sigma(m) == ref.sigma(a) ? a : b) = m;
  }
  return b;
}

/// Before the fix the flat map lost every digit within ~0.05 s after the cusp (v_t → 0 in the
/// jets): β_t1 = −π/2 at 0.1 ms, model residual 1.6e5. Now q̇_t = f(q_t, u_t) to 1e-5 on both sides:
/// 1e-11 outside the window where β_t is continued from |v_t| = 0.1 V to first order in the arc
/// length, inside it a residual growing like |v_t| Δs (measured 2.2e-9 at 10 ms, 1.5e-6 at 0.3 s after
/// the cusp); β_t = 0 on the straight before the cusp and the new segment's geometry after it; u_t → 0
/// at the cusp.
TEST(GearChange, FullReferenceIsATrajectoryThroughTheCusp) {
  const Config c = load_config(kDocking, {}, {});
  const RunSetup s = instantiate(c);
  const FullReference fr = FullReference::extended(*s.reference, c.lengths, 60.0);
  const FullModel m(c.lengths);
  const double t1 = cusp_time(*s.reference, 20.0, 30.0);
  EXPECT_NEAR(t1, 26.178, 1e-3);
  double worst = 0.0;
  for (double d : {-0.5, -0.1, -1e-2, -1e-3, -1e-4, 1e-4, 1e-3, 1e-2, 0.1, 0.3, 0.5, 1.0}) {
    const double t = t1 + d, h = std::min(1e-5, std::abs(d) / 4);
    const ReferencePoint r = fr.at(t);
    ASSERT_TRUE(r.q.allFinite() && r.u.allFinite()) << "d = " << d;
    Vector f;
    m.derivative(r.q, r.u, f);
    const double e = ((fr.at(t + h).q - fr.at(t - h).q) / (2 * h) - f).cwiseAbs().maxCoeff();
    std::printf("  d = %g: %.3g\n", d, e);
    worst = std::max(worst, e);
    if (d < 0) EXPECT_EQ(r.q.head(3).cwiseAbs().maxCoeff(), 0.0) << "d = " << d;  // straight: β_t = 0
    else EXPECT_NEAR(r.q[0], -0.0292, 1e-3) << "d = " << d;                       // the bay's curve
    if (std::abs(d) <= 1e-3) {
      EXPECT_LT(r.u.cwiseAbs().maxCoeff(), 1e-7) << "d = " << d;
    }
  }
  std::printf("[reverse docking] cusp at %.6f s, max |dq_t/dt - f(q_t, u_t)| %.3g\n", t1, worst);
  EXPECT_LT(worst, 1e-5);
}

/// The off-axle chain's reference through the cusp (docs/baselines.md §3a): each gear segment is
/// integrated in its own stable direction (joints behind the axles, b > 0: backward in time before
/// the cusp, forward after it; b < 0 the other way round), so on both sides (q_t, u_t) is a
/// trajectory of the off-axle model and u_t → 0 at the cusp; β_t jumps there, by the flat map's own
/// jump (0 → −0.029 rad: the bay's curve) plus O(b): measured below, the extra part halves with b.
TEST(GearChange, OffAxleReferenceIsATrajectoryOnEachSideOfTheCusp) {
  const Config c = load_config(kDocking, {}, {});
  const RunSetup s = instantiate(c);
  const double t1 = cusp_time(*s.reference, 20.0, 30.0);
  const FullReference flat = FullReference::extended(*s.reference, c.lengths, 30.0);
  const double flat_jump = (flat.at(t1).q - flat.at(t1 - 1e-3).q).head(3).cwiseAbs().maxCoeff();
  double previous = 0.0;
  for (double b : {-0.01, 0.01, 0.005}) {
    const std::vector<double> offsets(3, b);
    const FullReference fr = FullReference::extended(*s.reference, c.lengths, 30.0, offsets);
    ASSERT_TRUE(fr.chain() && fr.chain()->jumps().size() == 1u) << "b = " << b;
    const OffAxleChainReference::Jump& jump = fr.chain()->jumps().front();
    EXPECT_NEAR(jump.t, t1, 1e-9);
    EXPECT_EQ(fr.chain()->direction(), b > 0 ? -1 : 1);
    const FullModel m(c.lengths, offsets);
    double worst = 0.0;
    for (double d : {-20.0, -5.0, -0.5, -0.1, -1e-2, 1e-2, 0.1, 0.5, 1.0, 3.0}) {
      const double t = t1 + d, h = std::min(1e-5, std::abs(d) / 4);
      const ReferencePoint r = fr.at(t);
      ASSERT_TRUE(r.q.allFinite() && r.u.allFinite()) << "b = " << b << ", d = " << d;
      Vector f;
      m.derivative(r.q, r.u, f);
      worst = std::max(worst, ((fr.at(t + h).q - fr.at(t - h).q) / (2 * h) - f).cwiseAbs().maxCoeff());
    }
    for (double d : {-1e-4, 1e-4}) EXPECT_LT(fr.at(t1 + d).u.cwiseAbs().maxCoeff(), 1e-6) << "b = " << b;
    const double extra = std::abs(jump.size() - flat_jump);
    std::printf("[off-axle reverse docking] b = %g: beta_t jumps by %.4g at %.6f s (flat map %.4g), "
                "max |dq_t/dt - f| %.3g\n", b, jump.size(), jump.t, flat_jump, worst);
    EXPECT_LT(worst, 1e-5) << "b = " << b;
    EXPECT_LT(extra, 2.0 * std::abs(b)) << "b = " << b;
    if (b == 0.005) {
      EXPECT_LT(extra, 0.7 * previous);  // O(b)
    }
    previous = extra;
  }
}

/// Upper bounds on a run's final ‖ē‖, max|β|, max|ω_0|.
struct Bounds {
  double e_final = 0.05, beta = 0.5, omega0 = 2.0;
};

/// Runs `config` with the controller `controller` (and `sets`) and checks it within `bounds`,
/// and that it completes the path through the cusp (`complete`).
void expect_docks(const std::string& config, const std::string& controller, std::vector<std::string> sets = {},
                  const Bounds& bounds = {}, bool complete = true) {
  sets.push_back("controller=" + controller);
  const RunSummary r = simulate(instantiate(load_config(config, sets, {})).loop());
  std::printf("[%s] %s%s: completed %d, e_norm_final %.3g, max|beta| %.3f, max|w0| %.3f, max|v0| %.3f\n",
              config.c_str(), controller.c_str(), sets.size() > 1 ? " (off-axle)" : "", r.completed, r.e_norm_final,
              r.max_abs_beta, r.max_abs_omega0, r.max_abs_v0);
  ASSERT_TRUE(r.ok()) << config << " " << controller;
  if (complete) {
    EXPECT_TRUE(r.completed) << config << " " << controller;
  }
  EXPECT_LT(r.e_norm_final, bounds.e_final) << config << " " << controller;
  EXPECT_LT(r.max_abs_beta, bounds.beta) << config << " " << controller;
  EXPECT_LT(r.max_abs_omega0, bounds.omega0) << config << " " << controller;
}

const char* const kNmpc = "{plugin: nmpc, sample_period: 0.001, params: {omega_max: 10, v_max: 5}}";
const char* const kTvlqr = "{plugin: tvlqr, sample_period: 0.001}";

/// Both baselines pass the cusp and complete the path, on the waypoint path and on its CSV trace
/// (configs/scenarios/reverse-docking-csv.yaml, whose time law overshoots rest by a hair: v_t =
/// +2.8e-6 10 ms before the final stop while σ = −1). Before the fix: NMPC max|ω_0| 10 rad/s at
/// its bound and max|β| 1.53; TV-LQR 1279 rad/s and `completed` 0, and on the trace it jack-knifed
/// at the final stop (β_t3 = π there). Measured in docs/baselines.md.
TEST(GearChange, NmpcAndTvlqrCompleteReverseDocking) {
  const std::string csv = std::string(NTRAILER_SOURCE_DIR) + "/configs/scenarios/reverse-docking-csv.yaml";
  for (const std::string& config : {kDocking, csv})
    for (const char* controller : {kNmpc, kTvlqr}) expect_docks(config, controller);
}

/// The same on the off-axle plant (0.01 m offsets, joints behind the axles), each baseline with the
/// off-axle model and the reference integrated per gear segment (β_t jumps at the cusp, above).
/// Through the cusp (30 s; the NMPC with an update every 0.1 s to keep it short) the inputs stay
/// small: measured max|ω_0| 0.08 rad/s, max|β| 0.03. The whole path (TV-LQR) completes, but at
/// 44.5 s, where the bay curve's curvature has a kink (the flat map's β_t2 jumps by 0.11 rad), the
/// off-axle β_t has a fast transient (β_t1 swings to +0.44 rad and back within 0.5 s: the
/// chain's L/b amplification) which the law follows: max|ω_0| 9.7 rad/s, max|β| 0.56 (NMPC
/// 7.9, 0.48; docs/baselines.md §3a).
TEST(GearChange, OffAxleNmpcAndTvlqrPassTheCuspAndCompleteReverseDocking) {
  const std::vector<std::string> off_axle = {"plant.model=off_axle", "plant.hitch_offsets=[0.01, 0.01, 0.01]",
                                             "horizon=30"};
  const Bounds cusp{1e-2, 0.05, 0.2};
  expect_docks(kDocking, kTvlqr, off_axle, cusp, false);
  expect_docks(kDocking, "{plugin: nmpc, sample_period: 0.001, params: {omega_max: 10, v_max: 5, update_period: 0.1}}",
               off_axle, cusp, false);
  expect_docks(kDocking, kTvlqr, {off_axle[0], off_axle[1]}, Bounds{0.05, 0.6, 12.0});
}

/// The off-axle reference's jump at the cusp is a notice on the run's channel (ControllerContext::
/// notices, run_notices.hpp): once for the run, in its summary; none on the standard plant. A key
/// emitted again is dropped.
TEST(GearChange, OffAxleCuspJumpIsOneNoticeOfTheRun) {
  const std::vector<std::string> sets = {"horizon=16", "controller={plugin: tvlqr, sample_period: 0.01}"};
  std::vector<std::string> off_axle = sets;
  off_axle.insert(off_axle.end(), {"plant.model=off_axle", "plant.hitch_offsets=[0.01, 0.01, 0.01]"});
  const RunSetup s = instantiate(load_config(kDocking, off_axle, {}));
  ASSERT_EQ(s.notices->texts().size(), 1u);
  EXPECT_EQ(s.notices->texts()[0].rfind("off-axle reference: beta_t jumps by ", 0), 0u) << s.notices->texts()[0];
  EXPECT_NE(s.notices->texts()[0].find("at the cusp t = 26.178"), std::string::npos) << s.notices->texts()[0];
  EXPECT_EQ(simulate(s.loop()).notices, s.notices->texts());
  const RunSetup standard = instantiate(load_config(kDocking, sets, {}));
  EXPECT_TRUE(standard.notices->texts().empty());
  EXPECT_TRUE(simulate(standard.loop()).notices.empty());
  int printed = 0;
  RunNotices n([&](const std::string&) { ++printed; });
  EXPECT_TRUE(n.emit("k", "first"));
  EXPECT_FALSE(n.emit("k", "second"));
  EXPECT_TRUE(n.emit("other", "third"));
  EXPECT_EQ(n.texts(), (std::vector<std::string>{"first", "third"}));
  EXPECT_EQ(printed, 2);
}

}  // namespace
}  // namespace ntrailer::baselines

// Tracker conformance suite: what every LTPT plugin must satisfy, run against one plugin library.
//
//   tracker_conformance --plugin /path/to/libntrailer_tracker_NAME.so [--param NAME=VALUE]... [gtest flags]
//
// In-tree trackers are registered in ctest once each (conformance.tracker.NAME); the binary is
// installed so that out-of-tree authors can run it on their own library.
//
// Checks (test names): the kind-independent ones of common_checks.hpp (Handshake.*,
// SelfDescription.*, Parameters.*), then
//   Determinism.*        conformance::expect_deterministic on Sim1 backward from the two starts:
//                        reruns, a second object and concurrent runs on one shared object are
//                        bit-identical (all run state is in the context); every evaluation writes
//                        every declared state derivative (checked in every run).
//   Jet.*                evaluation on Jet at order 0, and the constant term at order 2, equals the
//                        double evaluation (outputs and state derivatives); the order-2 coefficients
//                        match finite differences of the double law along the same path.
//   LoneUnicycle/*       the tracker's (ω, v) drive a lone unicycle (θ̇ = ω, ẋ = v cos θ, ẏ = v sin θ)
//                        from 0.3 m / 0.3 rad off the reference (two starts, either side);
//                        ‖ē‖ = ‖q̄_t − q̄‖ (θ not wrapped) must stay below 1e-6 from τ = 40 s to the
//                        end of the run (60 s). References from q̄_t(0) = (π/2, −1, 0) (Section 4):
//                        line (ω_t = 0), circle (ω_t = 0.15), Sim1 (ω_t = 0.15(1 + sin 0.3τ)), each
//                        forward (v_t = +0.2 m/s) and backward (v_t = −0.2 m/s, as in Sim1/Sim2).
//     SampledData.*      the framework's loop (SampledLoop, the LTPT alone as a cascade of N = 0
//                        modules on the lone unicycle): tracker sampled at 1 ms, zero-order hold,
//                        RK4 at 1 ms, its states Euler-held between samples; line and circle.
//     ContinuousTime.*   the law itself: tracker evaluated at every RK4 stage (1 ms), its states
//                        integrated with the plant; line, circle and Sim1.
//     SampledDataSim1.*  Sim1 in the framework's loop, where a held ω lags the time-varying ω_t and
//                        leaves an O(h) residual (≈ 3e-6 with the paper's VFO gains at 1 ms): below
//                        1e-6 outright, or first order in h with a Richardson extrapolation to h = 0
//                        below 1e-6.
// The whole binary runs in a few seconds per plugin.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "common_checks.hpp"
#include "ntrailer/cascade_controller.hpp"
#include "ntrailer/error.hpp"
#include "ntrailer/held_input_plant.hpp"
#include "ntrailer/plugin_registry.hpp"
#include "ntrailer/profile.hpp"
#include "ntrailer/unicycle_reference.hpp"
#include "ntrailer/sampled_loop.hpp"

namespace {

using namespace ntrailer;

// The plugin under test: loaded by common_checks.cpp (which also holds the kind-independent checks).
using conformance::desc;
using conformance::where;

std::shared_ptr<Tracker> make(const conformance::Given& given = conformance::given()) {
  return PluginRegistry::make<Tracker>(conformance::plugin(), resolve_parameters(desc().parameters, given, where()));
}

// ---------------------------------------------------------------------------------------------
// The closed loop of a lone unicycle driven by the tracker.
constexpr double kH = 1e-3;            // sample period = RK4 step [s]
constexpr double kTol = 1e-6;          // ‖ē‖ required
constexpr double kConvergedBy = 40.0;  // [s]
constexpr double kHorizon = 60.0;      // [s]
const Posture<double> kRefStart{std::numbers::pi / 2, -1.0, 0.0};  // q̄_t(0), Section 4

struct Scenario {
  std::string name;
  Profile omega, v;
};

UnicycleReference make_reference(const Scenario& s, double horizon) {
  return UnicycleReference(s.omega, s.v, kRefStart, horizon + 1.0);
}

Scenario sim1(double v) { return {"sim1", Profile{0.15, 0.15, 0.3, 0.0}, Profile{v}}; }

/// What a hook sees of the tracker's run state at a sample (after its evaluation there).
struct Workspace {
  std::vector<double> x, xdot;
  std::vector<Atan2cMemory> mem;
  explicit Workspace(const Tracker& t)
      : x(t.state_size(), 0.0), xdot(t.state_size(), 0.0), mem(t.memory_size()) {}
  Workspace(std::span<const double> x_, std::span<const double> xdot_, std::span<const Atan2cMemory> mem_)
      : x(x_.begin(), x_.end()), xdot(xdot_.begin(), xdot_.end()), mem(mem_.begin(), mem_.end()) {}
};

/// One sample of a run, for bit-wise comparison.
struct Sample {
  double omega, v;
  Posture<double> q;
  std::vector<double> x;
};

struct RunResult {
  std::string failure;        // empty: the run completed
  double settle = 0.0;        // first τ after which ‖ē‖ < kTol at every sample until the end
  double tail_max = 0.0;      // max ‖ē‖ over [kConvergedBy, end]
  double e_max = 0.0;         // max ‖ē‖ over the run
  std::vector<Sample> trace;  // when requested
};

/// Called at every sample of a sampled run with the tracker's input there, its run state after the
/// evaluation and the output (ω, v) it gave.
using SampleHook =
    std::function<void(const TrackerInput<double>&, const Workspace&, const TrackerOutput<double>& output)>;

double e_norm(const Posture<double>& r, const Posture<double>& q) {
  return std::sqrt((r.theta - q.theta) * (r.theta - q.theta) + (r.x - q.x) * (r.x - q.x) + (r.y - q.y) * (r.y - q.y));
}

/// The checks at every sample, common to both loops: derivatives written, outputs finite, ‖ē‖
/// bounded; the statistics of ‖ē‖ and the trace. False (res.failure set) when the run must stop.
class SampleChecks {
 public:
  SampleChecks(RunResult& res, bool keep_trace) : res_(res), keep_(keep_trace) {}
  bool check(double t, const Posture<double>& ref, const Posture<double>& q, std::span<const double> x,
             std::span<const double> xdot, const TrackerOutput<double>& out) {
    for (std::size_t i = 0; i < xdot.size(); ++i)
      if (!std::isfinite(xdot[i]))
        return fail("state derivative " + std::to_string(i) + " not written (or not finite) at t = " + std::to_string(t));
    if (!std::isfinite(out.omega) || !std::isfinite(out.v)) return fail("non-finite output at t = " + std::to_string(t));
    const double e = e_norm(ref, q);
    res_.e_max = std::max(res_.e_max, e);
    if (t >= kConvergedBy - 1e-9) res_.tail_max = std::max(res_.tail_max, e);
    if (e < kTol) {
      if (!settled_) res_.settle = t;
      settled_ = true;
    } else {
      settled_ = false;
    }
    if (e > 100.0 || !std::isfinite(e))
      return fail("diverged: ‖ē‖ = " + std::to_string(e) + " at t = " + std::to_string(t));
    if (keep_) res_.trace.push_back({out.omega, out.v, q, std::vector<double>(x.begin(), x.end())});
    return true;
  }
  bool fail(const std::string& why) {
    res_.failure = why;
    return false;
  }
  void finish() {
    if (!settled_) res_.settle = std::numeric_limits<double>::infinity();
  }

 private:
  RunResult& res_;
  bool keep_;
  bool settled_ = false;
};

/// How the loop is closed.
enum class Loop {
  SampledZoh,     // the framework's SampledLoop: tracker sampled every h, (ω, v) held, unicycle by RK4
  ContinuousRk4,  // tracker evaluated at every RK4 stage, x_c integrated with the plant by RK4
};

/// The framework's loop with the LTPT alone (a cascade of N = 0 modules) on the lone unicycle.
class SampledRun final : public LoopObserver {
 public:
  SampledRun(const CascadeController& c, SampleChecks& checks, const SampleHook& hook)
      : c_(c), checks_(checks), hook_(hook) {}
  LoopHooks hooks() const override { return {.sample = Cadence::never(), .control = Cadence::each()}; }
  std::optional<LoopStop> on_control(const LoopState& s) override {
    const std::span<const double> q = s.continuous();
    const TrackerInput<double> in{s.reference(), {q[0], q[1], q[2]}, s.t(), c_.model().sigma};
    const TrackerOutput<double> out{s.input().omega0, s.input().v0};
    if (!checks_.check(s.t(), s.reference().q, in.q, s.discrete("tracker_x"), s.discrete("tracker_xdot"), out))
      return LoopStop{Termination::Divergence, {}, "stopped by the checks"};
    if (hook_) hook_(in, Workspace(s.discrete("tracker_x"), s.discrete("tracker_xdot"), c_.tracker_memory(s.controller())), out);
    return std::nullopt;
  }

 private:
  const CascadeController& c_;
  SampleChecks& checks_;
  const SampleHook& hook_;
};

RunResult run_sampled(const std::shared_ptr<const Tracker>& trk, const UnicycleReference& ref, Posture<double> q,
                      double horizon, bool keep_trace, const SampleHook& hook, double h) {
  RunResult res;
  SampleChecks checks(res, keep_trace);
  ControllerModel m;
  m.sigma = ref.sigma();
  m.sample_period = h;
  m.tracker_name = desc().name;
  const CascadeController c(m, trk, {});
  const UnicycleDynamics unicycle;
  const SampledLoop loop(unicycle, ref, c, LoopOptions{Integrator::Rk4, 1, 0.0, 0.0, false, {}, {}});
  LoopState s = loop.make_state({q.theta, q.x, q.y});
  SampledRun observer(c, checks, hook);
  LoopObserver* observers[] = {&observer};
  const auto stop = loop.run(s, std::lround(horizon / h), observers);
  if (stop && res.failure.empty()) res.failure = "evaluate threw: " + stop->status;
  checks.finish();
  return res;
}

/// The law in continuous time: classical RK4 on (q̄, x_c) with the tracker inside every stage.
RunResult run_continuous(const Tracker& trk, const UnicycleReference& ref, Posture<double> q, double horizon,
                         bool keep_trace, double h) {
  RunResult res;
  SampleChecks checks(res, keep_trace);
  Workspace w(trk);
  const long steps = std::lround(horizon / h);
  const double sigma = ref.sigma();
  // ẏ for y = (θ, x, y, x_c) at τ (writes the Atan2c memories like any evaluation).
  std::vector<double> stage_x(w.x.size());
  auto f = [&](double t, const Posture<double>& p, const std::vector<double>& x, Posture<double>& dp,
               std::vector<double>& dx) {
    stage_x = x;
    std::fill(dx.begin(), dx.end(), std::numeric_limits<double>::quiet_NaN());
    TrackerContext<double> ctx(stage_x, dx, w.mem, true);
    const TrackerOutput<double> o = trk.evaluate(TrackerInput<double>{ref.sample(t), p, t, sigma}, ctx);
    dp = {o.omega, o.v * std::cos(p.theta), o.v * std::sin(p.theta)};
    return o;
  };
  const std::size_t n = w.x.size();
  auto axpy = [n](const std::vector<double>& x, const std::vector<double>& d, double a) {
    std::vector<double> r(n);
    for (std::size_t i = 0; i < n; ++i) r[i] = x[i] + a * d[i];
    return r;
  };
  auto padd = [](const Posture<double>& p, const Posture<double>& d, double a) {
    return Posture<double>{p.theta + a * d.theta, p.x + a * d.x, p.y + a * d.y};
  };
  for (long k = 0; k <= steps; ++k) {
    const double t = k * h;
    const ReferenceSample<double> r = ref.sample(t);
    TrackerOutput<double> out{};
    try {
      if (k == 0) trk.initial_state(TrackerInput<double>{r, q, t, sigma}, w.x);
      Posture<double> p1;
      out = f(t, q, w.x, p1, w.xdot);  // k1 of the step: the sample's own evaluation
      if (!checks.check(t, r.q, q, w.x, w.xdot, out)) return res;
      if (k == steps) break;
      const std::vector<double> x1 = w.xdot;
      Posture<double> p2, p3, p4;
      std::vector<double> x2(n), x3(n), x4(n);
      f(t + h / 2, padd(q, p1, h / 2), axpy(w.x, x1, h / 2), p2, x2);
      f(t + h / 2, padd(q, p2, h / 2), axpy(w.x, x2, h / 2), p3, x3);
      f(t + h, padd(q, p3, h), axpy(w.x, x3, h), p4, x4);
      q = {q.theta + h / 6 * (p1.theta + 2 * p2.theta + 2 * p3.theta + p4.theta),
           q.x + h / 6 * (p1.x + 2 * p2.x + 2 * p3.x + p4.x), q.y + h / 6 * (p1.y + 2 * p2.y + 2 * p3.y + p4.y)};
      for (std::size_t i = 0; i < n; ++i) w.x[i] += h / 6 * (x1[i] + 2 * x2[i] + 2 * x3[i] + x4[i]);
    } catch (const std::exception& e) {
      res.failure = "evaluate threw at or after t = " + std::to_string(t) + ": " + e.what();
      return res;
    }
  }
  checks.finish();
  return res;
}

RunResult run(const std::shared_ptr<const Tracker>& trk, const UnicycleReference& ref, Posture<double> q,
              double horizon, bool keep_trace, const SampleHook& hook = {}, Loop loop = Loop::SampledZoh,
              double h = kH) {
  if (loop == Loop::SampledZoh) return run_sampled(trk, ref, q, horizon, keep_trace, hook, h);
  return run_continuous(*trk, ref, q, horizon, keep_trace, h);
}

/// The two starts: 0.3 m / 0.3 rad off the reference, on either side.
std::vector<Posture<double>> starts() {
  const double th = kRefStart.theta;
  return {{th + 0.3, kRefStart.x + 0.3 * std::cos(th + std::numbers::pi / 2), kRefStart.y + 0.3 * std::sin(th + std::numbers::pi / 2)},
          {th - 0.3, kRefStart.x + 0.3 * std::cos(th - 3 * std::numbers::pi / 4),
           kRefStart.y + 0.3 * std::sin(th - 3 * std::numbers::pi / 4)}};
}

// =============================================================================================
// Determinism and reset
TEST(Determinism, RunsBitIdenticalAlsoConcurrentlyOnOneObject) {
  REQUIRE_PLUGIN();
  const auto ref = make_reference(sim1(-0.2), 10.0);
  conformance::expect_deterministic<Tracker>([&](const Tracker& trk, int start) {
    // A fresh context = the framework's reset; the object is borrowed (aliasing pointer, no ownership).
    const RunResult r = run(std::shared_ptr<const Tracker>(std::shared_ptr<const Tracker>(), &trk), ref, starts()[start], 10.0, true);
    conformance::Trace t{{}, r.failure};
    for (const Sample& k : r.trace) {
      t.values.insert(t.values.end(), {k.omega, k.v, k.q.theta, k.q.x, k.q.y});
      t.values.insert(t.values.end(), k.x.begin(), k.x.end());
    }
    return t;
  });
}

// =============================================================================================
// Evaluation on Jet
struct JetCase {
  TrackerInput<Jet> in;
  std::vector<Jet> x;
};

/// Inputs as series along a path through the sample: q̄(s) with q̄̇ from the sample's (held) output,
/// the states with their last derivative, τ + s.
JetCase jet_input(const UnicycleReference& ref, const TrackerInput<double>& in, const Workspace& w,
                  const TrackerOutput<double>& prev, int order) {
  auto series = [order](double c0, double c1, double c2) {
    Jet j(c0, order);
    if (order >= 1) j[1] = c1;
    if (order >= 2) j[2] = c2;
    return j;
  };
  const double th = in.q.theta, om = prev.omega, v = prev.v;
  JetCase c;
  c.in.ref = ref.sample_jet(value(in.t), order);
  c.in.q = {series(th, om, 0.0), series(in.q.x, v * std::cos(th), -0.5 * v * om * std::sin(th)),
            series(in.q.y, v * std::sin(th), 0.5 * v * om * std::cos(th))};
  c.in.t = Jet::variable(in.t, order);
  c.in.sigma = in.sigma;
  for (std::size_t i = 0; i < w.x.size(); ++i) c.x.push_back(series(w.x[i], w.xdot[i], 0.0));
  return c;
}

/// The double input on the same path at s.
TrackerInput<double> double_input_at(const UnicycleReference& ref, const JetCase& c, double s) {
  auto at = [s](const Jet& j) {
    double r = 0.0;
    for (int k = j.order(); k >= 0; --k) r = r * s + j[k];
    return r;
  };
  TrackerInput<double> in;
  in.ref = ref.sample(at(c.in.t));
  in.q = {at(c.in.q.theta), at(c.in.q.x), at(c.in.q.y)};
  in.t = at(c.in.t);
  in.sigma = c.in.sigma;
  return in;
}

struct Eval {
  TrackerOutput<double> out;
  std::vector<double> xdot;
};

Eval eval_double(const Tracker& trk, const TrackerInput<double>& in, std::vector<double> x,
                 std::vector<Atan2cMemory> mem) {
  Eval e;
  e.xdot.assign(x.size(), std::numeric_limits<double>::quiet_NaN());
  TrackerContext<double> ctx(x, e.xdot, mem, false);
  e.out = trk.evaluate(in, ctx);
  return e;
}

/// Runs Sim1 backward and calls `check` at every 250th sample from 0.25 s on.
void along_run(const std::function<void(const Tracker&, const UnicycleReference&, const TrackerInput<double>&,
                                        const Workspace&, const TrackerOutput<double>&)>& check) {
  const auto trk = make();
  const auto ref = make_reference(sim1(-0.2), 6.0);
  long k = 0;
  const RunResult r = run(trk, ref, starts()[0], 6.0, false,
                          [&](const TrackerInput<double>& in, const Workspace& w, const TrackerOutput<double>& prev) {
                            if (k++ % 250 == 0 && in.t > 0.2) check(*trk, ref, in, w, prev);
                          });
  ASSERT_EQ(r.failure, "");
}

double tol(double a) { return 1e-12 * (1.0 + std::abs(a)); }

void expect_constant_terms_equal(int order) {
  int checked = 0;
  along_run([&](const Tracker& trk, const UnicycleReference& ref, const TrackerInput<double>& in, const Workspace& w,
                const TrackerOutput<double>& prev) {
    const Eval d = eval_double(trk, in, w.x, w.mem);
    JetCase c = jet_input(ref, in, w, prev, order);
    std::vector<Jet> xdot(w.x.size(), Jet(std::numeric_limits<double>::quiet_NaN(), order));
    std::vector<Atan2cMemory> mem = w.mem;
    TrackerContext<Jet> ctx(c.x, xdot, mem, false);
    const TrackerOutput<Jet> j = trk.evaluate(c.in, ctx);
    SCOPED_TRACE("t = " + std::to_string(in.t));
    EXPECT_EQ(j.omega.order(), order);
    EXPECT_EQ(j.v.order(), order);
    EXPECT_NEAR(j.omega.value(), d.out.omega, tol(d.out.omega));
    EXPECT_NEAR(j.v.value(), d.out.v, tol(d.out.v));
    for (std::size_t i = 0; i < xdot.size(); ++i) EXPECT_NEAR(xdot[i].value(), d.xdot[i], tol(d.xdot[i])) << "state " << i;
    ++checked;
  });
  EXPECT_GT(checked, 10);
}

TEST(Jet, Order0EqualsDouble) {
  REQUIRE_PLUGIN();
  expect_constant_terms_equal(0);
}

TEST(Jet, Order2ConstantTermEqualsDouble) {
  REQUIRE_PLUGIN();
  expect_constant_terms_equal(2);
}

TEST(Jet, Order2CoefficientsMatchFiniteDifferences) {
  REQUIRE_PLUGIN();
  // The jet of the output along a path is its Taylor series: compare with central differences of
  // the double law along the same (polynomial) path. A law that reads value() where it should keep
  // the series (no derivatives through it) fails here.
  constexpr double d = 1e-4;
  int checked = 0;
  along_run([&](const Tracker& trk, const UnicycleReference& ref, const TrackerInput<double>& in, const Workspace& w,
                const TrackerOutput<double>& prev) {
    JetCase c = jet_input(ref, in, w, prev, 2);
    std::vector<Jet> xdot(w.x.size(), Jet(0.0, 2));
    std::vector<Atan2cMemory> mem = w.mem;
    TrackerContext<Jet> ctx(c.x, xdot, mem, false);
    const TrackerOutput<Jet> j = trk.evaluate(c.in, ctx);
    auto x_at = [&](double s) {
      std::vector<double> x(w.x.size());
      for (std::size_t i = 0; i < x.size(); ++i) x[i] = c.x[i][0] + s * c.x[i][1];
      return x;
    };
    const Eval m = eval_double(trk, double_input_at(ref, c, -d), x_at(-d), w.mem);
    const Eval z = eval_double(trk, double_input_at(ref, c, 0.0), x_at(0.0), w.mem);
    const Eval p = eval_double(trk, double_input_at(ref, c, d), x_at(d), w.mem);
    auto check = [&](const Jet& jj, double fm, double f0, double fp, const char* what) {
      const double d1 = (fp - fm) / (2 * d), d2 = (fp - 2 * f0 + fm) / (d * d);
      const double scale = 1.0 + std::abs(f0) + std::abs(jj.derivative(1)) + std::abs(jj.derivative(2));
      EXPECT_NEAR(jj.derivative(1), d1, 1e-6 * scale) << what << "', first derivative";
      EXPECT_NEAR(jj.derivative(2), d2, 1e-3 * scale) << what << "', second derivative";
    };
    SCOPED_TRACE("t = " + std::to_string(in.t));
    check(j.omega, m.out.omega, z.out.omega, p.out.omega, "omega");
    check(j.v, m.out.v, z.out.v, p.out.v, "v");
    for (std::size_t i = 0; i < xdot.size(); ++i) check(xdot[i], m.xdot[i], z.xdot[i], p.xdot[i], "state derivative");
    ++checked;
  });
  EXPECT_GT(checked, 10);
}

// =============================================================================================
// Closed-loop convergence of a lone unicycle
struct ConvergenceCase {
  std::string reference;  // line | circle | sim1
  double v;               // ±0.2
};

Scenario scenario(const ConvergenceCase& c) {
  if (c.reference == "line") return {"line", Profile{0.0}, Profile{c.v}};
  if (c.reference == "circle") return {"circle", Profile{0.15}, Profile{c.v}};
  return sim1(c.v);
}

std::string label(const ConvergenceCase& c) { return c.reference + (c.v > 0 ? "_forward" : "_backward"); }
void PrintTo(const ConvergenceCase& c, std::ostream* os) { *os << label(c); }  // for gtest messages

void report(const std::string& what, int start, const RunResult& r) {
  std::ostringstream os;
  os.precision(3);
  os << desc().name << " " << what << " start " << start << ": ‖ē‖ < 1e-6 from t = " << r.settle
     << " s; max ‖ē‖ over [40, 60] s = " << r.tail_max << ", over the run = " << r.e_max;
  std::printf("[ result   ] %s\n", os.str().c_str());
}

/// Runs both starts; expects ‖ē‖ < 1e-6 over [40 s, 60 s].
void expect_converges(const ConvergenceCase& c, Loop loop, const std::string& what) {
  const auto trk = make();
  const auto ref = make_reference(scenario(c), kHorizon);
  int i = 0;
  for (const Posture<double>& q0 : starts()) {
    SCOPED_TRACE("start " + std::to_string(i) + ": (" + std::to_string(q0.theta) + ", " + std::to_string(q0.x) +
                 ", " + std::to_string(q0.y) + ")");
    const RunResult r = run(trk, ref, q0, kHorizon, false, {}, loop);
    ASSERT_EQ(r.failure, "");
    report(what + " " + label(c), i, r);
    ::testing::Test::RecordProperty("settle_s_start" + std::to_string(i), std::to_string(r.settle));
    EXPECT_LT(r.tail_max, kTol) << "max ‖ē‖ over [40, 60] s; ‖ē‖ < 1e-6 from t = " << r.settle << " s";
    ++i;
  }
}

// (a) The framework's loop, tracker sampled at 1 ms with ZOH. On the line and the circle the
//     reference inputs are constant, so the held inputs are exact at ē = 0 and the loop must
//     converge to round-off.
class SampledData : public ::testing::TestWithParam<ConvergenceCase> {};
TEST_P(SampledData, ErrorBelow1e6From40s) {
  REQUIRE_PLUGIN();
  expect_converges(GetParam(), Loop::SampledZoh, "sampled 1 ms");
}
INSTANTIATE_TEST_SUITE_P(LoneUnicycle, SampledData,
                         ::testing::Values(ConvergenceCase{"line", 0.2}, ConvergenceCase{"line", -0.2},
                                           ConvergenceCase{"circle", 0.2}, ConvergenceCase{"circle", -0.2}),
                         [](const ::testing::TestParamInfo<ConvergenceCase>& p) { return label(p.param); });

// (b) The law itself (continuous time: evaluated at every RK4 stage, step 1 ms, so the loop's
//     discretisation error is O(h⁴)): asymptotic convergence on all three references.
class ContinuousTime : public ::testing::TestWithParam<ConvergenceCase> {};
TEST_P(ContinuousTime, ErrorBelow1e6From40s) {
  REQUIRE_PLUGIN();
  expect_converges(GetParam(), Loop::ContinuousRk4, "continuous");
}
INSTANTIATE_TEST_SUITE_P(LoneUnicycle, ContinuousTime,
                         ::testing::Values(ConvergenceCase{"line", 0.2}, ConvergenceCase{"line", -0.2},
                                           ConvergenceCase{"circle", 0.2}, ConvergenceCase{"circle", -0.2},
                                           ConvergenceCase{"sim1", 0.2}, ConvergenceCase{"sim1", -0.2}),
                         [](const ::testing::TestParamInfo<ConvergenceCase>& p) { return label(p.param); });

// (c) Sim1 in the framework's sampled loop. ω_t varies, so a held ω lags the reference by h/2 on
//     average: the loop settles in an O(h) neighbourhood (≈ 6e-6 at h = 1 ms for a bandwidth of
//     1 rad/s, shrinking like 1/bandwidth²; the paper's VFO gains give ≈ 3e-6). Below 1e-6 at 1 ms
//     passes outright; otherwise the residual must be first order in h (halve with h) and its
//     Richardson extrapolation to h → 0, 2 r(h/2) − r(h), must be below 1e-6: the residual is the
//     hold alone, the law converges.
class SampledDataSim1 : public ::testing::TestWithParam<ConvergenceCase> {};
TEST_P(SampledDataSim1, ResidualBelow1e6OrFirstOrderInH) {
  REQUIRE_PLUGIN();
  const auto trk = make();
  const auto ref = make_reference(scenario(GetParam()), kHorizon);
  int i = 0;
  for (const Posture<double>& q0 : starts()) {
    SCOPED_TRACE("start " + std::to_string(i));
    const RunResult r1 = run(trk, ref, q0, kHorizon, false, {}, Loop::SampledZoh, kH);
    ASSERT_EQ(r1.failure, "");
    report("sampled 1 ms " + label(GetParam()), i, r1);
    if (r1.tail_max >= kTol) {
      const RunResult r2 = run(trk, ref, q0, kHorizon, false, {}, Loop::SampledZoh, kH / 2);
      ASSERT_EQ(r2.failure, "");
      const double ratio = r2.tail_max / r1.tail_max, extrapolated = std::abs(2 * r2.tail_max - r1.tail_max);
      std::printf("[ result   ]   h = 0.5 ms: max ‖ē‖ over [40, 60] s = %.3g; ratio %.3f; extrapolated to h = 0: %.3g\n",
                  r2.tail_max, ratio, extrapolated);
      EXPECT_GT(ratio, 0.4) << "the residual does not shrink like h: not the hold alone";
      EXPECT_LT(ratio, 0.6) << "the residual does not shrink like h: not the hold alone";
      EXPECT_LT(extrapolated, kTol) << "residual extrapolated to h = 0";
    }
    ++i;
  }
}
INSTANTIATE_TEST_SUITE_P(LoneUnicycle, SampledDataSim1,
                         ::testing::Values(ConvergenceCase{"sim1", 0.2}, ConvergenceCase{"sim1", -0.2}),
                         [](const ::testing::TestParamInfo<ConvergenceCase>& p) { return label(p.param); });

}  // namespace

int main(int argc, char** argv) {
  return ntrailer::conformance::suite_main(argc, argv, ntrailer::conformance::subject_of<ntrailer::Tracker>());
}

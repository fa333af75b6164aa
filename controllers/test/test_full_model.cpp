// The full model, its Jacobians and RK4 sensitivities against core's plant and central
// differences; the feasible full reference satisfies q̇_t = f(q_t, u_t).
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "ntrailer/baselines/discretization.hpp"
#include "ntrailer/baselines/full_reference.hpp"
#include "ntrailer/plant.hpp"
#include "scenarios.hpp"
#include "ntrailer/unicycle_reference.hpp"

namespace ntrailer::baselines {
namespace {

Vector some_state(int N) {
  Vector x(N + 3);
  for (int i = 0; i < N; ++i) x[i] = 0.3 * std::sin(1.7 * i + 0.4);
  x.tail(3) << 0.7, -0.4, 1.1;
  return x;
}

TEST(FullModel, DerivativeIsCorePlants) {
  for (int N : {1, 3, 10}) {
    const std::vector<double> L(N, 0.25);
    const FullModel m(L);
    const StandardNTrailer plant(L);
    const Vector x = some_state(N);
    Vector dx;
    m.derivative(x, Input(0.3, -0.2), dx);
    std::vector<double> ref(N + 3);
    plant.derivative(std::span<const double>(x.data(), N + 3), 0.3, -0.2, ref);
    for (int i = 0; i < N + 3; ++i) EXPECT_NEAR(dx[i], ref[i], 1e-15) << "N=" << N << " i=" << i;
  }
}

/// Column j of the central difference of g(x, u) (j < n: x_j, else u_{j−n}).
template <class G>
Vector central_difference(G&& g, const Vector& x, const Input& u, int j, double eps) {
  const int n = static_cast<int>(x.size());
  Vector xp = x, xm = x;
  Input up = u, um = u;
  if (j < n) xp[j] += eps, xm[j] -= eps;
  else up[j - n] += eps, um[j - n] -= eps;
  return (g(xp, up) - g(xm, um)) / (2 * eps);
}

/// A, B of `m` at some state against central differences of f.
void expect_jacobians_match_central_differences(const FullModel& m) {
  const int N = m.trailers();
  const Vector x = some_state(N);
  const Input u(0.3, -0.2);
  Vector f;
  Matrix A, B;
  m.derivative(x, u, f, A, B);
  const auto rate = [&](const Vector& y, const Input& w) {
    Vector d;
    m.derivative(y, w, d);
    return d;
  };
  for (int j = 0; j < N + 5; ++j) {
    const Vector exact = j < N + 3 ? Vector(A.col(j)) : Vector(B.col(j - N - 3));
    EXPECT_LT((central_difference(rate, x, u, j, 1e-6) - exact).cwiseAbs().maxCoeff(), 1e-8) << "N=" << N << " column " << j;
  }
}

std::vector<double> some_lengths(int N) {
  std::vector<double> L(N);
  for (int i = 0; i < N; ++i) L[i] = 0.2 + 0.03 * i;
  return L;
}

/// Hitch offsets of both signs (a joint behind and in front of the axle), Fig. 7's scale and larger.
std::vector<double> some_offsets(int N) {
  std::vector<double> b(N);
  for (int i = 0; i < N; ++i) b[i] = 0.01 + 0.05 * std::sin(2.3 * i + 1.0);
  return b;
}

TEST(FullModel, JacobiansMatchCentralDifferences) {
  for (int N : {1, 3, 10}) expect_jacobians_match_central_differences(FullModel(some_lengths(N)));
}

TEST(FullModel, OffAxleJacobiansMatchCentralDifferences) {
  for (int N : {1, 3, 10}) expect_jacobians_match_central_differences(FullModel(some_lengths(N), some_offsets(N)));
}

TEST(FullModel, OffAxleDerivativeIsCorePlants) {
  for (int N : {1, 3, 10}) {
    const FullModel m(some_lengths(N), some_offsets(N));
    const OffAxleNTrailer plant(some_lengths(N), some_offsets(N));
    const Vector x = some_state(N);
    Vector dx, dx2;
    Matrix A, B;
    m.derivative(x, Input(0.3, -0.2), dx);
    m.derivative(x, Input(0.3, -0.2), dx2, A, B);
    std::vector<double> ref(N + 3);
    plant.derivative(std::span<const double>(x.data(), N + 3), 0.3, -0.2, ref);
    for (int i = 0; i < N + 3; ++i) {
      EXPECT_NEAR(dx[i], ref[i], 1e-15) << "N=" << N << " i=" << i;
      EXPECT_EQ(dx2[i], dx[i]);
    }
  }
}

/// The off-axle code with every b_i = 0 is the standard model (2), f and its Jacobians, to round-off.
TEST(FullModel, ZeroHitchOffsetsAreTheStandardModel) {
  for (int N : {1, 3, 10}) {
    const FullModel standard(some_lengths(N)), zero(some_lengths(N), std::vector<double>(N, 0.0));
    ASSERT_TRUE(zero.off_axle());
    const Vector x = some_state(N);
    Vector f0, f1;
    Matrix A0, B0, A1, B1;
    standard.derivative(x, Input(0.3, -0.2), f0, A0, B0);
    zero.derivative(x, Input(0.3, -0.2), f1, A1, B1);
    EXPECT_LT((f0 - f1).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT((A0 - A1).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT((B0 - B1).cwiseAbs().maxCoeff(), 1e-15);
  }
}

/// F of `m` against core's RK4 on `plant` (1e-14) and A_d, B_d against central differences (1e-9).
void expect_discretization_exact(const FullModel& m, const Plant& plant) {
  const int N = m.trailers();
  const Vector x = some_state(N);
  const Input u(0.4, -0.25);
  const DiscreteStep d = rk4_step_sensitivity(m, x, u, 0.05, 3);
  std::vector<double> q(x.data(), x.data() + N + 3);
  plant.rk4(q, u[0], u[1], 0.05 / 3, 3);
  for (int i = 0; i < N + 3; ++i) EXPECT_NEAR(d.x[i], q[i], 1e-14);
  EXPECT_LT((rk4_step(m, x, u, 0.05, 3) - d.x).cwiseAbs().maxCoeff(), 1e-15);
  const auto step = [&](const Vector& y, const Input& w) { return rk4_step(m, y, w, 0.05, 3); };
  for (int j = 0; j < N + 5; ++j) {
    const Vector col = central_difference(step, x, u, j, 1e-6);
    const Vector exact = j < N + 3 ? Vector(d.A.col(j)) : Vector(d.B.col(j - N - 3));
    EXPECT_LT((col - exact).cwiseAbs().maxCoeff(), 1e-9) << "column " << j;
  }
}

TEST(Discretization, Rk4IsCorePlantsAndSensitivitiesAreExact) {
  const std::vector<double> L(3, 0.25);
  expect_discretization_exact(FullModel(L), StandardNTrailer(L));
}

TEST(Discretization, OffAxleRk4IsCorePlantsAndSensitivitiesAreExact) {
  expect_discretization_exact(FullModel(some_lengths(3), some_offsets(3)),
                              OffAxleNTrailer(some_lengths(3), some_offsets(3)));
}

/// q̇_t = f(q_t, u_t) of `m` by central differences at t (within tol), and q̄_t is the reference's posture.
void expect_trajectory_of(const FullModel& m, const FullReference& fr, const Reference& ref, double t,
                          double tol = 1e-7) {
  const int N = m.trailers();
  const double h = 1e-4;
  const ReferencePoint r = fr.at(t);
  Vector f;
  m.derivative(r.q, r.u, f);
  const Vector fd = (fr.at(t + h).q - fr.at(t - h).q) / (2 * h);
  EXPECT_LT((fd - f).cwiseAbs().maxCoeff(), tol) << "N=" << N << " t=" << t;
  const Posture<double> p = ref.posture(t);
  EXPECT_EQ(r.q[N], p.theta);
  EXPECT_EQ(r.q[N + 1], p.x);
  EXPECT_EQ(r.q[N + 2], p.y);
}

TEST(FullReference, IsATrajectoryOfTheModel) {
  const UnicycleReference ref = test::sim_reference(true, 30.0);
  for (int N : {3, 10}) {
    const std::vector<double> L(N, 0.25);
    const FullReference fr(ref, L);
    for (double t : {1.0, 3.3, 17.9}) expect_trajectory_of(FullModel(L), fr, ref, t);
  }
}

TEST(FullReference, CircleHasTheSteadyBetaOfSection4) {
  const UnicycleReference ref = test::sim_reference(false, 10.0);
  const std::vector<double> L(3, 0.25);
  const ReferencePoint r = FullReference(ref, L).at(5.0);
  const std::vector<double> beta = test::circle_steady_beta(L, 0.15, -0.2);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.q[i], beta[i], 1e-12);
  EXPECT_NEAR(beta[0], -0.1792905, 1e-7);
  EXPECT_NEAR(r.u[0], 0.15, 1e-12);
  EXPECT_NEAR(r.u[1], -0.21028, 1e-5);
}

/// The off-axle chain's β_t (integrated, off_axle_reference.hpp) with its u_t is a trajectory of
/// the off-axle model: Sim1 backward with Fig. 7's 0.01 m offsets (integrated forward in time), the
/// same forward (v_t = +0.2: integrated backward in time) and with joints in front of the axles.
/// 1e-7 for N = 3; for N = 5 the interpolation's O(Δ⁴) error in β_N reaches β̇_1 amplified by about
/// (L/b)⁴ (ω_{i−1} is divided by b_i down the chain): measured 2.4e-6, bound 1e-5.
TEST(FullReference, OffAxleIsATrajectoryOfTheModel) {
  const UnicycleReference backward = test::sim_reference(true, 30.0);
  const UnicycleReference forward(Profile{0.15, 0.15, 0.3, 0.0}, Profile{0.2, 0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, 30.0);
  struct Case {
    const UnicycleReference& ref;
    int N;
    double b;
    int direction;
  };
  for (const Case& c : {Case{backward, 3, 0.01, 1}, Case{backward, 5, 0.01, 1}, Case{forward, 3, 0.01, -1},
                        Case{backward, 3, -0.02, -1}, Case{forward, 3, -0.02, 1}}) {
    const std::vector<double> L(c.N, 0.25), b(c.N, c.b);
    const FullModel m(L, b);
    const FullReference fr(c.ref, L, b, 30.0);
    EXPECT_EQ(OffAxleChainReference(c.ref, L, b, 30.0).direction(), c.direction);
    for (double t : {1.0, 3.3, 17.9}) expect_trajectory_of(m, fr, c.ref, t, c.N == 3 ? 1e-7 : 1e-5);
  }
}

/// On Sim2's circle the off-axle β_t settles to a constant (the chain's steady state) that differs
/// from the standard one by O(b): measured below; as b → 0 it tends to the flat map's β_t.
TEST(FullReference, OffAxleCircleIsSteadyAndTendsToTheFlatMap) {
  const UnicycleReference circle = test::sim_reference(false, 20.0);
  const std::vector<double> L(3, 0.25);
  const Vector standard = FullReference(circle, L).at(5.0).q;
  double previous = 0.0;
  for (double b : {0.01, 1e-3, 1e-4}) {
    const FullReference fr(circle, L, std::vector<double>(3, b), 20.0);
    const ReferencePoint r5 = fr.at(5.0), r15 = fr.at(15.0);
    EXPECT_LT((r5.q.head(3) - r15.q.head(3)).cwiseAbs().maxCoeff(), 1e-12) << "b=" << b;
    EXPECT_LT((r5.u - r15.u).cwiseAbs().maxCoeff(), 1e-12) << "b=" << b;
    const double d = (r5.q.head(3) - standard.head(3)).cwiseAbs().maxCoeff();
    std::printf("[off-axle circle] b = %g: max |beta_t - beta_t(standard)| = %.4g, u_t = (%.7f, %.7f)\n", b, d,
                r5.u[0], r5.u[1]);
    EXPECT_LT(d, 2.0 * b);
    if (previous > 0.0) {
      EXPECT_LT(d, 0.2 * previous);  // O(b)
    }
    previous = d;
  }
}

/// Sim1 with Fig. 7's offsets, N = 3: the off-axle β_t stays within O(b) of the flat map's over
/// the whole run, the start transient included (measured below); N = 10 with 0.01 m is refused:
/// the start transient, amplified about L/b = 25 per joint, leaves [−π, π].
TEST(FullReference, OffAxleSim1StaysNearTheFlatMapAndLongChainsAreRefused) {
  const UnicycleReference ref = test::sim_reference(true, 30.0);
  const std::vector<double> L(3, 0.25), b(3, 0.01);
  const FullReference off(ref, L, b, 30.0), flat(ref, L);
  double d = 0.0, d_start = 0.0;
  for (double t = 0.0; t <= 30.0; t += 0.01) {
    const double e = (off.at(t).q - flat.at(t).q).cwiseAbs().maxCoeff();
    d = std::max(d, e);
    if (t < 2.0) d_start = std::max(d_start, e);
  }
  std::printf("[off-axle sim1 N=3] max |q_t - q_t(flat)| %.4g (first 2 s: %.4g)\n", d, d_start);
  EXPECT_LT(d, 0.03);
  EXPECT_THROW(FullReference(ref, std::vector<double>(10, 0.25), std::vector<double>(10, 0.01), 30.0),
               std::invalid_argument);
}

/// The largest |β_t − β_t(flat)| of the off-axle reference (Sim1, N × 0.25 m, b = 0.01 m, started
/// as `start`) over [0, 3) s and over [3, 30) s.
std::pair<double, double> off_axle_sim1_deviation(int N, OffAxleStart start) {
  const UnicycleReference ref = test::sim_reference(true, 30.0);
  const std::vector<double> L(N, 0.25), b(N, 0.01);
  const FullReference off(ref, L, b, 30.0, start), flat(ref, L);
  std::pair<double, double> d{0.0, 0.0};
  for (double t = 0.0; t <= 30.0; t += 0.01) {
    const double e = (off.at(t).q - flat.at(t).q).cwiseAbs().maxCoeff();
    (t < 3.0 ? d.first : d.second) = std::max(t < 3.0 ? d.first : d.second, e);
  }
  return d;
}

/// The first-order slow start leaves a start transient amplified about L/b per joint: for N = 5
/// β_t swings 1.41 rad off the flat map within 3 s (0.024 after). The pre-roll starts the chain on
/// its slow manifold: N = 5 within 0.03 rad from the start (measured 0.014), N = 3 too (0.011
/// against 0.016); N = 10 stays refused (the chain's ≈ (L/b)^(N−1) amplification of RK4's and
/// round-off's perturbations: docs/baselines.md §3a).
TEST(FullReference, OffAxlePrerollRemovesTheStartTransient) {
  for (int N : {3, 5}) {
    const auto [first, late] = off_axle_sim1_deviation(N, OffAxleStart::slow_manifold);
    const auto [pre_first, pre_late] = off_axle_sim1_deviation(N, OffAxleStart::preroll);
    std::printf("[off-axle sim1 N=%d] max |beta_t - flat| over [0, 3) s: slow start %.4g, pre-roll %.4g; after: %.4g, %.4g\n",
                N, first, pre_first, late, pre_late);
    EXPECT_LT(pre_first, 0.03) << "N = " << N;
    EXPECT_LT(pre_first, first) << "N = " << N;
    EXPECT_NEAR(pre_late, late, 1e-6) << "N = " << N;  // the same bounded solution after the transient
    if (N == 5) {
      EXPECT_GT(first, 0.5);
    }
  }
  const UnicycleReference ref = test::sim_reference(true, 30.0);
  EXPECT_THROW(FullReference(ref, std::vector<double>(10, 0.25), std::vector<double>(10, 0.01), 30.0,
                             OffAxleStart::preroll),
               std::invalid_argument);
}

TEST(FullReference, OffAxleRefusesMixedOrMissingOffsets) {
  const UnicycleReference circle = test::sim_reference(false, 20.0);
  const std::vector<double> L(3, 0.25);
  EXPECT_THROW(FullReference(circle, L, {0.01, 0.0, 0.01}, 20.0), std::invalid_argument);
  EXPECT_THROW(FullReference(circle, L, {0.01, -0.01, 0.01}, 20.0), std::invalid_argument);
  EXPECT_THROW(FullReference(circle, L, {0.01, 0.01, 0.01}, 0.0), std::invalid_argument);  // no span
  const FullReference zero(circle, L, {0.0, 0.0, 0.0}, 20.0), flat(circle, L);  // all 0: the flat map
  EXPECT_EQ(zero.at(3.0).q, flat.at(3.0).q);
}

/// Sim2's circle that ends at T, as a path driven to its end does: beyond T (and for the flatness
/// chain at T itself, where a real path has v_t = 0) the reference's values are NaN.
class EndingCircle final : public Reference {
 public:
  EndingCircle(const UnicycleReference& inner, double T) : inner_(inner), T_(T) {}
  Posture<double> posture(double t) const override {
    return t > T_ ? Posture<double>{kNaN, kNaN, kNaN} : inner_.posture(t);
  }
  ReferenceJets jets(double t, int order) const override { return inner_.jets(t, order); }
  void motion(double t, int order, std::span<double> omega, std::span<double> v) const override {
    inner_.motion(t, order, omega, v);
    if (t >= T_) std::fill(v.begin(), v.end(), kNaN);
  }
  ReferenceSample<double> sample(double t) const override { return inner_.sample(t); }
  double sigma(double t) const override { return inner_.sigma(t); }
  double duration() const override { return T_; }

 private:
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const UnicycleReference& inner_;
  double T_;
};

TEST(FullReference, StaysAtRestAfterAFiniteReferenceEnds) {
  const UnicycleReference circle = test::sim_reference(false, 20.0);
  const std::vector<double> L(3, 0.25);
  const EndingCircle ending(circle, 10.0);
  const FullReference full(circle, L), fr(ending, L);
  EXPECT_EQ(full.rest_time(), std::numeric_limits<double>::infinity());
  EXPECT_LT(fr.rest_time(), 10.0);
  EXPECT_GT(fr.rest_time(), 10.0 - 1e-6);
  for (double t : {0.0, 5.0, 9.9}) {  // before the end: the flat map itself
    EXPECT_EQ(fr.at(t).q, full.at(t).q);
    EXPECT_EQ(fr.at(t).u, full.at(t).u);
  }
  const ReferencePoint last = full.at(fr.rest_time());
  for (double t : {10.0, 12.0, 100.0}) {  // at rest: the last configuration, no motion
    const ReferencePoint r = fr.at(t);
    ASSERT_TRUE(r.q.allFinite());
    EXPECT_EQ(r.q, last.q);
    EXPECT_EQ(r.u, Input::Zero());
  }
}

}  // namespace
}  // namespace ntrailer::baselines

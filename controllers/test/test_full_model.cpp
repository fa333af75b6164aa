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

TEST(FullModel, JacobiansMatchCentralDifferences) {
  for (int N : {1, 3, 10}) {
    std::vector<double> L(N);
    for (int i = 0; i < N; ++i) L[i] = 0.2 + 0.03 * i;
    const FullModel m(L);
    const Vector x = some_state(N);
    const Input u(0.3, -0.2);
    Vector f, fp, fm;
    Matrix A, B;
    m.derivative(x, u, f, A, B);
    const double eps = 1e-6;
    for (int j = 0; j < N + 3; ++j) {
      Vector xp = x, xm = x;
      xp[j] += eps;
      xm[j] -= eps;
      m.derivative(xp, u, fp);
      m.derivative(xm, u, fm);
      EXPECT_LT(((fp - fm) / (2 * eps) - A.col(j)).cwiseAbs().maxCoeff(), 1e-8) << "N=" << N << " col " << j;
    }
    for (int j = 0; j < 2; ++j) {
      Input up = u, um = u;
      up[j] += eps;
      um[j] -= eps;
      m.derivative(x, up, fp);
      m.derivative(x, um, fm);
      EXPECT_LT(((fp - fm) / (2 * eps) - B.col(j)).cwiseAbs().maxCoeff(), 1e-8) << "N=" << N << " input " << j;
    }
  }
}

TEST(Discretization, Rk4IsCorePlantsAndSensitivitiesAreExact) {
  const int N = 3;
  const std::vector<double> L(N, 0.25);
  const FullModel m(L);
  const StandardNTrailer plant(L);
  const Vector x = some_state(N);
  const Input u(0.4, -0.25);
  const DiscreteStep d = rk4_step_sensitivity(m, x, u, 0.05, 3);
  std::vector<double> q(x.data(), x.data() + N + 3);
  plant.rk4(q, u[0], u[1], 0.05 / 3, 3);
  for (int i = 0; i < N + 3; ++i) EXPECT_NEAR(d.x[i], q[i], 1e-14);
  EXPECT_LT((rk4_step(m, x, u, 0.05, 3) - d.x).cwiseAbs().maxCoeff(), 1e-15);
  const double eps = 1e-6;
  for (int j = 0; j < N + 5; ++j) {
    Vector xp = x, xm = x;
    Input up = u, um = u;
    if (j < N + 3) xp[j] += eps, xm[j] -= eps;
    else up[j - N - 3] += eps, um[j - N - 3] -= eps;
    const Vector col = (rk4_step(m, xp, up, 0.05, 3) - rk4_step(m, xm, um, 0.05, 3)) / (2 * eps);
    const Vector exact = j < N + 3 ? Vector(d.A.col(j)) : Vector(d.B.col(j - N - 3));
    EXPECT_LT((col - exact).cwiseAbs().maxCoeff(), 1e-9) << "column " << j;
  }
}

TEST(FullReference, IsATrajectoryOfTheModel) {
  const UnicycleReference ref = test::sim_reference(true, 30.0);
  for (int N : {3, 10}) {
    const std::vector<double> L(N, 0.25);
    const FullModel m(L);
    const FullReference fr(ref, L);
    for (double t : {1.0, 3.3, 17.9}) {
      const double h = 1e-4;
      const ReferencePoint r = fr.at(t);
      Vector f;
      m.derivative(r.q, r.u, f);
      const Vector fd = (fr.at(t + h).q - fr.at(t - h).q) / (2 * h);
      EXPECT_LT((fd - f).cwiseAbs().maxCoeff(), 1e-7) << "N=" << N << " t=" << t;
    }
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

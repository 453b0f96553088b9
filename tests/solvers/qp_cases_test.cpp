// Hand-made cases with known answers (closed forms, an independent Eigen oracle, or the KKT
// checker), every failure status, and the "previous solution intact" rule.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>

#include <Eigen/Dense>

#include "solvers/qp/dense_qp.hpp"
#include "tests/solvers/kkt_checker.hpp"
#include "tests/solvers/qp_generator.hpp"

namespace {

using namespace cocarry::qp;

using SmallQp = Problem<double, 8, 4, 16>;
using SmallWs = Workspace<double, 8, 4, 16>;
using SmallSol = Solution<double, 8, 4, 16>;

struct Small {
  SmallQp p;
  SmallWs ws;
  SmallSol sol;
  Settings settings;
  Info info;
  QpStatus run() { return solve(p, settings, ws, sol, info); }
  double kkt() const { return qptest::check_kkt(p, sol).worst(); }
};

constexpr double kInf = std::numeric_limits<double>::infinity();

// min 1/2 |x|^2 - (1, 2)'x s.t. x1 + x2 <= 1: projection of (1, 2) onto the half plane.
TEST(QpCases, ProjectionOntoHalfPlane) {
  Small s;
  ASSERT_EQ(s.p.resize(2, 0, 1), cocarry::Status::kOk);
  s.p.H.setIdentity();
  s.p.g << -1, -2;
  s.p.C << 1, 1;
  s.p.set_row_upper(0, 1.0);
  ASSERT_EQ(s.run(), QpStatus::kOptimal);
  EXPECT_NEAR(s.sol.x(0), 0.0, 1e-12);
  EXPECT_NEAR(s.sol.x(1), 1.0, 1e-12);
  EXPECT_NEAR(s.sol.z(0), 1.0, 1e-12);            // H x + g + c z = 0
  EXPECT_NEAR(s.info.objective, 0.5 * 1.0 - 2.0, 1e-12);
  EXPECT_EQ(s.info.active_constraints, 1);
}

// Lower sides: multipliers are <= 0 (H x + g + C'z = 0 convention).
TEST(QpCases, LowerSideMultiplierSign) {
  Small s;
  ASSERT_EQ(s.p.resize(2, 0, 1), cocarry::Status::kOk);
  s.p.H.setIdentity();
  s.p.g << 1, 1;  // unconstrained optimum (-1, -1)
  s.p.C << 1, 0;
  s.p.set_row_lower(0, 0.5);
  ASSERT_EQ(s.run(), QpStatus::kOptimal);
  EXPECT_NEAR(s.sol.x(0), 0.5, 1e-12);
  EXPECT_NEAR(s.sol.x(1), -1.0, 1e-12);
  EXPECT_NEAR(s.sol.z(0), -1.5, 1e-12);
  EXPECT_LT(s.kkt(), 1e-12);
}

// Many rows through the optimal vertex (degenerate): x <= 0, y <= 0, x + y <= 0, 2x + y <= 0,
// x + 3y <= 0 with target (1, 1): the optimum is the origin.
TEST(QpCases, DegenerateVertex) {
  Small s;
  ASSERT_EQ(s.p.resize(2, 0, 5), cocarry::Status::kOk);
  s.p.H.setIdentity();
  s.p.g << -1, -1;
  s.p.C << 1, 0, 0, 1, 1, 1, 2, 1, 1, 3;
  for (int i = 0; i < 5; ++i) s.p.set_row_upper(i, 0.0);
  ASSERT_EQ(s.run(), QpStatus::kOptimal);
  EXPECT_NEAR(s.sol.x(0), 0.0, 1e-12);
  EXPECT_NEAR(s.sol.x(1), 0.0, 1e-12);
  EXPECT_LT(s.kkt(), 1e-12);
}

// The same row three times, a scaled copy, and a simple bound saying the same thing.
TEST(QpCases, LinearlyDependentActiveRows) {
  Small s;
  ASSERT_EQ(s.p.resize(3, 0, 4), cocarry::Status::kOk);
  s.p.H.setIdentity();
  s.p.g << -2, -1, 0.5;
  s.p.C << 1, 0, 0, 1, 0, 0, 1, 0, 0, 4, 0, 0;
  for (int i = 0; i < 3; ++i) s.p.set_row_upper(i, 1.0);
  s.p.set_row_upper(3, 4.0);
  s.p.set_var_upper(0, 1.0);
  ASSERT_EQ(s.run(), QpStatus::kOptimal);
  EXPECT_NEAR(s.sol.x(0), 1.0, 1e-12);
  EXPECT_NEAR(s.sol.x(1), 1.0, 1e-12);
  EXPECT_NEAR(s.sol.x(2), -0.5, 1e-12);
  EXPECT_LT(s.kkt(), 1e-12);
  // The multipliers of the copies share the total force 1 on x0 (any split is optimal).
  double total = s.sol.w(0);
  for (int i = 0; i < 3; ++i) total += s.sol.z(i);
  total += 4.0 * s.sol.z(3);
  EXPECT_NEAR(total, 1.0, 1e-12);
}

// Equality-only: x = -H^-1 (g + A'y), A x = b, solved by Eigen's dense LU on the KKT matrix.
TEST(QpCases, EqualityOnlyMatchesKktSystem) {
  Small s;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> N(0.0, 1.0);
  const int n = 6, neq = 3;
  ASSERT_EQ(s.p.resize(n, neq, 0), cocarry::Status::kOk);
  Eigen::MatrixXd M(n, n);
  for (int i = 0; i < n * n; ++i) M.data()[i] = N(rng);
  const Eigen::MatrixXd H = M * M.transpose() + Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd A(neq, n);
  for (int i = 0; i < neq * n; ++i) A.data()[i] = N(rng);
  Eigen::VectorXd g(n), b(neq);
  for (int i = 0; i < n; ++i) g(i) = N(rng);
  for (int i = 0; i < neq; ++i) b(i) = N(rng);
  s.p.H = H;
  s.p.g = g;
  s.p.A = A;
  s.p.b = b;
  ASSERT_EQ(s.run(), QpStatus::kOptimal);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + neq, n + neq);
  K.topLeftCorner(n, n) = H;
  K.topRightCorner(n, neq) = A.transpose();
  K.bottomLeftCorner(neq, n) = A;
  Eigen::VectorXd rhs(n + neq);
  rhs << -g, b;
  const Eigen::VectorXd xy = K.fullPivLu().solve(rhs);
  for (int i = 0; i < n; ++i) EXPECT_NEAR(s.sol.x(i), xy(i), 1e-12);
  for (int i = 0; i < neq; ++i) EXPECT_NEAR(s.sol.y(i), xy(n + i), 1e-12);
}

// Bounds only, diagonal H: the optimum is the clamped unconstrained minimiser.
TEST(QpCases, BoundsOnlyDiagonalIsClamp) {
  Small s;
  ASSERT_EQ(s.p.resize(5, 0, 0), cocarry::Status::kOk);
  const double h[5] = {1, 2, 3, 4, 5}, g[5] = {-3, 4, -1, 0.5, 10};
  const double lo[5] = {-1, -1, -1, -1, -kInf}, hi[5] = {1, 1, kInf, 1, 1};
  for (int i = 0; i < 5; ++i) {
    s.p.H(i, i) = h[i];
    s.p.g(i) = g[i];
    s.p.set_var_bounds_inf(i, lo[i], hi[i]);
  }
  ASSERT_EQ(s.run(), QpStatus::kOptimal);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(s.sol.x(i), std::clamp(-g[i] / h[i], lo[i], hi[i]), 1e-13) << i;
  EXPECT_LT(s.kkt(), 1e-12);
}

TEST(QpCases, OneVariable) {
  Small s;
  ASSERT_EQ(s.p.resize(1, 0, 1), cocarry::Status::kOk);
  s.p.H(0, 0) = 2.0;
  s.p.g(0) = -10.0;  // unconstrained x = 5
  s.p.C(0, 0) = 3.0;
  s.p.set_row_range(0, -3.0, 6.0);  // x <= 2
  s.p.set_var_range(0, -1.0, 4.0);
  ASSERT_EQ(s.run(), QpStatus::kOptimal);
  EXPECT_NEAR(s.sol.x(0), 2.0, 1e-13);
  EXPECT_NEAR(s.sol.z(0), 2.0, 1e-12);  // 2*2 - 10 + 3 z = 0
  EXPECT_NEAR(s.sol.w(0), 0.0, 1e-13);
}

// A zero row: feasible when its bounds contain 0, infeasible otherwise.
TEST(QpCases, ZeroRow) {
  Small s;
  ASSERT_EQ(s.p.resize(2, 0, 1), cocarry::Status::kOk);
  s.p.H.setIdentity();
  s.p.g << 1, -1;
  s.p.set_row_range(0, -1.0, 1.0);
  ASSERT_EQ(s.run(), QpStatus::kOptimal);
  EXPECT_NEAR(s.sol.x(0), -1.0, 1e-13);
  s.p.set_row_lower(0, 0.5);
  EXPECT_EQ(s.run(), QpStatus::kInfeasible);
}

// Infeasible problems of every kind; the previous solution is kept.
TEST(QpCases, InfeasibleDetectedAndPreviousSolutionKept) {
  Small s;
  ASSERT_EQ(s.p.resize(2, 0, 2), cocarry::Status::kOk);
  s.p.H.setIdentity();
  s.p.g << -1, -1;
  s.p.C << 1, 0, 0, 1;
  s.p.set_row_upper(0, 0.25);
  s.p.set_row_upper(1, 0.25);
  ASSERT_EQ(s.run(), QpStatus::kOptimal);
  const Eigen::VectorXd x_prev = s.sol.x.head(2);

  // Rows x0 >= 1 and x0 <= 0 (two rows).
  s.p.C << 1, 0, 1, 0;
  s.p.set_row_lower(0, 1.0);
  s.p.set_row_upper(1, 0.0);
  EXPECT_EQ(s.run(), QpStatus::kInfeasible);
  EXPECT_EQ(s.info.status, QpStatus::kInfeasible);
  EXPECT_EQ(s.sol.x.head(2), x_prev);

  // A row against a simple bound.
  s.p.set_row_free(1);
  s.p.set_var_upper(0, 0.5);
  EXPECT_EQ(s.run(), QpStatus::kInfeasible);
  EXPECT_EQ(s.sol.x.head(2), x_prev);

  // Three rows with an empty intersection in 2-D: x >= 0, y >= 0, x + y <= -1.
  ASSERT_EQ(s.p.resize(2, 0, 3), cocarry::Status::kOk);
  s.p.H.setIdentity();
  s.p.C << 1, 0, 0, 1, 1, 1;
  s.p.set_row_lower(0, 0.0);
  s.p.set_row_lower(1, 0.0);
  s.p.set_row_upper(2, -1.0);
  EXPECT_EQ(s.run(), QpStatus::kInfeasible);
  EXPECT_EQ(s.sol.x.head(2), x_prev);
}

TEST(QpCases, InconsistentEqualities) {
  Small s;
  ASSERT_EQ(s.p.resize(2, 2, 0), cocarry::Status::kOk);
  s.p.H.setIdentity();
  s.p.A << 1, 1, 2, 2;
  s.p.b << 1, 3;  // dependent rows, inconsistent right-hand sides
  EXPECT_EQ(s.run(), QpStatus::kInfeasible);
  s.p.b << 1, 2;  // dependent and consistent: fine
  ASSERT_EQ(s.run(), QpStatus::kOptimal);
  EXPECT_NEAR(s.sol.x(0), 0.5, 1e-13);
  EXPECT_NEAR(s.sol.x(1), 0.5, 1e-13);
  // Equality against a bound.
  ASSERT_EQ(s.p.resize(2, 1, 0), cocarry::Status::kOk);
  s.p.H.setIdentity();
  s.p.A << 1, 0;
  s.p.b << 2;
  s.p.set_var_upper(0, 1.0);
  EXPECT_EQ(s.run(), QpStatus::kInfeasible);
}

// Exactly at capacity: a generated problem of the capacity's sizes; one over is refused.
TEST(QpCases, CapacityLimit) {
  auto p = std::make_unique<Problem<double, 30, 5, 60>>();
  auto ws = std::make_unique<Workspace<double, 30, 5, 60>>();
  auto sol = std::make_unique<Solution<double, 30, 5, 60>>();
  const auto q = qptest::generate_qp(42, 30, 5, 60);
  ASSERT_TRUE(qptest::load_into(q, *p));
  Settings settings;
  Info info;
  ASSERT_EQ(solve(*p, settings, *ws, *sol, info), QpStatus::kOptimal);
  EXPECT_LT(qptest::check_kkt(*p, *sol).worst(), 1e-9);
  EXPECT_LT((sol->x.head(30) - q.x_star).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_EQ(p->resize(31, 5, 60), cocarry::Status::kCapacityExceeded);
  EXPECT_EQ(p->resize(30, 6, 60), cocarry::Status::kCapacityExceeded);
  EXPECT_EQ(p->resize(30, 5, 61), cocarry::Status::kCapacityExceeded);
  EXPECT_EQ(p->resize(0, 0, 0), cocarry::Status::kInvalidInput);
  // Sizes forced past capacity directly: the solver refuses them.
  p->n = 31;
  EXPECT_EQ(solve(*p, settings, *ws, *sol, info), QpStatus::kInvalidInput);
}

// cond(H) = 1e8: H = Q diag(1 .. 1e-8) Q', with the generator's construction of a known x*.
TEST(QpCases, IllConditionedHessian) {
  const int n = 20, m = 30;
  auto s = std::make_unique<Problem<double, 20, 1, 30>>();
  auto ws = std::make_unique<Workspace<double, 20, 1, 30>>();
  auto sol = std::make_unique<Solution<double, 20, 1, 30>>();
  std::mt19937_64 rng(11);
  std::normal_distribution<double> N(0.0, 1.0);
  Eigen::MatrixXd G(n, n);
  for (int i = 0; i < n * n; ++i) G.data()[i] = N(rng);
  const Eigen::MatrixXd Q = Eigen::HouseholderQR<Eigen::MatrixXd>(G).householderQ();
  Eigen::VectorXd ev(n);
  for (int i = 0; i < n; ++i) ev(i) = std::pow(10.0, -8.0 * i / (n - 1));
  const Eigen::MatrixXd H = Q * ev.asDiagonal() * Q.transpose();
  Eigen::MatrixXd C(m, n);
  for (int i = 0; i < m * n; ++i) C.data()[i] = N(rng);
  for (int i = 0; i < m; ++i) C.row(i).normalize();
  Eigen::VectorXd x_star(n), lambda = Eigen::VectorXd::Zero(m), slack(m);
  for (int i = 0; i < n; ++i) x_star(i) = N(rng);
  std::uniform_real_distribution<double> U(0.1, 1.0);
  for (int i = 0; i < m; ++i) {
    if (i % 5 == 0) { lambda(i) = U(rng); slack(i) = 0; } else { slack(i) = U(rng); }
  }
  ASSERT_EQ(s->resize(n, 0, m), cocarry::Status::kOk);
  s->H = 0.5 * (H + H.transpose());
  s->g = -(s->H * x_star + C.transpose() * lambda);
  s->C = C;
  const Eigen::VectorXd d = C * x_star + slack;
  for (int i = 0; i < m; ++i) s->set_row_upper(i, d(i));
  Settings settings;
  Info info;
  ASSERT_EQ(solve(*s, settings, *ws, *sol, info), QpStatus::kOptimal);
  const auto r = qptest::check_kkt(*s, *sol);
  EXPECT_TRUE(info.refined);  // smallest relative pivot 1.6e-6 < refinement_threshold
  std::printf("cond 1e8: stationarity %.3g primal %.3g dual sign %.3g complementarity %.3g\n", r.stationarity, r.primal,
              r.dual_sign, r.complementarity);
  EXPECT_LT(r.worst(), 1e-9);
  EXPECT_LT((sol->x.head(n) - x_star).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(QpCases, SemidefiniteHessianRefusedOrRegularised) {
  Small s;
  ASSERT_EQ(s.p.resize(2, 0, 0), cocarry::Status::kOk);
  s.p.H << 1, 0, 0, 0;
  s.p.g << -1, -1;
  s.p.set_var_range(1, -2.0, 3.0);
  EXPECT_EQ(s.run(), QpStatus::kNotPositiveDefinite);
  s.settings.regularization = 1e-9;
  ASSERT_EQ(s.run(), QpStatus::kOptimal);
  EXPECT_NEAR(s.sol.x(0), 1.0, 1e-8);
  // The linear term pushes x1 to its upper bound; the regularised H has cond 1e9, so the bound
  // holds to the scaled tolerance times diag(H)^-1/2 (about 3e4 here).
  EXPECT_NEAR(s.sol.x(1), 3.0, 1e-7);
  // Indefinite: refused even with a small regularisation.
  s.p.H << 1, 2, 2, 1;
  EXPECT_EQ(s.run(), QpStatus::kNotPositiveDefinite);
  s.p.H << 1, 0, 0, -1;
  EXPECT_EQ(s.run(), QpStatus::kNotPositiveDefinite);
}

TEST(QpCases, InvalidInputRefused) {
  Small s;
  auto reset = [&]() {
    ASSERT_EQ(s.p.resize(2, 1, 1), cocarry::Status::kOk);
    s.p.H.setIdentity();
    s.p.g << 1, 2;
    s.p.A << 1, 1;
    s.p.b << 1;
    s.p.C << 1, -1;
    s.p.set_row_range(0, -1.0, 1.0);
  };
  reset();
  ASSERT_EQ(s.run(), QpStatus::kOptimal);
  const Eigen::VectorXd x_prev = s.sol.x.head(2);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  int cases = 0;
  auto expect_invalid = [&](const char* what) {
    EXPECT_EQ(s.run(), QpStatus::kInvalidInput) << what;
    EXPECT_EQ(s.sol.x.head(2), x_prev) << what;
    ++cases;
    reset();
  };
  s.p.H(1, 0) = nan; expect_invalid("NaN in H");
  s.p.g(0) = kInf; expect_invalid("inf in g");
  s.p.A(0, 1) = nan; expect_invalid("NaN in A");
  s.p.b(0) = nan; expect_invalid("NaN in b");
  s.p.C(0, 0) = -kInf; expect_invalid("inf in C");
  s.p.l(0) = nan; expect_invalid("NaN in l");
  s.p.set_row_range(0, 2.0, 1.0); expect_invalid("l > u");
  s.p.set_var_range(0, 1.0, -1.0); expect_invalid("xl > xu");
  s.p.set_var_lower(1, kInf); expect_invalid("inf bound with its flag set");
  s.p.row_flags[0] = 7; expect_invalid("bad flag");
  s.p.H(0, 0) = 1e200; expect_invalid("out of range magnitude");
  s.settings.max_iterations = 0; expect_invalid("max_iterations 0");
  s.settings = Settings{};
  s.settings.primal_tolerance = -1; expect_invalid("negative tolerance");
  s.settings = Settings{};
  s.settings.regularization = nan; expect_invalid("NaN regularization");
  s.settings = Settings{};
  EXPECT_EQ(cases, 14);
  ASSERT_EQ(s.run(), QpStatus::kOptimal);  // and it recovers
}

TEST(QpCases, IterationCapHonoured) {
  auto p = std::make_unique<Problem<double, 40, 1, 96>>();
  auto ws = std::make_unique<Workspace<double, 40, 1, 96>>();
  auto sol = std::make_unique<Solution<double, 40, 1, 96>>();
  ASSERT_TRUE(qptest::load_into(qptest::generate_qp(100001, 40, 0, 96), *p));
  Settings settings;
  Info info;
  ASSERT_EQ(solve(*p, settings, *ws, *sol, info), QpStatus::kOptimal);
  const int needed = info.iterations;
  ASSERT_GT(needed, 5);
  const Eigen::VectorXd x_prev = sol->x.head(40);
  for (int cap = 1; cap < needed; cap += 3) {
    settings.max_iterations = cap;
    ws->reset();
    EXPECT_EQ(solve(*p, settings, *ws, *sol, info), QpStatus::kIterationLimit) << cap;
    EXPECT_LE(info.iterations, cap);
    EXPECT_EQ(sol->x.head(40), x_prev);
  }
  settings.max_iterations = needed;
  ws->reset();
  EXPECT_EQ(solve(*p, settings, *ws, *sol, info), QpStatus::kOptimal);
}

// Two-sided rows and bounds with both sides active somewhere: the KKT checker is the oracle
// (a strictly convex QP has exactly one KKT point).
TEST(QpCases, TwoSidedRowsAndBoundsRandom) {
  auto p = std::make_unique<Problem<double, 30, 4, 50>>();
  auto ws = std::make_unique<Workspace<double, 30, 4, 50>>();
  auto sol = std::make_unique<Solution<double, 30, 4, 50>>();
  std::mt19937_64 rng(5);
  std::normal_distribution<double> N(0.0, 1.0);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  int lower_active = 0, upper_active = 0, bounds_active = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 10 + trial % 21, neq = trial % 5, m = 20 + trial % 31;
    ASSERT_EQ(p->resize(n, neq, m), cocarry::Status::kOk);
    Eigen::MatrixXd M(n, n);
    for (int i = 0; i < n * n; ++i) M.data()[i] = N(rng);
    p->H = M * M.transpose() / n + 0.01 * Eigen::MatrixXd::Identity(n, n);
    for (int i = 0; i < n; ++i) p->g(i) = 3.0 * N(rng);
    for (int i = 0; i < neq; ++i)
      for (int j = 0; j < n; ++j) p->A(i, j) = N(rng);
    // Feasible by construction: every side is placed around C x0, A x0, x0.
    Eigen::VectorXd x0(n);
    for (int j = 0; j < n; ++j) x0(j) = 0.3 * N(rng);
    p->b = p->A * x0;
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < n; ++j) p->C(i, j) = N(rng);
      const double w = 0.2 + U(rng);
      const double c = p->C.row(i).dot(x0) + 0.9 * w * (2.0 * U(rng) - 1.0);
      const double r = U(rng);
      if (r < 0.6) p->set_row_range(i, c - w, c + w);
      else if (r < 0.8) p->set_row_lower(i, c - w);
      else if (r < 0.95) p->set_row_upper(i, c + w);
      else p->set_row_free(i);
    }
    for (int j = 0; j < n; ++j)
      if (U(rng) < 0.5) p->set_var_range(j, x0(j) - 0.1 - U(rng), x0(j) + 0.1 + U(rng));
    Settings settings;
    Info info;
    ws->reset();
    const QpStatus st = solve(*p, settings, *ws, *sol, info);
    ASSERT_EQ(st, QpStatus::kOptimal) << trial;
    EXPECT_LT(qptest::check_kkt(*p, *sol).worst(), 1e-9) << trial;
    for (int i = 0; i < m; ++i) {
      lower_active += sol->z(i) < -1e-9;
      upper_active += sol->z(i) > 1e-9;
    }
    for (int j = 0; j < n; ++j) bounds_active += std::abs(sol->w(j)) > 1e-9;
  }
  // The family exercises both sides of rows and the bounds.
  EXPECT_GT(lower_active, 100);
  EXPECT_GT(upper_active, 100);
  EXPECT_GT(bounds_active, 50);
}

TEST(QpCases, FloatAgreesWithDouble) {
  auto pd = std::make_unique<Problem<double, 40, 1, 96>>();
  auto wd = std::make_unique<Workspace<double, 40, 1, 96>>();
  auto sd = std::make_unique<Solution<double, 40, 1, 96>>();
  auto pf = std::make_unique<Problem<float, 40, 1, 96>>();
  auto wf = std::make_unique<Workspace<float, 40, 1, 96>>();
  auto sf = std::make_unique<Solution<float, 40, 1, 96>>();
  Settings settings;
  Info info;
  double worst = 0;
  for (int i = 0; i < 50; ++i) {
    const auto q = qptest::generate_qp(200000 + static_cast<std::uint64_t>(i), 40, 0, 96);
    qptest::load_into(q, *pd);
    qptest::load_into(q, *pf);
    ASSERT_EQ(solve(*pd, settings, *wd, *sd, info), QpStatus::kOptimal);
    ASSERT_EQ(solve(*pf, settings, *wf, *sf, info), QpStatus::kOptimal);
    worst = std::max(worst, (sd->x.head(40) - sf->x.head(40).cast<double>()).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-3);
}

}  // namespace

// Warm start: a warm-started solve returns the cold solve's solution (the optimum is unique),
// for the MPC pattern (kVectorsOnly: fixed H and C, drifting g and bounds) and the WBC pattern
// (kAllChanged: everything drifts, the active set is carried over).
#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <random>

#include "solvers/qp/dense_qp.hpp"
#include "tests/solvers/kkt_checker.hpp"
#include "tests/solvers/qp_generator.hpp"

namespace {

using namespace cocarry::qp;

template <int N, int E, int M>
struct Pair {
  Problem<double, N, E, M> p;
  Workspace<double, N, E, M> warm_ws, cold_ws;
  Solution<double, N, E, M> warm, cold;
};

TEST(QpWarm, MpcDriftVectorsOnlyMatchesCold) {
  auto f = std::make_unique<Pair<40, 1, 96>>();
  ASSERT_TRUE(qptest::load_into(qptest::generate_qp(100000, 40, 0, 96), f->p));
  Settings warm_set, cold_set;
  warm_set.warm_start = true;
  Info info;
  ASSERT_EQ(solve(f->p, warm_set, f->warm_ws, f->warm, info), QpStatus::kOptimal);
  std::mt19937_64 rng(9);
  std::normal_distribution<double> N(0.0, 1.0);
  long warm_iters = 0, cold_iters = 0;
  int reused = 0;
  for (int k = 0; k < 300; ++k) {
    for (int i = 0; i < 40; ++i) f->p.g(i) += 0.02 * N(rng);
    for (int i = 0; i < 96; ++i) f->p.u(i) += 0.005 * N(rng);
    ASSERT_EQ(solve(f->p, warm_set, f->warm_ws, f->warm, info, kVectorsOnly), QpStatus::kOptimal) << k;
    warm_iters += info.iterations;
    reused += info.active_set_reused && info.factorisation_reused;
    f->cold_ws.reset();
    ASSERT_EQ(solve(f->p, cold_set, f->cold_ws, f->cold, info), QpStatus::kOptimal) << k;
    cold_iters += info.iterations;
    EXPECT_LT((f->warm.x.head(40) - f->cold.x.head(40)).cwiseAbs().maxCoeff(), 1e-9) << k;
    EXPECT_LT((f->warm.z.head(96) - f->cold.z.head(96)).cwiseAbs().maxCoeff(), 1e-9) << k;
    EXPECT_LT(qptest::check_kkt(f->p, f->warm).worst(), 1e-9) << k;
  }
  EXPECT_EQ(reused, 300);
  EXPECT_LT(warm_iters * 5, cold_iters);  // the point of warm starting
  std::printf("300 drifting ticks: warm %ld iterations, cold %ld\n", warm_iters, cold_iters);
}

TEST(QpWarm, WbcEverythingChangesMatchesCold) {
  auto f = std::make_unique<Pair<88, 12, 200>>();
  const auto q = qptest::generate_qp(300000, 88, 12, 200);
  ASSERT_TRUE(qptest::load_into(q, f->p));
  Settings warm_set, cold_set;
  warm_set.warm_start = true;
  Info info;
  ASSERT_EQ(solve(f->p, warm_set, f->warm_ws, f->warm, info), QpStatus::kOptimal);
  std::mt19937_64 rng(10);
  std::normal_distribution<double> N(0.0, 1.0);
  long warm_iters = 0, cold_iters = 0;
  for (int k = 0; k < 40; ++k) {
    // Small symmetric change of H, of the rows and of the vectors.
    for (int j = 0; j < 88; ++j)
      for (int i = j; i < 88; ++i) {
        const double dh = 1e-3 * N(rng) / 88.0;
        f->p.H(i, j) += dh;
        if (i != j) f->p.H(j, i) += dh;
      }
    for (int i = 0; i < 200; ++i)
      for (int j = 0; j < 88; ++j) f->p.C(i, j) += 1e-3 * N(rng);
    for (int i = 0; i < 88; ++i) f->p.g(i) += 0.02 * N(rng);
    ASSERT_EQ(solve(f->p, warm_set, f->warm_ws, f->warm, info, kAllChanged), QpStatus::kOptimal) << k;
    EXPECT_FALSE(info.factorisation_reused);
    warm_iters += info.iterations;
    f->cold_ws.reset();
    ASSERT_EQ(solve(f->p, cold_set, f->cold_ws, f->cold, info), QpStatus::kOptimal) << k;
    cold_iters += info.iterations;
    EXPECT_LT((f->warm.x.head(88) - f->cold.x.head(88)).cwiseAbs().maxCoeff(), 1e-9) << k;
    EXPECT_LT(qptest::check_kkt(f->p, f->warm).worst(), 1e-9) << k;
  }
  EXPECT_LT(warm_iters * 3, cold_iters);
  std::printf("40 WBC ticks: warm %ld iterations, cold %ld\n", warm_iters, cold_iters);
}

// Between warm solves a row disappears (flag cleared) and a bound appears: the stored active
// set is repaired, the answer is still the cold one.
TEST(QpWarm, FlagsChangeBetweenWarmSolves) {
  auto f = std::make_unique<Pair<40, 1, 96>>();
  const auto q = qptest::generate_qp(100002, 40, 0, 96);
  ASSERT_TRUE(qptest::load_into(q, f->p));
  Settings warm_set, cold_set;
  warm_set.warm_start = true;
  Info info;
  ASSERT_EQ(solve(f->p, warm_set, f->warm_ws, f->warm, info), QpStatus::kOptimal);
  int removed = 0;
  for (int i = 0; i < 96 && removed < 3; ++i)
    if (q.active[static_cast<std::size_t>(i)]) {
      f->p.set_row_free(i);
      ++removed;
    }
  f->p.set_var_range(0, q.x_star(0) - 0.1, q.x_star(0) + 0.05);
  f->p.set_var_upper(1, q.x_star(1) - 0.2);
  ASSERT_EQ(solve(f->p, warm_set, f->warm_ws, f->warm, info, kVectorsOnly), QpStatus::kOptimal);
  f->cold_ws.reset();
  ASSERT_EQ(solve(f->p, cold_set, f->cold_ws, f->cold, info), QpStatus::kOptimal);
  EXPECT_LT((f->warm.x.head(40) - f->cold.x.head(40)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(qptest::check_kkt(f->p, f->warm).worst(), 1e-9);
}

// A failed tick (infeasible) does not poison the next warm solve.
TEST(QpWarm, RecoversAfterFailure) {
  auto f = std::make_unique<Pair<40, 1, 96>>();
  const auto q = qptest::generate_qp(100003, 40, 0, 96);
  ASSERT_TRUE(qptest::load_into(q, f->p));
  Settings warm_set;
  warm_set.warm_start = true;
  Info info;
  ASSERT_EQ(solve(f->p, warm_set, f->warm_ws, f->warm, info), QpStatus::kOptimal);
  const Eigen::VectorXd x_good = f->warm.x.head(40);
  f->p.set_var_range(0, 1e3, 1e3 + 1.0);  // with rows bounding x near x*: infeasible
  f->p.set_var_range(1, -1e3 - 1.0, -1e3);
  EXPECT_EQ(solve(f->p, warm_set, f->warm_ws, f->warm, info, kVectorsOnly), QpStatus::kInfeasible);
  EXPECT_EQ(f->warm.x.head(40), x_good);
  f->p.set_var_free(0);
  f->p.set_var_free(1);
  ASSERT_EQ(solve(f->p, warm_set, f->warm_ws, f->warm, info, kVectorsOnly), QpStatus::kOptimal);
  EXPECT_LT((f->warm.x.head(40) - q.x_star).cwiseAbs().maxCoeff(), 1e-9);
}

// Without warm_start, a stored factorisation is still reused for kVectorsOnly.
TEST(QpWarm, FactorisationReuseWithoutActiveSet) {
  auto f = std::make_unique<Pair<40, 1, 96>>();
  const auto q = qptest::generate_qp(100004, 40, 0, 96);
  ASSERT_TRUE(qptest::load_into(q, f->p));
  Settings set;
  Info info;
  ASSERT_EQ(solve(f->p, set, f->warm_ws, f->warm, info), QpStatus::kOptimal);
  EXPECT_FALSE(info.factorisation_reused);
  const int cold_iters = info.iterations;
  ASSERT_EQ(solve(f->p, set, f->warm_ws, f->warm, info, kVectorsOnly), QpStatus::kOptimal);
  EXPECT_TRUE(info.factorisation_reused);
  EXPECT_FALSE(info.active_set_reused);
  EXPECT_EQ(info.iterations, cold_iters);
  EXPECT_LT((f->warm.x.head(40) - q.x_star).cwiseAbs().maxCoeff(), 1e-9);
}

// Several Workspaces solved alternately (the WPG keeps one per gait phase): each Workspace
// carries everything its warm start needs, so interleaved kVectorsOnly solves on three
// different problems (different sizes too) give the cold solutions, with reuse every time.
// Phase A uses its own Problem object; phases B and C share one Problem refilled before each
// solve (the Workspace must not depend on the Problem's storage between solves).
TEST(QpWarm, InterleavedWorkspacesMatchCold) {
  using P = Problem<double, 40, 4, 96>;
  using Ws = Workspace<double, 40, 4, 96>;
  using Sol = Solution<double, 40, 4, 96>;
  struct Phase {
    qptest::GeneratedQp q;
    Ws ws;
    Sol sol;
  };
  auto phases = std::make_unique<std::array<Phase, 3>>();
  (*phases)[0].q = qptest::generate_qp(100010, 40, 0, 96);
  (*phases)[1].q = qptest::generate_qp(100011, 36, 4, 80);
  (*phases)[2].q = qptest::generate_qp(100012, 40, 2, 64);
  auto own = std::make_unique<P>();      // phase A's problem
  auto shared = std::make_unique<P>();   // phases B and C, refilled every solve
  auto cold_p = std::make_unique<P>();
  auto cold_ws = std::make_unique<Ws>();
  auto cold = std::make_unique<Sol>();
  Settings warm_set, cold_set;
  warm_set.warm_start = true;
  Info info;
  ASSERT_TRUE(qptest::load_into((*phases)[0].q, *own));
  ASSERT_EQ(solve(*own, warm_set, (*phases)[0].ws, (*phases)[0].sol, info), QpStatus::kOptimal);
  for (int k = 1; k < 3; ++k) {
    ASSERT_TRUE(qptest::load_into((*phases)[static_cast<std::size_t>(k)].q, *shared));
    Phase& ph = (*phases)[static_cast<std::size_t>(k)];
    ASSERT_EQ(solve(*shared, warm_set, ph.ws, ph.sol, info), QpStatus::kOptimal);
  }
  std::mt19937_64 rng(11);
  std::normal_distribution<double> N(0.0, 1.0);
  int reused = 0;
  for (int tick = 0; tick < 90; ++tick) {
    const int k = (tick * 7 + tick / 5) % 3;  // irregular phase order
    Phase& ph = (*phases)[static_cast<std::size_t>(k)];
    for (int i = 0; i < ph.q.n; ++i) ph.q.g(i) += 0.02 * N(rng);
    for (int i = 0; i < ph.q.m; ++i) ph.q.d(i) += 0.005 * N(rng);
    P& p = k == 0 ? *own : *shared;
    if (k == 0) {
      for (int i = 0; i < ph.q.n; ++i) own->g(i) = ph.q.g(i);
      for (int i = 0; i < ph.q.m; ++i) own->set_row_upper(i, ph.q.d(i));
    } else {
      ASSERT_TRUE(qptest::load_into(ph.q, *shared));
    }
    ASSERT_EQ(solve(p, warm_set, ph.ws, ph.sol, info, kVectorsOnly), QpStatus::kOptimal) << tick;
    reused += info.active_set_reused && info.factorisation_reused;
    ASSERT_TRUE(qptest::load_into(ph.q, *cold_p));
    cold_ws->reset();
    ASSERT_EQ(solve(*cold_p, cold_set, *cold_ws, *cold, info), QpStatus::kOptimal) << tick;
    const int n = ph.q.n;
    EXPECT_LT((ph.sol.x.head(n) - cold->x.head(n)).cwiseAbs().maxCoeff(), 1e-9) << tick;
    EXPECT_LT((ph.sol.z.head(ph.q.m) - cold->z.head(ph.q.m)).cwiseAbs().maxCoeff(), 1e-9) << tick;
    if (ph.q.neq > 0) {
      EXPECT_LT((ph.sol.y.head(ph.q.neq) - cold->y.head(ph.q.neq)).cwiseAbs().maxCoeff(), 1e-9) << tick;
    }
    EXPECT_LT(qptest::check_kkt(*cold_p, ph.sol).worst(), 1e-9) << tick;
  }
  EXPECT_EQ(reused, 90);
}

}  // namespace

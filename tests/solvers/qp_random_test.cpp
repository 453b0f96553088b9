// KKT conditions and the known optimum on thousands of problems of the qp_generator.hpp families
// (tests/solvers/qp_generator.hpp), in double (1e-9) and float (1e-4). Residuals come from the
// independent checker (kkt_checker.hpp), never from the solver.
#include <gtest/gtest.h>

#include <memory>

#include "solvers/qp/dense_qp.hpp"
#include "tests/solvers/kkt_checker.hpp"
#include "tests/solvers/qp_fixture.hpp"
#include "tests/solvers/qp_generator.hpp"

namespace {

using namespace cocarry::qp;

using test::Fixture;

template <typename S, int N, int E, int M>
void sweep(std::uint64_t seed0, int count, int n, int neq, int m, double kkt_tol, double x_tol) {
  auto f = std::make_unique<Fixture<S, N, E, M>>();
  Settings settings;
  double worst_kkt = 0, worst_x = 0;
  int max_iter = 0;
  for (int i = 0; i < count; ++i) {
    const auto q = qptest::generate_qp(seed0 + static_cast<std::uint64_t>(i), n, neq, m);
    ASSERT_TRUE(qptest::load_into(q, f->p));
    Info info;
    f->ws.reset();
    ASSERT_EQ(solve(f->p, settings, f->ws, f->sol, info), QpStatus::kOptimal) << "seed " << seed0 + i;
    const auto r = qptest::check_kkt(f->p, f->sol);
    worst_kkt = std::max(worst_kkt, r.worst());
    for (int j = 0; j < n; ++j) worst_x = std::max(worst_x, std::abs(static_cast<double>(f->sol.x(j)) - q.x_star(j)));
    // The known multipliers too: the optimum is unique and non-degenerate (lambda >= 0.1).
    for (int j = 0; j < m; ++j) worst_x = std::max(worst_x, std::abs(static_cast<double>(f->sol.z(j)) - q.lambda(j)));
    for (int j = 0; j < neq; ++j) worst_x = std::max(worst_x, std::abs(static_cast<double>(f->sol.y(j)) - q.nu(j)));
    max_iter = std::max(max_iter, info.iterations);
    EXPECT_LE(info.iterations, settings.max_iterations);
  }
  EXPECT_LT(worst_kkt, kkt_tol);
  EXPECT_LT(worst_x, x_tol);
  ::testing::Test::RecordProperty("worst_kkt", std::to_string(worst_kkt));
  ::testing::Test::RecordProperty("worst_x_error", std::to_string(worst_x));
  ::testing::Test::RecordProperty("max_iterations", max_iter);
  std::printf("n=%d neq=%d m=%d: %d problems, worst KKT %.3g, worst |x - x*|, |mult - mult*| %.3g, max iter %d\n", n,
              neq, m, count, worst_kkt, worst_x, max_iter);
}

TEST(QpRandom, MpcSizeDouble) { sweep<double, 40, 1, 96>(100000, 2000, 40, 0, 96, 1e-9, 1e-7); }
TEST(QpRandom, WbcSizeDouble) { sweep<double, 88, 12, 200>(300000, 1000, 88, 12, 200, 1e-9, 1e-7); }
TEST(QpRandom, MpcSizeFloat) { sweep<float, 40, 1, 96>(100000, 1000, 40, 0, 96, 1e-4, 1e-3); }
TEST(QpRandom, WbcSizeFloat) { sweep<float, 88, 12, 200>(300000, 300, 88, 12, 200, 1e-4, 1e-3); }

}  // namespace

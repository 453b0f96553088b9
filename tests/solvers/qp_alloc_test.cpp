// Zero heap allocations per solve, on every path (cold, warm, factorisation reuse, failures),
// witnessed by fw/core's counting interposer and Eigen's no-malloc check (NoAllocScope).
#include <gtest/gtest.h>

#include <memory>

#include "solvers/qp/dense_qp.hpp"
#include "tests/solvers/qp_fixture.hpp"
#include "tests/solvers/qp_generator.hpp"
#include "toolchain/alloc_guard/alloc_guard.hpp"

namespace {

using namespace cocarry::qp;

using test::Fixture;

template <typename S, int N, int E, int M>
void no_alloc_paths(std::uint64_t seed, int n, int neq, int m) {
  ASSERT_TRUE(cocarry::testing::interposer_active());
  auto f = std::make_unique<Fixture<S, N, E, M>>();
  const auto q = qptest::generate_qp(seed, n, neq, m);
  ASSERT_TRUE(qptest::load_into(q, f->p));
  Settings cold, warm;
  warm.warm_start = true;
  cold.compute_residuals = true;
  Info info;
  QpStatus st = QpStatus::kInvalidInput;
  {
    cocarry::testing::NoAllocScope scope;
    st = solve(f->p, cold, f->ws, f->sol, info);                      // cold, with residuals
    EXPECT_EQ(scope.allocations(), 0u);
  }
  EXPECT_EQ(st, QpStatus::kOptimal);
  f->p.g(0) += S(0.1);
  {
    cocarry::testing::NoAllocScope scope;
    st = solve(f->p, warm, f->ws, f->sol, info, kVectorsOnly);        // warm, reused J and R
    EXPECT_EQ(scope.allocations(), 0u);
  }
  EXPECT_EQ(st, QpStatus::kOptimal);
  EXPECT_TRUE(info.active_set_reused);
  f->p.H(0, 0) += S(0.01);
  {
    cocarry::testing::NoAllocScope scope;
    st = solve(f->p, warm, f->ws, f->sol, info, kAllChanged);         // warm, refactorised
    EXPECT_EQ(scope.allocations(), 0u);
  }
  EXPECT_EQ(st, QpStatus::kOptimal);
  Settings capped;
  capped.max_iterations = 2;
  f->ws.reset();
  {
    cocarry::testing::NoAllocScope scope;
    st = solve(f->p, capped, f->ws, f->sol, info);                    // iteration limit
    EXPECT_EQ(scope.allocations(), 0u);
  }
  EXPECT_EQ(st, QpStatus::kIterationLimit);
  f->p.set_var_range(0, S(5), S(6));
  f->p.set_var_range(1, S(-6), S(-5));
  f->p.set_row_range(0, S(1), S(0));
  {
    cocarry::testing::NoAllocScope scope;
    st = solve(f->p, cold, f->ws, f->sol, info);                      // invalid input (l > u)
    EXPECT_EQ(scope.allocations(), 0u);
  }
  EXPECT_EQ(st, QpStatus::kInvalidInput);
}

TEST(QpAlloc, MpcDouble) { no_alloc_paths<double, 40, 1, 96>(100000, 40, 0, 96); }
TEST(QpAlloc, WbcDouble) { no_alloc_paths<double, 88, 12, 200>(300000, 88, 12, 200); }
TEST(QpAlloc, MpcFloat) { no_alloc_paths<float, 40, 1, 96>(100000, 40, 0, 96); }
TEST(QpAlloc, WbcFloat) { no_alloc_paths<float, 88, 12, 200>(300000, 88, 12, 200); }

}  // namespace

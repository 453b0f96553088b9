// The solver instantiated with fw/core's Q32.32 fixed-point scalar (Fixed64) on well-scaled
// MPC-sized problems of the qp_generator.hpp family, against the double solve and the known optimum.
// The fixed-point scalar has no infinity and no NaN: this proves the algorithm needs neither
// (absent sides are flags) and that its guarded divisions and square roots hold.
#include <gtest/gtest.h>

#include <memory>

#include "fw/core/fixed_point.hpp"
#include "solvers/qp/fixed_point_traits.hpp"
#include "solvers/qp/dense_qp.hpp"
#include "solvers/qp/dense_qp_core_impl.hpp"  // instantiates the core for Fixed64 here
#include "tests/solvers/kkt_checker.hpp"
#include "tests/solvers/qp_generator.hpp"

namespace {

using namespace cocarry::qp;
using cocarry::core::Fixed64;

TEST(QpFixedPoint, MpcProblemsMatchDouble) {
  auto pf = std::make_unique<Problem<Fixed64, 40, 1, 96>>();
  auto wf = std::make_unique<Workspace<Fixed64, 40, 1, 96>>();
  auto sf = std::make_unique<Solution<Fixed64, 40, 1, 96>>();
  auto pd = std::make_unique<Problem<double, 40, 1, 96>>();
  auto wd = std::make_unique<Workspace<double, 40, 1, 96>>();
  auto sd = std::make_unique<Solution<double, 40, 1, 96>>();
  auto sx = std::make_unique<Solution<double, 40, 1, 96>>();  // fixed-point result in double
  Settings settings;
  // Always refine: 32 fraction bits lose ~4 digits to cond(H) ~1e4 (3.5e-7 unrefined).
  settings.refinement_threshold = 1.0;
  double worst_dx = 0, worst_kkt = 0, worst_star = 0;
  int max_iter = 0;
  const int count = 20;
  for (int i = 0; i < count; ++i) {
    const auto q = qptest::generate_qp(100000 + static_cast<std::uint64_t>(i), 40, 0, 96);
    ASSERT_TRUE(qptest::load_into(q, *pf));
    ASSERT_TRUE(qptest::load_into(q, *pd));
    Info info_f, info_d;
    cocarry::core::clear_fixed_flags();
    ASSERT_EQ(solve(*pf, settings, *wf, *sf, info_f), QpStatus::kOptimal) << i;
    // No saturation, no division by zero, no sqrt of a negative anywhere in the solve.
    EXPECT_EQ(cocarry::core::fixed_flags(), 0u) << i;
    ASSERT_EQ(solve(*pd, settings, *wd, *sd, info_d), QpStatus::kOptimal) << i;
    EXPECT_EQ(info_f.active_constraints, info_d.active_constraints) << i;
    for (int j = 0; j < 40; ++j) {
      sx->x(j) = static_cast<double>(sf->x(j));
      sx->w(j) = static_cast<double>(sf->w(j));
      worst_dx = std::max(worst_dx, std::abs(sx->x(j) - sd->x(j)));
      worst_star = std::max(worst_star, std::abs(sx->x(j) - q.x_star(j)));
    }
    for (int j = 0; j < 96; ++j) sx->z(j) = static_cast<double>(sf->z(j));
    worst_kkt = std::max(worst_kkt, qptest::check_kkt(*pd, *sx).worst());
    max_iter = std::max(max_iter, info_f.iterations);
  }
  std::printf("Q32.32, %d MPC problems: max |x_fixed - x_double| %.3g, max |x - x*| %.3g, KKT %.3g, max iter %d\n",
              count, worst_dx, worst_star, worst_kkt, max_iter);
  // Resolution 2.3e-10 amplified by cond(H) (~1e4) and ~40-term sums: measured 1e-8.
  EXPECT_LT(worst_dx, 1e-7);
  EXPECT_LT(worst_star, 1e-7);
  EXPECT_LT(worst_kkt, 1e-7);
}

// Absent sides are flags: a fixed-point problem with one-sided rows and free variables never
// needs an "infinite" bound, and an infeasible one is detected.
TEST(QpFixedPoint, InfeasibleDetected) {
  auto p = std::make_unique<Problem<Fixed64, 4, 1, 4>>();
  auto w = std::make_unique<Workspace<Fixed64, 4, 1, 4>>();
  auto s = std::make_unique<Solution<Fixed64, 4, 1, 4>>();
  ASSERT_EQ(p->resize(2, 0, 2), cocarry::Status::kOk);
  p->H(0, 0) = Fixed64(1);
  p->H(1, 1) = Fixed64(1);
  p->C(0, 0) = Fixed64(1);
  p->C(1, 0) = Fixed64(1);
  p->set_row_lower(0, Fixed64(1));
  p->set_row_upper(1, Fixed64(0));
  Settings settings;
  Info info;
  EXPECT_EQ(solve(*p, settings, *w, *s, info), QpStatus::kInfeasible);
  p->set_row_upper(1, Fixed64(2));
  ASSERT_EQ(solve(*p, settings, *w, *s, info), QpStatus::kOptimal);
  EXPECT_NEAR(static_cast<double>(s->x(0)), 1.0, 1e-8);
}

}  // namespace

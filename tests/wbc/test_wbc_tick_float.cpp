// The float instantiation of the whole-body tick (controller, stabilizer, estimators) against the
// double one: the same ticks on the same kinematic loop (each precision integrates its own state
// and synthesises its own sensors), no failure, agreement within a tolerance derived from float's
// resolution (see the bounds below).
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "tests/wbc/tick_rig.hpp"

using namespace cocarry;
using namespace cocarry::wbc;

namespace {

template <typename S>
cocarry::wbc::testing::TickRig<S>& rig() {
  static auto* r = new cocarry::wbc::testing::TickRig<S>();
  return *r;
}

void with_zmp_term(TickSettings<double>& s) { s.stabilizer.zmp_gain = 0.3; }
void with_zmp_term_f(TickSettings<float>& s) { s.stabilizer.zmp_gain = 0.3f; }

}  // namespace

TEST(WbcTickFloat, FloatTicksAgreeWithDoubleTicks) {
  auto& d = rig<double>();
  auto& f = rig<float>();
  ASSERT_EQ(d.init(with_zmp_term), Status::kOk);
  ASSERT_EQ(f.init(with_zmp_term_f), Status::kOk);
  double worst_q = 0, worst_com = 0, worst_qdot = 0;
  int float_failures = 0, double_failures = 0;
  // DS sway, then holding with both hands (the largest problem, eq. 49), 2 s in all.
  for (int k = 0; k < 400; ++k) {
    const WbcState s = k < 200 ? WbcState::kDoubleSupport : WbcState::kHoldDoubleSupport;
    const double t = 0.005 * k;
    d.sway(t, 0.02, 0.01, 3.0);
    f.sway(static_cast<float>(t), 0.02f, 0.01f, 3.0f);
    const auto& od = d.step(s);
    const auto& of = f.step(s);
    double_failures += od.wbc_status != WbcStatus::kOk;
    float_failures += of.wbc_status != WbcStatus::kOk;
    for (int j = 0; j < od.q_cmd.size(); ++j) {
      worst_q = std::max(worst_q, std::abs(od.q_cmd(j) - static_cast<double>(of.q_cmd(j))));
      worst_qdot = std::max(worst_qdot, std::abs(od.qdot_cmd(j) - static_cast<double>(of.qdot_cmd(j))));
    }
    for (int i = 0; i < 3; ++i) {
      worst_com = std::max(worst_com, std::abs(d.est().com(i) - static_cast<double>(f.est().com(i))));
    }
  }
  std::printf("float vs double over 400 ticks: max |dq_cmd| %.3e rad, max |dqdot_cmd| %.3e rad/s, "
              "max |dc_est| %.3e m\n",
              worst_q, worst_qdot, worst_com);
  EXPECT_EQ(double_failures, 0);
  EXPECT_EQ(float_failures, 0);
  // Bounds: float's unit round-off is 6e-8; the QP's KKT solve amplifies it by the conditioning
  // of [H A'; A 0] (weights 1e3 .. 1e-6, mass matrix entries up to ~1e1 kg m^2), and each tick's
  // round-off is integrated twice (eq. 35) but pulled back by the task gains (K = 10 .. 400).
  // The test prints what it measures; on the host build (x86-64, -march=native) that is 1.1e-6 rad,
  // 6.7e-6 rad/s, 2.9e-7 m; other targets round differently (the aarch64 build under qemu gave
  // 1.6e-6 rad). Bounds at roughly 35-150x the host figures, so that a different FMA contraction
  // or vector width does not fail the test but a float path that loses a digit more does:
  // 1e-4 rad (0.006 deg, ~800 float ULPs at 1 rad), 1e-3 rad/s, 1e-5 m.
  EXPECT_LT(worst_q, 1e-4);
  EXPECT_LT(worst_com, 1e-5);
  EXPECT_LT(worst_qdot, 1e-3);
}

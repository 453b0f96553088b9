// Bad input keeps the previous plan and says why; one tick allocates nothing.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "fw/wpg/generator.hpp"
#include "toolchain/alloc_guard/alloc_guard.hpp"

namespace w = cocarry::wpg;
using V3 = Eigen::Vector3d;

namespace {

w::Wpg<double>& gen_a() {
  static w::Wpg<double> g;
  return g;
}
w::Wpg<double>& gen_b() {
  static w::Wpg<double> g;
  return g;
}

const w::FootPose<double> kLeft{0.0, 0.095, 0.0}, kRight{0.0, -0.095, 0.0};

w::WpgInput<double> input(std::int64_t t, const V3& f = V3::Zero()) {
  w::WpgInput<double> in;
  in.now_us = t;
  in.force = f;
  in.velocity_ref = Eigen::Vector2d(0.1, 0.0);
  return in;
}

// Runs both generators identically up to t_bad, then feeds `bad` to A only at t_bad (B skips
// that plan), and checks A kept its plan: same sequence, and the 5 ms references of the next
// 100 ms are those of B.
void expect_plan_kept(w::Mode mode, const w::WpgInput<double>& bad, w::WpgStatus expected) {
  const w::Settings<double> st = w::Settings<double>::for_mode(mode);
  ASSERT_EQ(gen_a().init(st, kLeft, kRight, 0), w::WpgStatus::kOk);
  ASSERT_EQ(gen_b().init(st, kLeft, kRight, 0), w::WpgStatus::kOk);
  const std::int64_t t_bad = bad.now_us;
  for (std::int64_t t = 0; t < t_bad; t += w::kSamplePeriodUs) {
    ASSERT_EQ(gen_a().plan(input(t)), w::WpgStatus::kOk);
    ASSERT_EQ(gen_b().plan(input(t)), w::WpgStatus::kOk);
  }
  const std::uint32_t seq = gen_a().current_plan().sequence;
  EXPECT_EQ(gen_a().plan(bad), expected);
  EXPECT_EQ(gen_a().info().status, expected);
  EXPECT_EQ(gen_a().current_plan().sequence, seq);
  w::WpgReference<double> ra, rb;
  for (std::int64_t t = t_bad; t < t_bad + w::kSamplePeriodUs; t += w::kTickUs) {
    EXPECT_EQ(gen_a().sample(t, ra), expected);
    gen_b().sample(t, rb);
    EXPECT_EQ(ra.com_pos, rb.com_pos);
    EXPECT_EQ(ra.com_vel, rb.com_vel);
    EXPECT_EQ(ra.com_acc, rb.com_acc);
    EXPECT_EQ(ra.swing.pos, rb.swing.pos);
    EXPECT_EQ(ra.phase, rb.phase);
  }
  // The next good input recovers.
  EXPECT_EQ(gen_a().plan(input(t_bad + w::kSamplePeriodUs)), w::WpgStatus::kOk);
}

}  // namespace

TEST(WpgRobustness, NanWrenchKeepsPlan) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expect_plan_kept(w::Mode::kFollower, input(1200000, V3(nan, 0, 0)), w::WpgStatus::kInvalidWrench);
  expect_plan_kept(w::Mode::kLeader, input(1200000, V3(0, 0, std::numeric_limits<double>::infinity())),
                   w::WpgStatus::kInvalidWrench);
}

TEST(WpgRobustness, AbsurdWrenchKeepsPlan) {
  expect_plan_kept(w::Mode::kFollower, input(1200000, V3(5000, 0, 0)), w::WpgStatus::kInvalidWrench);
  w::WpgInput<double> in = input(1200000);
  in.torque = V3(0, 900, 0);
  expect_plan_kept(w::Mode::kLeader, in, w::WpgStatus::kInvalidWrench);
}

TEST(WpgRobustness, NoNormalForceKeepsPlan) {
  // m g - f_z <= min_normal_force: eq. 7 has no finite ZMP (the robot is lifted).
  const double mg = 62.4 * 9.81;
  expect_plan_kept(w::Mode::kFollower, input(1200000, V3(0, 0, mg - 10.0)), w::WpgStatus::kNoNormalForce);
  expect_plan_kept(w::Mode::kLeader, input(1200000, V3(0, 0, mg + 100.0)), w::WpgStatus::kNoNormalForce);
}

TEST(WpgRobustness, BadReferenceKeepsPlan) {
  w::WpgInput<double> in = input(1200000);
  in.velocity_ref.x() = std::numeric_limits<double>::quiet_NaN();
  expect_plan_kept(w::Mode::kStandard, in, w::WpgStatus::kInvalidReference);
  in = input(1200000);
  in.velocity_ref.x() = 3.0;  // beyond max_velocity
  expect_plan_kept(w::Mode::kStandard, in, w::WpgStatus::kInvalidReference);
}

TEST(WpgRobustness, InfeasibleMpcPublishesARelaxedStopFromTheCurrentState) {
  // A sudden 150 N pull while standing: at rest, eq. 7 puts the ZMP beta f = c^z f / (m g)
  // = 0.196 m ahead of the CoM, beyond the 0.08 m box: no trajectory keeps it inside (the MPC
  // says infeasible) and no stop does either, so the recovery relaxes the ZMP bounds.
  w::Settings<double> st = w::Settings<double>::for_mode(w::Mode::kLeader);
  st.walk = false;
  ASSERT_EQ(gen_a().init(st, kLeft, kRight, 0), w::WpgStatus::kOk);
  ASSERT_EQ(gen_a().plan(input(0)), w::WpgStatus::kOk);
  w::WpgReference<double> before;
  gen_a().sample(100000, before);
  const std::uint32_t seq = gen_a().current_plan().sequence;
  w::WpgInput<double> in = input(100000, V3(150, 0, 0));
  in.velocity_ref.setZero();
  ASSERT_GT(0.8 * 150 / (62.4 * 9.81), 0.1 - 0.02);
  EXPECT_EQ(gen_a().plan(in), w::WpgStatus::kRecoveryRelaxed);
  EXPECT_EQ(gen_a().info().mpc_status, w::WpgStatus::kInfeasible);
  EXPECT_TRUE(gen_a().degraded());
  EXPECT_EQ(gen_a().current_plan().sequence, seq + 1);
  // Starts exactly where the reference was (no jump), in double support, and comes to rest.
  w::WpgReference<double> after;
  EXPECT_EQ(gen_a().sample(100000, after), w::WpgStatus::kRecoveryRelaxed);
  EXPECT_EQ(after.com_pos, before.com_pos);
  EXPECT_EQ(after.com_vel, before.com_vel);
  EXPECT_EQ(after.phase, w::SupportPhase::kDoubleSupport);
  double vmax = 0;
  for (std::int64_t t = 100000; t <= 100000 + 16 * w::kSamplePeriodUs; t += w::kTickUs) {
    gen_a().sample(t, after);
    EXPECT_EQ(after.phase, w::SupportPhase::kDoubleSupport);
    vmax = std::max(vmax, after.com_vel.norm());
  }
  EXPECT_LT(vmax, 0.5);
  // Horizon used up with no new plan: the reference holds still and says so.
  EXPECT_EQ(gen_a().sample(100000 + 16 * w::kSamplePeriodUs, after), w::WpgStatus::kPlanExhausted);
  EXPECT_EQ(after.com_vel.norm(), 0.0);
  EXPECT_EQ(after.phase, w::SupportPhase::kDoubleSupport);
}

TEST(WpgRobustness, InvalidSettingsRefused) {
  w::Settings<double> st;
  st.mass = -1;
  EXPECT_EQ(gen_a().init(st, kLeft, kRight, 0), w::WpgStatus::kInvalidSettings);
  st = w::Settings<double>{};
  st.single_support_us = 300000;  // 0.4 s steps: 5 landings in 1.6 s do not fit the storage
  st.double_support_us = 100000;
  EXPECT_FALSE(st.validate());
  st = w::Settings<double>{};
  st.single_support_us = 702000;  // not on the 5 ms grid
  EXPECT_FALSE(st.validate());
}

TEST(WpgRobustness, TickAllocatesNothing) {
  ASSERT_TRUE(cocarry::testing::interposer_active());
  for (w::Mode mode : {w::Mode::kStandard, w::Mode::kLeader, w::Mode::kLeaderWithWrench, w::Mode::kFollower}) {
    w::Settings<double> st = w::Settings<double>::for_mode(mode);
    w::WpgReference<double> ref;
    cocarry::testing::NoAllocScope guard;
    ASSERT_EQ(gen_a().init(st, kLeft, kRight, 0), w::WpgStatus::kOk);
    for (std::int64_t t = 0; t <= 4000000; t += w::kTickUs) {
      if (t % w::kSamplePeriodUs == 0) gen_a().plan(input(t, V3(10, 0, -100)));
      gen_a().sample(t, ref);
    }
    const std::uint64_t n = guard.allocations();
    EXPECT_EQ(n, 0u) << w::to_string(mode);
    EXPECT_EQ(gen_a().last_status(), w::WpgStatus::kOk);
  }
}

TEST(WpgRobustness, RecoveryStopsAndModeSwitchesAllocateNothing) {
  ASSERT_TRUE(cocarry::testing::interposer_active());
  const w::Settings<double> st = w::Settings<double>::for_mode(w::Mode::kLeader);
  w::WpgReference<double> ref;
  w::WpgCommand<double> c;
  c.mode = w::Mode::kFollower;
  c.walk = true;
  cocarry::testing::NoAllocScope guard;
  ASSERT_EQ(gen_a().init(st, kLeft, kRight, 0), w::WpgStatus::kOk);
  int recoveries = 0, switches = 0;
  for (std::int64_t t = 0; t <= 6000000; t += w::kTickUs) {
    if (t == 1100000) gen_a().request(c);  // switch at the 1.6 s double support
    if (t == 3000000) {
      c.walk = false;  // stop at the next double support
      gen_a().request(c);
    }
    if (t % w::kSamplePeriodUs == 0) {
      // A sudden 200 N pull from 2.0 to 2.5 s: recovery plans.
      const w::WpgStatus s = gen_a().plan(input(t, V3(t >= 2000000 && t < 2500000 ? 200 : 0, 0, 0)));
      recoveries += s == w::WpgStatus::kRecoveryStop || s == w::WpgStatus::kRecoveryRelaxed;
      switches += gen_a().info().mode_switched;
    }
    gen_a().sample(t, ref);
  }
  const std::uint64_t n = guard.allocations();
  EXPECT_EQ(n, 0u);
  EXPECT_GT(recoveries, 0);
  EXPECT_EQ(switches, 1);
}

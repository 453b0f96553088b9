// Runtime commands (Wpg::request()): validation, start / stop at double support, mode switches
// without a jump in the CoM reference, turning, and init() from a CoM state.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <gtest/gtest.h>

#include "toolchain/cli/wpg/walk_runner.hpp"

namespace w = cocarry::wpg;
namespace wt = cocarry::wpg::tools;
using Cmd = w::WpgCommand<double>;

namespace {

w::Wpg<double>& generator() {
  static w::Wpg<double> g;
  return g;
}

const w::FootPose<double> kLeft{0.0, 0.095, 0.0}, kRight{0.0, -0.095, 0.0};

Cmd cmd(w::Mode m, bool walk, double vx = 0.0, double yaw_rate = 0.0) {
  Cmd c;
  c.mode = m;
  c.walk = walk;
  c.velocity = Eigen::Vector2d(vx, 0.0);
  c.yaw_rate = yaw_rate;
  return c;
}

int lift_offs(const wt::WalkLog& log, double t0, double t1) {
  int n = 0;
  for (std::size_t i = 1; i < log.samples.size(); ++i) {
    const double t = static_cast<double>(log.samples[i].ref.stamp_us) * 1e-6;
    if (t < t0 || t > t1) continue;
    n += log.samples[i - 1].ref.phase == w::SupportPhase::kDoubleSupport &&
         log.samples[i].ref.phase != w::SupportPhase::kDoubleSupport;
  }
  return n;
}

}  // namespace

TEST(WpgCommand, BadCommandsAreRefusedAndThePreviousOneKept) {
  w::Wpg<double>& g = generator();
  EXPECT_EQ(g.init(w::Settings<double>::for_mode(w::Mode::kLeader), kLeft, kRight, 0), w::WpgStatus::kOk);
  ASSERT_EQ(g.request(cmd(w::Mode::kLeader, true, 0.1)), w::WpgStatus::kOk);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Cmd bad = cmd(w::Mode::kFollower, true, nan);
  EXPECT_EQ(g.request(bad), w::WpgStatus::kInvalidCommand);
  bad = cmd(w::Mode::kFollower, true, 1.5);  // beyond max_velocity (1 m/s)
  EXPECT_EQ(g.request(bad), w::WpgStatus::kInvalidCommand);
  bad = cmd(w::Mode::kFollower, true, 0.1, std::numeric_limits<double>::infinity());
  EXPECT_EQ(g.request(bad), w::WpgStatus::kInvalidCommand);
  // 0.3 rad per 0.8 s step: the feet can follow 0.375 rad/s.
  EXPECT_EQ(g.request(cmd(w::Mode::kLeader, true, 0.1, 0.5)), w::WpgStatus::kInvalidCommand);
  EXPECT_EQ(g.request(cmd(w::Mode::kLeader, true, 0.1, 0.37)), w::WpgStatus::kOk);
  bad = cmd(static_cast<w::Mode>(7), true);
  EXPECT_EQ(g.request(bad), w::WpgStatus::kInvalidCommand);
  EXPECT_EQ(g.command().mode, w::Mode::kLeader);
  EXPECT_DOUBLE_EQ(g.command().velocity.x(), 0.1);
  EXPECT_DOUBLE_EQ(g.command().yaw_rate, 0.37);
  // The compact generator cannot hold the wrench variables.
  static w::Wpg<double, w::kVarsWithoutWrench> compact;
  ASSERT_EQ(compact.init(w::Settings<double>::for_mode(w::Mode::kLeader), kLeft, kRight, 0), w::WpgStatus::kOk);
  EXPECT_EQ(compact.request(cmd(w::Mode::kLeaderWithWrench, true)), w::WpgStatus::kInvalidCommand);
  // Before init.
  static w::Wpg<double, w::kVarsWithoutWrench> fresh;
  EXPECT_EQ(fresh.request(cmd(w::Mode::kLeader, true)), w::WpgStatus::kNotReady);
}

TEST(WpgCommand, StartFromStandingThenStopWithAClosingStepAndRestBetweenTheFeet) {
  wt::WalkScenario sc;
  sc.settings = w::Settings<double>::for_mode(w::Mode::kLeader);
  sc.settings.walk = false;
  sc.duration_s = 12.0;
  sc.command = [](double t, Cmd& c) {
    if (std::abs(t - 1.0) < 1e-9) {
      c = cmd(w::Mode::kLeader, true, 0.1);
      return true;
    }
    if (std::abs(t - 5.3) < 1e-9) {  // during a single support
      c = cmd(w::Mode::kLeader, false);
      return true;
    }
    return false;
  };
  const wt::WalkLog log = wt::run_walk(sc, generator());
  ASSERT_EQ(log.init_status, w::WpgStatus::kOk);
  for (const auto& p : log.plans) {
    ASSERT_EQ(p.status, w::WpgStatus::kOk) << p.t;
    if (p.requested) {
      EXPECT_EQ(p.request_status, w::WpgStatus::kOk);
    }
  }
  EXPECT_EQ(lift_offs(log, 0.0, 1.8), 0);  // standing, then initial_double_support_us (0.8 s)
  int first_lift = -1;
  for (std::size_t i = 1; i < log.samples.size(); ++i) {
    if (log.samples[i].ref.phase != w::SupportPhase::kDoubleSupport) {
      first_lift = static_cast<int>(log.samples[i - 1].ref.stamp_us / 1000);
      break;
    }
  }
  EXPECT_EQ(first_lift, 1800);  // [ms] the walk starts 0.8 s after the request took effect
  // The stop at 5.3 s (single support of the step lifted at 5.0 s) takes effect at the next DS
  // plan (5.8 s): one closing step (5.8 -> 6.5 s), then no lift-off.
  EXPECT_EQ(lift_offs(log, 5.805, 12.0), 1);
  const auto& last = log.samples.back().ref;
  EXPECT_EQ(last.phase, w::SupportPhase::kDoubleSupport);
  EXPECT_EQ(last.next_step_count, 0);
  // The closing step lands beside the stance foot at the nominal width, aligned.
  const double c = std::cos(last.left_foot.yaw), s = std::sin(last.left_foot.yaw);
  const double dx = last.left_foot.x - last.right_foot.x, dy = last.left_foot.y - last.right_foot.y;
  EXPECT_NEAR(c * dx + s * dy, 0.0, 1e-12);
  EXPECT_NEAR(-s * dx + c * dy, sc.settings.foot_separation, 1e-12);
  // The CoM comes to rest between the feet (about 5 s after the closing landing).
  const Eigen::Vector2d mid((last.left_foot.x + last.right_foot.x) / 2, (last.left_foot.y + last.right_foot.y) / 2);
  EXPECT_LT((last.com_pos.head<2>() - mid).norm(), 0.005);
  EXPECT_LT(last.com_vel.norm(), 0.002);
  for (const auto& smp : log.samples) EXPECT_GE(smp.zmp_margin, -2e-4);
  std::printf("stopped %.4f m from the midpoint, |v| %.5f m/s, walked to x = %.3f m\n",
              (last.com_pos.head<2>() - mid).norm(), last.com_vel.norm(), mid.x());
}

TEST(WpgCommand, ModeSwitchesKeepTheCoMReferenceContinuous) {
  // Walking under a 15 N pull: leader -> follower -> standard -> leader -> leader with wrench,
  // requested in the middle of single supports; each takes effect at the next plan in double
  // support. (Leaving the wrench variant under a measured pull is not smooth by nature: its plan
  // assumed the wrench it decided, the next mode the one measured; the recovery handles it.)
  wt::WalkScenario sc;
  sc.settings = w::Settings<double>::for_mode(w::Mode::kLeader);
  sc.duration_s = 14.0;
  sc.wrench = [](double, Eigen::Vector3d& f, Eigen::Vector3d&) { f = Eigen::Vector3d(15.0, 0, 0); };
  const w::Mode seq[] = {w::Mode::kLeader, w::Mode::kFollower, w::Mode::kStandard, w::Mode::kLeader,
                         w::Mode::kLeaderWithWrench};
  sc.command = [&seq](double t, Cmd& c) {
    for (int i = 0; i < 5; ++i) {
      if (std::abs(t - (1.1 + 2.4 * i)) < 1e-9) {
        c = cmd(seq[i], true, 0.1);
        return true;
      }
    }
    return false;
  };
  const wt::WalkLog log = wt::run_walk(sc, generator());
  ASSERT_EQ(log.init_status, w::WpgStatus::kOk);
  for (const auto& p : log.plans) ASSERT_EQ(p.status, w::WpgStatus::kOk) << p.t;
  EXPECT_EQ(generator().settings().mode, w::Mode::kLeaderWithWrench);
  // Continuity over every 5 ms interval, from the bounded jerk (|j| <= max_jerk): the sampled
  // state is the exact integral of a piecewise-constant jerk, so
  // |dp - v dt - a dt^2/2| <= J dt^3/6, |dv - a dt| <= J dt^2/2, |da| <= J dt.
  const double J = sc.settings.max_jerk, dt = 0.005, eps = 1e-12;
  double worst[3] = {0, 0, 0};
  for (std::size_t i = 1; i < log.samples.size(); ++i) {
    const auto& a = log.samples[i - 1].ref;
    const auto& b = log.samples[i].ref;
    for (int ax = 0; ax < 2; ++ax) {
      const double ep = std::abs(b.com_pos(ax) - a.com_pos(ax) - a.com_vel(ax) * dt - a.com_acc(ax) * dt * dt / 2);
      const double ev = std::abs(b.com_vel(ax) - a.com_vel(ax) - a.com_acc(ax) * dt);
      const double ea = std::abs(b.com_acc(ax) - a.com_acc(ax));
      worst[0] = std::max(worst[0], ep / (J * dt * dt * dt / 6));
      worst[1] = std::max(worst[1], ev / (J * dt * dt / 2));
      worst[2] = std::max(worst[2], ea / (J * dt));
      ASSERT_LE(ep, J * dt * dt * dt / 6 + eps) << b.stamp_us;
      ASSERT_LE(ev, J * dt * dt / 2 + eps) << b.stamp_us;
      ASSERT_LE(ea, J * dt + eps) << b.stamp_us;
    }
  }
  std::printf("continuity: worst / bound %.3f (pos) %.3f (vel) %.3f (acc)\n", worst[0], worst[1], worst[2]);
}

TEST(WpgCommand, SwitchesTakeEffectOnlyAtDoubleSupport) {
  w::Wpg<double>& g = generator();
  ASSERT_EQ(g.init(w::Settings<double>::for_mode(w::Mode::kLeader), kLeft, kRight, 0), w::WpgStatus::kOk);
  w::WpgInput<double> in;
  int switched_at = -1;
  for (std::int64_t t = 0; t <= 4000000; t += w::kSamplePeriodUs) {
    if (t == 1100000) {
      ASSERT_EQ(g.request(cmd(w::Mode::kFollower, true, 0.0)), w::WpgStatus::kOk);
    }
    in.now_us = t;
    ASSERT_EQ(g.plan(in), w::WpgStatus::kOk);
    if (g.info().mode_switched) {
      EXPECT_EQ(switched_at, -1);
      switched_at = static_cast<int>(t / 1000);
    }
    EXPECT_EQ(g.settings().mode, t < 1600000 ? w::Mode::kLeader : w::Mode::kFollower) << t;
  }
  EXPECT_EQ(switched_at, 1600);  // first lift-off after 1.1 s (single support 0.8..1.5, DS to 1.6)
  // The follower's weights are the mode's defaults.
  EXPECT_DOUBLE_EQ(g.settings().w_track_lateral, w::Settings<double>::mode_weights(w::Mode::kFollower).w_track_lateral);
}

TEST(WpgCommand, TurnsFollowTheYawRate) {
  // 0.1 and 0.25 m/s with a 0.2 rad/s yaw rate for 6 s, then straight: the feet turn with the
  // heading (<= max_turn_per_step per step), the CoM walks along the heading, plans stay ok.
  for (const double v : {0.1, 0.25}) {
    wt::WalkScenario sc;
    sc.settings = w::Settings<double>::for_mode(w::Mode::kLeader);
    sc.duration_s = 14.0;
    const double rate = 0.2;
    sc.command = [v, rate](double t, Cmd& c) {
      c = cmd(w::Mode::kLeader, true, v, t >= 2.0 && t < 8.0 ? rate : 0.0);
      return true;
    };
    const wt::WalkLog log = wt::run_walk(sc, generator());
    ASSERT_EQ(log.init_status, w::WpgStatus::kOk);
    int bad = 0;
    for (const auto& p : log.plans) bad += p.status != w::WpgStatus::kOk;
    EXPECT_EQ(bad, 0) << v;
    const double heading = generator().heading();
    EXPECT_NEAR(heading, rate * 6.0, 1e-9) << v;  // integrated while walking
    // Feet: each landing turns by at most max_turn_per_step; the last ones face the heading.
    double max_turn = 0, prev_yaw = 0;
    for (const auto& s : log.samples) {
      const double yaw = std::max(s.ref.left_foot.yaw, s.ref.right_foot.yaw);
      max_turn = std::max(max_turn, yaw - prev_yaw);
      prev_yaw = yaw;
    }
    EXPECT_LE(max_turn, sc.settings.max_turn_per_step + 1e-12);
    const auto& last = log.samples.back().ref;
    EXPECT_NEAR(last.left_foot.yaw, heading, 1e-9);
    EXPECT_NEAR(last.right_foot.yaw, heading, 1e-9);
    // The CoM moves along the heading over the last two gait cycles, at the commanded speed.
    const auto& a = log.samples[static_cast<std::size_t>(10.8 / 0.005)].ref;
    const Eigen::Vector2d d = last.com_pos.head<2>() - a.com_pos.head<2>();
    const double dir = std::atan2(d.y(), d.x());
    EXPECT_NEAR(dir, heading, 0.05) << v;
    EXPECT_NEAR(d.norm() / 3.2, v, 0.1 * v) << v;
    double min_margin = 1;
    for (const auto& s : log.samples) {
      if (s.ref.stamp_us % w::kSamplePeriodUs == 0) min_margin = std::min(min_margin, s.zmp_margin);
    }
    EXPECT_GE(min_margin, -1e-9) << v;
    std::printf("v %.2f: heading %.3f rad, walking direction %.3f rad, speed %.4f m/s, max foot turn %.3f rad\n", v,
                heading, dir, d.norm() / 3.2, max_turn);
  }
}

TEST(WpgCommand, InitFromAGivenCoMState) {
  w::Wpg<double>& g = generator();
  w::InitialCom<double> com;
  com.pos = Eigen::Vector2d(0.02, -0.01);
  com.vel = Eigen::Vector2d(0.05, 0.0);
  ASSERT_EQ(g.init(w::Settings<double>::for_mode(w::Mode::kLeader), kLeft, kRight, 0, com), w::WpgStatus::kOk);
  w::WpgReference<double> r;
  g.sample(0, r);
  EXPECT_EQ(r.com_pos.head<2>(), com.pos);
  EXPECT_EQ(r.com_vel.head<2>(), com.vel);
  // Constant velocity until the first plan (zero jerk, zero acceleration).
  g.sample(50000, r);
  EXPECT_NEAR(r.com_pos.x(), 0.02 + 0.05 * 0.05, 1e-15);
  w::WpgInput<double> in;
  EXPECT_EQ(g.plan(in), w::WpgStatus::kOk);
  g.sample(0, r);
  EXPECT_EQ(r.com_vel.head<2>(), com.vel);
  com.vel.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(g.init(w::Settings<double>::for_mode(w::Mode::kLeader), kLeft, kRight, 0, com),
            w::WpgStatus::kInvalidSettings);
}

// Degraded behaviour: a failed MPC never leaves the reference following nonsense.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "toolchain/cli/wpg/walk_runner.hpp"

namespace w = cocarry::wpg;
namespace wt = cocarry::wpg::tools;

namespace {

w::Wpg<double>& generator() {
  static w::Wpg<double> g;
  return g;
}

bool is_recovery(w::WpgStatus s) { return s == w::WpgStatus::kRecoveryStop || s == w::WpgStatus::kRecoveryRelaxed; }

}  // namespace

TEST(WpgDegraded, RampedPullOf300NStaysPlausibleAndRecovers) {
  // Follower, 0 -> 300 N forward over 4 s, held 2 s, back to 0 over 4 s, then 8 s without pull.
  // Before: the CoM reference ran 1.5 m ahead at 5 m/s, dropped to rest in one tick, and every
  // later plan was infeasible.
  wt::WalkScenario sc;
  sc.settings = w::Settings<double>::for_mode(w::Mode::kFollower);
  sc.duration_s = 18.0;
  sc.velocity.setZero();
  auto pull = [](double t) {
    if (t < 4.0) return 300.0 * t / 4.0;
    if (t < 6.0) return 300.0;
    if (t < 10.0) return 300.0 * (10.0 - t) / 4.0;
    return 0.0;
  };
  sc.wrench = [pull](double t, Eigen::Vector3d& f, Eigen::Vector3d&) { f = Eigen::Vector3d(pull(t), 0, 0); };
  const wt::WalkLog log = wt::run_walk(sc, generator());
  ASSERT_EQ(log.init_status, w::WpgStatus::kOk);
  int recoveries = 0;
  for (const auto& p : log.plans) recoveries += is_recovery(p.status);
  EXPECT_GT(recoveries, 0);
  const double m = sc.settings.mass, g = sc.settings.gravity, cz = sc.settings.com_height;
  // Standing against f needs the CoM c^z f / (m g) behind the ZMP (eq. 7 at rest): 0.39 m at
  // 300 N; with the 0.1 m half sole, the CoM stays within that plus 0.1 m of the feet.
  const double reach = cz * 300.0 / (m * g) + 0.1;
  double vmax = 0, dmax = 0;
  int lift_offs_while_degraded = 0;
  for (std::size_t i = 0; i < log.samples.size(); ++i) {
    const auto& r = log.samples[i].ref;
    vmax = std::max(vmax, r.com_vel.head<2>().norm());
    const Eigen::Vector2d mid((r.left_foot.x + r.right_foot.x) / 2, (r.left_foot.y + r.right_foot.y) / 2);
    dmax = std::max(dmax, (r.com_pos.head<2>() - mid).norm());
    if (i > 0 && is_recovery(r.plan_status) && log.samples[i - 1].ref.phase == w::SupportPhase::kDoubleSupport &&
        r.phase != w::SupportPhase::kDoubleSupport) {
      ++lift_offs_while_degraded;  // the phase must stay in DS without a regular plan
    }
  }
  EXPECT_LT(vmax, 0.5);  // a walking speed (the follower's steps allow 0.25 m/s), not 5 m/s
  EXPECT_LT(dmax, reach);
  EXPECT_EQ(lift_offs_while_degraded, 0);
  // Recovered: the last 6 s are regular plans, the follower walks in place over its feet.
  for (const auto& p : log.plans) {
    if (p.t >= 12.0) {
      EXPECT_EQ(p.status, w::WpgStatus::kOk) << p.t;
    }
  }
  const auto& a = log.samples[static_cast<std::size_t>(14.4 / 0.005)].ref;
  const auto& b = log.samples.back().ref;
  const double v_mean = (b.com_pos.x() - a.com_pos.x()) / 3.6;
  EXPECT_LT(std::abs(v_mean), 0.01);
  const double mid_x = (b.left_foot.x + b.right_foot.x) / 2;
  EXPECT_LT(std::abs(b.com_pos.x() - mid_x), 0.03);
  std::printf("300 N ramp: %d recovery plans, max |v| %.3f m/s, max CoM-feet distance %.3f m (bound %.3f), "
              "final mean v %.4f m/s\n", recoveries, vmax, dmax, reach, v_mean);
}

TEST(WpgDegraded, FailureInSingleSupportLandsThePlannedStepThenStandsUntilAPlanSucceeds) {
  // Leader walking at 0.1 m/s; a sudden 150 N forward pull from 3.5 s (single support of the
  // step lifted at 3.2 s, landing at 3.9 s) for 0.5 s. The MPC fails; the recovery lands the
  // step in progress where it was planned and then stands.
  wt::WalkScenario sc;
  sc.settings = w::Settings<double>::for_mode(w::Mode::kLeader);
  sc.duration_s = 10.0;
  sc.velocity = Eigen::Vector2d(0.1, 0.0);
  sc.wrench = [](double t, Eigen::Vector3d& f, Eigen::Vector3d&) {
    f = Eigen::Vector3d(t >= 3.5 && t < 4.0 ? 150.0 : 0.0, 0, 0);
  };
  const wt::WalkLog log = wt::run_walk(sc, generator());
  ASSERT_EQ(log.init_status, w::WpgStatus::kOk);
  // First recovery plan and the phase at that time.
  std::size_t first = log.samples.size();
  for (std::size_t i = 0; i < log.samples.size(); ++i) {
    if (is_recovery(log.samples[i].ref.plan_status)) {
      first = i;
      break;
    }
  }
  ASSERT_LT(first, log.samples.size()) << "no recovery plan";
  const auto& before = log.samples[first - 1].ref;
  ASSERT_NE(before.phase, w::SupportPhase::kDoubleSupport) << "the failure should hit a single support";
  ASSERT_GT(before.next_step_count, 0);
  const w::Footstep<double> planned = before.next_steps[0];
  // The swing foot lands at the planned pose, at the planned time; then DS while degraded.
  bool landed = false;
  std::size_t end_degraded = first;
  for (std::size_t i = first; i < log.samples.size() && is_recovery(log.samples[i].ref.plan_status); ++i) {
    const auto& r = log.samples[i].ref;
    end_degraded = i;
    if (r.stamp_us > planned.land_time_us) {
      EXPECT_EQ(r.phase, w::SupportPhase::kDoubleSupport) << r.stamp_us;
      const w::FootPose<double>& f = planned.foot == w::Foot::kLeft ? r.left_foot : r.right_foot;
      EXPECT_NEAR(f.x, planned.pose.x, 1e-12);
      EXPECT_NEAR(f.y, planned.pose.y, 1e-12);
      landed = true;
    } else {
      EXPECT_NE(r.phase, w::SupportPhase::kDoubleSupport) << "the step in progress continues";
    }
  }
  EXPECT_TRUE(landed);
  // After the pull (4.0 s) regular plans come back within 0.5 s. (Walking resumes only once the
  // CoM is back inside the standing box of the staggered feet: docs/wpg.md, degraded behaviour.)
  double first_ok_after = -1;
  for (const auto& p : log.plans) {
    if (p.t >= 4.0 && p.status == w::WpgStatus::kOk) {
      first_ok_after = p.t;
      break;
    }
  }
  EXPECT_GE(first_ok_after, 4.0);
  EXPECT_LE(first_ok_after, 4.5);
  int lift_offs_after = 0;
  for (std::size_t i = end_degraded + 1; i < log.samples.size(); ++i) {
    lift_offs_after += log.samples[i - 1].ref.phase == w::SupportPhase::kDoubleSupport &&
                       log.samples[i].ref.phase != w::SupportPhase::kDoubleSupport;
  }
  std::printf("recovery from %.3f s to %.3f s, step landed at (%.4f, %.4f), first ok plan after the pull %.1f s, "
              "%d lift-offs after\n",
              static_cast<double>(log.samples[first].ref.stamp_us) * 1e-6,
              static_cast<double>(log.samples[end_degraded].ref.stamp_us) * 1e-6, planned.pose.x, planned.pose.y,
              first_ok_after, lift_offs_after);
}

// The partner LEADS the stretcher (Fig. 12 profile, sim/scenarios/stretcher_leader.yaml) while the
// robot only holds its posture: the partner's spring stretches, the force it logs follows the
// spring-damper law and rises, and the tip-over guard ends the run with status "dragged" before
// the robot falls (the same run without the guard does fall). The leader's velocity profile with
// the 13-15 s pause is checked against a rigid stand-in in test_sim_human.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "sim/runner/runner.hpp"

using namespace cocarry::sim;

namespace {
Scenario leader_scenario() {
  Scenario sc;
  std::string err;
  EXPECT_TRUE(load_scenario(std::string(COCARRY_SIM_SCENARIO_DIR) + "/stretcher_leader.yaml", sc, err)) << err;
  return sc;
}
}  // namespace

TEST(SimLeader, PartnerForceRisesWithTheSpringAndTheGuardStopsBeforeTheRobotIsDraggedOver) {
  const Scenario sc = leader_scenario();
  std::string err;
  auto r = Runner::create(sc, err);
  ASSERT_TRUE(r) << err;
  RunLog log;
  const RunSummary s = r->run(RunOptions{}, &log);
  std::printf("guarded: stopped %d at %.3f s: %s\n", s.stopped, s.stop_time, s.stop_reason.c_str());
  ASSERT_TRUE(s.stopped);
  EXPECT_FALSE(s.fell);
  EXPECT_EQ(s.stop_reason.rfind("dragged", 0), 0u) << s.stop_reason;
  EXPECT_GT(s.stop_time, sc.human.start);
  EXPECT_LT(s.cop_edge_margin_min, sc.guard_cop_margin);

  const int t = log.column("t"), fx = log.column("human_fx"), hx = log.column("hand_x"), ox = log.column("obj_x"),
            ovx = log.column("obj_vx"), sp = log.column("human_speed");
  ASSERT_GE(std::min({t, fx, hx, ox, ovx, sp}), 0);
  const auto& rows = log.rows();
  ASSERT_GT(rows.size(), 100u);
  // Spring-damper law along the heading (the stretcher stays level and straight: handle = centre + 1 m in x):
  // f = k (x_hand - x_handle) + d (v_hand - v_handle), checked on every row after walking starts.
  double worst = 0;
  for (const auto& row : rows) {
    if (row[static_cast<std::size_t>(t)] < sc.human.start + 0.1) continue;
    const double stretch = row[static_cast<std::size_t>(hx)] - (row[static_cast<std::size_t>(ox)] + 1.0);
    const double rate = row[static_cast<std::size_t>(sp)] - row[static_cast<std::size_t>(ovx)];
    const double f = sc.human.k_lin * stretch + sc.human.d_lin * rate;
    worst = std::max(worst, std::abs(row[static_cast<std::size_t>(fx)] - f));
  }
  EXPECT_LT(worst, 1.0) << "N off the spring-damper law";
  // The pull rises as the spring stretches: sampled every 0.1 s over the last 0.6 s before the stop.
  const std::size_t n = rows.size();
  for (std::size_t k = n - 1; k >= 20 && rows[n - 1][static_cast<std::size_t>(t)] - rows[k][static_cast<std::size_t>(t)] < 0.6; k -= 20)
    EXPECT_GT(rows[k][static_cast<std::size_t>(fx)], rows[k - 20][static_cast<std::size_t>(fx)]) << "at t = " << rows[k][static_cast<std::size_t>(t)];
  EXPECT_GT(rows[n - 1][static_cast<std::size_t>(fx)], 20.0);

  // Without the guard the same run ends with the robot on the floor, after the guard's stop time.
  Scenario unguarded = sc;
  unguarded.guard = false;
  unguarded.duration = 12.0;  // it tips over slowly onto its toes and falls at about 8 s
  auto r2 = Runner::create(unguarded, err);
  ASSERT_TRUE(r2) << err;
  RunLog log2;
  const RunSummary s2 = r2->run(RunOptions{}, &log2);
  EXPECT_TRUE(s2.fell);
  EXPECT_FALSE(s2.stopped);
  double fell_at = -1;
  const int pitch = log2.column("base_pitch");
  for (const auto& row : log2.rows())  // the runner's fall rule: base tilted more than 0.6 rad
    if (fell_at < 0 && std::abs(row[static_cast<std::size_t>(pitch)]) > 0.6) fell_at = row[0];
  std::printf("unguarded: fell %d, base tilted past 0.6 rad at %.3f s\n", s2.fell, fell_at);
  EXPECT_GT(fell_at, s.stop_time);
}

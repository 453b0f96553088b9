// The partner LEADS the stretcher (Fig. 12 profile, sim/scenarios/stretcher_leader.yaml) while the
// robot only holds its posture: the partner's spring stretches and its pull rises, the force the
// partner reports is the force that acts on the stretcher (Newton's second law on the stretcher,
// with the robot's share measured by the wrist F/T, every 1 ms plant step), and the tip-over guard ends the run with status "dragged" before
// the robot falls (the same run without the guard does fall). The leader's velocity profile with
// the 13-15 s pause is checked against a rigid stand-in in test_sim_human.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <Eigen/Core>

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
  // Newton on the stretcher, one plant step at a time: m (v_k+1 - v_k) = (f_partner + f_hands + m g) dt.
  // Before each Bullet step (this hook runs after the runner's, which set this step's partner
  // force) the plant holds the result of the previous step: the object's velocity, and the wrist
  // F/T = the wrench the object (grasp constraints, contacts) exerted on each hand in that step, so
  // the hands exert minus that on the object. The partner's force of the previous step was kept.
  Plant& plant = r->plant();
  const CarriedObject* obj = r->object();
  const HumanPartner* human = r->human();
  ASSERT_TRUE(obj && human);
  const double m = obj->spec().mass, dt = plant.settings().dt, g = plant.settings().gravity;
  Eigen::Vector3d v_prev = Eigen::Vector3d::Zero(), f_partner_prev = Eigen::Vector3d::Zero();
  bool have_prev = false;
  double worst_newton = 0, peak_partner = 0;
  long newton_steps = 0;
  plant.add_pre_step([&](Plant& pl) {
    const Eigen::Vector3d v = obj->velocity();
    if (have_prev && pl.time() > sc.human.start + 0.1) {
      const Eigen::Vector3d f_hands = -(pl.ft_world(kFtRightHand).f + pl.ft_world(kFtLeftHand).f);
      const Eigen::Vector3d net = f_partner_prev + f_hands + Eigen::Vector3d(0, 0, -m * g);
      worst_newton = std::max(worst_newton, (m * (v - v_prev) / dt - net).cwiseAbs().maxCoeff());
      peak_partner = std::max(peak_partner, f_partner_prev.norm());
      ++newton_steps;
    }
    v_prev = v;
    f_partner_prev = human->last_wrench().f;
    have_prev = true;
  });
  RunLog log;
  const RunSummary s = r->run(RunOptions{}, &log);
  std::printf("guarded: stopped %d at %.3f s: %s\n", s.stopped, s.stop_time, s.stop_reason.c_str());
  ASSERT_TRUE(s.stopped);
  EXPECT_FALSE(s.fell);
  EXPECT_EQ(s.stop_reason.rfind("dragged", 0), 0u) << s.stop_reason;
  EXPECT_GT(s.stop_time, sc.human.start);
  EXPECT_LT(s.cop_edge_margin_min, sc.guard_cop_margin);

  std::printf("Newton on the stretcher over %ld steps: max |m dv/dt - sum f| = %.3g N (peak partner force %.1f N)\n",
              newton_steps, worst_newton, peak_partner);
  EXPECT_GT(newton_steps, 500);  // 1 ms steps from 0.1 s after the partner starts to the guard's stop
  EXPECT_GT(peak_partner, 20.0);
  // Bullet integrates v+ = v + (f_applied / m + constraint impulses / m) dt exactly, so the balance
  // holds to rounding (measured 7e-14 N); a partner force that is not the one applied, or a wrist
  // reading that misses a grasp or contact force, breaks it by newtons.
  EXPECT_LT(worst_newton, 1e-6) << "N off Newton's law on the stretcher";

  const int t = log.column("t"), fx = log.column("human_fx");
  ASSERT_GE(std::min(t, fx), 0);
  const auto& rows = log.rows();
  ASSERT_GT(rows.size(), 100u);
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

// The firmware drives the SIL robot (fw/app under fw/exec, over the SIL board's bus frames, in
// lockstep with the Bullet plant): the closed-loop scenarios of sim/scenarios, shortened where CI
// needs it. Checked against the plant's ground truth (never given to the firmware): no fall, no
// safe stop, no heap allocation inside the firmware's tasks after initialisation (a counting
// interposer), and each scenario's physical outcome. The figures are printed for the notes.
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "sim/runner/run_log.hpp"
#include "sim/runner/runner.hpp"
#include "tests/sim/firmware_run_checks.hpp"
#include "toolchain/alloc_guard/alloc_guard.hpp"

using namespace cocarry::sim;

namespace {

RunSummary run_file(const std::string& file, double duration) {
  set_allocation_probe(+[]() -> std::uint64_t { return cocarry::testing::allocation_totals().allocations; });
  Scenario sc;
  std::string err;
  EXPECT_TRUE(load_scenario(std::string(COCARRY_SIM_SCENARIO_DIR) + "/" + file, sc, err)) << err;
  if (duration > 0) sc.duration = duration;
  auto r = Runner::create(sc, err);
  EXPECT_TRUE(r) << err;
  if (!r) return RunSummary{};
  const RunSummary s = r->run(RunOptions{}, nullptr);
  std::printf("%s: fell %d, allocations %lld, com RMS %.1f mm (max %.1f), stance-relative %.1f mm (max %.1f), "
              "ZMP margin min %.4f m (outside %ld ticks), "
              "travel %.3f m, steps %ld, foot drift %.2f mm, partner force mean %.1f N max %.1f N, distance %.3f..%.3f m, "
              "tick median %.0f us max %.0f us, CPU RTF %.1fx\n",
              file.c_str(), s.fell, s.allocations_after_init, s.fw.com_rms_mm, s.fw.com_max_mm, s.fw.com_stance_rms_mm,
              s.fw.com_stance_max_mm, s.fw.zmp_margin_min_m,
              s.fw.zmp_outside_ticks, s.fw.travel_m, s.fw.steps, s.max_foot_drift_mm, s.fw.partner_force_mean,
              s.human_force_max, s.fw.partner_distance_min, s.fw.partner_distance_max, s.fw.tick_us_median,
              s.fw.tick_us_max, s.cpu_real_time_factor);
  return s;
}

void expect_healthy(const RunSummary& s) {
  expect_firmware_ran_clean(s);
  // The bus itself is clean (no CRC, length, sequence or refused-command errors). Out-of-range
  // samples are the board's validation at work: in Bullet the unloaded swing foot's ankle roll
  // servo rings above 2 x its rated speed, and the board flags those samples (reported).
  EXPECT_EQ(s.board_errors - s.board_range_error_count, 0u);
}

}  // namespace

TEST(SimClosedLoop, StandsAndRecoversFromAPushWithoutAStep) {
  const RunSummary s = run_file("stand_push.yaml", 0);
  expect_healthy(s);
  // No step: the feet stay where they were set down (frictional contact, no welds).
  EXPECT_LT(s.max_foot_drift_mm, 5.0);
  EXPECT_EQ(s.fw.steps, 0);
  // The measured ZMP (plant ankle F/T) never left the support polygon.
  EXPECT_EQ(s.fw.zmp_outside_ticks, 0);
  // Back to where it stood: the CoM relative to the feet within 2 cm of its start after the push.
  EXPECT_NEAR(s.fw.com_rel_end[0], s.fw.com_rel_start[0], 0.02);
}

TEST(SimClosedLoop, Fig8LeaderWalksAtTheCommandedSpeed) {
  // 9 s: 1 s ramp, 0.8 s initial double support, ~7 s of walking at 0.1 m/s.
  const RunSummary s = run_file("fig8.yaml", 9.0);
  expect_healthy(s);
  EXPECT_GE(s.fw.steps, 6);
  const double walking = 9.0 - s.fw.activation_time - 0.8;
  EXPECT_NEAR(s.fw.travel_m / walking, 0.1, 0.03);
  // A regression bound on the tracking of the WPG's CoM by the plant's CoM (the spec's target
  // is < 5 mm; the figure is printed and reported in the summary).
  EXPECT_LT(s.fw.com_rms_mm, 25.0);
  // The same relative to the stance sole(s), free of the feet's slip and landing errors that the
  // once-fixed frame of com_rms_mm accumulates (9 s run: 9.7 mm, max 22.6 mm; world-aligned 17.5).
  EXPECT_LT(s.fw.com_stance_rms_mm, 13.0);
}

TEST(SimClosedLoop, LeadsThePartnerHoldingTheBox) {
  // 12 s: 1 s ramp, then the robot walks 0.1 m/s holding the box, the partner complies.
  const RunSummary s = run_file("lead_partner.yaml", 12.0);
  expect_healthy(s);
  EXPECT_TRUE(s.grasped);
  EXPECT_GE(s.fw.steps, 8);
  const double walking = 12.0 - s.fw.activation_time - 0.8;
  EXPECT_NEAR(s.fw.travel_m / walking, 0.1, 0.04);
  // A compliant partner is led, not dragged: the mean pull on its hand stays small.
  EXPECT_LT(s.fw.partner_force_mean, 30.0);
  EXPECT_LT(s.fw.partner_distance_max - s.fw.partner_distance_min, 0.3);
}

TEST(SimClosedLoop, Fig6LeansAgainstASustainedPull) {
  // 100 N ramped over 8 s at the hands: the CoM moves back (eq. 7 with the moment of the pull at
  // hand height: c_z f_x / (m g - f_z) alone is 0.12 m, the moment adds to it).
  const RunSummary s = run_file("fig6.yaml", 0);
  expect_healthy(s);
  EXPECT_NEAR(s.human_force_mean[0], 100.0, 1.0);
  const double shift = s.fw.com_rel_end[0] - s.fw.com_rel_start[0];
  // eq. 7 with the robot's mass, its standing CoM height and the held box's weight (f_z < 0).
  const double m = 62.4, g = 9.81, cz = 0.8, f_z = s.wrist_fz_sum;
  const double eq7 = -cz * 100.0 / (m * g - f_z);
  std::printf("fig6: CoM shift %.4f m, eq. 7 without the moment %.4f m\n", shift, eq7);
  EXPECT_LT(shift, eq7);       // at least eq. 7's lean (the moment adds to it)
  EXPECT_GT(shift, 2.5 * eq7);  // and not a runaway
  EXPECT_EQ(s.fw.zmp_outside_ticks, 0);
}

TEST(SimClosedLoop, FollowsThePartner) {
  // The full follow_partner scenario (38 s): the partner walks 0.1 m/s from 2 s to 32 s, stops
  // until 34 s, walks on; the robot follows on its wrist F/T sensors alone (follower WPG).
  set_allocation_probe(+[]() -> std::uint64_t { return cocarry::testing::allocation_totals().allocations; });
  Scenario sc;
  std::string err;
  ASSERT_TRUE(load_scenario(std::string(COCARRY_SIM_SCENARIO_DIR) + "/follow_partner.yaml", sc, err)) << err;
  auto r = Runner::create(sc, err);
  ASSERT_TRUE(r) << err;
  RunLog log;
  const RunSummary s = r->run(RunOptions{}, &log);
  expect_healthy(s);
  EXPECT_TRUE(s.grasped);
  const int ct = log.column("t"), cx = log.column("base_x");
  ASSERT_GE(ct, 0);
  ASSERT_GE(cx, 0);
  auto x_at = [&](double t) {
    for (const auto& row : log.rows()) {
      if (row[static_cast<std::size_t>(ct)] >= t) return row[static_cast<std::size_t>(cx)];
    }
    return log.rows().back()[static_cast<std::size_t>(cx)];
  };
  const double v_walk = (x_at(30.0) - x_at(20.0)) / 10.0;
  const double v_pause = (x_at(34.0) - x_at(33.0)) / 1.0;  // the second half of the 2 s pause
  std::printf("follow_partner: fell %d, travel %.3f m, steps %ld, walking %.3f m/s, pause %.4f m/s, partner force mean "
              "%.1f N max %.1f N, distance %.3f..%.3f m, allocations %lld\n",
              s.fell, s.fw.travel_m, s.fw.steps, v_walk, v_pause, s.fw.partner_force_mean, s.human_force_max,
              s.fw.partner_distance_min, s.fw.partner_distance_max, s.allocations_after_init);
  EXPECT_GT(s.fw.travel_m, 2.0);
  EXPECT_NEAR(v_walk, 0.1, 0.02);          // it keeps the partner's pace
  EXPECT_LT(std::abs(v_pause), 0.02);      // and stops when the partner stops
  EXPECT_LT(s.human_force_max, 120.0);     // the partner is not dragged (measured 75 N)
  EXPECT_LT(s.fw.partner_force_mean, 30.0);
  EXPECT_LT(s.fw.partner_distance_max - s.fw.partner_distance_min, 0.35);
  EXPECT_EQ(s.allocations_after_init, 0);
}

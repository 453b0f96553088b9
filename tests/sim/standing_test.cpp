// Validation (docs/sim.md "Validation"): JVRC-1 stands 10 s under the posture-holding PD driven through the SIL
// board: no fall, feet drift < 1 mm, ankle F/T sum = robot weight within 1 %, IMU reads gravity.
#include <gtest/gtest.h>

#include "sim/runner/runner.hpp"

using namespace cocarry::sim;

TEST(SimStanding, TenSecondsNoFallNoDriftAnkleSumIsWeight) {
  Scenario sc;
  std::string err;
  ASSERT_TRUE(load_scenario(std::string(COCARRY_SIM_SCENARIO_DIR) + "/stand.yaml", sc, err)) << err;
  sc.duration = 10.0;
  auto r = Runner::create(sc, err);
  ASSERT_TRUE(r) << err;
  RunLog log;
  const RunSummary s = r->run(RunOptions{}, &log);
  EXPECT_FALSE(s.fell);
  EXPECT_LT(s.max_foot_drift_mm, 1.0);
  const double weight = 62.4 * 9.81;  // models/README.md: 62.4 kg
  EXPECT_NEAR(s.ankle_fz_sum, weight, 0.01 * weight);
  EXPECT_EQ(s.board_errors, 0u);
  EXPECT_GT(s.board_frames_ok, 0u);
  // The firmware-side view (through the bus codecs): accelerometer ~ +g, gyro ~ 0, F/T sum ~ weight.
  const cocarry::hal::SensorFrame& f = r->last_frame();
  EXPECT_TRUE(f.imu.valid);
  EXPECT_NEAR(f.imu.accel[2], 9.81, 0.01 * 9.81);
  for (int i = 0; i < 3; ++i) EXPECT_LT(std::abs(f.imu.gyro[i]), 0.01);
  // Ankle sensors in their own frames: feet flat, so sensor z ~ world z.
  const double fz = f.ft[0].wrench[2] + f.ft[1].wrench[2];
  EXPECT_NEAR(fz, weight, 0.01 * weight);
  // Joints reach the bus in model order with the posture the plant holds.
  ASSERT_EQ(f.n_joints, 32);
  EXPECT_NEAR(f.joints[3].q, 0.72, 0.02);  // R_KNEE of the default posture (stiff PD, small sag)
}

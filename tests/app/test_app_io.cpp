// fw/app's pure pieces: the board frame -> estimator samples conversion (sample validation:
// a sample the board did not validate reaches the estimators as NaN and is counted), the lost-
// joint monitor, the mode request validation, and the servo gain table.
#include <cmath>

#include <gtest/gtest.h>

#include "fw/app/joint_health.hpp"
#include "fw/core/median3.hpp"
#include "fw/app/mode.hpp"
#include "fw/app/sensor_input.hpp"
#include "fw/app/servo_gains.hpp"

using namespace cocarry;
using namespace cocarry::app;

namespace {

hal::SensorFrame valid_frame() {
  hal::SensorFrame f{};
  f.n_joints = model::kNjoints;
  for (int j = 0; j < model::kNjoints; ++j) {
    f.joints[j].valid = true;
    f.joints[j].q = 0.01 * j;
    f.joints[j].stamp = hal::Nanoseconds(5'000'000);
  }
  for (int k = 0; k < hal::kNumForceSensors; ++k) {
    f.ft[k].valid = true;
    f.ft[k].stamp = hal::Nanoseconds(4'000'000);
    for (int i = 0; i < 6; ++i) f.ft[k].wrench[i] = 10.0 * k + i;  // sensor k, axis i: 10 k + i
  }
  f.imu.valid = true;
  f.imu.stamp = hal::Nanoseconds(4'500'000);
  f.imu.accel[2] = 9.81;
  return f;
}

}  // namespace

TEST(AppSensorInput, MapsEverySensorToItsEstimatorInput) {
  const hal::SensorFrame f = valid_frame();
  estim::RobotSensors<double> s;
  const InputFaults faults = to_robot_sensors(f, s);
  EXPECT_FALSE(faults.any());
  // [left, right] ankles, [right, left] wrists (grasp points 1, 2), by the named hal sensors.
  const int la = hal::sensor_index(hal::ForceSensor::kLeftAnkle), ra = hal::sensor_index(hal::ForceSensor::kRightAnkle);
  const int rw = hal::sensor_index(hal::ForceSensor::kRightWrist), lw = hal::sensor_index(hal::ForceSensor::kLeftWrist);
  EXPECT_EQ(s.ankle[0].force.x(), 10.0 * la);
  EXPECT_EQ(s.ankle[1].torque.z(), 10.0 * ra + 5);
  EXPECT_EQ(s.wrist[0].force.y(), 10.0 * rw + 1);
  EXPECT_EQ(s.wrist[1].torque.x(), 10.0 * lw + 3);
  EXPECT_EQ(s.ankle[0].stamp_us, 4000u);
  EXPECT_EQ(s.imu.stamp_us, 4500u);
  EXPECT_EQ(s.imu.accel.z(), 9.81);
  for (int j = 0; j < model::kNjoints; ++j) EXPECT_EQ(s.encoders(j), 0.01 * j);
  EXPECT_EQ(s.encoder_stamp_us, 5000u);
}

TEST(AppSensorInput, UnvalidatedSamplesBecomeNanAndAreCounted) {
  hal::SensorFrame f = valid_frame();
  f.joints[3].valid = false;
  f.ft[hal::sensor_index(hal::ForceSensor::kRightWrist)].saturated = true;
  f.imu.valid = false;
  estim::RobotSensors<double> s;
  const InputFaults faults = to_robot_sensors(f, s);
  EXPECT_EQ(faults.joints, 1);
  EXPECT_EQ(faults.ft, 1);
  EXPECT_EQ(faults.imu, 1);
  EXPECT_TRUE(std::isnan(s.encoders(3)));
  EXPECT_FALSE(std::isnan(s.encoders(4)));
  EXPECT_TRUE(std::isnan(s.wrist[0].force.x()));   // grasp point 1 = right wrist
  EXPECT_FALSE(std::isnan(s.wrist[1].force.x()));
  EXPECT_TRUE(std::isnan(s.imu.gyro.y()));
  // A frame with fewer joints than the model: the missing ones are faults too.
  f = valid_frame();
  f.n_joints = model::kNjoints - 2;
  EXPECT_EQ(to_robot_sensors(f, s).joints, 2);
}

// A joint is lost after kLostAfterTicks invalid frames in a row (not one frame earlier), at once
// when its driver reports an alarm, and recovers with its first valid alarm-free sample.
TEST(AppJointHealth, LostAfterItsTimeOrAtOnceOnAnAlarm) {
  hal::SensorFrame f = valid_frame();
  JointHealth h;
  h.update(f, model::kNjoints);
  EXPECT_TRUE(h.ok());
  f.joints[5].valid = false;
  for (int k = 1; k < JointHealth::kLostAfterTicks; ++k) {
    h.update(f, model::kNjoints);
    ASSERT_TRUE(h.ok()) << "lost after " << k << " invalid frames";
  }
  h.update(f, model::kNjoints);
  EXPECT_FALSE(h.ok());
  EXPECT_EQ(h.lost(), 1);
  // An intermittent joint (valid every other frame, like a ringing servo) is never lost.
  JointHealth g;
  for (int k = 0; k < 4 * JointHealth::kLostAfterTicks; ++k) {
    f.joints[5].valid = (k % 2) == 0;
    g.update(f, model::kNjoints);
    ASSERT_TRUE(g.ok()) << k;
  }
  f.joints[5].valid = true;
  h.update(f, model::kNjoints);
  EXPECT_TRUE(h.ok());
  f.joints[9].alarms = hal::alarm::kOverCurrent;
  h.update(f, model::kNjoints);
  EXPECT_FALSE(h.ok());
  EXPECT_EQ(h.alarmed(), 1);
  EXPECT_EQ(h.lost(), 0);
  f.joints[9].alarms = 0;
  f.joints[9].servo = hal::ServoState::kFault;  // a latched fault without alarm bits
  h.update(f, model::kNjoints);
  EXPECT_EQ(h.alarmed(), 1);
  // Joints beyond n are not looked at.
  JointHealth e;
  f.joints[9].servo = hal::ServoState::kOn;
  f.joints[model::kNjoints - 1].alarms = hal::alarm::kDriverFault;
  e.update(f, model::kNjoints - 1);
  EXPECT_TRUE(e.ok());
}

// The guarded move's force filter (core::Median3, fw/wbc/whole_body_tick.cpp): a one-frame spike
// of either sign vanishes, a step passes one frame late, a non-finite sample passes through and
// restarts it.
TEST(AppMedian3, RemovesOneFrameSpikesAndDelaysStepsByOneFrame) {
  core::Median3<double> m;
  const double base = 30.0;
  EXPECT_EQ(m.update(base), base);  // start: the sample itself
  m.update(base);
  for (double spike : {500.0, -500.0}) {
    EXPECT_EQ(m.update(base + spike), base);  // the spike frame
    EXPECT_EQ(m.update(base), base);          // and after it
    m.update(base);
  }
  const double step = base - 25.0;
  EXPECT_EQ(m.update(step), base);  // one frame late
  EXPECT_EQ(m.update(step), step);
  EXPECT_TRUE(std::isnan(m.update(std::nan(""))));
  EXPECT_EQ(m.update(base), base);  // restarted: no pre-gap value mixes in
  core::Median3<float> f;  // the float instance of the firmware
  f.update(1.0f);
  f.update(1.0f);
  EXPECT_EQ(f.update(900.0f), 1.0f);
}

TEST(AppMode, RequestsAreValidated) {
  const ModeLimits lim;
  EXPECT_EQ(lim.check(ModeCommand{}), Status::kOk);
  ModeCommand lead{Behaviour::kLead, false, 0.1, 0.0, 0.1};
  EXPECT_EQ(lim.check(lead), Status::kOk);
  lead.vx = NAN;
  EXPECT_EQ(lim.check(lead), Status::kInvalidInput);
  lead.vx = 0.31;
  EXPECT_EQ(lim.check(lead), Status::kOutOfRange);
  lead.vx = 0.1;
  lead.yaw_rate = -0.5;
  EXPECT_EQ(lim.check(lead), Status::kOutOfRange);
  // Only the leader tracks a velocity; an unknown behaviour is refused.
  EXPECT_EQ(lim.check(ModeCommand{Behaviour::kFollow, true, 0.1, 0, 0}), Status::kInvalidInput);
  EXPECT_EQ(lim.check(ModeCommand{static_cast<Behaviour>(7), false, 0, 0, 0}), Status::kInvalidInput);
}

TEST(AppServoGains, EveryModelJointHasItsGroupsGains) {
  const model::RobotTables& t = model::robot::kTables;
  for (int j = 0; j < model::kNjoints; ++j) {
    const ServoGain g = servo_gain(t, j);
    EXPECT_TRUE(contains(t.bodies[j + 1].joint, g.pattern)) << t.bodies[j + 1].joint;
    EXPECT_GT(g.kp, 0.0);
    EXPECT_GT(g.kd, 0.0);
  }
  EXPECT_EQ(servo_gain(t, model::find_joint(t, "R_KNEE")).kp, 3000.0);
  EXPECT_EQ(servo_gain(t, model::find_joint(t, "L_WRIST_Y")).kp, 100.0);
  EXPECT_TRUE(contains("R_ANKLE_P", "ANKLE"));
  EXPECT_FALSE(contains("R_KNEE", "ANKLE"));
}

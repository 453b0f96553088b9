// hrp4::IobBoard against a fake iob library (fake_iob.cpp): the joint / sensor maps, the SS_*
// alarm bits with iob.h's values, velocities by finite difference, bad data (NaN, out of range,
// a sensor that stops updating, a stopped iob), command checks and what reaches the iob.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "boards/hrp4/hrp4_iob.hpp"
#include "fake_iob.hpp"
#include "toolchain/alloc_guard/alloc_guard.hpp"

namespace cocarry::hrp4 {
namespace {

namespace fake = cocarry::testing::fake_iob;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

int table_index(const char* name) {
  for (int i = 0; i < kHrp4BusJoints; ++i) {
    if (std::strcmp(kHrp4Joints[i].name, name) == 0) return i;
  }
  return -1;
}
double mid(const bus::JointSpec& j) { return 0.5 * (j.lower + j.upper); }

struct IobBoardTest : ::testing::Test {
  hal::SensorFrame frame{};
  hal::CommandFrame cmd{};
  // Every joint in the middle of its range, each F/T and IMU channel with its own value.
  void SetUp() override {
    fake::reset(kHrp4BusJoints);
    fake::State& s = fake::state();
    for (int i = 0; i < kHrp4BusJoints; ++i) s.q[kHrp4IobJointIds[i]] = mid(kHrp4Joints[i]);
    for (int f = 0; f < 4; ++f) {
      for (int c = 0; c < 6; ++c) s.force[f][c] = 2.0 * f + 0.5 * c + 1.0;  // inside every rated range
    }
    cmd.n_joints = kHrp4ModelJoints;
    cmd.power_on = true;
    for (int i = 0; i < kHrp4BusJoints; ++i) {
      const bus::JointSpec& j = kHrp4Joints[i];
      if (j.model_index == bus::kHeldByBoard) continue;
      hal::JointCommand& c = cmd.joints[j.model_index];
      c.q_ref = mid(j) + 0.01;
      c.qdot_ref = 0.1;
      c.tau_ff = 1.5;
      c.kp = 1000.0 + i;
      c.kd = 10.0 + i;
      c.mode = hal::ControlMode::kPosition;
      c.servo_on = true;
    }
  }
  // Sensors get fresh noise each frame, as analog channels do.
  void next_frame(IobBoard& b) {
    fake::State& s = fake::state();
    for (auto& f : s.force) f[0] += 1e-3;
    s.gyro[0] += 1e-6;
    s.accel[0] += 1e-6;
    ASSERT_EQ(b.wait_next_frame(), Status::kOk);
  }
};

TEST(IobAlarms, EverySsBitMapsToItsHalAlarm) {
  // iob.h's values, written out (not taken from iob.hpp): SS_OVER_VOLTAGE 0x001 ... SS_EMERGENCY 0x8000.
  EXPECT_EQ(hal_alarms_from_iob(0x001), hal::alarm::kOverVoltage);
  EXPECT_EQ(hal_alarms_from_iob(0x002), hal::alarm::kOverCurrent);     // SS_OVER_LOAD
  EXPECT_EQ(hal_alarms_from_iob(0x004), hal::alarm::kDriverFault);     // SS_OVER_VELOCITY
  EXPECT_EQ(hal_alarms_from_iob(0x008), hal::alarm::kOverCurrent);
  EXPECT_EQ(hal_alarms_from_iob(0x010), hal::alarm::kOverTemperature);  // SS_OVER_HEAT
  for (int ss : {0x020, 0x040, 0x080, 0x100, 0x800}) {                // limits, SS_OTHER
    EXPECT_EQ(hal_alarms_from_iob(ss), hal::alarm::kDriverFault) << ss;
  }
  EXPECT_EQ(hal_alarms_from_iob(0x200), hal::alarm::kFollowingError);  // SS_POSITION_ERROR
  EXPECT_EQ(hal_alarms_from_iob(0x400), hal::alarm::kEncoderError);
  EXPECT_EQ(hal_alarms_from_iob(0x8000), hal::alarm::kEmergencyStop);
  EXPECT_EQ(hal_alarms_from_iob(0x1000 | 0x2000 | 0x4000), 0u);         // SS_RESERVED1-3
  EXPECT_EQ(hal_alarms_from_iob(0x8001), hal::alarm::kEmergencyStop | hal::alarm::kOverVoltage);
  EXPECT_EQ(iob::ss::kEmergency, 0x8000);
  EXPECT_EQ(iob::ss::kEncoderError, 0x400);
  EXPECT_EQ(iob::ss::kReserved1, 0x1000);
}

TEST(IobSpecCheck, RejectsDuplicateAndOutOfRangeIds) {
  std::int16_t ids[kHrp4BusJoints];
  std::memcpy(ids, kHrp4IobJointIds, sizeof(ids));
  IobSpec s = kHrp4Iob;
  s.joint_id = ids;
  EXPECT_TRUE(check_iob_spec(s));
  ids[1] = ids[0];
  EXPECT_FALSE(check_iob_spec(s));
  ids[1] = kHrp4BusJoints;  // one past the last id
  EXPECT_FALSE(check_iob_spec(s));
  s = kHrp4Iob;
  s.ft_id[2] = s.ft_id[0];
  EXPECT_FALSE(check_iob_spec(s));
  s = kHrp4Iob;
  s.table = nullptr;
  EXPECT_FALSE(check_iob_spec(s));
  IobBoard bad(s);
  EXPECT_FALSE(bad.spec_ok());
  hal::SensorFrame f{};
  EXPECT_EQ(bad.open(), Status::kInvalidInput);
  EXPECT_EQ(bad.read(f), Status::kInvalidInput);
  EXPECT_EQ(fake::state().opens, 0);
}

TEST_F(IobBoardTest, OpenChecksTheCountsAndReadWaitsForIt) {
  Hrp4Board b;
  EXPECT_EQ(b.read(frame), Status::kNotReady);
  EXPECT_EQ(b.wait_next_frame(), Status::kNotReady);
  EXPECT_EQ(b.write(cmd), Status::kNotReady);  // valid, but no iob to send it to
  fake::state().open_ok = false;
  EXPECT_EQ(b.open(), Status::kNotReady);
  fake::state().open_ok = true;
  fake::state().joints = kHrp4BusJoints + 1;
  EXPECT_EQ(b.open(), Status::kCapacityExceeded);
  fake::state().joints = kHrp4BusJoints;
  fake::state().force_sensors = 3;
  EXPECT_EQ(b.open(), Status::kCapacityExceeded);
  fake::state().force_sensors = 4;
  fake::state().gyros = 0;
  EXPECT_EQ(b.open(), Status::kCapacityExceeded);
  fake::state().gyros = 1;
  EXPECT_EQ(b.open(), Status::kOk);
  EXPECT_EQ(b.read(frame), Status::kNotReady);  // opened, no frame yet
  next_frame(b);
  EXPECT_EQ(b.read(frame), Status::kOk);
  EXPECT_TRUE(frame.all_valid);
  EXPECT_TRUE(frame.held_joints_ok);
  EXPECT_EQ(frame.n_joints, kHrp4ModelJoints);
}

TEST_F(IobBoardTest, JointsArriveInModelOrderFromTheirIobIds) {
  // A permuted id table (reversed) so that model index, table index and iob id all differ.
  std::int16_t ids[kHrp4BusJoints];
  for (int i = 0; i < kHrp4BusJoints; ++i) ids[i] = static_cast<std::int16_t>(kHrp4BusJoints - 1 - i);
  IobSpec spec = kHrp4Iob;
  spec.joint_id = ids;
  fake::State& s = fake::state();
  for (int i = 0; i < kHrp4BusJoints; ++i) {
    s.q[ids[i]] = kHrp4Joints[i].lower + 0.001 * (i + 1);
    s.dq[ids[i]] = 0.01 * (i + 1);
    s.tau[ids[i]] = -0.5 * (i + 1);
    s.temperature[ids[i]] = static_cast<unsigned char>(30 + i);
  }
  IobBoard b(spec);
  ASSERT_EQ(b.open(), Status::kOk);
  next_frame(b);
  ASSERT_EQ(b.read(frame), Status::kOk);
  for (int i = 0; i < kHrp4BusJoints; ++i) {
    const bus::JointSpec& j = kHrp4Joints[i];
    if (j.model_index == bus::kHeldByBoard) continue;
    const hal::JointSample& js = frame.joints[j.model_index];
    EXPECT_DOUBLE_EQ(js.q, j.lower + 0.001 * (i + 1)) << j.name;
    EXPECT_DOUBLE_EQ(js.qdot, 0.01 * (i + 1)) << j.name;
    EXPECT_DOUBLE_EQ(js.tau, -0.5 * (i + 1)) << j.name;
    EXPECT_TRUE(js.tau_valid);
    EXPECT_DOUBLE_EQ(js.temperature, 30.0 + i) << j.name;
    EXPECT_EQ(js.servo, hal::ServoState::kOn);
    EXPECT_EQ(js.power, hal::PowerState::kOn);
    EXPECT_TRUE(js.valid);
  }
  // The stamp is the iob frame number times the 5 ms period.
  EXPECT_EQ(hal::count_ns(frame.cycle.stamp), 5'000'000);
}

TEST_F(IobBoardTest, SensorsGoToTheirSlots) {
  Hrp4Board b;
  ASSERT_EQ(b.open(), Status::kOk);
  next_frame(b);
  ASSERT_EQ(b.read(frame), Status::kOk);
  // kHrp4Iob: R ankle 0, L ankle 1, R wrist 2, L wrist 3 (iob ids).
  const fake::State& s = fake::state();
  const int slot_of_id[4] = {hal::sensor_index(hal::ForceSensor::kRightAnkle), hal::sensor_index(hal::ForceSensor::kLeftAnkle),
                             hal::sensor_index(hal::ForceSensor::kRightWrist), hal::sensor_index(hal::ForceSensor::kLeftWrist)};
  for (int id = 0; id < 4; ++id) {
    for (int c = 0; c < 6; ++c) EXPECT_DOUBLE_EQ(frame.ft[slot_of_id[id]].wrench[c], s.force[id][c]);
    EXPECT_TRUE(frame.ft[slot_of_id[id]].valid);
    EXPECT_FALSE(frame.ft[slot_of_id[id]].saturated);
  }
  for (int c = 0; c < 3; ++c) {
    EXPECT_DOUBLE_EQ(frame.imu.gyro[c], s.gyro[c]);
    EXPECT_DOUBLE_EQ(frame.imu.accel[c], s.accel[c]);
  }
  EXPECT_TRUE(frame.imu.valid);
}

TEST_F(IobBoardTest, WithoutMeasuredVelocitiesTheBoardDifferentiates) {
  fake::State& s = fake::state();
  s.velocities_supported = false;
  Hrp4Board b;
  ASSERT_EQ(b.open(), Status::kOk);
  const int knee = table_index("R_KNEE_P");
  const int id = kHrp4IobJointIds[knee];
  const int m = kHrp4Joints[knee].model_index;
  next_frame(b);
  EXPECT_EQ(b.read(frame), Status::kStale);  // no velocity yet: not valid
  EXPECT_FALSE(frame.joints[m].valid);
  EXPECT_FALSE(b.measured_velocities());
  // 0.5 rad/s for one frame, then a frame is missed (two periods) at -0.25 rad/s.
  s.q[id] += 0.5 * 0.005;
  next_frame(b);
  ASSERT_EQ(b.read(frame), Status::kOk);
  EXPECT_NEAR(frame.joints[m].qdot, 0.5, 1e-9);
  s.frame += 1;
  s.q[id] -= 0.25 * 0.010;
  next_frame(b);
  ASSERT_EQ(b.read(frame), Status::kOk);
  EXPECT_NEAR(frame.joints[m].qdot, -0.25, 1e-9);
  EXPECT_EQ(b.missed_frames(), 1u);
}

TEST_F(IobBoardTest, NanAndOutOfRangeAnglesAreInvalidAndKeepTheLastGoodValue) {
  Hrp4Board b;
  ASSERT_EQ(b.open(), Status::kOk);
  next_frame(b);
  ASSERT_EQ(b.read(frame), Status::kOk);
  const int elbow = table_index("R_ELBOW_P"), hip = table_index("L_HIP_P");
  const int me = kHrp4Joints[elbow].model_index, mh = kHrp4Joints[hip].model_index;
  const double good = frame.joints[me].q;
  fake::State& s = fake::state();
  s.q[kHrp4IobJointIds[elbow]] = kNaN;
  s.q[kHrp4IobJointIds[hip]] = kHrp4Joints[hip].upper + kHrp4Board.range_margin + 0.01;
  next_frame(b);
  EXPECT_EQ(b.read(frame), Status::kStale);
  EXPECT_FALSE(frame.joints[me].valid);
  EXPECT_FALSE(frame.joints[mh].valid);
  EXPECT_DOUBLE_EQ(frame.joints[me].q, good);
  EXPECT_EQ(frame.health.range_errors, 2u);
  EXPECT_TRUE(frame.joints[kHrp4Joints[table_index("R_KNEE_P")].model_index].valid);
  // Inside the margin beyond the limit is a plausible reading.
  s.q[kHrp4IobJointIds[elbow]] = mid(kHrp4Joints[elbow]);
  s.q[kHrp4IobJointIds[hip]] = kHrp4Joints[hip].upper + 0.5 * kHrp4Board.range_margin;
  next_frame(b);
  EXPECT_EQ(b.read(frame), Status::kOk);
  // A NaN velocity or torque is as bad as a NaN angle.
  s.dq[kHrp4IobJointIds[elbow]] = kNaN;
  next_frame(b);
  EXPECT_EQ(b.read(frame), Status::kStale);
  EXPECT_FALSE(frame.joints[me].valid);
}

TEST_F(IobBoardTest, ServoAlarmBitsMakeAFault) {
  Hrp4Board b;
  ASSERT_EQ(b.open(), Status::kOk);
  const int knee = table_index("L_KNEE_P");
  const int id = kHrp4IobJointIds[knee], m = kHrp4Joints[knee].model_index;
  fake::State& s = fake::state();
  s.alarm[id] = 0x8000 | 0x010;  // SS_EMERGENCY | SS_OVER_HEAT
  s.servo[id] = 0;               // the driver switched itself off
  next_frame(b);
  EXPECT_EQ(b.read(frame), Status::kFault);
  EXPECT_EQ(frame.joints[m].alarms, hal::alarm::kEmergencyStop | hal::alarm::kOverTemperature);
  EXPECT_EQ(frame.joints[m].servo, hal::ServoState::kFault);
  EXPECT_TRUE(frame.joints[m].valid);  // the reading itself is good
  // A reserved bit alone is no alarm; power off is reported.
  s.alarm[id] = 0x1000;
  s.servo[id] = 1;
  s.power[id] = 0;
  next_frame(b);
  EXPECT_EQ(b.read(frame), Status::kOk);
  EXPECT_EQ(frame.joints[m].alarms, 0u);
  EXPECT_EQ(frame.joints[m].power, hal::PowerState::kOff);
  // An alarm on a held hand joint clears held_joints_ok, not read()'s status.
  s.alarm[kHrp4IobJointIds[table_index("R_HAND_J0")]] = 0x008;
  next_frame(b);
  EXPECT_EQ(b.read(frame), Status::kOk);
  EXPECT_FALSE(frame.held_joints_ok);
}

TEST_F(IobBoardTest, ASensorThatStopsUpdatingGoesStaleAndComesBack) {
  Hrp4Board b;
  ASSERT_EQ(b.open(), Status::kOk);
  const int lw = hal::sensor_index(hal::ForceSensor::kLeftWrist);  // iob id 3
  fake::State& s = fake::state();
  next_frame(b);
  ASSERT_EQ(b.read(frame), Status::kOk);
  // From now on, the left wrist sensor repeats one value: fresh, fresh... then frozen at the 4th repeat.
  int valid_frames = 0;
  for (int k = 0; k < 6; ++k) {
    const double keep[6] = {s.force[3][0], s.force[3][1], s.force[3][2], s.force[3][3], s.force[3][4], s.force[3][5]};
    next_frame(b);
    std::memcpy(s.force[3], keep, sizeof(keep));
    const Status st = b.read(frame);
    if (frame.ft[lw].valid) ++valid_frames;
    EXPECT_EQ(st, frame.ft[lw].valid ? Status::kOk : Status::kStale);
  }
  EXPECT_EQ(valid_frames, 3);  // repeats 1-3 pass, the 4th (20 ms unchanged) is frozen
  EXPECT_EQ(frame.health.stale_events, 1u);
  next_frame(b);  // it moves again
  EXPECT_EQ(b.read(frame), Status::kOk);
  EXPECT_TRUE(frame.ft[lw].valid);
  // The IMU too.
  for (int k = 0; k < 5; ++k) {
    const double g[3] = {s.gyro[0], s.gyro[1], s.gyro[2]};
    next_frame(b);
    std::memcpy(s.gyro, g, sizeof(g));
    (void)b.read(frame);
  }
  EXPECT_FALSE(frame.imu.valid);
  EXPECT_EQ(frame.health.stale_events, 2u);
}

TEST_F(IobBoardTest, BadSensorValuesAreInvalidAndSaturationIsFlagged) {
  Hrp4Board b;
  ASSERT_EQ(b.open(), Status::kOk);
  fake::State& s = fake::state();
  const int ra = hal::sensor_index(hal::ForceSensor::kRightAnkle);  // iob id 0
  const int rw = hal::sensor_index(hal::ForceSensor::kRightWrist);  // iob id 2
  s.force[0][2] = kNaN;
  s.force[2][2] = 1.2 * kHrp4ForceSensors[rw].force_range;  // above rated, below 1.5x: saturated, valid
  next_frame(b);
  EXPECT_EQ(b.read(frame), Status::kStale);
  EXPECT_FALSE(frame.ft[ra].valid);
  EXPECT_TRUE(frame.ft[rw].valid);
  EXPECT_TRUE(frame.ft[rw].saturated);
  s.force[0][2] = 100.0;
  s.force[2][2] = 1.6 * kHrp4ForceSensors[rw].force_range;  // implausible
  s.accel[2] = kNaN;
  next_frame(b);
  EXPECT_EQ(b.read(frame), Status::kStale);
  EXPECT_TRUE(frame.ft[ra].valid);
  EXPECT_FALSE(frame.ft[rw].valid);
  EXPECT_FALSE(frame.imu.valid);
  s.accel[2] = 9.81;
  s.gyro[1] = 2.0 * kHrp4Board.imu.gyro_range;
  next_frame(b);
  (void)b.read(frame);
  EXPECT_FALSE(frame.imu.valid);
}

TEST_F(IobBoardTest, AStoppedIobMakesEverySampleStaleAndLostSignalsAreMissedFrames) {
  Hrp4Board b;
  ASSERT_EQ(b.open(), Status::kOk);
  next_frame(b);
  ASSERT_EQ(b.read(frame), Status::kOk);
  fake::State& s = fake::state();
  s.auto_advance = false;  // the iob's frame counter stops
  ASSERT_EQ(b.wait_next_frame(), Status::kOk);
  EXPECT_EQ(b.read(frame), Status::kStale);
  EXPECT_FALSE(frame.joints[0].valid);
  EXPECT_FALSE(frame.imu.valid);
  EXPECT_EQ(frame.health.stale_events, 1u);
  s.signal_ok = false;
  EXPECT_EQ(b.wait_next_frame(), Status::kTimeout);
  EXPECT_EQ(b.missed_frames(), 1u);
  s.signal_ok = true;
  s.auto_advance = true;
  s.frame += 3;  // three frames went by
  next_frame(b);
  EXPECT_EQ(b.missed_frames(), 4u);
  EXPECT_EQ(b.read(frame), Status::kOk);
}

TEST_F(IobBoardTest, CommandsReachTheIobByIdAndSettingsOnlyOnChange) {
  Hrp4Board b;
  ASSERT_EQ(b.open(), Status::kOk);
  ASSERT_EQ(b.write(cmd), Status::kOk);
  const fake::State& s = fake::state();
  for (int i = 0; i < kHrp4BusJoints; ++i) {
    const bus::JointSpec& j = kHrp4Joints[i];
    const int id = kHrp4IobJointIds[i];
    if (j.model_index == bus::kHeldByBoard) {
      EXPECT_DOUBLE_EQ(s.cmd_q[id], j.hold_position) << j.name;
      EXPECT_DOUBLE_EQ(s.pgain[id], j.hold_kp);
      continue;
    }
    EXPECT_DOUBLE_EQ(s.cmd_q[id], mid(j) + 0.01) << j.name;
    EXPECT_DOUBLE_EQ(s.cmd_dq[id], 0.1);
    EXPECT_DOUBLE_EQ(s.pgain[id], 1000.0 + i);
    EXPECT_DOUBLE_EQ(s.dgain[id], 10.0 + i);
    EXPECT_EQ(s.mode[id], JCM_POSITION);  // HRP-4: position servos, no torque feed-forward
    EXPECT_EQ(s.servo_cmd[id], 1);
    EXPECT_EQ(s.power_cmd[id], 1);
  }
  EXPECT_EQ(s.torque_writes, 0);
  EXPECT_EQ(s.gain_writes, 2 * kHrp4BusJoints);
  EXPECT_EQ(s.servo_writes, kHrp4BusJoints);
  // The same frame again: angles are written every frame, the rest only when it changes.
  ASSERT_EQ(b.write(cmd), Status::kOk);
  EXPECT_EQ(s.angle_writes, 2);
  EXPECT_EQ(s.gain_writes, 2 * kHrp4BusJoints);
  EXPECT_EQ(s.servo_writes, kHrp4BusJoints);
  EXPECT_EQ(s.mode_writes, kHrp4BusJoints);
  cmd.joints[3].kp += 1.0;
  cmd.joints[3].servo_on = false;
  ASSERT_EQ(b.write(cmd), Status::kOk);
  EXPECT_EQ(s.gain_writes, 2 * kHrp4BusJoints + 1);
  EXPECT_EQ(s.servo_writes, kHrp4BusJoints + 1);
  // The command angle shows up as q_cmd in the next read.
  next_frame(b);
  (void)b.read(frame);
  EXPECT_DOUBLE_EQ(frame.joints[5].q_cmd, cmd.joints[5].q_ref);
  EXPECT_EQ(b.health().frames_sent, 3u);
}

TEST_F(IobBoardTest, BadCommandsAreRefusedAsAWholeAndNothingIsWritten) {
  Hrp4Board b;
  ASSERT_EQ(b.open(), Status::kOk);
  ASSERT_EQ(b.write(cmd), Status::kOk);
  const fake::State& s = fake::state();
  const double before = s.cmd_q[0];
  hal::CommandFrame bad = cmd;
  bad.joints[7].q_ref = kNaN;
  EXPECT_EQ(b.write(bad), Status::kInvalidInput);
  bad = cmd;
  bad.joints[3].q_ref = kHrp4Joints[table_index("R_KNEE_P")].upper + 1e-6;  // model joint 3: R_KNEE_P
  EXPECT_EQ(b.write(bad), Status::kOutOfRange);
  bad = cmd;
  bad.joints[0].qdot_ref = kHrp4Joints[table_index("R_HIP_Y")].max_velocity * 1.01;
  EXPECT_EQ(b.write(bad), Status::kOutOfRange);
  bad = cmd;
  bad.joints[0].kp = -1.0;
  EXPECT_EQ(b.write(bad), Status::kOutOfRange);
  bad = cmd;
  bad.n_joints = 32;
  EXPECT_EQ(b.write(bad), Status::kCapacityExceeded);
  EXPECT_EQ(s.angle_writes, 1);
  EXPECT_EQ(s.cmd_q[0], before);
  EXPECT_EQ(b.health().rejected_commands, 5u);
  // The iob refusing the angles is a fault, counted.
  fake::state().command_angles_ok = false;
  EXPECT_EQ(b.write(cmd), Status::kFault);
  EXPECT_EQ(b.health().send_errors, 1u);
}

TEST_F(IobBoardTest, TorqueFeedForwardWhenTheSpecSendsIt) {
  IobSpec spec = kHrp4Iob;
  spec.torque_feedforward = true;
  IobBoard b(spec);
  ASSERT_EQ(b.open(), Status::kOk);
  ASSERT_EQ(b.write(cmd), Status::kOk);
  const fake::State& s = fake::state();
  const int knee = table_index("R_KNEE_P");
  EXPECT_EQ(s.mode[kHrp4IobJointIds[knee]], JCM_POSITION_TORQUE);
  EXPECT_DOUBLE_EQ(s.cmd_tau[kHrp4IobJointIds[knee]], 1.5);
  EXPECT_DOUBLE_EQ(s.cmd_tau[kHrp4IobJointIds[table_index("R_HAND_J0")]], 0.0);
  // Torque mode.
  cmd.joints[3].mode = hal::ControlMode::kTorque;
  ASSERT_EQ(b.write(cmd), Status::kOk);
  EXPECT_EQ(s.mode[kHrp4IobJointIds[knee]], JCM_TORQUE);
}

TEST_F(IobBoardTest, ReadAndWriteDoNotAllocate) {
  Hrp4Board b;
  ASSERT_EQ(b.open(), Status::kOk);
  cocarry::testing::NoAllocScope scope;
  for (int k = 0; k < 50; ++k) {
    (void)b.wait_next_frame();
    (void)b.read(frame);
    (void)b.write(cmd);
  }
  EXPECT_EQ(scope.allocations(), 0u);
}

}  // namespace
}  // namespace cocarry::hrp4

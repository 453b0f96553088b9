// The bus board end to end over a lockstep link with emulated HRP-4 drivers: conversions, held
// joints, and every kind of bus fault detected, counted and survived.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>

#include "board_rig.hpp"
#include "boards/bus/byte_order.hpp"
#include "boards/bus/convert.hpp"
#include "boards/bus/crc32c.hpp"
#include "boards/hal/board.hpp"
#include "boards/hrp4/hrp4_table.hpp"
#include "boards/sil/jvrc1_table.hpp"

namespace cocarry::bus {
namespace {
using namespace cocarry::hrp4;  // HRP-4's table as one more table of the bus

using testing::BoardRig;
using testing::mid_range_command;

constexpr double kCount = kTwoPi / (16384.0 * 100.0);  // coarsest HRP-4 angle quantum [rad]

struct Hrp4BoardTest : ::testing::Test {
  std::unique_ptr<BoardRig> rig = std::make_unique<BoardRig>(kHrp4Board);
  hal::SensorFrame s;
  hal::CommandFrame c = mid_range_command(kHrp4Board);

  /// Command, let the devices answer, read: the usual first cycles.
  void settle(int cycles = 2) {
    for (int k = 0; k < cycles; ++k) {
      ASSERT_EQ(rig->board.write(c), Status::kOk);
      rig->cycle(s);
    }
  }
  std::uint16_t bus_index(const char* name) const {
    for (std::uint16_t i = 0; i < kHrp4BusJoints; ++i) {
      if (std::strcmp(kHrp4Joints[i].name, name) == 0) return i;
    }
    ADD_FAILURE() << name;
    return 0;
  }
};

TEST_F(Hrp4BoardTest, NotReadyBeforeAnyDeviceAnswered) {
  rig->plant_silent = true;
  EXPECT_EQ(rig->cycle(s), Status::kNotReady);
  EXPECT_FALSE(s.all_valid);
  EXPECT_EQ(s.n_joints, 30);
  for (int i = 0; i < s.n_joints; ++i) EXPECT_FALSE(s.joints[i].valid);
}

TEST_F(Hrp4BoardTest, CommandsReachTheDriversInBusUnitsAndComeBack) {
  settle();
  EXPECT_EQ(rig->board.read(s), Status::kOk);
  EXPECT_TRUE(s.all_valid);
  for (std::uint16_t i = 0; i < kHrp4BusJoints; ++i) {
    const JointSpec& j = kHrp4Joints[i];
    const DeviceJointCommand& d = rig->cmd[i];
    ASSERT_TRUE(d.fresh) << j.name;
    if (j.model_index == kHeldByBoard) {
      // the board holds the hands at their hold angle with the hold gains
      EXPECT_NEAR(d.q_ref, j.hold_position, kCount) << j.name;
      EXPECT_NEAR(d.kp, j.hold_kp, kKpLsb / 2) << j.name;
      EXPECT_NEAR(d.kd, j.hold_kd, kKdLsb / 2) << j.name;
      EXPECT_TRUE(d.servo_on);
      continue;
    }
    const hal::JointCommand& jc = c.joints[j.model_index];
    EXPECT_NEAR(d.q_ref, jc.q_ref, kCount) << j.name;
    EXPECT_NEAR(d.qdot_ref, jc.qdot_ref, kCount) << j.name;
    EXPECT_NEAR(d.kp, jc.kp, kKpLsb / 2) << j.name;
    EXPECT_NEAR(d.kd, jc.kd, kKdLsb / 2) << j.name;
    EXPECT_NEAR(d.tau_ff, jc.tau_ff, kTorqueLsb / 2) << j.name;  // sign survives direction -1
    EXPECT_EQ(d.mode, hal::ControlMode::kPosition);
    EXPECT_TRUE(d.servo_on && d.power_on);
    // ideal servo: the sensed angle in model order equals the command
    const hal::JointSample& js = s.joints[j.model_index];
    EXPECT_TRUE(js.valid) << j.name;
    EXPECT_NEAR(js.q, jc.q_ref, 2 * kCount) << j.name;
    EXPECT_NEAR(js.q_cmd, jc.q_ref, 1e-15) << j.name;
    EXPECT_EQ(js.servo, hal::ServoState::kOn);
    EXPECT_EQ(js.power, hal::PowerState::kOn);
    EXPECT_EQ(js.mode, hal::ControlMode::kPosition);
    EXPECT_EQ(js.tau_valid, j.torque_constant > 0.0) << j.name;
  }
}

TEST_F(Hrp4BoardTest, JointOrderMapsModelToBus) {
  // A distinctive angle on one model joint shows up on exactly its bus driver.
  c.joints[3].q_ref = 1.2345;  // model 3 = R_KNEE_P
  settle();
  const std::uint16_t knee = bus_index("R_KNEE_P");
  EXPECT_NEAR(rig->cmd[knee].q_ref, 1.2345, kCount);
  for (std::uint16_t i = 0; i < kHrp4BusJoints; ++i) {
    if (i != knee) {
      EXPECT_GT(std::fabs(rig->cmd[i].q_ref - 1.2345), 1e-3) << kHrp4Joints[i].name;
    }
  }
  EXPECT_NEAR(s.joints[3].q, 1.2345, 2 * kCount);
}

TEST_F(Hrp4BoardTest, SensorsAndTorqueComeThroughWithTheirUnits) {
  const int rw = hal::sensor_index(hal::ForceSensor::kRightWrist), ra = hal::sensor_index(hal::ForceSensor::kRightAnkle);
  rig->ft[rw][0] = 12.5;     // R wrist fx [N]
  rig->ft[rw][5] = -0.75;    // R wrist nz [Nm]
  rig->ft[ra][2] = 380.0;    // R ankle fz
  const std::uint16_t hip = bus_index("L_HIP_P");
  rig->state[hip].tau = -20.0;  // [Nm], direction -1 joint
  settle();
  EXPECT_NEAR(s.ft[rw].wrench[0], 12.5, 1e-3);
  EXPECT_NEAR(s.ft[rw].wrench[5], -0.75, 5e-5);
  EXPECT_NEAR(s.ft[ra].wrench[2], 380.0, 1e-3);
  EXPECT_TRUE(s.ft[ra].valid);
  EXPECT_NEAR(s.imu.accel[2], 9.81, 1e-5);
  EXPECT_NEAR(s.imu.gyro[1], -0.02, 1e-6);
  // current quantum 1 mA x 0.0302 Nm/A x 160 = 4.832e-3 Nm
  EXPECT_NEAR(s.joints[8].tau, -20.0, 4.832e-3 / 2 + 1e-12);
  EXPECT_GT(s.joints[8].stamp, hal::Nanoseconds{});
}

TEST_F(Hrp4BoardTest, LostFramesAreCountedAndStaleDataFlagged) {
  settle();
  const std::uint8_t addr = kHrp4Joints[bus_index("R_ELBOW_P")].address;
  rig->tamper = [addr](std::vector<std::uint8_t>& f) { return !(f.size() > 2 && f[2] == addr); };
  ASSERT_EQ(rig->board.write(c), Status::kOk);
  EXPECT_EQ(rig->cycle(s), Status::kOk);  // one lost frame: 5 ms old, still fresh
  EXPECT_TRUE(s.joints[19].valid);
  ASSERT_EQ(rig->board.write(c), Status::kOk);
  EXPECT_EQ(rig->cycle(s), Status::kOk);  // 10 ms: still within the 12 ms timeout
  ASSERT_EQ(rig->board.write(c), Status::kOk);
  EXPECT_EQ(rig->cycle(s), Status::kStale);  // 15 ms: stale
  EXPECT_FALSE(s.joints[19].valid);
  EXPECT_FALSE(s.all_valid);
  EXPECT_EQ(s.health.stale_events, 1u);
  const std::uint16_t elbow = bus_index("R_ELBOW_P");
  EXPECT_EQ(rig->board.device_counters(elbow).stale_events, 1u);  // and it says which device
  EXPECT_EQ(rig->board.device_counters(static_cast<std::uint16_t>(elbow + 1)).stale_events, 0u);
  EXPECT_TRUE(s.joints[18].valid);  // neighbours unaffected
  rig->tamper = nullptr;
  ASSERT_EQ(rig->board.write(c), Status::kOk);
  EXPECT_EQ(rig->cycle(s), Status::kOk);  // resynced
  EXPECT_TRUE(s.joints[19].valid);
  EXPECT_EQ(s.health.stale_events, 1u);
}

TEST_F(Hrp4BoardTest, SequenceGapCountsTheMissingFrames) {
  settle();
  const std::uint8_t addr = kHrp4Joints[0].address;
  int drop = 1;
  rig->tamper = [&](std::vector<std::uint8_t>& f) { return !(f[2] == addr && f[1] == 0x02 && drop-- > 0); };
  const std::uint32_t lost0 = s.health.frames_lost;
  rig->board.write(c);
  rig->cycle(s);
  rig->board.write(c);
  rig->cycle(s);
  EXPECT_EQ(s.health.frames_lost - lost0, 1u);
}

TEST_F(Hrp4BoardTest, CorruptShortDuplicateAndUnknownFramesAreCountedAndDropped) {
  settle();
  const hal::JointSample before = s.joints[0];
  const std::uint8_t addr = kHrp4Joints[bus_index("R_HIP_Y")].address;
  rig->state[bus_index("R_HIP_Y")].q = 0.3;  // a new value that must NOT get through
  rig->tamper = [addr](std::vector<std::uint8_t>& f) {
    if (f[2] == addr) f[10] ^= 0x40;  // payload bit flip: CRC mismatch
    return true;
  };
  rig->ideal_servo = false;
  const hal::BusHealth h0 = s.health;
  rig->board.write(c);
  rig->cycle(s);
  EXPECT_EQ(s.health.crc_errors - h0.crc_errors, 1u);
  EXPECT_EQ(rig->board.device_counters(bus_index("R_HIP_Y")).rejected, 1u);
  EXPECT_NEAR(s.joints[0].q, before.q, 1e-15);  // previous value kept

  // direct ingestion of damaged frames
  std::uint8_t b[kMaxFrameSize + 4];
  JointStatusMsg m;
  m.address = addr;
  m.seq = 60000;
  encode(m, b, sizeof b);
  const hal::BusHealth h1 = rig->board.health();
  EXPECT_EQ(rig->board.ingest(b, 10), Status::kCorrupt);  // short
  EXPECT_EQ(rig->board.health().length_errors - h1.length_errors, 1u);
  EXPECT_EQ(rig->board.ingest(b, 2), Status::kCorrupt);
  EXPECT_EQ(rig->board.ingest(nullptr, 0), Status::kCorrupt);
  m.address = 0xEE;  // nobody on the bus
  encode(m, b, sizeof b);
  EXPECT_EQ(rig->board.ingest(b, kJointStatusSize), Status::kCorrupt);
  EXPECT_EQ(rig->board.health().header_errors - h1.header_errors, 1u);
  m.address = kHrp4ForceSensors[0].address;  // a joint status frame from an F/T sensor's address
  encode(m, b, sizeof b);
  EXPECT_EQ(rig->board.ingest(b, kJointStatusSize), Status::kCorrupt);
  JointCommandMsg cm;  // a command frame travelling the wrong way
  cm.address = addr;
  encode(cm, b, sizeof b);
  EXPECT_EQ(rig->board.ingest(b, kJointCommandSize), Status::kCorrupt);
  EXPECT_EQ(rig->board.health().header_errors - h1.header_errors, 3u);

  // duplicate: replay the very frame that was just accepted
  rig->tamper = nullptr;
  rig->board.write(c);
  rig->board.wait_next_frame();
  std::uint8_t last[kMaxFrameSize + 4];
  std::size_t n = 0;
  std::vector<std::vector<std::uint8_t>> all;
  while (rig->link.to_controller().size() > 0) {
    n = rig->link.to_controller().pop(last, sizeof last);
    all.emplace_back(last, last + n);
  }
  for (auto& f : all) rig->board.ingest(f.data(), f.size());
  const std::uint32_t dup0 = rig->board.health().duplicates;
  EXPECT_EQ(rig->board.ingest(all[0].data(), all[0].size()), Status::kCorrupt);
  EXPECT_EQ(rig->board.health().duplicates - dup0, 1u);
}

TEST_F(Hrp4BoardTest, ImplausibleValuesAreRangeErrors) {
  settle();
  const std::uint16_t k = bus_index("R_KNEE_P");
  rig->ideal_servo = false;
  rig->state[k].q = 2.4 + 0.2;  // beyond upper limit + 0.1 rad margin
  rig->board.write(c);
  const std::uint32_t r0 = s.health.range_errors;
  EXPECT_EQ(rig->cycle(s), Status::kStale);
  EXPECT_EQ(s.health.range_errors - r0, 1u);
  EXPECT_FALSE(s.joints[3].valid);
  rig->state[k].q = 2.45;  // beyond the limit but inside the margin: plausible (overshoot)
  rig->board.write(c);
  EXPECT_EQ(rig->cycle(s), Status::kOk);
  EXPECT_TRUE(s.joints[3].valid);
  EXPECT_NEAR(s.joints[3].q, 2.45, 2 * kCount);
  rig->state[k].temperature = 200.0;
  rig->board.write(c);
  rig->cycle(s);
  EXPECT_FALSE(s.joints[3].valid);
  rig->state[k].temperature = 40.0;
  const int lw = hal::sensor_index(hal::ForceSensor::kLeftWrist);
  ASSERT_EQ(kHrp4ForceSensors[lw].force_range, 580.0);  // HRP-4's wrist rating (boards/hal/targets/hrp4.hpp)
  rig->ft[lw][1] = 900.0;  // wrist sensor rated 580 N: 1.5x exceeded
  rig->board.write(c);
  rig->cycle(s);
  EXPECT_FALSE(s.ft[lw].valid);
  EXPECT_TRUE(s.joints[3].valid);
}

TEST_F(Hrp4BoardTest, AlarmsReportFault) {
  settle();
  rig->state[bus_index("L_ANKLE_P")].alarms = hal::alarm::kOverTemperature;
  rig->board.write(c);
  EXPECT_EQ(rig->cycle(s), Status::kFault);
  EXPECT_EQ(s.joints[10].alarms, hal::alarm::kOverTemperature);
  EXPECT_EQ(s.joints[10].servo, hal::ServoState::kFault);
  EXPECT_TRUE(s.joints[10].valid);  // the reading itself is fine
}

TEST_F(Hrp4BoardTest, HeldJointTroubleIsFlaggedApartFromTheModelJoints) {
  settle();
  EXPECT_TRUE(s.held_joints_ok);
  rig->state[bus_index("L_HAND_J1")].alarms = hal::alarm::kOverCurrent;
  rig->board.write(c);
  EXPECT_EQ(rig->cycle(s), Status::kOk);  // the model's joints are all fine
  EXPECT_TRUE(s.all_valid);
  EXPECT_FALSE(s.held_joints_ok);
}

TEST_F(Hrp4BoardTest, RejectedCommandKeepsTheLastGoodTargetsOnTheBus) {
  settle();
  const hal::CommandFrame good = c;
  c.joints[5].q_ref = NAN;
  const std::uint32_t sent0 = rig->board.health().frames_sent;
  EXPECT_EQ(rig->board.write(c), Status::kInvalidInput);
  EXPECT_EQ(rig->board.health().rejected_commands, 1u);
  EXPECT_EQ(rig->board.health().frames_sent - sent0, kHrp4BusJoints);  // re-sent, not silent
  rig->cycle(s);
  const std::uint16_t ankle = bus_index("R_ANKLE_R");
  EXPECT_TRUE(rig->cmd[ankle].fresh);
  EXPECT_NEAR(rig->cmd[ankle].q_ref, good.joints[5].q_ref, kCount);

  c = good;
  c.joints[3].q_ref = 2.5;  // knee above its 2.4 rad limit
  EXPECT_EQ(rig->board.write(c), Status::kOutOfRange);
  c = good;
  c.joints[3].kp = -1.0;
  EXPECT_EQ(rig->board.write(c), Status::kOutOfRange);
  c = good;
  c.n_joints = 32;  // a JVRC-1 frame sent to HRP-4
  EXPECT_EQ(rig->board.write(c), Status::kCapacityExceeded);
  EXPECT_EQ(rig->board.health().rejected_commands, 4u);
  rig->cycle(s);
  EXPECT_NEAR(rig->cmd[bus_index("R_KNEE_P")].q_ref, good.joints[3].q_ref, kCount);
}

TEST_F(Hrp4BoardTest, NothingIsSentBeforeTheFirstGoodCommand) {
  c.joints[0].q_ref = INFINITY;
  EXPECT_EQ(rig->board.write(c), Status::kInvalidInput);
  EXPECT_EQ(rig->link.to_plant().size(), 0u);
}

TEST_F(Hrp4BoardTest, CycleCountsFramesAndMissedFrames) {
  settle(3);
  EXPECT_EQ(s.cycle.frame_counter, 3u);
  EXPECT_EQ(s.cycle.missed_frames, 0u);
  EXPECT_EQ(s.cycle.stamp, hal::Nanoseconds{15'000'000});
  rig->link.advance(hal::Nanoseconds{12'000'000});  // the controller overran by two frames
  rig->board.write(c);
  rig->cycle(s);
  EXPECT_EQ(s.cycle.missed_frames, 2u);
  EXPECT_EQ(s.cycle.stamp, hal::Nanoseconds{30'000'000});
  EXPECT_EQ(rig->board.frame_counter(), 4u);
}

TEST_F(Hrp4BoardTest, ServoOffAndFreeModeAreReported) {
  for (int i = 0; i < c.n_joints; ++i) {
    c.joints[i].servo_on = false;
    c.joints[i].mode = hal::ControlMode::kFree;
  }
  c.power_on = false;
  settle();
  EXPECT_EQ(s.joints[0].servo, hal::ServoState::kOff);
  EXPECT_EQ(s.joints[0].power, hal::PowerState::kOff);
  EXPECT_EQ(s.joints[0].mode, hal::ControlMode::kFree);
  EXPECT_FALSE(rig->cmd[bus_index("R_HAND_J0")].servo_on);  // held joints follow power
}

TEST_F(Hrp4BoardTest, DriverWatchdogTripsWhenTheControllerStopsWriting) {
  rig->device.set_command_watchdog(3);  // > 3 silent frames (15 ms) trip the drivers
  settle();
  EXPECT_EQ(rig->board.read(s), Status::kOk);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(rig->cycle(s), Status::kOk);  // 3 silent frames: tolerated
  EXPECT_TRUE(rig->cmd[0].servo_on);
  EXPECT_EQ(rig->cycle(s), Status::kFault);  // the 4th trips every driver
  EXPECT_FALSE(rig->cmd[0].servo_on);
  EXPECT_EQ(s.joints[0].alarms, hal::alarm::kCommandTimeout);
  EXPECT_EQ(s.joints[0].servo, hal::ServoState::kFault);
  settle();  // commands again, but the alarm is latched
  EXPECT_EQ(rig->board.read(s), Status::kFault);
  EXPECT_FALSE(rig->cmd[0].servo_on);
  c.clear_alarms = true;
  settle();
  c.clear_alarms = false;
  settle();
  EXPECT_EQ(rig->board.read(s), Status::kOk);
  EXPECT_TRUE(rig->cmd[0].servo_on);
  EXPECT_EQ(s.joints[0].servo, hal::ServoState::kOn);
}

TEST(BusBoardSpec, ARunTimeTableThatFailsItsChecksIsRefusedNotIndexed) {
  JointSpec joints[2] = {kHrp4Joints[0], kHrp4Joints[1]};
  joints[1].address = joints[0].address;  // duplicate address
  const BoardSpec bad{joints, 2, 2, kHrp4ForceSensors, kHrp4Board.imu, hal::Nanoseconds{12'000'000}, 0.1};
  auto link = std::make_unique<sil::LockstepLink>();
  BusBoard board(bad, link->controller_end());
  DeviceSide device(bad, link->plant_end());
  EXPECT_FALSE(board.spec_ok());
  hal::SensorFrame s;
  hal::CommandFrame c;
  c.n_joints = 2;
  EXPECT_EQ(board.read(s), Status::kInvalidInput);
  EXPECT_EQ(board.write(c), Status::kInvalidInput);
  const std::uint8_t junk[4] = {0xA5, 0x02, 0x31, 0};
  EXPECT_EQ(board.ingest(junk, sizeof junk), Status::kInvalidInput);
  DeviceJointCommand out[2];
  std::uint32_t frames = 0;
  EXPECT_EQ(device.receive_commands(out, 2, frames), Status::kInvalidInput);
  EXPECT_EQ(link->to_plant().size(), 0u);
}

/// Firmware-style code written once against the Board concept (no knowledge of the board type).
template <class Board>
double hold_and_read_knee(Board& board, hal::CommandFrame& cmd, hal::SensorFrame& sensed, int knee) {
  static_assert(hal::is_board_v<Board>, "a Board");
  for (int k = 0; k < 3; ++k) {
    board.write(cmd);
    board.wait_next_frame();
    board.read(sensed);
  }
  return sensed.joints[knee].q;
}

TEST(BoardConcept, TheSameFirmwareCodeRunsOnTwoTables) {
  static_assert(hal::is_board_v<BusBoard>, "the bus board satisfies the concept");
  auto hrp4 = std::make_unique<BoardRig>(kHrp4Board);
  auto jvrc = std::make_unique<BoardRig>(sil::kJvrc1Board);
  auto s = std::make_unique<hal::SensorFrame>();
  hal::CommandFrame c4 = mid_range_command(kHrp4Board);
  hal::CommandFrame cj = mid_range_command(sil::kJvrc1Board);
  c4.joints[3].q_ref = 1.0;  // HRP-4 model 3 = R_KNEE_P
  cj.joints[3].q_ref = 1.0;  // JVRC-1 model 3 = R_KNEE
  EXPECT_NEAR(hold_and_read_knee(hrp4->board, c4, *s, 3), 1.0, 1e-5);
  EXPECT_EQ(s->n_joints, 30);
  EXPECT_NEAR(hold_and_read_knee(jvrc->board, cj, *s, 3), 1.0, 1e-5);
  EXPECT_EQ(s->n_joints, 32);
}

}  // namespace
}  // namespace cocarry::bus

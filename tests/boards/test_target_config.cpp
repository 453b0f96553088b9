// The per-target configuration against the model and the components that read it: joint map and
// sensor map of the JVRC-1 SIL target checked at run time against the generated JVRC-1 model
// (independently of the constexpr checks the headers static_assert), the checks themselves shown
// to reject wrong tables, and every period of the firmware shown to be the one control period.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "boards/hal/firmware_target.hpp"
#include "boards/hal/time.hpp"
#include "boards/hrp4/hrp4_table.hpp"
#include "boards/sil/target_config.hpp"
#include "fw/estim/attitude_filter.hpp"
#include "fw/estim/robot_state_estimator.hpp"
#include "fw/estim/external_wrench.hpp"
#include "fw/estim/zmp_estimator.hpp"
#include "fw/model/robot.hpp"
#include "fw/wbc/settings.hpp"
#include "fw/wbc/stabilizer.hpp"
#include "fw/wbc/whole_body_tick.hpp"
#include "fw/wpg/config.hpp"

namespace cocarry {
namespace {

const model::RobotTables& jvrc1() { return model::jvrc1::kTables; }

bool starts_with(const char* s, const char* prefix) { return std::strncmp(s, prefix, std::strlen(prefix)) == 0; }

TEST(TargetConfig, SilJointMapIsTheModelsJointOrder) {
  const hal::TargetConfig& t = sil::kTarget;
  ASSERT_EQ(t.model_joints, model::jvrc1::kNjoints);
  ASSERT_EQ(jvrc1().nbodies, t.model_joints + 1);
  int seen[hal::kMaxJoints] = {};
  int held = 0;
  for (const bus::JointSpec& j : sil::kJvrcJointTable) {
    if (j.model_index == bus::kHeldByBoard) {
      // Only the fingers are held (toolchain/robots/jvrc1.yaml locks exactly them).
      EXPECT_TRUE(std::strstr(j.name, "THUMB") || std::strstr(j.name, "INDEX") || std::strstr(j.name, "LITTLE")) << j.name;
      ++held;
      continue;
    }
    ASSERT_GE(j.model_index, 0);
    ASSERT_LT(j.model_index, t.model_joints);
    ++seen[j.model_index];
    const model::BodyRecord& body = jvrc1().bodies[j.model_index + 1];
    EXPECT_STREQ(j.name, body.joint) << "model index " << j.model_index;
    EXPECT_NEAR(j.lower, body.lower, 1e-9) << j.name;
    EXPECT_NEAR(j.upper, body.upper, 1e-9) << j.name;
  }
  EXPECT_EQ(held, t.bus_joints - t.model_joints);
  for (int i = 0; i < t.model_joints; ++i) EXPECT_EQ(seen[i], 1) << "model joint " << i;
}

TEST(TargetConfig, SensorSlotsAreTheModelsSensorsOnTheirSide) {
  const hal::TargetConfig& t = sil::kTarget;
  const struct {
    hal::ForceSensor slot;
    const char* model_frame;  // toolchain/robots/jvrc1.yaml
    const char* joint_prefix;
  } expected[] = {
      {hal::ForceSensor::kLeftAnkle, "LeftFootForceSensor", "L_ANKLE"},
      {hal::ForceSensor::kRightAnkle, "RightFootForceSensor", "R_ANKLE"},
      {hal::ForceSensor::kLeftWrist, "LeftWristForceSensor", "L_WRIST"},
      {hal::ForceSensor::kRightWrist, "RightWristForceSensor", "R_WRIST"},
  };
  for (const auto& e : expected) {
    const int k = hal::sensor_index(e.slot);
    EXPECT_STREQ(t.frame(e.slot), e.model_frame);
    const int f = model::find_frame(jvrc1(), t.frame(e.slot));
    ASSERT_GE(f, 0) << e.model_frame;
    EXPECT_EQ(jvrc1().frames[f].kind, model::FrameKind::kForceSensor);
    const char* joint = jvrc1().bodies[jvrc1().frames[f].body].joint;
    EXPECT_TRUE(starts_with(joint, e.joint_prefix)) << e.model_frame << " on " << joint;
    // The board's sensor in that slot is the one mounted after that joint (rsdf name "<joint>_S").
    EXPECT_EQ(std::string(sil::kJvrcForceSensors[k].name), std::string(joint) + "_S");
    EXPECT_EQ(sil::kJvrcForceSensors[k].slot, e.slot);
    EXPECT_EQ(sil::kJvrcForceSensors[k].force_range, t.range(e.slot).force);
    EXPECT_EQ(hrp4::kHrp4ForceSensors[k].slot, e.slot);
    EXPECT_EQ(hrp4::kHrp4ForceSensors[k].force_range, hrp4::kTarget.range(e.slot).force);
  }
  // The slots follow the side order: ankles [left, right], then wrists [left, right].
  EXPECT_EQ(hal::sensor_index(hal::ankle_sensor(hal::Side::kLeft)), 0);
  EXPECT_EQ(hal::sensor_index(hal::ankle_sensor(hal::Side::kRight)), 1);
  EXPECT_EQ(hal::sensor_index(hal::wrist_sensor(hal::Side::kLeft)), 2);
  EXPECT_EQ(hal::sensor_index(hal::wrist_sensor(hal::Side::kRight)), 3);
  EXPECT_EQ(hal::side_of(hal::ForceSensor::kRightWrist), hal::Side::kRight);
  EXPECT_FALSE(hal::is_ankle(hal::ForceSensor::kLeftWrist));
}

TEST(TargetConfig, RatedRangesAreTheTargetsOwn) {
  // HRP-4 (boards/hrp4/hrp4_table.hpp ratings) and the generous SIL sensors.
  EXPECT_EQ(hrp4::kTarget.range(hal::ForceSensor::kLeftWrist).force, 580.0);
  EXPECT_EQ(hrp4::kTarget.range(hal::ForceSensor::kRightAnkle).force, 1500.0);
  EXPECT_EQ(sil::kTarget.range(hal::ForceSensor::kRightWrist).force, 1000.0);
  EXPECT_EQ(sil::kTarget.range(hal::ForceSensor::kLeftAnkle).force, 3000.0);
  EXPECT_EQ(hrp4::kHrp4Board.imu.gyro_range, hrp4::kTarget.gyro_range);
  EXPECT_EQ(sil::kJvrc1Board.imu.accel_range, sil::kTarget.accel_range);
}

TEST(TargetConfig, FirmwareReadsItsTargetsSensorMapAndRanges) {
  // The firmware robot is JVRC-1, so the firmware target is the JVRC-1 SIL target.
  ASSERT_STREQ(model::robot::kTables.name, "jvrc1");
  EXPECT_EQ(&hal::kFirmwareTarget, &hal::targets::kJvrc1Sil);
  const hal::TargetConfig& t = hal::kFirmwareTarget;
  EXPECT_EQ(estim::ExternalWrenchSettings<double>{}.force_limit, t.range(hal::ForceSensor::kLeftWrist).force);
  EXPECT_EQ(estim::ExternalWrenchSettings<float>{}.torque_limit,
            static_cast<float>(t.range(hal::ForceSensor::kRightWrist).torque));
  EXPECT_EQ(estim::ZmpSettings<double>{}.force_limit, t.range(hal::ForceSensor::kRightAnkle).force);
  EXPECT_EQ(estim::ZmpSettings<double>{}.torque_limit, t.range(hal::ForceSensor::kLeftAnkle).torque);
  EXPECT_EQ(estim::AttitudeSettings<double>{}.gyro_limit, t.gyro_range);
  EXPECT_EQ(estim::AttitudeSettings<double>{}.accel_limit, t.accel_range);
  // The estimation stage's sensor frames are the target's, in the side order (wrists: grasp 1 = right).
  estim::RobotStateSettings<double> e;
  ASSERT_EQ(estim::robot_default_state_settings(e), Status::kOk);
  wbc::TickSettings<double> s;
  ASSERT_EQ(wbc::robot_default_tick_settings(s), Status::kOk);
  const model::RobotTables& m = model::robot::kTables;
  EXPECT_STREQ(m.frames[e.ankle_sensor_frame[wbc::kLeft]].name, "LeftFootForceSensor");
  EXPECT_STREQ(m.frames[e.ankle_sensor_frame[wbc::kRight]].name, "RightFootForceSensor");
  EXPECT_STREQ(m.frames[e.wrist_sensor_frame[0]].name, "RightWristForceSensor");
  EXPECT_STREQ(m.frames[e.wrist_sensor_frame[1]].name, "LeftWristForceSensor");
  // The feet are [left, right] too, in the estimator and the whole-body controller.
  EXPECT_EQ(e.foot_frame[wbc::kLeft], s.wbc.foot_frame[wbc::kLeft]);
  EXPECT_EQ(e.foot_frame[wbc::kRight], s.wbc.foot_frame[wbc::kRight]);
  EXPECT_STREQ(m.frames[s.wbc.foot_frame[wbc::kLeft]].name, "LeftFoot");
  EXPECT_STREQ(m.frames[s.wbc.foot_frame[wbc::kRight]].name, "RightFoot");
}

TEST(TargetConfig, ModelChecksRejectWrongTables) {
  EXPECT_TRUE(bus::joints_match_model(sil::kJvrc1Board, jvrc1(), 1e-9));
  // Another robot's table (HRP-4: 30 model joints) is not JVRC-1's.
  EXPECT_FALSE(bus::joints_match_model(hrp4::kHrp4Board, jvrc1(), 1e-9));
  // Two model indices swapped (R_HIP_P <-> R_HIP_R): still a bijection, but not the model's order.
  bus::JointSpec joints[sil::kJvrcBusJoints];
  for (int i = 0; i < sil::kJvrcBusJoints; ++i) joints[i] = sil::kJvrcJointTable[i];
  bus::BoardSpec b = sil::kJvrc1Board;
  b.joints = joints;
  std::swap(joints[0].model_index, joints[1].model_index);
  EXPECT_TRUE(bus::model_map_is_bijection(joints, sil::kJvrcBusJoints, sil::kJvrcModelJoints));
  EXPECT_FALSE(bus::joints_match_model(b, jvrc1(), 1e-9));
  std::swap(joints[0].model_index, joints[1].model_index);
  ASSERT_TRUE(bus::joints_match_model(b, jvrc1(), 1e-9));
  // A limit off by 1 mrad.
  joints[3].upper += 1e-3;
  EXPECT_FALSE(bus::joints_match_model(b, jvrc1(), 1e-9));

  // Sensor map with the feet swapped: the frames exist but are on the wrong side.
  hal::TargetConfig t = sil::kTarget;
  EXPECT_TRUE(bus::sensors_match_model(t, jvrc1()));
  std::swap(t.ft_frame[0], t.ft_frame[1]);
  EXPECT_FALSE(bus::sensors_match_model(t, jvrc1()));
  t = sil::kTarget;
  t.ft_frame[hal::sensor_index(hal::ForceSensor::kLeftWrist)] = "LeftHand";  // a hand frame, not a sensor
  EXPECT_FALSE(bus::sensors_match_model(t, jvrc1()));
  t.ft_frame[hal::sensor_index(hal::ForceSensor::kLeftWrist)] = "NoSuchFrame";
  EXPECT_FALSE(bus::sensors_match_model(t, jvrc1()));

  // Board vs target: the other target's table, and a target with a different wrist rating.
  EXPECT_TRUE(bus::board_matches_target(sil::kJvrc1Board, sil::kTarget));
  EXPECT_FALSE(bus::board_matches_target(hrp4::kHrp4Board, sil::kTarget));
  t = sil::kTarget;
  t.ft_range[hal::sensor_index(hal::ForceSensor::kRightWrist)].force = 290.0;
  EXPECT_FALSE(bus::board_matches_target(sil::kJvrc1Board, t));
  EXPECT_FALSE(hal::check_target(t));  // the two wrists of a target must have one rating
}

TEST(ControlPeriod, EveryPeriodIsTheOneControlPeriod) {
  // The spec, Sect. 5: 5 ms whole-body tick, 100 ms WPG sample (docs/core.md "Time").
  EXPECT_EQ(hal::kFramePeriod, core::kControlPeriod);
  EXPECT_EQ(hal::count_ns(hal::kFramePeriod), 5'000'000);
  EXPECT_EQ(wpg::kTickUs, 5000);
  EXPECT_EQ(wpg::kSamplePeriodUs, 100000);
  EXPECT_EQ(wpg::kTicksPerSample, 20);
  EXPECT_EQ(core::Nanoseconds::from_micros(wpg::kTickUs), core::kControlPeriod);
  EXPECT_EQ(core::TickCounter::kMinorPeriod, hal::kFramePeriod);
  EXPECT_EQ(wbc::WbcSettings<double>{}.dt, 0.005);
  EXPECT_EQ(wbc::WbcSettings<float>{}.dt, 0.005f);
  EXPECT_EQ(wbc::StabilizerSettings<double>{}.dt, 0.005);
  EXPECT_EQ(wbc::StabilizerSettings<float>{}.dt, 0.005f);
}

}  // namespace
}  // namespace cocarry

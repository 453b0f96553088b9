// Board tables and unit conversions, against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "boards/bus/convert.hpp"
#include "boards/hrp4/hrp4_table.hpp"
#include "boards/sil/jvrc1_table.hpp"

namespace cocarry::bus {
namespace {
using namespace cocarry::hrp4;  // HRP-4's table as one more table of the bus

const JointSpec& hrp4_joint(const char* name) {
  for (const JointSpec& j : kHrp4Joints) {
    if (std::strcmp(j.name, name) == 0) return j;
  }
  ADD_FAILURE() << "no joint " << name;
  return kHrp4Joints[0];
}

TEST(Hrp4Table, StructureIsHrp4s) {
  // legs 2x6, arms 2x7, hands 2x2, chest 2, neck 2 = 34; the model controls all but the hands.
  EXPECT_EQ(kHrp4Board.n_joints, 34);
  EXPECT_EQ(kHrp4Board.n_model_joints, 30);
  int held = 0, legs = 0, arms = 0;
  for (const JointSpec& j : kHrp4Joints) {
    const bool hand = std::strstr(j.name, "HAND") != nullptr;
    EXPECT_EQ(hand, j.model_index == kHeldByBoard) << j.name;
    held += hand ? 1 : 0;
    legs += (std::strstr(j.name, "HIP") || std::strstr(j.name, "KNEE") || std::strstr(j.name, "ANKLE")) ? 1 : 0;
    arms += (std::strstr(j.name, "SHOULDER") || std::strstr(j.name, "ELBOW") || std::strstr(j.name, "WRIST")) ? 1 : 0;
  }
  EXPECT_EQ(held, 4);
  EXPECT_EQ(legs, 12);
  EXPECT_EQ(arms, 14);
  EXPECT_EQ(hrp4_joint("R_HIP_Y").model_index, 0);
  EXPECT_EQ(hrp4_joint("L_ANKLE_R").model_index, 11);
  EXPECT_EQ(hrp4_joint("CHEST_P").model_index, 12);
  EXPECT_EQ(hrp4_joint("L_WRIST_R").model_index, 29);
}

TEST(Conversion, CountsToRadiansHandComputed) {
  // R_HIP_P: 16384 counts/motor rev x 160 = 2'621'440 counts per joint revolution, offset 0.
  const JointSpec& hip = hrp4_joint("R_HIP_P");
  EXPECT_NEAR(counts_to_rad(hip, 655'360), M_PI / 2.0, 1e-12);      // a quarter turn
  EXPECT_NEAR(counts_to_rad(hip, -2'621'440), -2.0 * M_PI, 1e-12);  // a full turn back
  EXPECT_NEAR(counts_to_rad_s(hip, 262'144), 2.0 * M_PI / 10.0, 1e-12);  // 1/10 rev per s
  // R_HIP_R: offset -300, direction +1: 0.1 rad = 41721.513 counts above the offset.
  const JointSpec& rr = hrp4_joint("R_HIP_R");
  std::int32_t c = 0;
  ASSERT_TRUE(rad_to_counts(rr, 0.1, c));
  EXPECT_EQ(c, 41422);  // -300 + 41721.51 rounded
  EXPECT_NEAR(counts_to_rad(rr, -300), 0.0, 1e-15);
  // L_HIP_R: offset +300, direction -1 (mirrored mounting).
  const JointSpec& lr = hrp4_joint("L_HIP_R");
  ASSERT_TRUE(rad_to_counts(lr, 0.1, c));
  EXPECT_EQ(c, -41422);  // 300 - 41721.51 rounded
  EXPECT_NEAR(counts_to_rad(lr, 300 - 41'721), 0.1 - 0.513 / 417'215.134, 1e-9);
  // quantisation: one count is 2 pi / 2'621'440 = 2.397e-6 rad
  EXPECT_NEAR(counts_to_rad(hip, 1), 2.39684e-6, 1e-10);
}

TEST(Conversion, JvrcSilTableHandComputed) {
  // L_KNEE on the SIL bus: 16384 x 100 counts per rev, direction -1, offset 1234.
  const int k = sil::jvrc_bus_index("L_KNEE");
  ASSERT_GE(k, 0);
  const JointSpec& j = sil::kJvrcJointTable[k];
  std::int32_t c = 0;
  ASSERT_TRUE(rad_to_counts(j, 0.5, c));
  EXPECT_EQ(c, -129'146);  // 1234 - 0.5 x 1'638'400 / 2 pi = 1234 - 130379.73
}

TEST(Conversion, TorqueFromCurrentHandComputed) {
  // R_HIP_P: kt 0.0302 Nm/A x 160 = 4.832 Nm/A at the joint.
  EXPECT_NEAR(current_to_torque(hrp4_joint("R_HIP_P"), 1.0), 4.832, 1e-12);
  EXPECT_NEAR(current_to_torque(hrp4_joint("L_HIP_P"), 1.0), -4.832, 1e-12);  // mirrored
  EXPECT_EQ(current_to_torque(hrp4_joint("NECK_Y"), 5.0), 0.0);  // no torque sensing
}

TEST(Conversion, UnrepresentableValuesRefusedWithoutUndefinedBehaviour) {
  const JointSpec& hip = hrp4_joint("R_HIP_P");
  std::int32_t c = 77;
  EXPECT_FALSE(rad_to_counts(hip, NAN, c));
  EXPECT_FALSE(rad_to_counts(hip, INFINITY, c));
  EXPECT_FALSE(rad_to_counts(hip, 1e6, c));   // 4e11 counts: does not fit int32
  EXPECT_FALSE(rad_s_to_counts(hip, -1e5, c));
  EXPECT_EQ(c, 77);
  std::int16_t s = 0;
  EXPECT_TRUE(to_i16(327.67, kTorqueLsb, s));
  EXPECT_EQ(s, 32767);
  EXPECT_FALSE(to_i16(327.68, kTorqueLsb, s));
  EXPECT_TRUE(to_i16(-327.68, kTorqueLsb, s));
  EXPECT_EQ(s, -32768);
  std::uint16_t u = 0;
  EXPECT_FALSE(to_u16(-0.1, kKpLsb, u));
  EXPECT_TRUE(to_u16(6553.5, kKpLsb, u));
  EXPECT_EQ(u, 65535);
}

// ---- table checks reject bad tables (the same constexpr functions the static_asserts use) ----

JointSpec good_joint(std::uint8_t addr, std::int16_t model) {
  return JointSpec{"J", addr, model, 16384, 100.0, 1, 0, -1.0, 1.0, 5.0, 0.0, 0.0, 0.0, 0.0};
}

TEST(TableChecks, BijectionDetectsDuplicatesGapsAndCounts) {
  JointSpec j[4] = {good_joint(1, 0), good_joint(2, 1), good_joint(3, kHeldByBoard), good_joint(4, 2)};
  EXPECT_TRUE(model_map_is_bijection(j, 4, 3));
  EXPECT_FALSE(model_map_is_bijection(j, 4, 4));  // model index 3 never used
  j[3].model_index = 1;                            // two bus joints drive model joint 1
  EXPECT_FALSE(model_map_is_bijection(j, 4, 3));
  j[3].model_index = 3;                            // outside the model
  EXPECT_FALSE(model_map_is_bijection(j, 4, 3));
  j[3].model_index = -2;
  EXPECT_FALSE(model_map_is_bijection(j, 4, 3));
}

TEST(TableChecks, BoardSpecRejectsInconsistentEntries) {
  JointSpec j[2] = {good_joint(1, 0), good_joint(2, 1)};
  const ForceSensorSpec* ft = kHrp4ForceSensors;
  BoardSpec b{j, 2, 2, ft, kHrp4Board.imu, hal::Nanoseconds{12'000'000}, 0.1};
  EXPECT_TRUE(check_board_spec(b));
  j[1].address = 1;  // duplicate address
  EXPECT_FALSE(check_board_spec(b));
  j[1].address = 0x61;  // collides with an F/T sensor
  EXPECT_FALSE(check_board_spec(b));
  j[1].address = 2;
  j[1].direction = 0;
  EXPECT_FALSE(check_board_spec(b));
  j[1].direction = -1;
  j[1].lower = 2.0;  // lower > upper
  EXPECT_FALSE(check_board_spec(b));
  j[1].lower = -1.0;
  j[1].gear_ratio = 1e6;  // angles no longer fit the int32 count field
  EXPECT_FALSE(check_board_spec(b));
  j[1].gear_ratio = 100.0;
  j[1].model_index = kHeldByBoard;
  j[1].hold_position = 3.0;  // hold outside the limits
  b.n_model_joints = 1;
  EXPECT_FALSE(check_board_spec(b));
  j[1].hold_position = 0.0;
  EXPECT_TRUE(check_board_spec(b));
  b.stale_timeout = hal::Nanoseconds{};
  EXPECT_FALSE(check_board_spec(b));
}

TEST(JvrcTable, ModelOrderIsTheUrdfOrderWithoutFingers) {
  const char* model_order[32] = {
      "R_HIP_P", "R_HIP_R", "R_HIP_Y", "R_KNEE", "R_ANKLE_R", "R_ANKLE_P", "L_HIP_P", "L_HIP_R",
      "L_HIP_Y", "L_KNEE", "L_ANKLE_R", "L_ANKLE_P", "WAIST_Y", "WAIST_P", "WAIST_R", "NECK_Y",
      "NECK_R", "NECK_P", "R_SHOULDER_P", "R_SHOULDER_R", "R_SHOULDER_Y", "R_ELBOW_P", "R_ELBOW_Y",
      "R_WRIST_R", "R_WRIST_Y", "L_SHOULDER_P", "L_SHOULDER_R", "L_SHOULDER_Y", "L_ELBOW_P",
      "L_ELBOW_Y", "L_WRIST_R", "L_WRIST_Y"};
  for (int m = 0; m < 32; ++m) {
    const int b = sil::jvrc_bus_index(model_order[m]);
    ASSERT_GE(b, 0) << model_order[m];
    EXPECT_EQ(sil::kJvrcJointTable[b].model_index, m) << model_order[m];
  }
  EXPECT_EQ(sil::jvrc_bus_index("R_UTHUMB"), 25);  // fingers follow R_WRIST_Y in the URDF
  EXPECT_EQ(sil::kJvrcJointTable[25].model_index, kHeldByBoard);
  EXPECT_EQ(sil::jvrc_bus_index("NOPE"), -1);
  // URDF limits (jvrc1.urdf): R_KNEE [0, 2.618], L_SHOULDER_R [-0.1745, 1.745]
  const JointSpec& knee = sil::kJvrcJointTable[sil::jvrc_bus_index("R_KNEE")];
  EXPECT_NEAR(knee.lower, 0.0, 1e-12);
  EXPECT_NEAR(knee.upper, 2.61799387799, 1e-9);
  const JointSpec& lsr = sil::kJvrcJointTable[sil::jvrc_bus_index("L_SHOULDER_R")];
  EXPECT_NEAR(lsr.lower, -0.174532925199, 1e-9);
}

}  // namespace
}  // namespace cocarry::bus

#pragma once
// HRP-4's joints and sensors: 34 joint drivers (legs 2x6, arms 2x7, hands 2x2, chest 2, neck 2), 4 six-axis F/T
// sensors (ankles, wrists) and the pelvis IMU.
//
// HRP-4's real data (limits, gear ratios, encoder resolutions, offsets) is proprietary. The values
// below are PLAUSIBLE ENGINEERING VALUES for a 1.5 m, 39 kg position-controlled humanoid
// (harmonic drives 100-160:1, 16384-count motor encoders, Maxon-class motors), to be replaced by
// the owner's calibration data. The structure (names, counts, order, checks) is HRP-4's.
//
// Bus order (the order of this table) follows the driver chain: chest/neck, right arm + hand,
// left arm + hand, right leg, left leg. Model order (the firmware's) is
//   R leg (HIP_Y HIP_R HIP_P KNEE_P ANKLE_P ANKLE_R) 0-5, L leg 6-11, CHEST_P CHEST_Y 12-13,
//   NECK_Y NECK_P 14-15, R arm (SHOULDER_P SHOULDER_R SHOULDER_Y ELBOW_P WRIST_Y WRIST_P WRIST_R)
//   16-22, L arm 23-29;  the 4 hand joints are held by the board (bus::kHeldByBoard).
#include <cstdint>

#include "boards/hal/targets/hrp4.hpp"
#include "boards/bus/spec.hpp"

namespace cocarry::hrp4 {

namespace hrp4_detail {
constexpr std::uint32_t kEnc = 16384;  ///< counts per motor revolution (4096-line, x4)
constexpr double kKtLeg = 0.0302;      ///< [Nm/A]
constexpr double kKtArm = 0.0235;      ///< [Nm/A]

constexpr bus::JointSpec joint(const char* name, std::uint8_t address, std::int16_t model, double gear,
                          std::int8_t direction, std::int32_t offset, double lower, double upper,
                          double vmax, double kt) {
  return bus::JointSpec{name, address, model, kEnc, gear, direction, offset, lower, upper, vmax, kt, 0.0, 0.0, 0.0};
}
constexpr bus::JointSpec held(const char* name, std::uint8_t address, double gear, std::int8_t direction,
                         double lower, double upper, double hold, double kp, double kd) {
  return bus::JointSpec{name, address, bus::kHeldByBoard, kEnc, gear, direction, 0, lower, upper, 3.0, 0.0, hold, kp, kd};
}
}  // namespace hrp4_detail

inline constexpr const hal::TargetConfig& kTarget = hal::targets::kHrp4;
constexpr std::uint16_t kHrp4BusJoints = kTarget.bus_joints;      ///< 34
constexpr std::uint16_t kHrp4ModelJoints = kTarget.model_joints;  ///< 30

inline constexpr bus::JointSpec kHrp4Joints[kHrp4BusJoints] = {
    //                 name            addr model gear  dir  offset  lower   upper  vmax  kt
    hrp4_detail::joint("CHEST_P",      0x31, 12, 160.0,  1,     0, -0.30,  0.80, 4.0, hrp4_detail::kKtLeg),
    hrp4_detail::joint("CHEST_Y",      0x32, 13, 160.0,  1,     0, -0.80,  0.80, 4.0, hrp4_detail::kKtLeg),
    hrp4_detail::joint("NECK_Y",       0x33, 14, 100.0,  1,     0, -1.00,  1.00, 4.0, 0.0),
    hrp4_detail::joint("NECK_P",       0x34, 15, 100.0, -1,   512, -0.60,  0.60, 4.0, 0.0),
    hrp4_detail::joint("R_SHOULDER_P", 0x41, 16, 160.0,  1,     0, -3.00,  1.00, 5.0, hrp4_detail::kKtArm),
    hrp4_detail::joint("R_SHOULDER_R", 0x42, 17, 160.0,  1,     0, -1.70,  0.17, 5.0, hrp4_detail::kKtArm),
    hrp4_detail::joint("R_SHOULDER_Y", 0x43, 18, 120.0,  1,     0, -1.50,  1.50, 5.0, hrp4_detail::kKtArm),
    hrp4_detail::joint("R_ELBOW_P",    0x44, 19, 160.0,  1,     0, -2.40,  0.00, 5.0, hrp4_detail::kKtArm),
    hrp4_detail::joint("R_WRIST_Y",    0x45, 20, 100.0,  1,     0, -1.50,  1.50, 6.0, 0.0),
    hrp4_detail::joint("R_WRIST_P",    0x46, 21, 100.0,  1,     0, -1.00,  1.00, 6.0, 0.0),
    hrp4_detail::joint("R_WRIST_R",    0x47, 22, 100.0,  1,     0, -0.80,  0.80, 6.0, 0.0),
    hrp4_detail::held("R_HAND_J0",     0x48, 200.0,  1, -0.20, 1.20, 0.0, 20.0, 0.2),
    hrp4_detail::held("R_HAND_J1",     0x49, 200.0,  1, -1.20, 0.20, 0.0, 20.0, 0.2),
    hrp4_detail::joint("L_SHOULDER_P", 0x51, 23, 160.0, -1,     0, -3.00,  1.00, 5.0, hrp4_detail::kKtArm),
    hrp4_detail::joint("L_SHOULDER_R", 0x52, 24, 160.0, -1,     0, -0.17,  1.70, 5.0, hrp4_detail::kKtArm),
    hrp4_detail::joint("L_SHOULDER_Y", 0x53, 25, 120.0, -1,     0, -1.50,  1.50, 5.0, hrp4_detail::kKtArm),
    hrp4_detail::joint("L_ELBOW_P",    0x54, 26, 160.0, -1,     0, -2.40,  0.00, 5.0, hrp4_detail::kKtArm),
    hrp4_detail::joint("L_WRIST_Y",    0x55, 27, 100.0, -1,     0, -1.50,  1.50, 6.0, 0.0),
    hrp4_detail::joint("L_WRIST_P",    0x56, 28, 100.0, -1,     0, -1.00,  1.00, 6.0, 0.0),
    hrp4_detail::joint("L_WRIST_R",    0x57, 29, 100.0, -1,     0, -0.80,  0.80, 6.0, 0.0),
    hrp4_detail::held("L_HAND_J0",     0x58, 200.0, -1, -0.20, 1.20, 0.0, 20.0, 0.2),
    hrp4_detail::held("L_HAND_J1",     0x59, 200.0, -1, -1.20, 0.20, 0.0, 20.0, 0.2),
    hrp4_detail::joint("R_HIP_Y",      0x11,  0, 160.0,  1,     0, -0.78,  0.78, 6.0, hrp4_detail::kKtLeg),
    hrp4_detail::joint("R_HIP_R",      0x12,  1, 160.0,  1,  -300, -0.52,  0.35, 6.0, hrp4_detail::kKtLeg),
    hrp4_detail::joint("R_HIP_P",      0x13,  2, 160.0,  1,     0, -1.90,  0.60, 6.0, hrp4_detail::kKtLeg),
    hrp4_detail::joint("R_KNEE_P",     0x14,  3, 160.0,  1,     0,  0.00,  2.40, 6.0, hrp4_detail::kKtLeg),
    hrp4_detail::joint("R_ANKLE_P",    0x15,  4, 160.0,  1,     0, -1.30,  0.80, 6.0, hrp4_detail::kKtLeg),
    hrp4_detail::joint("R_ANKLE_R",    0x16,  5, 160.0,  1,     0, -0.60,  0.60, 6.0, hrp4_detail::kKtLeg),
    hrp4_detail::joint("L_HIP_Y",      0x21,  6, 160.0, -1,     0, -0.78,  0.78, 6.0, hrp4_detail::kKtLeg),
    hrp4_detail::joint("L_HIP_R",      0x22,  7, 160.0, -1,   300, -0.35,  0.52, 6.0, hrp4_detail::kKtLeg),
    hrp4_detail::joint("L_HIP_P",      0x23,  8, 160.0, -1,     0, -1.90,  0.60, 6.0, hrp4_detail::kKtLeg),
    hrp4_detail::joint("L_KNEE_P",     0x24,  9, 160.0, -1,     0,  0.00,  2.40, 6.0, hrp4_detail::kKtLeg),
    hrp4_detail::joint("L_ANKLE_P",    0x25, 10, 160.0, -1,     0, -1.30,  0.80, 6.0, hrp4_detail::kKtLeg),
    hrp4_detail::joint("L_ANKLE_R",    0x26, 11, 160.0, -1,     0, -0.60,  0.60, 6.0, hrp4_detail::kKtLeg),
};

namespace hrp4_detail {
constexpr bus::ForceSensorSpec ft(const char* name, std::uint8_t address, hal::ForceSensor slot) {
  return bus::ForceSensorSpec{name, address, slot, 1.0e-3, 5.0e-5, kTarget.range(slot).force, kTarget.range(slot).torque};
}
}  // namespace hrp4_detail

/// Slot order (hal::ForceSensor: ankles, wrists, each [left, right]); ranges from the target.
inline constexpr bus::ForceSensorSpec kHrp4ForceSensors[hal::kNumForceSensors] = {
    //               name         addr  slot                         (1 mN/count, 50 uNm/count)
    hrp4_detail::ft("L_ANKLE_FS", 0x62, hal::ForceSensor::kLeftAnkle),
    hrp4_detail::ft("R_ANKLE_FS", 0x61, hal::ForceSensor::kRightAnkle),
    hrp4_detail::ft("L_WRIST_FS", 0x64, hal::ForceSensor::kLeftWrist),
    hrp4_detail::ft("R_WRIST_FS", 0x63, hal::ForceSensor::kRightWrist),
};

inline constexpr bus::BoardSpec kHrp4Board{
    kHrp4Joints, kHrp4BusJoints, kHrp4ModelJoints, kHrp4ForceSensors,
    bus::ImuSpec{"WAIST_IMU", 0x70, 1.0e-6, 1.0e-5, kTarget.gyro_range, kTarget.accel_range},
    hal::Nanoseconds{12'000'000},  // stale after 12 ms: one lost 5 ms frame is tolerated, two are not
    0.1,         // [rad] encoder reading beyond a limit by more than this is implausible
};

// ---- compile-time checks ----
static_assert(check_board_spec(kHrp4Board), "HRP-4 board table is inconsistent");
static_assert(model_map_is_bijection(kHrp4Joints, kHrp4BusJoints, kHrp4ModelJoints),
              "HRP-4 model order <-> bus order is not a bijection");
static_assert(board_matches_target(kHrp4Board, kTarget), "HRP-4 board table differs from its target");

constexpr std::uint16_t count_held(const bus::JointSpec* j, std::uint16_t n) {
  std::uint16_t h = 0;
  for (std::uint16_t i = 0; i < n; ++i) h = static_cast<std::uint16_t>(h + (j[i].model_index == bus::kHeldByBoard ? 1 : 0));
  return h;
}
static_assert(count_held(kHrp4Joints, kHrp4BusJoints) == 4, "HRP-4: exactly the 4 hand joints are held");

}  // namespace cocarry::hrp4

#pragma once
// The SIL board's bus: JVRC-1's 44 revolute joints in URDF order (32 body joints the firmware
// commands + 12 finger joints the board holds), 4 F/T sensors, the pelvis IMU.
// Limits and velocities are the URDF's (shared/models/jvrc1/urdf/jvrc1.urdf). Encoder, gear and
// torque-constant values are plausible engineering values (JVRC-1 is a virtual robot); left-side
// joints are given direction -1 and an offset so the SIL exercises the same sign/offset paths
// as a real robot (the plant never sees counts: the conversion is undone on the plant side).
// Model order = URDF order without the fingers (docs/model.md "Configuration convention");
// bus order = URDF order.
#include <cstdint>

#include "boards/hal/targets/jvrc1_sil.hpp"
#include "boards/bus/spec.hpp"

namespace cocarry::sil {

namespace sil_detail {
constexpr std::uint32_t kEnc = 16384;   ///< counts per motor revolution
constexpr double kGear = 100.0;
constexpr double kGearFinger = 50.0;
constexpr double kKt = 0.05;            ///< [Nm/A]: +-32.7 A on the bus <-> +-163 Nm at the joint

constexpr bus::JointSpec joint(const char* name, std::uint8_t address, std::int16_t model, std::int8_t dir,
                                std::int32_t offset, double lower, double upper, double vmax) {
  return bus::JointSpec{name, address, model, kEnc, kGear, dir, offset, lower, upper, vmax, kKt, 0.0, 0.0, 0.0};
}
/// Fingers: held at 0 rad (open hand) with soft gains, no torque sensing.
constexpr bus::JointSpec held(const char* name, std::uint8_t address, std::int8_t dir, double lower,
                               double upper, double vmax) {
  return bus::JointSpec{name, address, bus::kHeldByBoard, kEnc, kGearFinger, dir, 0, lower, upper, vmax, 0.0,
                         0.0, 10.0, 0.02};
}
}  // namespace sil_detail

inline constexpr const hal::TargetConfig& kTarget = hal::targets::kJvrc1Sil;
constexpr std::uint16_t kJvrcBusJoints = kTarget.bus_joints;      ///< 44
constexpr std::uint16_t kJvrcModelJoints = kTarget.model_joints;  ///< 32

inline constexpr bus::JointSpec kJvrcJointTable[kJvrcBusJoints] = {
    sil_detail::joint("R_HIP_P", 0x01,  0,  1,     0, -2.09439510239, 0.785398163397, 12.56636),
    sil_detail::joint("R_HIP_R", 0x02,  1,  1,     0, -0.785398163397, 0.349065850399, 8.90117),
    sil_detail::joint("R_HIP_Y", 0x03,  2,  1,     0, -0.523598775598, 0.785398163397, 8.90117),
    sil_detail::joint("R_KNEE", 0x04,  3,  1,     0, 0.0, 2.61799387799, 14.66075),
    sil_detail::joint("R_ANKLE_R", 0x05,  4,  1,     0, -0.610865238198, 0.785398163397, 15.18435),
    sil_detail::joint("R_ANKLE_P", 0x06,  5,  1,     0, -1.4835298642, 0.959931088597, 14.18435),
    sil_detail::joint("L_HIP_P", 0x07,  6, -1,  1234, -2.09439510239, 0.785398163397, 12.56636),
    sil_detail::joint("L_HIP_R", 0x08,  7, -1,  1234, -0.349065850399, 0.785398163397, 8.90117),
    sil_detail::joint("L_HIP_Y", 0x09,  8, -1,  1234, -0.785398163397, 0.523598775598, 8.90117),
    sil_detail::joint("L_KNEE", 0x0A,  9, -1,  1234, 0.0, 2.61799387799, 14.66075),
    sil_detail::joint("L_ANKLE_R", 0x0B, 10, -1,  1234, -0.785398163397, 0.610865238198, 15.18435),
    sil_detail::joint("L_ANKLE_P", 0x0C, 11, -1,  1234, -1.4835298642, 0.959931088597, 14.18435),
    sil_detail::joint("WAIST_Y", 0x0D, 12,  1,     0, -0.785398163397, 0.785398163397, 8.90117),
    sil_detail::joint("WAIST_P", 0x0E, 13,  1,     0, -0.523598775598, 1.0471975512, 8.90117),
    sil_detail::joint("WAIST_R", 0x0F, 14,  1,     0, -0.872664625997, 0.872664625997, 9.42477),
    sil_detail::joint("NECK_Y", 0x10, 15,  1,     0, -1.2217304764, 1.2217304764, 5.23598),
    sil_detail::joint("NECK_R", 0x11, 16,  1,     0, -0.872664625997, 0.872664625997, 5.75958),
    sil_detail::joint("NECK_P", 0x12, 17,  1,     0, -0.872664625997, 1.0471975512, 5.75958),
    sil_detail::joint("R_SHOULDER_P", 0x13, 18,  1,     0, -3.14159265359, 1.0471975512, 8.90117),
    sil_detail::joint("R_SHOULDER_R", 0x14, 19,  1,     0, -1.74532925199, 0.174532925199, 8.90117),
    sil_detail::joint("R_SHOULDER_Y", 0x15, 20,  1,     0, -1.57079632679, 1.57079632679, 4.18879),
    sil_detail::joint("R_ELBOW_P", 0x16, 21,  1,     0, -2.53072741539, 0.0, 9.42477),
    sil_detail::joint("R_ELBOW_Y", 0x17, 22,  1,     0, -1.91986217719, 1.91986217719, 3.66519),
    sil_detail::joint("R_WRIST_R", 0x18, 23,  1,     0, -1.91986217719, 1.91986217719, 5.75958),
    sil_detail::joint("R_WRIST_Y", 0x19, 24,  1,     0, -2.61799387799, 2.61799387799, 3.66519),
    sil_detail::held("R_UTHUMB", 0x1A,  1, -0.785398163397, 0.785398163397, 6.80678),
    sil_detail::held("R_LTHUMB", 0x1B,  1, -2.356194490191, 2.356194490191, 20.42034),
    sil_detail::held("R_UINDEX", 0x1C,  1, -0.785398163397, 0.785398163397, 6.80678),
    sil_detail::held("R_LINDEX", 0x1D,  1, -2.356194490191, 2.356194490191, 20.42034),
    sil_detail::held("R_ULITTLE", 0x1E,  1, -0.785398163397, 0.785398163397, 6.80678),
    sil_detail::held("R_LLITTLE", 0x1F,  1, -2.356194490191, 2.356194490191, 20.42034),
    sil_detail::joint("L_SHOULDER_P", 0x20, 25, -1,  1234, -3.14159265359, 1.0471975512, 8.90117),
    sil_detail::joint("L_SHOULDER_R", 0x21, 26, -1,  1234, -0.174532925199, 1.74532925199, 8.90117),
    sil_detail::joint("L_SHOULDER_Y", 0x22, 27, -1,  1234, -1.57079632679, 1.57079632679, 4.18879),
    sil_detail::joint("L_ELBOW_P", 0x23, 28, -1,  1234, -2.53072741539, 0.0, 9.42477),
    sil_detail::joint("L_ELBOW_Y", 0x24, 29, -1,  1234, -1.91986217719, 1.91986217719, 3.66519),
    sil_detail::joint("L_WRIST_R", 0x25, 30, -1,  1234, -1.91986217719, 1.91986217719, 5.75958),
    sil_detail::joint("L_WRIST_Y", 0x26, 31, -1,  1234, -2.61799387799, 2.61799387799, 3.66519),
    sil_detail::held("L_UTHUMB", 0x27, -1, -0.785398163397, 0.785398163397, 6.80678),
    sil_detail::held("L_LTHUMB", 0x28, -1, -2.356194490191, 2.356194490191, 20.42034),
    sil_detail::held("L_UINDEX", 0x29, -1, -0.785398163397, 0.785398163397, 6.80678),
    sil_detail::held("L_LINDEX", 0x2A, -1, -2.356194490191, 2.356194490191, 20.42034),
    sil_detail::held("L_ULITTLE", 0x2B, -1, -0.785398163397, 0.785398163397, 6.80678),
    sil_detail::held("L_LLITTLE", 0x2C, -1, -2.356194490191, 2.356194490191, 20.42034),
};

namespace sil_detail {
constexpr bus::ForceSensorSpec ft(const char* name, std::uint8_t address, hal::ForceSensor slot) {
  return bus::ForceSensorSpec{name, address, slot, 1.0e-3, 1.0e-4, kTarget.range(slot).force,
                               kTarget.range(slot).torque};
}
}  // namespace sil_detail

/// Slot order (hal::ForceSensor: ankles, wrists, each [left, right]); ranges from the target.
inline constexpr bus::ForceSensorSpec kJvrcForceSensors[hal::kNumForceSensors] = {
    sil_detail::ft("L_ANKLE_P_S", 0x62, hal::ForceSensor::kLeftAnkle),
    sil_detail::ft("R_ANKLE_P_S", 0x61, hal::ForceSensor::kRightAnkle),
    sil_detail::ft("L_WRIST_Y_S", 0x64, hal::ForceSensor::kLeftWrist),
    sil_detail::ft("R_WRIST_Y_S", 0x63, hal::ForceSensor::kRightWrist),
};

inline constexpr bus::BoardSpec kJvrc1Board{
    kJvrcJointTable, kJvrcBusJoints, kJvrcModelJoints, kJvrcForceSensors,
    bus::ImuSpec{"pelvis_imu", 0x70, 1.0e-6, 1.0e-5, kTarget.gyro_range, kTarget.accel_range},
    hal::Nanoseconds{12'000'000},  // [ns] stale after two lost frames
    0.1,         // [rad]
};

static_assert(bus::check_board_spec(kJvrc1Board), "JVRC-1 SIL board table is inconsistent");
static_assert(bus::model_map_is_bijection(kJvrcJointTable, kJvrcBusJoints, kJvrcModelJoints),
              "JVRC-1 model order <-> bus order is not a bijection");
static_assert(bus::board_matches_target(kJvrc1Board, kTarget), "JVRC-1 SIL board table differs from its target");

constexpr const bus::BoardSpec& jvrc1_board_spec() { return kJvrc1Board; }

/// Bus index of a joint name, -1 if unknown (constexpr: usable in static_asserts and tables).
constexpr int jvrc_bus_index(const char* name) {
  for (int i = 0; i < kJvrcBusJoints; ++i) {
    const char* a = kJvrcJointTable[i].name;
    int k = 0;
    while (a[k] != '\0' && a[k] == name[k]) ++k;
    if (a[k] == '\0' && name[k] == '\0') return i;
  }
  return -1;
}

}  // namespace cocarry::sil

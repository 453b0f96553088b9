#pragma once
// The per-target configuration: what the firmware must know about one robot + board pair, in one
// constexpr value (PX4's per-board config: the sizes of one target live in one header, checked where they meet).
//
//   joint counts       model joints the firmware commands (model order) and joints on the bus
//   sensor ranges      rated per-axis range of each F/T sensor (by ForceSensor slot) and of the IMU
//   sensor map         the model frame of each F/T slot (slot order = hal::ForceSensor)
//
// The targets live in boards/hal/targets/ so that both sides can read them without breaking the
// dependency direction: the board tables (boards/<board>) take their counts and ranges from their
// target and static_assert the rest; the firmware (fw/) reads its defaults from kFirmwareTarget
// (boards/hal/firmware_target.hpp). The control period and the time type are the same for every
// target and live in fw/core/time.hpp.
#include <cstdint>

#include "boards/hal/frames.hpp"
#include "boards/hal/sensors.hpp"

namespace cocarry::hal {

/// Rated per-axis range of a 6-axis F/T sensor: |f_i| <= force, |n_i| <= torque.
struct WrenchRange {
  double force;   ///< [N]
  double torque;  ///< [N m]
};

struct TargetConfig {
  const char* name;
  std::uint16_t model_joints;            ///< joints the firmware commands (model order)
  std::uint16_t bus_joints;              ///< joint drivers on the bus (model joints + held ones)
  WrenchRange ft_range[kNumForceSensors];  ///< indexed by ForceSensor
  const char* ft_frame[kNumForceSensors];  ///< model frame of each F/T sensor, indexed by ForceSensor
  double gyro_range;                     ///< [rad/s] per axis
  double accel_range;                    ///< [m/s^2] per axis

  constexpr const WrenchRange& range(ForceSensor f) const { return ft_range[sensor_index(f)]; }
  constexpr const char* frame(ForceSensor f) const { return ft_frame[sensor_index(f)]; }
};

/// Structural checks every target passes (evaluated in a static_assert next to each target).
constexpr bool check_target(const TargetConfig& t) {
  if (t.name == nullptr || t.model_joints == 0 || t.model_joints > kMaxJoints || t.bus_joints < t.model_joints) {
    return false;
  }
  for (int k = 0; k < kNumForceSensors; ++k) {
    if (!(t.ft_range[k].force > 0.0 && t.ft_range[k].torque > 0.0) || t.ft_frame[k] == nullptr) return false;
  }
  // One scalar range per sensor pair in the estimators: both sides of a pair are the same sensor.
  for (int s = 0; s < kNumSides; ++s) {
    const Side side = static_cast<Side>(s);
    if (t.range(ankle_sensor(side)).force != t.range(ankle_sensor(Side::kLeft)).force ||
        t.range(ankle_sensor(side)).torque != t.range(ankle_sensor(Side::kLeft)).torque ||
        t.range(wrist_sensor(side)).force != t.range(wrist_sensor(Side::kLeft)).force ||
        t.range(wrist_sensor(side)).torque != t.range(wrist_sensor(Side::kLeft)).torque) {
      return false;
    }
  }
  return t.gyro_range > 0.0 && t.accel_range > 0.0;
}

}  // namespace cocarry::hal

#pragma once
// Force/torque and inertial samples of the board interface.
#include <cstdint>

#include "boards/hal/time.hpp"

namespace cocarry::hal {

/// The side of a limb. THE order of every per-side array in the firmware: [left, right]
/// (feet in fw/wbc, ankle samples in fw/estim, F/T slots below). Index with side_index().
enum class Side : std::uint8_t {
  kLeft = 0,
  kRight = 1,
};
constexpr int kNumSides = 2;
constexpr int side_index(Side s) { return static_cast<int>(s); }

/// The 4 six-axis F/T sensors, in this order in SensorFrame::ft: ankles then wrists, each
/// [left, right] (the Side order). Index with sensor_index(); never count by hand.
enum class ForceSensor : std::uint8_t {
  kLeftAnkle = 0,
  kRightAnkle = 1,
  kLeftWrist = 2,
  kRightWrist = 3,
};
constexpr std::uint8_t kNumForceSensors = 4;

constexpr int sensor_index(ForceSensor f) { return static_cast<int>(f); }
constexpr ForceSensor ankle_sensor(Side s) { return static_cast<ForceSensor>(side_index(s)); }
constexpr ForceSensor wrist_sensor(Side s) { return static_cast<ForceSensor>(kNumSides + side_index(s)); }
constexpr bool is_ankle(ForceSensor f) { return sensor_index(f) < kNumSides; }
constexpr Side side_of(ForceSensor f) { return static_cast<Side>(sensor_index(f) % kNumSides); }

static_assert(sensor_index(ankle_sensor(Side::kLeft)) == 0 && sensor_index(ankle_sensor(Side::kRight)) == 1 &&
                  ankle_sensor(Side::kRight) == ForceSensor::kRightAnkle &&
                  wrist_sensor(Side::kLeft) == ForceSensor::kLeftWrist &&
                  wrist_sensor(Side::kRight) == ForceSensor::kRightWrist && 2 * kNumSides == kNumForceSensors,
              "F/T slots follow the Side order, ankles first");

/// A wrench measured by a 6-axis F/T sensor, expressed in the sensor frame.
struct ForceTorqueSample {
  Nanoseconds stamp{};                   ///< [ns]
  double wrench[6] = {0, 0, 0, 0, 0, 0};   ///< [f (N); n (Nm)] in the sensor frame
  bool valid = false;                      ///< fresh, checked, within the sensor's range
  bool saturated = false;                  ///< the sensor reports a saturated channel
};

/// Gyrometer + accelerometer of the IMU (pelvis), expressed in the IMU frame.
struct ImuSample {
  Nanoseconds stamp{};            ///< [ns]
  double gyro[3] = {0, 0, 0};       ///< angular velocity [rad/s]
  double accel[3] = {0, 0, 0};      ///< specific force [m/s^2] (+9.81 along up at rest)
  bool valid = false;
};

}  // namespace cocarry::hal

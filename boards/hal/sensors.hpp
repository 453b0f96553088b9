#pragma once
// Force/torque and inertial samples of the board interface.
#include <cstdint>

#include "boards/hal/time.hpp"

namespace cocarry::hal {

/// The 4 six-axis F/T sensors, in this order in SensorFrame::ft.
enum class ForceSensor : std::uint8_t {
  kRightAnkle = 0,
  kLeftAnkle = 1,
  kRightWrist = 2,
  kLeftWrist = 3,
};
constexpr std::uint8_t kNumForceSensors = 4;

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

#pragma once
// Per-joint messages of the board interface (I/O-board conventions of HRP-class robots:
// angle, velocity, torque, PD gains, control mode, servo on/off and state, alarms, power).
#include <cstdint>

#include "boards/hal/time.hpp"

namespace cocarry::hal {

/// How the joint driver closes its loop.
enum class ControlMode : std::uint8_t {
  kFree = 0,      ///< no torque produced (brake released, back-drivable)
  kPosition = 1,  ///< PD on (q_ref, qdot_ref) + tau_ff  (HRP-4's normal mode)
  kTorque = 2,    ///< tau_ff only
};

/// Servo state reported by the driver.
enum class ServoState : std::uint8_t {
  kUnknown = 0,  ///< no valid status frame received yet
  kOff = 1,
  kOn = 2,
  kFault = 3,    ///< an alarm latched the servo off; needs clear_alarms + servo_on
};

/// Motor power stage state reported by the driver.
enum class PowerState : std::uint8_t {
  kUnknown = 0,
  kOff = 1,
  kOn = 2,
};

/// Servo alarm bits (JointSample::alarms). Values are the bus's bit positions (docs/boards.md).
namespace alarm {
constexpr std::uint16_t kOverVoltage = 1u << 0;
constexpr std::uint16_t kUnderVoltage = 1u << 1;
constexpr std::uint16_t kOverCurrent = 1u << 2;
constexpr std::uint16_t kOverTemperature = 1u << 3;
constexpr std::uint16_t kEncoderError = 1u << 4;
constexpr std::uint16_t kEmergencyStop = 1u << 5;
constexpr std::uint16_t kFollowingError = 1u << 6;   ///< |q_ref - q| above the driver's limit
constexpr std::uint16_t kCommandTimeout = 1u << 7;   ///< driver watchdog: no command frame
constexpr std::uint16_t kDriverFault = 1u << 8;
constexpr std::uint16_t kAll = 0x01FF;
}  // namespace alarm

/// One joint as sensed (model convention: angle, sign and zero of the robot model).
struct JointSample {
  Nanoseconds stamp{};      ///< receive time of the status frame [ns]
  double q = 0.0;             ///< actual angle [rad]
  double qdot = 0.0;          ///< actual velocity [rad/s]
  double tau = 0.0;           ///< joint torque estimated from motor current [Nm] (tau_valid)
  double q_cmd = 0.0;         ///< angle last commanded to the driver [rad]
  double temperature = 0.0;   ///< driver temperature [degC]
  std::uint16_t alarms = 0;   ///< alarm:: bits latched in the driver
  ServoState servo = ServoState::kUnknown;
  PowerState power = PowerState::kUnknown;
  ControlMode mode = ControlMode::kFree;  ///< mode the driver reports it runs
  bool valid = false;         ///< fresh (not stale), CRC/sequence checked, in physical range
  bool tau_valid = false;     ///< the board measures torque for this joint
};

/// One joint as commanded (model convention).
struct JointCommand {
  double q_ref = 0.0;     ///< target angle [rad]
  double qdot_ref = 0.0;  ///< target velocity [rad/s]
  double tau_ff = 0.0;    ///< feed-forward torque [Nm]
  double kp = 0.0;        ///< stiffness [Nm/rad]
  double kd = 0.0;        ///< damping [Nm s/rad]
  ControlMode mode = ControlMode::kFree;
  bool servo_on = false;
};

}  // namespace cocarry::hal

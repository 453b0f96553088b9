#pragma once
// The DEVICE end of the bus: what the joint drivers and sensors do with the frames. Used by the
// SIL plant (sil::PlantPort wraps it with the JVRC-1 table) and by tests that stand in for
// a robot's drivers. Joints are indexed in BUS order; values are in model units and convention.
#include <cstdint>

#include "boards/hal/frames.hpp"
#include "boards/bus/link.hpp"
#include "boards/bus/spec.hpp"
#include "boards/bus/stream.hpp"
#include "fw/core/status.hpp"

namespace cocarry::bus {

/// A joint command as a driver decoded it (model convention).
struct DeviceJointCommand {
  double q_ref = 0.0;     ///< [rad]
  double qdot_ref = 0.0;  ///< [rad/s]
  double tau_ff = 0.0;    ///< [Nm]
  double kp = 0.0;        ///< [Nm/rad]
  double kd = 0.0;        ///< [Nm s/rad]
  hal::ControlMode mode = hal::ControlMode::kFree;
  bool servo_on = false;
  bool power_on = false;
  bool clear_alarms = false;
  bool fresh = false;     ///< decoded in the last receive_commands() call
  bool received = false;  ///< at least one command ever decoded
};

/// A joint's sensed state as a device reports it (model convention).
struct DeviceJointState {
  double q = 0.0;             ///< [rad]
  double qdot = 0.0;          ///< [rad/s]
  double tau = 0.0;           ///< [Nm] (sent as motor current; ignored if the joint has no kt)
  double temperature = 30.0;  ///< [degC]
  std::uint16_t alarms = 0;   ///< hal::alarm bits
};

struct DeviceSensors {
  const DeviceJointState* joints = nullptr;
  std::uint16_t n_joints = 0;                        ///< must equal the spec's bus joints
  const double* ft[hal::kNumForceSensors] = {};      ///< 6 values each [N, Nm], sensor frame
  bool ft_saturated[hal::kNumForceSensors] = {};
  const double* gyro = nullptr;                      ///< 3 values [rad/s]
  const double* accel = nullptr;                     ///< 3 values [m/s^2]
};

class DeviceSide {
 public:
  DeviceSide(const BoardSpec& spec, FrameLink& link);

  /// Decode every pending frame into out[bus index] (n must equal the spec's bus joints).
  /// kOk: every joint fresh; kStale: some joint got no frame; kCorrupt: a frame was rejected.
  Status receive_commands(DeviceJointCommand* out, std::uint16_t n, std::uint32_t& frames);

  /// Encode and send all status/F/T/IMU frames, then flush the link.
  Status send_sensors(const DeviceSensors& in);

  const hal::BusHealth& health() const { return health_; }

  /// Driver command watchdog: after more than `frames` receive_commands() calls without a command
  /// for a joint, its driver latches hal::alarm::kCommandTimeout and reports/forces servo off
  /// until a command with clear_alarms arrives. 0 (the default) disables it.
  void set_command_watchdog(std::uint16_t frames) { watchdog_frames_ = frames; }

 private:
  Status ingest(const std::uint8_t* data, std::size_t n, DeviceJointCommand* out);

  const BoardSpec& spec_;
  FrameLink& link_;
  bool spec_ok_;  ///< check_board_spec(spec_); when false every call returns kInvalidInput
  hal::BusHealth health_;
  StreamTracker rx_[kMaxBusJoints];
  std::uint16_t rx_seq_last_[kMaxBusJoints] = {};
  bool servo_on_[kMaxBusJoints] = {};
  bool power_on_[kMaxBusJoints] = {};
  std::uint8_t mode_bits_[kMaxBusJoints] = {};
  std::uint16_t silent_frames_[kMaxBusJoints] = {};
  bool watchdog_tripped_[kMaxBusJoints] = {};
  std::uint16_t watchdog_frames_ = 0;
  std::uint16_t tx_seq_[kMaxBusJoints + hal::kNumForceSensors + 1] = {};
  std::int16_t joint_of_address_[256];
};

}  // namespace cocarry::bus

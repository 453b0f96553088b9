#pragma once
// PLANT SIDE of the SIL board: the API the Bullet plant (sim/) uses to stand in for the robot.
//
// The firmware runs sil::SilBoard (same HAL, same bus frames as the HRP-4 board). The plant owns a
// PlantPort bound to the other end of a transport (sil::LockstepLink in-process, or
// sil::UdpPlantLink across processes) and, once per 5 ms bus frame:
//
//   sil::PlantCommands cmd;                      // static or member storage (about 2.2 KB)
//   port.receive_commands(cmd);                  // decode every command frame that arrived
//   for (i < sil::kJvrcBusJoints) apply cmd.joints[i]  (PD: tau = kp (q_ref - q) + kd (qdot_ref
//        - qdot) + tau_ff when servo_on && mode == kPosition; tau_ff alone in kTorque; 0 in kFree)
//   ... step Bullet 5 x 1 ms ...
//   sil::PlantSensors s;  fill s.joints[i].q/qdot/tau, s.ft[k][6], s.gyro, s.accel
//   port.send_sensors(s);                        // encode status, F/T and IMU frames and send them
//
// Indexing: joints are in JVRC-1 URDF order INCLUDING the 12 finger joints (sil::kJvrcBusJoints =
// 44, names in sil::kJvrcJointTable[i].name, see jvrc1_table.hpp); the firmware only commands the
// 32 body joints, the SIL board itself holds the fingers at their hold angle with hold gains, so
// the plant gets a command for every joint. Angles follow the URDF (positive about the joint
// axis), [rad], [rad/s], [Nm]. F/T index = hal::ForceSensor (R ankle, L ankle, R wrist, L wrist),
// wrench [f (N); n (Nm)] exerted BY the environment ON the robot, in the sensor frame. IMU in
// the pelvis frame: gyro [rad/s], accel = specific force [m/s^2] (+9.81 up at rest).
// Values are quantised exactly as on the bus (encoder counts, 0.01 Nm, sensor LSBs).
//
// Lockstep (deterministic tests): LockstepLink::set_plant_step(fn, ctx) registers a plain
// function that SilBoard::wait_next_frame() calls once per frame; fn does the receive / step /
// send above. No heap, no exceptions, no virtual calls on the plant's side of this header.
#include <cstdint>

#include "boards/hal/frames.hpp"
#include "boards/bus/device_side.hpp"
#include "boards/sil/jvrc1_table.hpp"
#include "fw/core/status.hpp"

namespace cocarry::sil {

/// What the drivers of one joint were told (model/URDF convention, decoded from the bus).
using PlantJointCommand = bus::DeviceJointCommand;
/// What the plant reports for one joint.
using PlantJointState = bus::DeviceJointState;

struct PlantCommands {
  PlantJointCommand joints[kJvrcBusJoints];
  std::uint32_t frames_decoded = 0;   ///< command frames accepted by this call
  hal::BusHealth health;              ///< plant-side counters (cumulative)
};

struct PlantSensors {
  PlantJointState joints[kJvrcBusJoints];
  double ft[hal::kNumForceSensors][6] = {};  ///< [f (N); n (Nm)], sensor frame
  bool ft_saturated[hal::kNumForceSensors] = {};
  double gyro[3] = {0, 0, 0};                ///< [rad/s], IMU frame
  double accel[3] = {0, 0, 0};               ///< [m/s^2], IMU frame
};

class PlantPort {
 public:
  explicit PlantPort(bus::FrameLink& link) : device_(jvrc1_board_spec(), link) {}

  /// Decode every pending command frame. Joints without a new frame keep their previous command
  /// (fresh = false). kOk when every joint got a fresh command, kStale if some did not, kCorrupt
  /// when a frame was rejected (CRC, length, header, range; counted in out.health).
  Status receive_commands(PlantCommands& out) {
    const Status s = device_.receive_commands(out.joints, kJvrcBusJoints, out.frames_decoded);
    out.health = device_.health();
    return s;
  }

  /// Encode + send one status frame per joint, 4 F/T frames and the IMU frame, then flush.
  /// kOutOfRange if a value cannot be represented on the bus (that frame is not sent).
  Status send_sensors(const PlantSensors& in) {
    bus::DeviceSensors s;
    s.joints = in.joints;
    s.n_joints = kJvrcBusJoints;
    for (std::uint8_t k = 0; k < hal::kNumForceSensors; ++k) {
      s.ft[k] = in.ft[k];
      s.ft_saturated[k] = in.ft_saturated[k];
    }
    s.gyro = in.gyro;
    s.accel = in.accel;
    return device_.send_sensors(s);
  }

  const hal::BusHealth& health() const { return device_.health(); }

  /// Emulate the drivers' command watchdog (see bus::DeviceSide); 0 = off (default).
  void set_command_watchdog(std::uint16_t frames) { device_.set_command_watchdog(frames); }

 private:
  bus::DeviceSide device_;
};

}  // namespace cocarry::sil

#pragma once
// Test rig: a controller-side board and emulated devices (DeviceSide) over a lockstep link.
// The emulated servos are ideal (q follows q_ref of a servo-on joint) unless told otherwise.
#include <cstdint>
#include <cstring>
#include <functional>
#include <vector>

#include "boards/bus/bus_board.hpp"
#include "boards/bus/device_side.hpp"
#include "boards/sil/lockstep_link.hpp"

namespace cocarry::testing {

struct BoardRig {
  explicit BoardRig(const bus::BoardSpec& s)
      : spec(s), board(s, link.controller_end()), device(s, link.plant_end()) {
    link.set_plant_step(&BoardRig::step, this);
  }

  static void step(void* self) {
    BoardRig& r = *static_cast<BoardRig*>(self);
    std::uint32_t frames = 0;
    r.device_status = r.device.receive_commands(r.cmd, r.spec.n_joints, frames);
    if (r.ideal_servo) {
      for (std::uint16_t i = 0; i < r.spec.n_joints; ++i) {
        if (r.cmd[i].received && r.cmd[i].servo_on) r.state[i].q = r.cmd[i].q_ref;
      }
    }
    if (!r.plant_silent) {
      bus::DeviceSensors s;
      s.joints = r.state;
      s.n_joints = r.spec.n_joints;
      for (int k = 0; k < hal::kNumForceSensors; ++k) s.ft[k] = r.ft[k];
      s.gyro = r.gyro;
      s.accel = r.accel;
      r.sensor_status = r.device.send_sensors(s);
    }
    if (r.tamper) r.tamper_controller_bound();
  }

  /// Rewrite the frames travelling to the controller: fn may edit a frame, or return false to drop it.
  void tamper_controller_bound() {
    std::vector<std::vector<std::uint8_t>> frames;
    std::uint8_t buf[sil::FrameQueue::kSlotBytes];
    std::size_t n = 0;
    while (link.to_controller().size() > 0) {
      n = link.to_controller().pop(buf, sizeof buf);
      frames.emplace_back(buf, buf + n);
    }
    for (auto& f : frames) {
      if (tamper(f)) link.to_controller().push(f.data(), f.size());
    }
  }

  /// One controller cycle: wait (runs the devices), read.
  Status cycle(hal::SensorFrame& out) {
    board.wait_next_frame();
    return board.read(out);
  }

  const bus::BoardSpec& spec;
  sil::LockstepLink link;
  bus::BusBoard board;
  bus::DeviceSide device;
  bus::DeviceJointCommand cmd[bus::kMaxBusJoints];
  bus::DeviceJointState state[bus::kMaxBusJoints];
  double ft[hal::kNumForceSensors][6] = {};
  double gyro[3] = {0.01, -0.02, 0.03};
  double accel[3] = {0.1, -0.2, 9.81};
  bool ideal_servo = true;
  bool plant_silent = false;
  Status device_status = Status::kNotReady;
  Status sensor_status = Status::kNotReady;
  std::function<bool(std::vector<std::uint8_t>&)> tamper;
};

/// A valid command: every model joint in position mode at the middle of its range.
inline hal::CommandFrame mid_range_command(const bus::BoardSpec& spec) {
  hal::CommandFrame c;
  c.n_joints = spec.n_model_joints;
  c.power_on = true;
  for (std::uint16_t i = 0; i < spec.n_joints; ++i) {
    const bus::JointSpec& j = spec.joints[i];
    if (j.model_index == bus::kHeldByBoard) continue;
    hal::JointCommand& jc = c.joints[j.model_index];
    jc.q_ref = 0.5 * (j.lower + j.upper) + 0.01 * j.model_index;
    jc.kp = 1000.0 + j.model_index;
    jc.kd = 10.0 + 0.5 * j.model_index;
    jc.tau_ff = 0.25 * j.model_index - 3.0;
    jc.qdot_ref = 0.01 * j.model_index;
    jc.mode = hal::ControlMode::kPosition;
    jc.servo_on = true;
  }
  return c;
}

}  // namespace cocarry::testing

#pragma once
// A board for running app::Controller without a plant: ideal servos (the measured angle is the
// last commanded one), feet loaded by the robot's weight, IMU at rest, and an optional constant
// wrist wrench (sensor frame). Enough for the controller to ramp, go active and walk its plan.
#include <cstdint>

#include "boards/hal/board.hpp"
#include "fw/core/status.hpp"
#include "fw/exec/executive.hpp"
#include "fw/model/robot.hpp"

namespace cocarry::testing {

class EchoBoard {
 public:
  Status wait_next_frame() { return Status::kOk; }
  Status read(hal::SensorFrame& f) {
    ++frames_;
    const hal::Nanoseconds now(static_cast<std::int64_t>(frames_) * 5'000'000);
    f.cycle.stamp = now;
    f.n_joints = model::kNjoints;
    for (int j = 0; j < model::kNjoints; ++j) {
      hal::JointSample& s = f.joints[j];
      s.stamp = now;
      s.q = q_[j];
      s.qdot = 0.0;
      s.valid = true;
    }
    for (int k = 0; k < hal::kNumForceSensors; ++k) {
      f.ft[k] = hal::ForceTorqueSample{};
      f.ft[k].stamp = now;
      f.ft[k].valid = true;
    }
    for (int side = 0; side < 2; ++side) f.ft[side].wrench[2] = 0.5 * 62.4 * 9.81;  // ankles: half the weight each
    for (const hal::ForceSensor w : {hal::ForceSensor::kLeftWrist, hal::ForceSensor::kRightWrist}) {
      for (int i = 0; i < 6; ++i) f.ft[hal::sensor_index(w)].wrench[i] = wrist_[i];
    }
    f.imu = hal::ImuSample{};
    f.imu.stamp = now;
    f.imu.accel[2] = 9.81;
    f.imu.valid = true;
    f.all_valid = true;
    f.held_joints_ok = true;
    return Status::kOk;
  }
  Status write(const hal::CommandFrame& c) {
    for (int j = 0; j < model::kNjoints && j < c.n_joints; ++j) q_[j] = c.joints[j].q_ref;
    return Status::kOk;
  }
  std::uint32_t frame_counter() const { return frames_; }
  std::uint32_t missed_frames() const { return 0; }
  std::uint16_t model_joint_count() const { return model::kNjoints; }
  /// The same wrench on both wrist sensors from the next read() on [N; N m], sensor frame.
  void set_wrist_wrench(const double (&w)[6]) {
    for (int i = 0; i < 6; ++i) wrist_[i] = w[i];
  }

 private:
  std::uint32_t frames_ = 0;
  double q_[model::kNjoints] = {};
  double wrist_[6] = {};
};

/// One 5 ms tick of every task in TaskId order, without the executive (frame start t x 5 ms).
template <class App>
void run_tick(App& a, std::uint64_t t) {
  exec::FrameContext ctx{};
  ctx.tick = t;
  ctx.minor_index = static_cast<std::uint32_t>(t % 20);
  ctx.major_tick = ctx.minor_index == 0;
  ctx.frame_start = core::Nanoseconds(static_cast<std::int64_t>(t) * 5'000'000);
  for (int k = 0; k < exec::kTaskCount; ++k) (void)a.run_task(static_cast<exec::TaskId>(k), ctx);
}

}  // namespace cocarry::testing

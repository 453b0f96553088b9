#include "fw/comm/convert.hpp"

#include <cstring>

#include "fw/app/command.hpp"
#include "fw/comm/topics.hpp"
#include "fw/exec/frame_table.hpp"
#include "fw/model/robot.hpp"

namespace cocarry::comm {

// The IDL's sizes are the firmware's: one source of truth, checked here.
static_assert(cocarry_comm_kMaxJoints == hal::kMaxJoints, "IDL kMaxJoints != hal::kMaxJoints");
static_assert(cocarry_comm_kForceSensors == hal::kNumForceSensors, "IDL kForceSensors != hal::kNumForceSensors");
static_assert(cocarry_comm_kTasks == exec::kTaskCount, "IDL kTasks != exec::kTaskCount");
static_assert(cocarry_comm_kFootsteps == wpg::kMaxFootsteps, "IDL kFootsteps != wpg::kMaxFootsteps");
static_assert(cocarry_comm_kParams == app::kParamCount, "IDL kParams != app::kParamCount");
static_assert(model::kNjoints <= hal::kMaxJoints, "the model has more joints than a frame carries");

namespace {
template <typename T, std::size_t N>
void copy(const T (&src)[N], T (&dst)[N]) {
  std::memcpy(dst, src, sizeof(T) * N);
}
}  // namespace

void to_robot_state(const app::TelemetryRecord& r, cocarry_comm_RobotState& o) {
  o.tick = r.tick;
  o.stamp_ns = r.stamp_ns;
  o.n_joints = r.n_joints;
  copy(r.q, o.q);
  copy(r.qdot, o.qdot);
  copy(r.tau, o.tau);
  copy(r.base_pos, o.base_position);
  copy(r.base_quat, o.base_orientation);
  copy(r.base_twist, o.base_twist);
  copy(r.wrench, o.wrench);
  copy(r.imu_gyro, o.imu_gyro);
  copy(r.imu_accel, o.imu_accel);
  o.input_faults = r.input_faults;
}

void to_controller_state(const app::TelemetryRecord& r, cocarry_comm_ControllerState& o) {
  o.tick = r.tick;
  o.stamp_ns = r.stamp_ns;
  o.phase = static_cast<std::uint8_t>(r.phase);
  o.behaviour = r.behaviour;
  o.hold = r.hold;
  o.support = r.support;
  o.wbc_state = r.wbc_state;
  o.tick_status = r.tick_status;
  o.plan_status = r.plan_status;
  o.read_status = r.read_status;
  o.qp_iterations = r.qp_iterations;
  o.plan_sequence = r.plan_sequence;
  copy(r.com_ref, o.com_ref);
  copy(r.com_target, o.com_target);
  copy(r.com_est, o.com_est);
  copy(r.zmp_ref, o.zmp_ref);
  copy(r.zmp_meas, o.zmp_meas);
  copy(r.dcm_error, o.dcm_error);
  copy(r.h_ext, o.h_ext);
  copy(r.left_foot, o.left_foot);
  copy(r.right_foot, o.right_foot);
  o.n_footsteps = r.n_footsteps;
  copy(r.footstep_foot, o.footstep_foot);
  copy(r.footstep_pose, o.footstep_pose);
  copy(r.footstep_land_ns, o.footstep_land_ns);
  o.encoder_error = r.encoder_error;
  o.fsm_state = r.fsm_state;
  o.fsm_last_guard = r.fsm_last_guard;
  o.gripper = r.gripper;
  o.fsm_fault_mask = r.fsm_fault_mask;
  o.fsm_faults = r.fsm_faults;
  o.fsm_entry_tick = r.fsm_entry_tick;
  o.fsm_frame_error = r.fsm_frame_error;
  copy(r.hand_target, o.hand_target);
  copy(r.hand_pos, o.hand_pos);
  copy(r.object_est, o.object_est);
  o.command_sequence = r.command_sequence;
  o.command_kind = r.command_kind;
  o.command_status = r.command_status;
  o.commands_applied = r.commands_applied;
  o.param_revision = r.param_revision;
  o.param_pending = r.param_pending;
  copy(r.params, o.params);
}

builtin_interfaces_msg_dds__Time_ ros_time(std::int64_t ns) {
  if (ns < 0) ns = 0;
  builtin_interfaces_msg_dds__Time_ t;
  t.sec = static_cast<std::int32_t>(ns / 1'000'000'000);
  t.nanosec = static_cast<std::uint32_t>(ns % 1'000'000'000);
  return t;
}

Ros2Twins::Ros2Twins() {
  const int n = model::kNjoints;
  for (int j = 0; j < n; ++j) names_.emplace_back(model::robot::kTables.bodies[1 + j].joint);
  for (std::string& s : names_) name_ptrs_.push_back(s.data());
  position_.assign(n, 0.0);
  velocity_.assign(n, 0.0);
  effort_.assign(n, 0.0);
  joints_.header.frame_id = joints_frame_.data();
  joints_.name = {static_cast<std::uint32_t>(n), static_cast<std::uint32_t>(n), name_ptrs_.data(), false};
  joints_.position = {static_cast<std::uint32_t>(n), static_cast<std::uint32_t>(n), position_.data(), false};
  joints_.velocity = {static_cast<std::uint32_t>(n), static_cast<std::uint32_t>(n), velocity_.data(), false};
  joints_.effort = {static_cast<std::uint32_t>(n), static_cast<std::uint32_t>(n), effort_.data(), false};
  odom_.header.frame_id = odom_frame_.data();
  odom_.child_frame_id = base_frame_.data();
  // Covariances unknown: ROS's convention marks that with -1 on the diagonal's first element.
  odom_.pose.covariance[0] = -1.0;
  odom_.twist.covariance[0] = -1.0;
  for (int k = 0; k < hal::kNumForceSensors; ++k) {
    wrench_frames_[k] = wrench_frame_id(k);
    wrench_[k].header.frame_id = wrench_frames_[k].data();
  }
}

void Ros2Twins::fill(const app::TelemetryRecord& r) {
  const builtin_interfaces_msg_dds__Time_ t = ros_time(r.stamp_ns);
  joints_.header.stamp = t;
  for (std::size_t j = 0; j < position_.size(); ++j) {
    position_[j] = r.q[j];
    velocity_[j] = r.qdot[j];
    effort_[j] = r.tau[j];
  }
  odom_.header.stamp = t;
  odom_.pose.pose.position = {r.base_pos[0], r.base_pos[1], r.base_pos[2]};
  odom_.pose.pose.orientation = {r.base_quat[0], r.base_quat[1], r.base_quat[2], r.base_quat[3]};
  odom_.twist.twist.linear = {r.base_twist[0], r.base_twist[1], r.base_twist[2]};
  odom_.twist.twist.angular = {r.base_twist[3], r.base_twist[4], r.base_twist[5]};
  for (int k = 0; k < hal::kNumForceSensors; ++k) {
    wrench_[k].header.stamp = t;
    const double* w = r.wrench[k];
    wrench_[k].wrench.force = {w[0], w[1], w[2]};
    wrench_[k].wrench.torque = {w[3], w[4], w[5]};
  }
}

}  // namespace cocarry::comm

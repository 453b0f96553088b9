#pragma once
// Controller<Board, S> member definitions (see controller.hpp).
#include <algorithm>

#include "fw/core/spatial/rotation.hpp"

namespace cocarry::app {

template <class Board, typename S>
Status Controller<Board, S>::init(Board& board, const AppSettings<S>* settings) {
  board_ = &board;
  phase_ = Phase::kStartup;
  stop_reason_ = exec::SafeStopReason::kNone;
  command_ready_ = false;
  has_pending_ = false;
  for (int i = 0; i < kParamCount; ++i) param_pending_[i] = false;
  params_pending_ = false;
  if (board.model_joint_count() != kNj) return Status::kInvalidInput;
  if (!ok(model::build_robot_model(model_))) return Status::kInvalidInput;
  if (!ok(wbc::robot_standing_configuration(model_, data_, q0_))) return Status::kInvalidInput;
  if (settings != nullptr) {
    settings_ = *settings;
  } else if (!ok(robot_default_app_settings(model_, data_, q0_, settings_))) {
    return Status::kInvalidInput;
  }
  const Status v = settings_.validate();
  if (!ok(v)) return v;
  // The carrying task's body frame, if any, becomes the whole-body controller's grasp point 2.
  if (settings_.carry.enabled && !ok(assign_grasp_slots(settings_.carry.task, settings_.tick.wbc))) return Status::kInvalidInput;
  if (!ok(tick_.configure(model_, settings_.tick, q0_))) return Status::kInvalidInput;
  const Eigen::Quaternion<S> base0(q0_(6), q0_(3), q0_(4), q0_(5));
  if (!ok(estimator_.configure(model_, settings_.estimation, base0))) return Status::kInvalidInput;
  // Grasp targets (used only by the manipulation subtasks): where the hands are in q0.
  model::forward_kinematics(model_, data_, q0_);
  model::update_frame_placements(model_, data_);
  for (int i = 0; i < settings_.tick.wbc.n_grasp && i < wbc::kMaxGraspPoints; ++i) {
    manip_.grasp[i].R = data_.oRf[settings_.tick.wbc.grasp_frame[i]];
    manip_.grasp[i].p = data_.opf[settings_.tick.wbc.grasp_frame[i]];
  }
  manip_.object = manip_.grasp[0];
  const int hands[2] = {settings_.tick.wbc.grasp_frame[0], settings_.tick.wbc.grasp_frame[1]};
  const int body = settings_.tick.wbc.n_grasp > kBodySlot ? settings_.tick.wbc.grasp_frame[kBodySlot] : -1;
  if (!ok(carry_.configure(settings_.carry, model_, data_, q0_, hands, body))) return Status::kInvalidInput;
  ref_ = wpg::WpgReference<S>{};
  return Status::kOk;
}

template <class Board, typename S>
Status Controller<Board, S>::run_task(exec::TaskId id, const exec::FrameContext& ctx) {
  if (board_ == nullptr) return Status::kNotReady;
  switch (id) {
    case exec::TaskId::kBoardRead: return read(ctx);
    case exec::TaskId::kEstimation: return estimate();
    case exec::TaskId::kMode: return step_mode(ctx);
    case exec::TaskId::kWpg: return plan(ctx);
    case exec::TaskId::kWholeBody: return whole_body(ctx);
    case exec::TaskId::kBoardWrite: return write();
    case exec::TaskId::kTelemetry: return publish(ctx);
    case exec::TaskId::kCount: break;
  }
  return Status::kInvalidInput;
}

template <class Board, typename S>
void Controller<Board, S>::enter_safe_stop(exec::SafeStopReason why) {
  if (phase_ == Phase::kSafeStop) return;
  stop_reason_ = why;
  phase_ = Phase::kSafeStop;
  // The last command stays (position hold); its velocity is zeroed so the servos brake.
  qdot_cmd_.setZero();
}

template <class Board, typename S>
Status Controller<Board, S>::read(const exec::FrameContext& ctx) {
  apply_commands();  // the start of the tick: commands act on this tick's stages
  read_status_ = board_->read(frame_);
  faults_ = to_robot_sensors(frame_, sensors_);
  joint_health_.update(frame_, frame_.n_joints < kNj ? frame_.n_joints : kNj);
  if (phase_ == Phase::kStartup && faults_.joints == 0 && frame_.n_joints == kNj) {
    for (int j = 0; j < kNj; ++j) q_start_(j) = static_cast<S>(frame_.joints[j].q);
    ramp_start_ = ctx.frame_start;
    q_cmd_ = q_start_;
    qdot_cmd_.setZero();
    tau_ff_.setZero();
    command_ready_ = true;
    phase_ = Phase::kRamp;
  }
  return read_status_;
}

template <class Board, typename S>
void Controller<Board, S>::apply_commands() {
  CommandRecord c;
  for (std::uint32_t n = 0; n < kCommandCapacity && ok(commands_.pop(c)); ++n) {  // bounded: one ring's worth
    command_status_ = apply(c);
    last_command_ = c;
    ++commands_applied_;
  }
}

template <class Board, typename S>
Status Controller<Board, S>::apply(const CommandRecord& c) {
  const auto carry = [this](CarryRequest r) {
    if (!carry_.enabled()) return Status::kNotReady;  // no carrying FSM: scripted modes
    carry_request(r);
    return Status::kOk;
  };
  switch (c.kind) {
    case CommandKind::kStart: return carry(CarryRequest::kStart);
    case CommandKind::kPlace: return carry(CarryRequest::kPlace);
    case CommandKind::kReset: return carry(CarryRequest::kReset);
    case CommandKind::kRole:
      if (c.role == CommandRole::kLeader) return carry(CarryRequest::kLeader);
      if (c.role == CommandRole::kFollower) return carry(CarryRequest::kFollower);
      return Status::kInvalidInput;
    case CommandKind::kStop: return request_mode(ModeCommand{Behaviour::kStand, walking_.mode().hold, 0.0, 0.0, 0.0});
    case CommandKind::kMode: return request_mode(c.mode);
    case CommandKind::kAbort: enter_safe_stop(exec::SafeStopReason::kCommanded); return Status::kOk;
    case CommandKind::kParam: return set_parameter(c.param, c.value);
    case CommandKind::kCount: break;
  }
  return Status::kInvalidInput;
}

template <class Board, typename S>
Status Controller<Board, S>::estimate() {
  if (phase_ != Phase::kActive) return Status::kOk;
  bool contact[estim::kFeet];
  tick_.contacts(contact);
  const auto& w = tick_.controller().output();
  const estim::RobotStateEstimate<S>& e =
      estimator_.update(w.q, w.v, w.q_cmd, contact, sensors_, to_us(frame_.cycle.stamp));
  walking_.add_wrench(e.h_ext);
  return Status::kOk;
}

template <class Board, typename S>
Status Controller<Board, S>::step_mode(const exec::FrameContext& ctx) {
  if (phase_ != Phase::kActive) return Status::kOk;
  if (carry_.enabled()) {
    // The carrying FSM: one step per tick; its mode becomes the pending request when it differs
    // from the mode in force (applied in double support below, like any mode request).
    const wbc::TickOutput<S>& o = tick_.output();
    carry_.step(ctx.tick, model_, data_, tick_.controller().output().q, ref_, estimator_.output(),
                o.wbc_status == wbc::WbcStatus::kOk, joint_health_.ok());
    carry_.manipulation(manip_);
    if (carry_.posture_changed()) tick_.set_posture(carry_.posture(), carry_.posture_weight());
    const ModeCommand m = carry_.mode();
    if (!(m == walking_.mode()) && !(has_pending_ && m == pending_)) {
      if (ok(settings_.mode_limits.check(m))) {
        pending_ = m;
        has_pending_ = true;
      } else {
        ++rejected_requests_;
      }
    } else if (has_pending_ && m == walking_.mode()) {
      has_pending_ = false;  // the FSM went back to the mode in force
    }
  }
  if (!has_pending_) return Status::kOk;
  if (ref_.phase != wpg::SupportPhase::kDoubleSupport) return Status::kOk;  // wait for double support
  has_pending_ = false;
  return wpg::to_status(walking_.apply(pending_));
}

template <class Board, typename S>
Status Controller<Board, S>::activate(const exec::FrameContext& ctx) {
  model::forward_kinematics(model_, data_, q0_);
  model::update_frame_placements(model_, data_);
  wpg::FootPose<S> feet[2];
  for (int i = 0; i < 2; ++i) {
    const int f = settings_.tick.wbc.foot_frame[i];
    feet[i].x = data_.opf[f].x();
    feet[i].y = data_.opf[f].y();
    feet[i].yaw = core::yaw_of<S>(data_.oRf[f]);
  }
  plan_status_ = walking_.init(settings_.wpg, feet[0], feet[1], to_wpg_us(ctx.frame_start), settings_.initial_mode);
  if (plan_status_ != wpg::WpgStatus::kOk) return wpg::to_status(plan_status_);
  phase_ = Phase::kActive;
  return Status::kOk;
}

template <class Board, typename S>
Status Controller<Board, S>::plan(const exec::FrameContext& ctx) {
  if (phase_ == Phase::kRamp && ctx.major_tick) {
    const S elapsed = (ctx.frame_start - ramp_start_).template seconds<S>();
    if (elapsed >= settings_.ramp_time) return activate(ctx);  // init() plans once
    return Status::kOk;
  }
  if (phase_ != Phase::kActive) return Status::kOk;
  plan_status_ = walking_.plan(to_wpg_us(ctx.frame_start));
  return wpg::to_status(plan_status_);
}

template <class Board, typename S>
Status Controller<Board, S>::whole_body(const exec::FrameContext& ctx) {
  if (phase_ == Phase::kRamp) {
    // Smooth joint-space ramp (zero velocity at both ends), then hold q0 until activation.
    const S t = (ctx.frame_start - ramp_start_).template seconds<S>();
    const S s = settings_.ramp_time > S(0) ? std::clamp(t / settings_.ramp_time, S(0), S(1)) : S(1);
    const S a = s * s * (S(3) - S(2) * s);
    const S a_dot = settings_.ramp_time > S(0) && s < S(1) ? S(6) * s * (S(1) - s) / settings_.ramp_time : S(0);
    const JointVector dq = q0_.template tail<kNj>() - q_start_;
    q_cmd_ = q_start_ + a * dq;
    qdot_cmd_ = a_dot * dq;
    tau_ff_.setZero();
    return Status::kOk;
  }
  if (phase_ != Phase::kActive) return Status::kOk;
  walking_.sample(to_wpg_us(ctx.frame_start), ref_);
  // Run-time parameters wait for a double-support reference (the contact set does not change
  // there): the stabilizer's gains act in this tick, the WPG's at its next plan. One flag test
  // per tick otherwise (the tick's instruction count is a tracked figure).
  if (params_pending_ && ref_.phase == wpg::SupportPhase::kDoubleSupport) apply_pending_parameters();
  if (carry_.enabled()) free_com_height();
  const wbc::TickOutput<S>& out = tick_.update(ref_, estimator_.output(), manip_, fsm_state());
  q_cmd_ = out.q_cmd;
  qdot_cmd_ = out.qdot_cmd;
  tau_ff_ = settings_.torque_feedforward ? out.tau : JointVector::Zero();
  return out.status == wbc::TickStatus::kControllerFault || out.status == wbc::TickStatus::kNotConfigured
             ? Status::kNumericalFailure
             : Status::kOk;
}

template <class Board, typename S>
void Controller<Board, S>::free_com_height() {
  // The standing manipulation subtasks (pregrasp, squeeze, lift, place, release) move the CoM
  // height with the hands: its set point is the model's CoM plus half the hands' height error
  // (saturated), so the body goes down when the hands reach down. With the WPG's constant c_z the
  // QP straightened the legs to hold the CoM up and the hands stopped 4 cm above a 0.73 m table
  // top; with a set point that only followed the CoM, the CoM task (as heavy as the hand tasks)
  // still resisted every vertical acceleration and a placed table hung 2 cm above the floor.
  // While the object is held and walked, the height the lift left is kept (the held hands keep
  // theirs); without an object the offset returns to the WPG's c_z (LIPM) at kComHeightRate,
  // below the FSM's quasi-static speed.
  const wbc::WbcState s = carry_.wbc_state();
  const bool manipulating = s == wbc::WbcState::kPregrasp || s == wbc::WbcState::kRelease ||
                            s == wbc::WbcState::kSqueeze || s == wbc::WbcState::kHoldLift ||
                            s == wbc::WbcState::kHoldPlace;
  const S c_z = ref_.com_pos.z();
  const bool holding = carry_.output().hold;
  if (manipulating) {
    const S e = std::clamp(static_cast<S>(carry_.hand_height_error(manip_)), -kComHeightLead, kComHeightLead);
    com_z_offset_ = estimator_.output().com_model.z() + S(0.5) * e - c_z;
    ref_.com_vel.z() = S(0);
  } else if (holding) {
    ref_.com_vel.z() = S(0);  // carrying: the height the lift left (the held hands keep theirs)
  } else {
    // Not manipulating, not holding, once the task started (walking to the object, idle after the
    // release, safe stop): the WPG's c_z lowered by approach_crouch (0 by default): a grasp from
    // below walks in under the object and stays low under it once it is placed.
    const S target = carry_.started() ? -static_cast<S>(carry_.settings().approach_crouch) : S(0);
    const S step = kComHeightRate * settings_.tick.wbc.dt;
    const S d = std::clamp(target - com_z_offset_, -step, step);
    com_z_offset_ += d;
    ref_.com_vel.z() = d / settings_.tick.wbc.dt;
  }
  ref_.com_pos.z() = c_z + com_z_offset_;
  ref_.com_acc.z() = S(0);
}

template <class Board, typename S>
Status Controller<Board, S>::write() {
  if (!command_ready_) return Status::kNotReady;  // no valid state read yet: the servos stay as they are
  cmd_.stamp = frame_.cycle.stamp;
  cmd_.n_joints = static_cast<std::uint16_t>(kNj);
  cmd_.power_on = true;
  cmd_.clear_alarms = false;
  for (int j = 0; j < kNj; ++j) {
    const ServoGain g = servo_gain(model::robot::kTables, j);
    hal::JointCommand& c = cmd_.joints[j];
    c.q_ref = static_cast<double>(q_cmd_(j));
    c.qdot_ref = static_cast<double>(qdot_cmd_(j));
    c.tau_ff = static_cast<double>(tau_ff_(j));
    c.kp = g.kp;
    c.kd = g.kd;
    c.mode = hal::ControlMode::kPosition;
    c.servo_on = true;
  }
  return board_->write(cmd_);
}

template <class Board, typename S>
Status Controller<Board, S>::publish(const exec::FrameContext& ctx) {
  TelemetryRecord& r = record_;
  r.tick = ctx.tick;
  r.stamp_ns = ctx.frame_start.count();
  r.phase = phase_;
  r.behaviour = static_cast<std::uint8_t>(walking_.mode().behaviour);
  r.hold = walking_.mode().hold;
  r.read_status = static_cast<std::uint8_t>(read_status_);
  r.input_faults = static_cast<std::uint16_t>(faults_.joints + faults_.ft + faults_.imu);
  r.bus = frame_.health;
  r.joints_lost = joint_health_.lost();
  r.joints_alarmed = joint_health_.alarmed();
  if (phase_ == Phase::kActive || phase_ == Phase::kSafeStop) {
    const estim::RobotStateEstimate<S>& e = estimator_.output();
    const wbc::TickOutput<S>& o = tick_.output();
    r.support = static_cast<std::uint8_t>(ref_.phase);
    r.wbc_state = static_cast<std::uint8_t>(o.state);
    r.tick_status = static_cast<std::uint8_t>(o.status);
    r.plan_status = static_cast<std::uint8_t>(plan_status_);
    r.plan_sequence = ref_.plan_sequence;
    r.qp_iterations = static_cast<std::uint16_t>(tick_.controller().output().qp_info.iterations);
    for (int i = 0; i < 3; ++i) {
      r.com_ref[i] = static_cast<double>(ref_.com_pos(i));
      r.com_target[i] = static_cast<double>(o.com_target(i));
      r.com_est[i] = static_cast<double>(e.com(i));
    }
    for (int i = 0; i < 2; ++i) {
      r.zmp_ref[i] = static_cast<double>(ref_.zmp(i));
      r.zmp_meas[i] = static_cast<double>(e.zmp(i));
      r.dcm_error[i] = static_cast<double>(o.dcm_error(i));
    }
    for (int i = 0; i < 6; ++i) r.h_ext[i] = static_cast<double>(e.h_ext(i));
    const wpg::FootPose<S>* feet[2] = {&ref_.left_foot, &ref_.right_foot};
    double* dst[2] = {r.left_foot, r.right_foot};
    for (int f = 0; f < 2; ++f) {
      dst[f][0] = static_cast<double>(feet[f]->x);
      dst[f][1] = static_cast<double>(feet[f]->y);
      dst[f][2] = static_cast<double>(feet[f]->yaw);
    }
    r.n_footsteps = ref_.next_step_count <= wpg::kMaxFootsteps ? ref_.next_step_count : wpg::kMaxFootsteps;
    for (int k = 0; k < wpg::kMaxFootsteps; ++k) {
      const bool valid = k < r.n_footsteps;
      const wpg::Footstep<S>& f = ref_.next_steps[k];
      r.footstep_foot[k] = valid ? static_cast<std::uint8_t>(f.foot) : 0;
      r.footstep_pose[k][0] = valid ? static_cast<double>(f.pose.x) : 0.0;
      r.footstep_pose[k][1] = valid ? static_cast<double>(f.pose.y) : 0.0;
      r.footstep_pose[k][2] = valid ? static_cast<double>(f.pose.yaw) : 0.0;
      r.footstep_land_ns[k] = valid ? f.land_time_us * 1000 : 0;
    }
    r.encoder_error = static_cast<double>(e.encoder_error);
  }
  if (carry_.enabled() && (phase_ == Phase::kActive || phase_ == Phase::kSafeStop)) {
    const fsm::FsmOutput& f = carry_.output();
    r.fsm_state = static_cast<std::uint8_t>(f.state);
    r.fsm_last_guard = static_cast<std::uint8_t>(f.last_guard);
    r.gripper = carry_.gripper();
    r.fsm_fault_mask = f.faults.active_mask;
    r.fsm_faults = f.faults.total();
    r.fsm_entry_tick = f.state_entry_tick;
    r.fsm_frame_error = carry_.frame_error();
    for (int i = 0; i < 3; ++i) {
      r.anchor_target[i] = static_cast<double>(manip_.object.p(i));
      r.object_est[i] = carry_.inputs().object.position(i);
    }
    for (int h = 0; h < 2; ++h)
      for (int i = 0; i < 3; ++i) {
        r.hand_target[h][i] = static_cast<double>(manip_.grasp[h].p(i));
        r.hand_pos[h][i] = carry_.hand_position(h)(i);
      }
  }
  r.n_joints = frame_.n_joints <= hal::kMaxJoints ? frame_.n_joints : hal::kMaxJoints;
  for (int j = 0; j < r.n_joints; ++j) {
    r.q[j] = frame_.joints[j].q;
    r.qdot[j] = frame_.joints[j].qdot;
    r.tau[j] = frame_.joints[j].tau_valid ? frame_.joints[j].tau : 0.0;
  }
  for (int k = 0; k < hal::kNumForceSensors; ++k)
    for (int i = 0; i < 6; ++i) r.wrench[k][i] = frame_.ft[k].wrench[i];
  for (int i = 0; i < 3; ++i) {
    r.imu_gyro[i] = frame_.imu.gyro[i];
    r.imu_accel[i] = frame_.imu.accel[i];
  }
  if (phase_ == Phase::kActive || phase_ == Phase::kSafeStop) {
    const auto& w = tick_.controller().output();
    for (int i = 0; i < 3; ++i) r.base_pos[i] = static_cast<double>(w.q(i));
    for (int i = 0; i < 4; ++i) r.base_quat[i] = static_cast<double>(w.q(3 + i));
    for (int i = 0; i < 6; ++i) r.base_twist[i] = static_cast<double>(w.v(i));
  }
  r.command_sequence = last_command_.sequence;
  r.command_kind = static_cast<std::uint8_t>(last_command_.kind);
  r.command_status = static_cast<std::uint8_t>(command_status_);
  r.commands_applied = commands_applied_;
  r.param_revision = param_revision_;
  r.param_pending = 0;
  for (int i = 0; i < kParamCount; ++i) {
    r.params[i] = parameter(static_cast<ParamId>(i));
    if (param_pending_[i]) r.param_pending = static_cast<std::uint16_t>(r.param_pending | (1u << i));
  }
  if (!ok(ring_.push(r))) ++telemetry_dropped_;
  return Status::kOk;
}

}  // namespace cocarry::app

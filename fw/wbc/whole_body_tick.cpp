// The whole-body stage: stabilizer -> WBC QP (see whole_body_tick.hpp).
#include "fw/wbc/whole_body_tick.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "fw/core/spatial/rotation.hpp"
#include "fw/core/spatial/yaw.hpp"

namespace cocarry::wbc {

namespace {

constexpr bool is_walking_family(WbcState s) {
  return s == WbcState::kDoubleSupport || s == WbcState::kLeftSingleSupport || s == WbcState::kRightSingleSupport;
}
constexpr bool is_holding_walk_family(WbcState s) {
  return s == WbcState::kHoldDoubleSupport || s == WbcState::kHoldLeftSingleSupport ||
         s == WbcState::kHoldRightSingleSupport;
}

}  // namespace

template <typename S>
Status TickSettings<S>::validate() const {
  return ok(wbc.validate()) && ok(stabilizer.validate()) ? Status::kOk : Status::kInvalidInput;
}

template <typename S>
Status robot_default_tick_settings(TickSettings<S>& s) {
  const Status st = robot_default_settings(s.wbc);
  if (!ok(st)) return st;
  // Position-level contact drift correction on (critically damped, 400 1/s^2): the tick runs for
  // hours, the second-order drift of eq. 35 (~2e-5 m per second of motion) must not sum.
  s.wbc.contact_position_gain = S(400);
  s.wbc.contact_velocity_damping = S(40);
  return Status::kOk;
}

template <typename S>
WbcState WholeBodyTick<S>::select_state(WbcState fsm_state, wpg::SupportPhase phase) {
  const bool hold = is_holding_walk_family(fsm_state);
  if (!hold && !is_walking_family(fsm_state)) return fsm_state;
  switch (phase) {
    case wpg::SupportPhase::kLeftSingleSupport:
      return hold ? WbcState::kHoldLeftSingleSupport : WbcState::kLeftSingleSupport;
    case wpg::SupportPhase::kRightSingleSupport:
      return hold ? WbcState::kHoldRightSingleSupport : WbcState::kRightSingleSupport;
    case wpg::SupportPhase::kDoubleSupport: break;
  }
  return hold ? WbcState::kHoldDoubleSupport : WbcState::kDoubleSupport;
}

template <typename S>
Status WholeBodyTick<S>::configure(const ModelT& model, const TickSettings<S>& settings, const ConfigVector& q0) {
  configured_ = false;
  out_ = TickOutput<S>{};
  if (!ok(settings.validate())) return Status::kInvalidInput;
  Status s = wbc_.configure(model, settings.wbc, q0);
  if (!ok(s)) return s;
  if (!ok(stabilizer_.configure(settings.stabilizer))) return Status::kInvalidInput;
  model_ = &model;
  settings_ = settings;
  model::forward_kinematics(model, data_, q0);
  model::update_frame_placements(model, data_);
  const S yaw0 = core::mean_yaw(core::yaw_of<S>(data_.oRf[settings.wbc.foot_frame[0]]),
                          core::yaw_of<S>(data_.oRf[settings.wbc.foot_frame[1]]));
  torso_in_feet_ = core::rotation_z<S>(-yaw0) * data_.oRf[settings.wbc.torso_frame];
  wref_ = typename Controller::References{};
  wref_.posture = q0.template tail<Controller::kNj>();
  fsm_state_ = WbcState::kDoubleSupport;
  st_in_ = StabilizerInput<S>{};
  out_.q_cmd = wbc_.output().q_cmd;
  out_.status = TickStatus::kOk;
  configured_ = true;
  return Status::kOk;
}

template <typename S>
void WholeBodyTick<S>::build_references(const wpg::WpgReference<S>& ref, const estim::RobotStateEstimate<S>& est,
                                        const ManipulationReference<S>& manip, const StabilizerOutput<S>& st) {
  wref_.com = st.com_ref;
  wref_.com_vel = st.com_vel_ref;
  wref_.com_acc = st.com_acc_ref;
  // Torso: q0's orientation relative to the feet, turned with the feet's mean yaw, then the
  // stabilizer's roll/pitch correction (in the feet's yaw frame).
  const S yaw = core::mean_yaw(ref.left_foot.yaw, ref.right_foot.yaw);
  Mat3 torso = core::rotation_z<S>(yaw) * torso_in_feet_;
  if (st.torso_correction.x() != S(0) || st.torso_correction.y() != S(0)) {
    const Mat3 Ry = core::rotation_z<S>(yaw);
    const Mat3 corr = (Eigen::AngleAxis<S>(st.torso_correction.x(), Vec3::UnitX()) *
                       Eigen::AngleAxis<S>(st.torso_correction.y(), Vec3::UnitY()))
                          .toRotationMatrix();
    torso = Ry * corr * Ry.transpose() * torso;
  }
  wref_.torso_R = torso;
  if (ref.swing.active) {
    wref_.swing_pos = ref.swing.pos;
    wref_.swing_vel = ref.swing.vel;
    wref_.swing_pos.template head<2>() += st.swing_correction;
    wref_.swing_vel.template head<2>() += st.swing_correction_vel;
    wref_.swing_acc = ref.swing.acc;
    wref_.swing_yaw = ref.swing.yaw;
    wref_.swing_yaw_rate = ref.swing.yaw_rate;
  }
  for (int i = 0; i < kMaxGraspPoints; ++i) {
    wref_.grasp[i] = manip.grasp[i];
    // The guarded move (eq. 47) stops on this force: one frame's spike (an impact, a wrong but
    // valid sample: the fault campaign's +/-500 N for 5 ms) latched it with the hand short of its
    // handle. Only this consumer is filtered: the follower's impedance and the WPG take the raw
    // wrench (a 5 ms lag there destabilised follow_partner's stiff partner loop).
    wref_.grasp_force[i] = i < 2 ? grasp_force_filter_[i].update(est.hand_force[i]) : S(0);
    wref_.grasp_external_force[i] = i < 2 ? est.hand_force_world[i] : Vec3::Zero();
  }
  wref_.object = manip.object;
  wref_.object_height = manip.object_height;
}

template <typename S>
const TickOutput<S>& WholeBodyTick<S>::update(const wpg::WpgReference<S>& ref, const estim::RobotStateEstimate<S>& est,
                                              const ManipulationReference<S>& manip, WbcState fsm_state) {
  if (!configured_) {
    out_.status = TickStatus::kNotConfigured;
    return out_;
  }
  ++out_.tick;
  bool bad_state = false;
  if (static_cast<int>(fsm_state) < static_cast<int>(WbcState::kCount)) {
    fsm_state_ = fsm_state;
  } else {
    bad_state = true;  // keep the previous FSM state
  }
  const WbcState solve_state = select_state(fsm_state_, ref.phase);
  // The estimator's inputs: the tilt-corrected CoM state, the measured ZMP and tilt.
  st_in_.com = est.com;
  st_in_.com_vel = est.com_vel;
  st_in_.zmp_measured = est.zmp.template head<2>();
  st_in_.zmp_valid = est.zmp_valid();
  st_in_.tilt_measured = est.tilt_measured;
  st_in_.tilt_model = est.tilt_model;
  st_in_.attitude_valid = est.attitude_valid();
  // solve_state comes from select_state() of a state checked above, so set_state() cannot refuse it.
  if (solve_state != wbc_.state()) static_cast<void>(wbc_.set_state(solve_state));
  out_.state = solve_state;

  st_in_.com_ref = ref.com_pos;
  st_in_.com_vel_ref = ref.com_vel;
  st_in_.com_acc_ref = ref.com_acc;
  st_in_.zmp_ref = ref.zmp;
  st_in_.swing_active = ref.swing.active;
  st_in_.swing_phase = ref.swing.phase;
  const StabilizerOutput<S>& st = stabilizer_.update(st_in_);
  out_.stabilizer_status = st.status;
  out_.dcm_error = st.dcm_error;
  out_.zmp_correction = st.zmp_correction;
  out_.swing_correction = st.swing_correction;
  build_references(ref, est, manip, st);
  out_.com_target = wref_.com;

  const typename Controller::Output& w = wbc_.update(wref_);
  out_.q_cmd = w.q_cmd;
  out_.qdot_cmd = w.qdot_cmd;
  out_.tau = w.tau;
  out_.wbc_status = w.status;
  const bool sensors_ok = est.all_ok();
  out_.status = w.status != WbcStatus::kOk ? TickStatus::kControllerFault
                : bad_state                ? TickStatus::kInvalidInput
                : !sensors_ok              ? TickStatus::kSensorFault
                                           : TickStatus::kOk;
  return out_;
}

template struct TickSettings<double>;
template struct TickSettings<float>;
template class WholeBodyTick<double>;
template class WholeBodyTick<float>;
template Status robot_default_tick_settings<double>(TickSettings<double>&);
template Status robot_default_tick_settings<float>(TickSettings<float>&);

}  // namespace cocarry::wbc

// The firmware whole-body tick: estim -> stabilizer -> WBC QP (see whole_body_tick.hpp).
#include "fw/wbc/whole_body_tick.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "fw/estim/sample_check.hpp"

namespace cocarry::wbc {

namespace {

template <typename S>
Eigen::Matrix<S, 3, 3> yaw_rotation(S yaw) {
  const S c = std::cos(yaw), s = std::sin(yaw);
  Eigen::Matrix<S, 3, 3> R;
  R << c, -s, S(0), s, c, S(0), S(0), S(0), S(1);
  return R;
}

template <typename S>
S yaw_of(const Eigen::Matrix<S, 3, 3>& R) {
  return std::atan2(R(1, 0), R(0, 0));
}

/// Mean of two yaws, the shorter way round.
template <typename S>
S mean_yaw(S a, S b) {
  const S pi = S(3.14159265358979323846);
  S d = b - a;
  while (d > pi) d -= S(2) * pi;
  while (d < -pi) d += S(2) * pi;
  return a + S(0.5) * d;
}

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
  if (!ok(wbc.validate()) || !ok(stabilizer.validate()) || !ok(zmp.validate()) || !ok(attitude.validate()) ||
      !ok(wrench.validate())) {
    return Status::kInvalidInput;
  }
  if (!(encoder_tolerance > S(0)) || !std::isfinite(encoder_tolerance)) return Status::kInvalidInput;
  if (wrench.n_sensors > 2 || wrench.n_sensors > wbc.n_grasp) return Status::kInvalidInput;
  return Status::kOk;
}

template <typename S>
Status robot_default_tick_settings(TickSettings<S>& s) {
  const Status st = robot_default_settings(s.wbc);
  if (!ok(st)) return st;
  // Position-level contact drift correction on (critically damped, 400 1/s^2): the tick runs for
  // hours, the second-order drift of eq. 35 (~2e-5 m per second of motion) must not sum.
  s.wbc.contact_position_gain = S(400);
  s.wbc.contact_velocity_damping = S(40);
  const model::RobotTables& t = model::robot::kTables;
  s.ankle_sensor_frame[0] = model::find_frame(t, "LeftFootForceSensor");
  s.ankle_sensor_frame[1] = model::find_frame(t, "RightFootForceSensor");
  s.wrist_sensor_frame[0] = model::find_frame(t, "RightWristForceSensor");
  s.wrist_sensor_frame[1] = model::find_frame(t, "LeftWristForceSensor");
  for (int f : {s.ankle_sensor_frame[0], s.ankle_sensor_frame[1], s.wrist_sensor_frame[0], s.wrist_sensor_frame[1]}) {
    if (f < 0) return Status::kInvalidInput;
  }
  s.wrench.n_sensors = 2;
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
  auto frame_ok = [&](int f) { return f >= 0 && f < model.nframes; };
  for (int i = 0; i < kFeet; ++i) {
    if (!frame_ok(settings.ankle_sensor_frame[i])) return Status::kInvalidInput;
  }
  for (int i = 0; i < settings.wrench.n_sensors; ++i) {
    if (!frame_ok(settings.wrist_sensor_frame[i])) return Status::kInvalidInput;
  }
  Status s = wbc_.configure(model, settings.wbc, q0);
  if (!ok(s)) return s;
  const Eigen::Quaternion<S> base(q0(6), q0(3), q0(4), q0(5));
  if (!ok(stabilizer_.configure(settings.stabilizer)) || !ok(zmp_.configure(settings.zmp)) ||
      !ok(attitude_.configure(settings.attitude, base.normalized())) || !ok(wrench_.configure(settings.wrench))) {
    return Status::kInvalidInput;
  }
  model_ = &model;
  settings_ = settings;
  model::forward_kinematics(model, data_, q0);
  model::update_frame_placements(model, data_);
  const S yaw0 = mean_yaw(yaw_of<S>(data_.oRf[settings.wbc.foot_frame[0]]), yaw_of<S>(data_.oRf[settings.wbc.foot_frame[1]]));
  torso_in_feet_ = yaw_rotation<S>(-yaw0) * data_.oRf[settings.wbc.torso_frame];
  wref_ = typename Controller::References{};
  wref_.posture = q0.template tail<Controller::kNj>();
  fsm_state_ = WbcState::kDoubleSupport;
  tilt_error_.setZero();
  st_in_ = StabilizerInput<S>{};
  out_.q_cmd = wbc_.output().q_cmd;
  out_.status = TickStatus::kOk;
  configured_ = true;
  return Status::kOk;
}

template <typename S>
void WholeBodyTick<S>::estimate(const SensorReadings<S>& sensors, std::uint64_t now_us) {
  const ModelT& m = *model_;
  const typename Controller::Output& w = wbc_.output();
  // Model state of the previous tick: sensor frames, CoM and its velocity (one forward pass).
  model::center_of_mass(m, data_, w.q, w.v);
  model::update_frame_placements(m, data_);
  estim::FramePose<S> ankle[kFeet], wrist[2];
  for (int i = 0; i < kFeet; ++i) {
    ankle[i].rotation = data_.oRf[settings_.ankle_sensor_frame[i]];
    ankle[i].position = data_.opf[settings_.ankle_sensor_frame[i]];
  }
  for (int i = 0; i < settings_.wrench.n_sensors; ++i) {
    wrist[i].rotation = data_.oRf[settings_.wrist_sensor_frame[i]];
    wrist[i].position = data_.opf[settings_.wrist_sensor_frame[i]];
  }
  const estim::ZmpEstimate<S>& z = zmp_.update(sensors.ankle, ankle, now_us);
  const estim::AttitudeEstimate<S>& a = attitude_.update(sensors.imu, now_us);
  const Vec3 com = data_.com, com_vel = data_.vcom;
  const estim::ExternalWrench<S>& h = wrench_.update(sensors.wrist, wrist, com, now_us);

  // Measured minus model base tilt (held while the IMU is faulty: no jump in c_est).
  const Eigen::Quaternion<S> qm(w.q(6), w.q(3), w.q(4), w.q(5));
  const Vec3 rpy_model = estim::roll_pitch_yaw<S>(qm);
  if (ok(a.status)) {
    const Vec3 rpy_meas = estim::roll_pitch_yaw<S>(a.orientation);
    tilt_error_ = rpy_meas.template head<2>() - rpy_model.template head<2>();
  }
  // Tilt-corrected CoM about the support point (small angles, world axes).
  const SubtaskConfig& cfg = subtask(out_.state);
  const Vec3& pl = data_.opf[settings_.wbc.foot_frame[0]];
  const Vec3& pr = data_.opf[settings_.wbc.foot_frame[1]];
  const Vec3 support = cfg.contact[0] && !cfg.contact[1]   ? pl
                       : cfg.contact[1] && !cfg.contact[0] ? pr
                                                           : Vec3(S(0.5) * (pl + pr));
  const Vec3 d = yaw_rotation<S>(rpy_model.z()) * Vec3(tilt_error_.x(), tilt_error_.y(), S(0));
  const Vec3 offset = d.cross(com - support);
  // Its rate from the gyro (a rate sensor: no differentiation of the attitude estimate):
  // d_dot = horizontal part of (w_measured - w_model), world axes.
  Vec3 d_dot = Vec3::Zero();
  if (ok(a.status)) {
    const Vec3 w_meas = a.orientation.toRotationMatrix() * a.angular_velocity;
    const Vec3 w_model = qm.normalized().toRotationMatrix() * Vec3(w.v.template segment<3>(3));
    d_dot = w_meas - w_model;
    d_dot.z() = S(0);
  }
  const Vec3 offset_rate = d_dot.cross(com - support) + d.cross(com_vel);

  st_in_.com = com + offset;
  st_in_.com_vel = com_vel + offset_rate;
  st_in_.zmp_measured = z.zmp.template head<2>();
  st_in_.zmp_valid = ok(z.status);
  st_in_.tilt_measured = rpy_model.template head<2>() + tilt_error_;
  st_in_.tilt_model = rpy_model.template head<2>();
  st_in_.attitude_valid = ok(a.status);

  // Encoders: validated and compared with the previous command, not fed back.
  S err = S(0);
  Status enc = estim::all_finite(sensors.encoders) ? Status::kOk : Status::kInvalidInput;
  if (ok(enc)) {
    for (int j = 0; j < Controller::kNj; ++j) err = std::max(err, std::abs(sensors.encoders(j) - w.q_cmd(j)));
    if (err > settings_.encoder_tolerance) enc = Status::kOutOfRange;
    if (ok(enc) && estim::is_stale(sensors.encoder_stamp_us, now_us, settings_.encoder_timeout_us)) enc = Status::kStale;
  }
  out_.encoder_error = err;
  out_.encoder_status = enc;
  out_.zmp_status = z.status;
  out_.attitude_status = a.status;
  out_.wrench_status = h.status;
  out_.zmp_measured = z.zmp;
  out_.com_estimated = st_in_.com;
  out_.h_ext = h.h_ext;
  out_.h_partner = h.h_partner;
}

template <typename S>
void WholeBodyTick<S>::build_references(const wpg::WpgReference<S>& ref, const ManipulationReference<S>& manip,
                                        const StabilizerOutput<S>& st) {
  wref_.com = st.com_ref;
  wref_.com_vel = st.com_vel_ref;
  wref_.com_acc = st.com_acc_ref;
  // Torso: q0's orientation relative to the feet, turned with the feet's mean yaw, then the
  // stabilizer's roll/pitch correction (in the feet's yaw frame).
  const S yaw = mean_yaw(ref.left_foot.yaw, ref.right_foot.yaw);
  Mat3 torso = yaw_rotation<S>(yaw) * torso_in_feet_;
  if (st.torso_correction.x() != S(0) || st.torso_correction.y() != S(0)) {
    const Mat3 Ry = yaw_rotation<S>(yaw);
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
    wref_.grasp_force[i] = i < settings_.wrench.n_sensors ? wrench_.hand_force(i).norm() : S(0);
  }
  wref_.object = manip.object;
}

template <typename S>
const TickOutput<S>& WholeBodyTick<S>::update(const wpg::WpgReference<S>& ref, const SensorReadings<S>& sensors,
                                              const ManipulationReference<S>& manip, WbcState fsm_state,
                                              std::uint64_t now_us) {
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
  estimate(sensors, now_us);  // with the contact set of the previous tick (the model state's)
  if (solve_state != wbc_.state()) wbc_.set_state(solve_state);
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
  build_references(ref, manip, st);
  out_.com_target = wref_.com;

  const typename Controller::Output& w = wbc_.update(wref_);
  out_.q_cmd = w.q_cmd;
  out_.qdot_cmd = w.qdot_cmd;
  out_.wbc_status = w.status;
  const bool sensors_ok = ok(out_.zmp_status) && ok(out_.attitude_status) && ok(out_.wrench_status) &&
                          ok(out_.encoder_status);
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

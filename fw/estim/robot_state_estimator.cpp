// The estimation stage of the 5 ms tick (see robot_state_estimator.hpp).
#include "fw/estim/robot_state_estimator.hpp"

#include <algorithm>
#include <cmath>

#include "boards/hal/firmware_target.hpp"
#include "fw/core/spatial/rotation.hpp"
#include "fw/estim/sample_check.hpp"

namespace cocarry::estim {

template <typename S>
Status RobotStateSettings<S>::validate() const {
  if (!ok(zmp.validate()) || !ok(attitude.validate()) || !ok(wrench.validate())) return Status::kInvalidInput;
  if (!(encoder_tolerance > S(0)) || !std::isfinite(encoder_tolerance)) return Status::kInvalidInput;
  if (wrench.n_sensors < 0 || wrench.n_sensors > 2) return Status::kInvalidInput;
  return Status::kOk;
}

template <typename S>
Status robot_default_state_settings(RobotStateSettings<S>& s) {
  const model::RobotTables& t = model::robot::kTables;
  s.foot_frame[0] = model::find_frame(t, "LeftFoot");
  s.foot_frame[1] = model::find_frame(t, "RightFoot");
  // The sensor frames are the firmware target's (boards/hal/targets): feet [left, right], wrists of
  // grasp points 1 (right hand) and 2 (left hand).
  const hal::TargetConfig& target = hal::kFirmwareTarget;
  s.ankle_sensor_frame[0] = model::find_frame(t, target.frame(hal::ankle_sensor(hal::Side::kLeft)));
  s.ankle_sensor_frame[1] = model::find_frame(t, target.frame(hal::ankle_sensor(hal::Side::kRight)));
  s.wrist_sensor_frame[0] = model::find_frame(t, target.frame(hal::wrist_sensor(hal::Side::kRight)));
  s.wrist_sensor_frame[1] = model::find_frame(t, target.frame(hal::wrist_sensor(hal::Side::kLeft)));
  for (int f : {s.foot_frame[0], s.foot_frame[1], s.ankle_sensor_frame[0], s.ankle_sensor_frame[1],
                s.wrist_sensor_frame[0], s.wrist_sensor_frame[1]}) {
    if (f < 0) return Status::kInvalidInput;
  }
  s.wrench.n_sensors = 2;
  return Status::kOk;
}

template <typename S>
Status RobotStateEstimator<S>::configure(const ModelT& model, const RobotStateSettings<S>& settings,
                                         const Eigen::Quaternion<S>& base0) {
  model_ = nullptr;
  out_ = RobotStateEstimate<S>{};
  if (!ok(settings.validate())) return Status::kInvalidInput;
  auto frame_ok = [&](int f) { return f >= 0 && f < model.nframes; };
  for (int i = 0; i < kFeet; ++i) {
    if (!frame_ok(settings.foot_frame[i]) || !frame_ok(settings.ankle_sensor_frame[i])) return Status::kInvalidInput;
  }
  for (int i = 0; i < settings.wrench.n_sensors; ++i) {
    if (!frame_ok(settings.wrist_sensor_frame[i])) return Status::kInvalidInput;
  }
  if (!ok(zmp_.configure(settings.zmp)) || !ok(attitude_.configure(settings.attitude, base0.normalized())) ||
      !ok(wrench_.configure(settings.wrench))) {
    return Status::kInvalidInput;
  }
  settings_ = settings;
  tilt_error_.setZero();
  model_ = &model;
  return Status::kOk;
}

template <typename S>
const RobotStateEstimate<S>& RobotStateEstimator<S>::update(const ConfigVector& q, const TangentVector& v,
                                                            const JointVector& q_cmd, const bool (&contact)[kFeet],
                                                            const RobotSensors<S>& sensors, std::uint64_t now_us) {
  if (model_ == nullptr) return out_;
  const ModelT& m = *model_;
  // Model state of the previous tick: sensor frames, CoM and its velocity (one forward pass).
  model::center_of_mass(m, data_, q, v);
  model::update_frame_placements(m, data_);
  FramePose<S> ankle[kFeet], wrist[2];
  for (int i = 0; i < kFeet; ++i) {
    ankle[i].rotation = data_.oRf[settings_.ankle_sensor_frame[i]];
    ankle[i].position = data_.opf[settings_.ankle_sensor_frame[i]];
  }
  for (int i = 0; i < settings_.wrench.n_sensors; ++i) {
    wrist[i].rotation = data_.oRf[settings_.wrist_sensor_frame[i]];
    wrist[i].position = data_.opf[settings_.wrist_sensor_frame[i]];
  }
  const ZmpEstimate<S>& z = zmp_.update(sensors.ankle, ankle, now_us);
  const AttitudeEstimate<S>& a = attitude_.update(sensors.imu, now_us);
  const Vec3 com = data_.com, com_vel = data_.vcom;
  const ExternalWrench<S>& h = wrench_.update(sensors.wrist, wrist, com, now_us);

  // Measured minus model base tilt (held while the IMU is faulty: no jump in c_est).
  const Eigen::Quaternion<S> qm(q(6), q(3), q(4), q(5));
  const Vec3 rpy_model = roll_pitch_yaw<S>(qm);
  if (ok(a.status)) {
    const Vec3 rpy_meas = roll_pitch_yaw<S>(a.orientation);
    tilt_error_ = rpy_meas.template head<2>() - rpy_model.template head<2>();
  }
  // Tilt-corrected CoM about the support point (small angles, world axes).
  const Vec3& pl = data_.opf[settings_.foot_frame[0]];
  const Vec3& pr = data_.opf[settings_.foot_frame[1]];
  const Vec3 support = contact[0] && !contact[1] ? pl : contact[1] && !contact[0] ? pr : Vec3(S(0.5) * (pl + pr));
  const Vec3 d = core::rotation_z<S>(rpy_model.z()) * Vec3(tilt_error_.x(), tilt_error_.y(), S(0));
  const Vec3 offset = d.cross(com - support);
  // Its rate from the gyro (a rate sensor: no differentiation of the attitude estimate):
  // d_dot = horizontal part of (w_measured - w_model), world axes.
  Vec3 d_dot = Vec3::Zero();
  if (ok(a.status)) {
    const Vec3 w_meas = a.orientation.toRotationMatrix() * a.angular_velocity;
    const Vec3 w_model = qm.normalized().toRotationMatrix() * Vec3(v.template segment<3>(3));
    d_dot = w_meas - w_model;
    d_dot.z() = S(0);
  }
  out_.com_model = com;
  out_.com = com + offset;
  out_.com_vel = com_vel + d_dot.cross(com - support) + d.cross(com_vel);
  out_.zmp = z.zmp;
  out_.tilt_measured = rpy_model.template head<2>() + tilt_error_;
  out_.tilt_model = rpy_model.template head<2>();
  out_.h_ext = h.h_ext;
  out_.h_partner = h.h_partner;
  for (int i = 0; i < 2; ++i) {
    out_.hand_force_world[i] = i < settings_.wrench.n_sensors ? wrench_.hand_force(i) : Vec3::Zero();
    out_.hand_force[i] = out_.hand_force_world[i].norm();
  }

  // Encoders: validated and compared with the previous command, not fed back.
  S err = S(0);
  Status enc = all_finite(sensors.encoders) ? Status::kOk : Status::kInvalidInput;
  if (ok(enc)) {
    for (int j = 0; j < model::kNjoints; ++j) err = std::max(err, std::abs(sensors.encoders(j) - q_cmd(j)));
    if (err > settings_.encoder_tolerance) enc = Status::kOutOfRange;
    if (ok(enc) && is_stale(sensors.encoder_stamp_us, now_us, settings_.encoder_timeout_us)) enc = Status::kStale;
  }
  out_.encoder_error = err;
  out_.encoder_status = enc;
  out_.zmp_status = z.status;
  out_.attitude_status = a.status;
  out_.wrench_status = h.status;
  out_.stamp_us = now_us;
  return out_;
}

template struct RobotStateSettings<double>;
template struct RobotStateSettings<float>;
template class RobotStateEstimator<double>;
template class RobotStateEstimator<float>;
template Status robot_default_state_settings<double>(RobotStateSettings<double>&);
template Status robot_default_state_settings<float>(RobotStateSettings<float>&);

}  // namespace cocarry::estim

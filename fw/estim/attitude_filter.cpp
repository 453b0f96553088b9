#include "fw/estim/attitude_filter.hpp"

#include <algorithm>
#include <cmath>

#include "fw/estim/sample_check.hpp"

namespace cocarry::estim {

template <typename S>
Status AttitudeSettings<S>::validate() const {
  if (!(accel_gain >= S(0)) || !(accel_tolerance > S(0)) || !(gyro_limit > S(0)) || !(accel_limit > S(0)) ||
      !(max_dt > S(0)) || !(gravity > S(0))) {
    return Status::kInvalidInput;
  }
  return Status::kOk;
}

template <typename S>
Status AttitudeFilter<S>::configure(const AttitudeSettings<S>& settings, const Eigen::Quaternion<S>& initial) {
  const Status s = settings.validate();
  if (!ok(s)) return s;
  if (!all_finite(initial.coeffs()) || std::abs(initial.norm() - S(1)) > S(1e-3)) return Status::kInvalidInput;
  settings_ = settings;
  configured_ = true;
  initialised_ = false;
  out_ = AttitudeEstimate<S>{};
  out_.orientation = initial.normalized();
  return Status::kOk;
}

namespace {
// Rotation with R^T e_z = a_hat and zero yaw: the attitude a static accelerometer implies.
template <typename S>
Eigen::Quaternion<S> tilt_from_accel(const Eigen::Matrix<S, 3, 1>& a) {
  const Eigen::Matrix<S, 3, 1> u = a.normalized();  // = (-sin p, sin r cos p, cos r cos p)
  const S roll = std::atan2(u.y(), u.z());
  const S pitch = std::atan2(-u.x(), std::sqrt(u.y() * u.y() + u.z() * u.z()));
  return Eigen::Quaternion<S>(Eigen::AngleAxis<S>(pitch, Eigen::Matrix<S, 3, 1>::UnitY())) *
         Eigen::Quaternion<S>(Eigen::AngleAxis<S>(roll, Eigen::Matrix<S, 3, 1>::UnitX()));
}
}  // namespace

template <typename S>
const AttitudeEstimate<S>& AttitudeFilter<S>::update(const ImuSample<S>& sample, std::uint64_t now_us) {
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  if (!configured_) {
    out_.status = Status::kNotReady;
    return out_;
  }
  const Status s = check_sample(sample.gyro, settings_.gyro_limit, sample.accel, settings_.accel_limit,
                                sample.stamp_us, now_us, settings_.timeout_us);
  if (!ok(s) || (initialised_ && sample.stamp_us <= last_stamp_us_)) {
    // Rejected or repeated sample: hold the attitude (no extrapolation on bad data).
    out_.status = ok(s) ? Status::kStale : s;
    out_.accel_used = false;
    return out_;
  }
  const S a_norm = sample.accel.norm();
  const bool accel_ok = std::abs(a_norm / settings_.gravity - S(1)) <= settings_.accel_tolerance;
  if (!initialised_) {
    initialised_ = true;
    last_stamp_us_ = sample.stamp_us;
    if (settings_.init_from_accel && accel_ok) out_.orientation = tilt_from_accel<S>(sample.accel);
    out_.angular_velocity = sample.gyro;
    out_.accel_used = accel_ok && settings_.init_from_accel;
    out_.status = Status::kOk;
    out_.stamp_us = sample.stamp_us;
    return out_;
  }
  S dt = static_cast<S>(sample.stamp_us - last_stamp_us_) * S(1e-6);
  if (dt > settings_.max_dt) dt = settings_.max_dt;
  last_stamp_us_ = sample.stamp_us;

  Vec3 w = sample.gyro;
  if (accel_ok && settings_.accel_gain > S(0)) {
    const Vec3 a_hat = sample.accel / a_norm;
    const Vec3 v_hat = out_.orientation.conjugate() * Vec3::UnitZ();
    w += settings_.accel_gain * a_hat.cross(v_hat);
  }
  // q <- q * exp(w dt / 2): body-frame angular velocity integrates on the right.
  const S angle = w.norm() * dt;
  if (angle > S(0)) {
    const Eigen::Quaternion<S> dq(Eigen::AngleAxis<S>(angle, w.normalized()));
    out_.orientation = (out_.orientation * dq).normalized();
  }
  out_.angular_velocity = sample.gyro;
  out_.accel_used = accel_ok;
  out_.status = Status::kOk;
  out_.stamp_us = sample.stamp_us;
  return out_;
}

template <typename S>
Eigen::Matrix<S, 3, 1> roll_pitch_yaw(const Eigen::Quaternion<S>& q) {
  const Eigen::Matrix<S, 3, 3> R = q.toRotationMatrix();
  const S pitch = std::asin(std::max(S(-1), std::min(S(1), -R(2, 0))));
  return Eigen::Matrix<S, 3, 1>(std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0)));
}

template struct AttitudeSettings<double>;
template struct AttitudeSettings<float>;
template class AttitudeFilter<double>;
template class AttitudeFilter<float>;
template Eigen::Matrix<double, 3, 1> roll_pitch_yaw(const Eigen::Quaternion<double>&);
template Eigen::Matrix<float, 3, 1> roll_pitch_yaw(const Eigen::Quaternion<float>&);

}  // namespace cocarry::estim

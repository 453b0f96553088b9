#include "fw/estim/external_wrench.hpp"

#include <cmath>

#include "fw/estim/sample_check.hpp"

namespace cocarry::estim {

template <typename S>
Status ExternalWrenchSettings<S>::validate() const {
  if (n_sensors < 1 || n_sensors > kMaxWristSensors) return Status::kInvalidInput;
  if (!(force_limit > S(0)) || !(torque_limit > S(0)) || !(gravity > S(0))) return Status::kInvalidInput;
  for (int i = 0; i < n_sensors; ++i) {
    const auto& c = compensation[i];
    if (!std::isfinite(c.distal_mass) || c.distal_mass < S(0)) return Status::kInvalidInput;
    if (!all_finite(c.distal_com) || !all_finite(c.force_bias) || !all_finite(c.torque_bias)) return Status::kInvalidInput;
  }
  return Status::kOk;
}

template <typename S>
Status ExternalWrenchEstimator<S>::configure(const ExternalWrenchSettings<S>& settings) {
  const Status s = settings.validate();
  if (!ok(s)) return s;
  settings_ = settings;
  configured_ = true;
  for (int i = 0; i < kMaxWristSensors; ++i) has_valid_[i] = false;
  clear_load();
  out_ = ExternalWrench<S>{};
  return Status::kOk;
}

namespace {
// Severity order for the summary status: a fault the FSM must see first.
int severity(Status s) {
  switch (s) {
    case Status::kOk: return 0;
    case Status::kStale: return 1;
    case Status::kOutOfRange: return 2;
    case Status::kInvalidInput: return 3;
    case Status::kNotReady: return 4;
    default: return 5;
  }
}
}  // namespace

template <typename S>
const ExternalWrench<S>& ExternalWrenchEstimator<S>::update(const WrenchSample<S>* samples, const FramePose<S>* poses,
                                                            const Vec3& com, std::uint64_t now_us) {
  if (!configured_ || samples == nullptr || poses == nullptr || !all_finite(com)) {
    out_.status = configured_ ? Status::kInvalidInput : Status::kNotReady;
    return out_;  // previous output kept
  }
  Vec3 f_total = Vec3::Zero(), n_total = Vec3::Zero();
  Vec3 f_partner = Vec3::Zero(), n_partner = Vec3::Zero();
  Status worst = Status::kOk;
  for (int i = 0; i < settings_.n_sensors; ++i) {
    Status s = check_sample(samples[i].force, settings_.force_limit, samples[i].torque, settings_.torque_limit,
                            samples[i].stamp_us, now_us, settings_.timeout_us);
    const bool pose_ok = all_finite(poses[i].rotation) && all_finite(poses[i].position);
    if (!pose_ok) s = Status::kInvalidInput;
    if (ok(s)) {
      last_valid_[i] = samples[i];
      has_valid_[i] = true;
    } else if (!has_valid_[i]) {
      s = severity(s) > severity(Status::kNotReady) ? s : Status::kNotReady;
    }
    out_.sensor_status[i] = s;
    if (severity(s) > severity(worst)) worst = s;
    if (!has_valid_[i] || !pose_ok) {
      force_world_[i].setZero();
      torque_world_[i].setZero();
      continue;
    }
    Vec3 f_s, n_s;
    compensate(last_valid_[i], settings_.compensation[i], poses[i].rotation, settings_.gravity, f_s, n_s);
    force_world_[i] = poses[i].rotation * f_s;
    torque_world_[i] = poses[i].rotation * n_s;
    const Vec3 arm = poses[i].position - com;  // transport from the sensor to the CoM
    f_total += force_world_[i];
    n_total += torque_world_[i] + arm.cross(force_world_[i]);
    const Vec3 f_p = force_world_[i] - load_force_[i];
    f_partner += f_p;
    n_partner += torque_world_[i] - load_torque_[i] + arm.cross(f_p);
  }
  out_.h_ext.template head<3>() = f_total;
  out_.h_ext.template tail<3>() = n_total;
  out_.h_partner.template head<3>() = f_partner;
  out_.h_partner.template tail<3>() = n_partner;
  out_.status = worst;
  out_.stamp_us = now_us;
  return out_;
}

template <typename S>
Status ExternalWrenchEstimator<S>::capture_load() {
  if (!configured_) return Status::kNotReady;
  for (int i = 0; i < settings_.n_sensors; ++i) {
    if (!ok(out_.sensor_status[i])) return Status::kNotReady;
  }
  for (int i = 0; i < settings_.n_sensors; ++i) {
    load_force_[i] = force_world_[i];
    load_torque_[i] = torque_world_[i];
  }
  return Status::kOk;
}

template <typename S>
Status ExternalWrenchEstimator<S>::set_load_share(S object_mass, S share) {
  if (!configured_) return Status::kNotReady;
  if (!std::isfinite(object_mass) || !std::isfinite(share) || object_mass < S(0) || share < S(0) || share > S(1)) {
    return Status::kInvalidInput;
  }
  const S per_hand = -share * object_mass * settings_.gravity / static_cast<S>(settings_.n_sensors);
  for (int i = 0; i < settings_.n_sensors; ++i) {
    load_force_[i] = Vec3(S(0), S(0), per_hand);
    load_torque_[i].setZero();
  }
  return Status::kOk;
}

template <typename S>
void ExternalWrenchEstimator<S>::clear_load() {
  for (int i = 0; i < kMaxWristSensors; ++i) {
    load_force_[i].setZero();
    load_torque_[i].setZero();
  }
}

template struct ExternalWrenchSettings<double>;
template struct ExternalWrenchSettings<float>;
template class ExternalWrenchEstimator<double>;
template class ExternalWrenchEstimator<float>;

}  // namespace cocarry::estim

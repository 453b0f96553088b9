#include "fw/estim/zmp_estimator.hpp"

#include <cmath>

#include "fw/estim/sample_check.hpp"

namespace cocarry::estim {

template <typename S>
Status ZmpSettings<S>::validate() const {
  if (!(contact_force > S(0)) || !std::isfinite(ground_height) || !(force_limit > S(0)) || !(torque_limit > S(0)) ||
      !(gravity > S(0))) {
    return Status::kInvalidInput;
  }
  for (const auto& c : compensation) {
    if (!std::isfinite(c.distal_mass) || c.distal_mass < S(0)) return Status::kInvalidInput;
    if (!all_finite(c.distal_com) || !all_finite(c.force_bias) || !all_finite(c.torque_bias)) return Status::kInvalidInput;
  }
  return Status::kOk;
}

template <typename S>
Status ZmpEstimator<S>::configure(const ZmpSettings<S>& settings) {
  const Status s = settings.validate();
  if (!ok(s)) return s;
  settings_ = settings;
  configured_ = true;
  out_ = ZmpEstimate<S>{};
  return Status::kOk;
}

template <typename S>
const ZmpEstimate<S>& ZmpEstimator<S>::update(const WrenchSample<S> samples[2], const FramePose<S> poses[2],
                                              std::uint64_t now_us) {
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  if (!configured_) {
    out_.status = Status::kNotReady;
    return out_;
  }
  // Validate both feet first: a rejected sample keeps the whole previous estimate (a ZMP mixed
  // from a fresh and a held foot would be inconsistent in double support).
  for (int i = 0; i < 2; ++i) {
    Status s = check_sample(samples[i].force, settings_.force_limit, samples[i].torque, settings_.torque_limit,
                            samples[i].stamp_us, now_us, settings_.timeout_us);
    if (ok(s) && !(all_finite(poses[i].rotation) && all_finite(poses[i].position))) s = Status::kInvalidInput;
    if (!ok(s)) {
      out_.status = s;
      return out_;
    }
  }
  const S h = settings_.ground_height;
  Vec3 f_total = Vec3::Zero(), n0 = Vec3::Zero();
  Vec3 cop[2];
  bool contact[2];
  for (int i = 0; i < 2; ++i) {
    Vec3 f_s, n_s;
    compensate(samples[i], settings_.compensation[i], poses[i].rotation, settings_.gravity, f_s, n_s);
    const Vec3 f = poses[i].rotation * f_s;
    const Vec3 n = poses[i].rotation * n_s + poses[i].position.cross(f);  // moment about the world origin
    contact[i] = f.z() > settings_.contact_force;
    cop[i] = out_.cop[i];
    if (contact[i]) {
      cop[i] = Vec3((h * f.x() - n.y()) / f.z(), (n.x() + h * f.y()) / f.z(), h);
      f_total += f;
      n0 += n;
    }
  }
  out_.contact[0] = contact[0];
  out_.contact[1] = contact[1];
  out_.support = contact[0] && contact[1] ? MeasuredSupport::kDouble
                 : contact[0]             ? MeasuredSupport::kLeft
                 : contact[1]             ? MeasuredSupport::kRight
                                          : MeasuredSupport::kNone;
  if (out_.support == MeasuredSupport::kNone) {
    out_.status = Status::kNotReady;  // flight or lifted: keep the last ZMP
    return out_;
  }
  out_.cop[0] = cop[0];
  out_.cop[1] = cop[1];
  out_.force = f_total;
  out_.zmp = Vec3((h * f_total.x() - n0.y()) / f_total.z(), (n0.x() + h * f_total.y()) / f_total.z(), h);
  out_.status = Status::kOk;
  out_.stamp_us = now_us;
  return out_;
}

template struct ZmpSettings<double>;
template struct ZmpSettings<float>;
template class ZmpEstimator<double>;
template class ZmpEstimator<float>;

}  // namespace cocarry::estim

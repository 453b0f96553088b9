#include "fw/wbc/stabilizer.hpp"

#include <algorithm>
#include <cmath>

namespace cocarry::wbc {

template <typename S>
Status StabilizerSettings<S>::validate() const {
  const bool ok_all = dcm_gain >= S(0) && zmp_gain >= S(0) && max_zmp_correction >= S(0) && max_com_offset >= S(0) &&
                      offset_leak_time >= S(0) && step_gain >= S(0) && max_step_adjustment >= S(0) && attitude_gain >= S(0) && max_attitude_correction >= S(0) &&
                      gravity > S(0) && dt > S(0) && std::isfinite(dcm_gain + zmp_gain + max_zmp_correction +
                                                                  max_com_offset + offset_leak_time + step_gain + max_step_adjustment + attitude_gain +
                                                                  max_attitude_correction + gravity + dt);
  return ok_all ? Status::kOk : Status::kInvalidInput;
}

template <typename S>
Status Stabilizer<S>::configure(const StabilizerSettings<S>& settings) {
  const Status s = settings.validate();
  if (!ok(s)) return s;
  settings_ = settings;
  configured_ = true;
  reset();
  return Status::kOk;
}

template <typename S>
Status Stabilizer<S>::retune(const StabilizerSettings<S>& settings) {
  if (!configured_) return Status::kNotReady;
  const Status s = settings.validate();
  if (!ok(s)) return s;
  settings_ = settings;
  return Status::kOk;
}

template <typename S>
void Stabilizer<S>::reset() {
  offset_.setZero();
  offset_vel_.setZero();
  last_swing_.setZero();
  out_ = StabilizerOutput<S>{};
}

template <typename S>
const StabilizerOutput<S>& Stabilizer<S>::update(const StabilizerInput<S>& in) {
  using Vec2 = Eigen::Matrix<S, 2, 1>;
  out_.com_ref = in.com_ref;
  out_.com_vel_ref = in.com_vel_ref;
  out_.com_acc_ref = in.com_acc_ref;
  out_.zmp_correction.setZero();
  out_.torso_correction.setZero();
  out_.swing_correction.setZero();
  out_.swing_correction_vel.setZero();
  out_.saturated = false;
  if (!configured_) {
    out_.status = Status::kNotReady;
    return out_;
  }
  const bool finite = in.com_ref.allFinite() && in.com_vel_ref.allFinite() && in.com_acc_ref.allFinite() &&
                      in.zmp_ref.allFinite() && in.com.allFinite() && in.com_vel.allFinite() &&
                      in.zmp_measured.allFinite() && in.tilt_measured.allFinite() && in.tilt_model.allFinite() &&
                      std::isfinite(in.swing_phase);
  if (!finite || !(in.com_ref.z() > S(0))) {
    out_.status = Status::kInvalidInput;  // pass the WPG references through untouched
    return out_;
  }
  const S omega = std::sqrt(settings_.gravity / in.com_ref.z());
  const Vec2 xi = in.com.template head<2>() + in.com_vel.template head<2>() / omega;
  const Vec2 xi_ref = in.com_ref.template head<2>() + in.com_vel_ref.template head<2>() / omega;
  out_.dcm_error = xi - xi_ref;  // reported also when disabled (diagnostic)
  if (!settings_.enabled) {
    offset_.setZero();
    offset_vel_.setZero();
    last_swing_.setZero();
    out_.status = Status::kOk;
    return out_;
  }
  Vec2 dz = dcm_zmp_correction<S>(xi, xi_ref, omega, settings_.dcm_gain);
  if (in.zmp_valid && settings_.zmp_gain > S(0)) {
    dz += settings_.zmp_gain * (in.zmp_ref + dz - in.zmp_measured);
  }
  const Vec2 dz_sat = saturate<S, 2>(dz, settings_.max_zmp_correction);
  out_.saturated = dz_sat != dz;
  out_.zmp_correction = dz_sat;

  // The offset is a LIPM driven by dz: tracking c_ref + dc realises the ZMP z_ref + dz (leak optional).
  const S dt = settings_.dt;
  const S leak = settings_.offset_leak_time > S(0) ? S(1) / settings_.offset_leak_time : S(0);
  const Vec2 dcdd = omega * omega * (offset_ - dz_sat) - leak * (S(2) * offset_vel_ + leak * offset_);
  offset_vel_ += dcdd * dt;
  offset_ += offset_vel_ * dt;
  const Vec2 offset_sat = saturate<S, 2>(offset_, settings_.max_com_offset);
  if (offset_sat != offset_) {
    out_.saturated = true;
    offset_ = offset_sat;
    offset_vel_.setZero();
  }
  out_.com_ref.template head<2>() += offset_;
  out_.com_vel_ref.template head<2>() += offset_vel_;
  out_.com_acc_ref.template head<2>() += dcdd;

  // DCM step adjustment of the swing foot, faded in with the phase (smoothstep: no jump at lift-off).
  if (in.swing_active && settings_.step_gain > S(0)) {
    const S p = std::min(std::max(in.swing_phase, S(0)), S(1));
    const S fade = p * p * (S(3) - S(2) * p);
    const Vec2 raw = settings_.step_gain * fade * out_.dcm_error;
    const Vec2 sw = saturate<S, 2>(raw, settings_.max_step_adjustment);
    out_.saturated = out_.saturated || sw != raw;
    out_.swing_correction = sw;
    out_.swing_correction_vel = (sw - last_swing_) / dt;
    last_swing_ = sw;
  } else {
    last_swing_.setZero();
  }

  if (in.attitude_valid) {
    const Vec2 corr = -settings_.attitude_gain * (in.tilt_measured - in.tilt_model);
    const Vec2 corr_sat = saturate<S, 2>(corr, settings_.max_attitude_correction);
    out_.saturated = out_.saturated || corr_sat != corr;
    out_.torso_correction = corr_sat;
  }
  out_.status = Status::kOk;
  return out_;
}

template struct StabilizerSettings<double>;
template struct StabilizerSettings<float>;
template class Stabilizer<double>;
template class Stabilizer<float>;

}  // namespace cocarry::wbc

#pragma once
// WholeBodyController: configuration, state changes and the reference check.
#include <cmath>

#include "fw/wbc/whole_body_controller.hpp"

namespace cocarry::wbc {

template <typename S, int NB, int NF>
Status WholeBodyController<S, NB, NF>::configure(const ModelT& model, const WbcSettings<S>& settings,
                                                 const ConfigVector& q0) {
  configured_ = false;
  const Status s = settings.validate();
  if (!ok(s)) return s;
  if (model.nv != kNv) return Status::kInvalidInput;  // the storage is sized for this robot exactly
  auto frame_ok = [&](int f) { return f >= 0 && f < model.nframes; };
  if (!frame_ok(settings.foot_frame[0]) || !frame_ok(settings.foot_frame[1]) || !frame_ok(settings.torso_frame)) {
    return Status::kInvalidInput;
  }
  for (int i = 0; i < settings.n_grasp; ++i) {
    if (!frame_ok(settings.grasp_frame[i])) return Status::kInvalidInput;
  }
  if (!ok(model::check_state(model, q0, TangentVector::Zero()))) return Status::kInvalidInput;
  model_ = &model;
  settings_ = settings;
  nv_ = model.nv;
  nj_ = model.nv - 6;
  n_lambda_ = kMaxContactPoints * settings.generators;
  q_ = q0;
  v_.setZero();
  q_last_good_ = q0;
  state_ = WbcState::kDoubleSupport;
  ws_.reset();
  out_ = Output{};
  out_.q = q_;
  out_.v = v_;
  out_.q_cmd = q_.template tail<kNj>();
  out_.status = WbcStatus::kOk;
  for (auto& p : latched_pose_) p = Pose{};
  anchor_valid_[0] = anchor_valid_[1] = false;
  configured_ = true;
  return Status::kOk;
}

template <typename S, int NB, int NF>
Status WholeBodyController<S, NB, NF>::set_state(WbcState s) {
  if (static_cast<int>(s) >= static_cast<int>(WbcState::kCount)) return Status::kInvalidInput;
  if (s == WbcState::kSqueeze && state_ != WbcState::kSqueeze) {
    for (bool& l : out_.squeeze_latched) l = false;
    out_.squeeze_complete = false;
  }
  state_ = s;
  return Status::kOk;
}

template <typename S, int NB, int NF>
Status WholeBodyController<S, NB, NF>::reset_state(const ConfigVector& q, const TangentVector& v) {
  if (!configured_) return Status::kNotReady;
  if (!ok(model::check_state(*model_, q, v))) return Status::kInvalidInput;
  q_ = q;
  q_.template segment<4>(3).normalize();
  v_ = v;
  q_last_good_ = q_;
  anchor_valid_[0] = anchor_valid_[1] = false;  // the contacts re-anchor where the new state puts them
  ws_.reset();  // the previous active set belongs to another state
  return Status::kOk;
}

template <typename S, int NB, int NF>
bool WholeBodyController<S, NB, NF>::references_finite(const References& r) const {
  bool f = r.com.allFinite() && r.com_vel.allFinite() && r.com_acc.allFinite() && r.torso_R.allFinite() &&
           r.swing_pos.allFinite() && r.swing_vel.allFinite() && r.swing_acc.allFinite() &&
           std::isfinite(r.swing_yaw) && std::isfinite(r.swing_yaw_rate) && r.object.R.allFinite() &&
           r.object.p.allFinite() && r.posture.allFinite() && r.posture_weight.allFinite() &&
           (r.posture_weight.array() >= S(0)).all();
  for (int i = 0; i < kMaxGraspPoints; ++i) {
    f = f && r.grasp[i].R.allFinite() && r.grasp[i].p.allFinite() && std::isfinite(r.grasp_force[i]) &&
        r.grasp_external_force[i].allFinite();
  }
  return f;
}

template <typename S, int NB, int NF>
Status WholeBodyController<S, NB, NF>::retune_iterations(int max_iterations) {
  if (max_iterations < 1) return Status::kInvalidInput;
  settings_.qp.max_iterations = max_iterations;
  return Status::kOk;
}

}  // namespace cocarry::wbc

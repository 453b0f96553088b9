#pragma once
// Definitions of WholeBodyController (included by the explicit instantiations and by tests that
// instantiate other robots).
#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "fw/core/spatial/rotation.hpp"
#include "fw/wbc/friction_cone.hpp"
#include "fw/wbc/whole_body_controller.hpp"

namespace cocarry::wbc {

namespace detail {
/// Scalar 3-vector cross product. Eigen's packet cross product loads 4 lanes from a 3-vector,
/// which GCC 12 rejects for float on aarch64 (-Warray-bounds, read past the object).
template <typename S, typename A, typename B>
Eigen::Matrix<S, 3, 1> cross(const A& a, const B& b) {
  return Eigen::Matrix<S, 3, 1>(a(1) * b(2) - a(2) * b(1), a(2) * b(0) - a(0) * b(2), a(0) * b(1) - a(1) * b(0));
}
}  // namespace detail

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
void WholeBodyController<S, NB, NF>::compute_kinematics(const SubtaskConfig& cfg) {
  const ModelT& m = *model_;
  model::crba(m, data_, q_);
  model::nonlinear_effects(m, data_, q_, v_);
  model::com_jacobian(m, data_, q_);
  Jcom_ = data_.Jcom;
  com_ = data_.com;
  // Body twists and bias accelerations (qddot = 0) for Jdot qdot (eq. 39).
  model::forward_kinematics(m, data_, q_, v_);
  com_vel_.noalias() = Jcom_.leftCols(nv_).lazyProduct(v_.head(nv_));
  // CoM bias acceleration: mass-weighted classical acceleration of each body's CoM at qddot = 0.
  Vec3 acc = Vec3::Zero();
  for (int b = 0; b < m.nbodies; ++b) {
    const Vec3& c = m.com_local[b];
    const Vec3 vc = data_.v[b] + data_.w[b].cross(c);
    const Vec3 ac = data_.a[b] + data_.alpha[b].cross(c) + data_.w[b].cross(vc);
    acc.noalias() += m.mass[b] * (data_.oR[b] * ac);
  }
  com_bias_ = acc / data_.mass;

  for (bool& u : slot_used_) u = false;
  slot_used_[kSlotLeft] = slot_used_[kSlotRight] = true;  // contacts or swing, and the CoM set-point
  slot_used_[kSlotTorso] = cfg.torso;
  const bool grasp_needed = cfg.grasp_setpoints || cfg.hold || cfg.object;
  for (int i = 0; i < settings_.n_grasp; ++i) slot_used_[kSlotGrasp0 + i] = grasp_needed;
  for (int s = 0; s < kSlotCount; ++s) {
    if (!slot_used_[s]) continue;
    const int frame = s == kSlotLeft    ? settings_.foot_frame[0]
                      : s == kSlotRight ? settings_.foot_frame[1]
                      : s == kSlotTorso ? settings_.torso_frame
                                        : settings_.grasp_frame[s - kSlotGrasp0];
    model::frame_jacobian(m, data_, frame, model::ReferenceFrame::kWorldAligned, J_[s]);
    bias_[s] = model::frame_bias_acceleration(m, data_, frame, model::ReferenceFrame::kWorldAligned);
  }
}

template <typename S, int NB, int NF>
void WholeBodyController<S, NB, NF>::add_external_forces(const References& ref) {
  // nle - sum_i J_gr,i(linear rows)' f_i: the generalised force of the measured hand forces.
  const ModelT& m = *model_;
  for (int i = 0; i < settings_.n_grasp; ++i) {
    const Vec3& f = ref.grasp_external_force[i];
    if (f.isZero(S(0))) continue;
    const int s = kSlotGrasp0 + i;
    if (!slot_used_[s]) {
      model::frame_jacobian(m, data_, settings_.grasp_frame[i], model::ReferenceFrame::kWorldAligned, J_[s]);
    }
    for (int c = 0; c < nv_; ++c) {
      data_.nle(c) -= J_[s](0, c) * f.x() + J_[s](1, c) * f.y() + J_[s](2, c) * f.z();
    }
  }
}

template <typename S, int NB, int NF>
void WholeBodyController<S, NB, NF>::update_guard(const References& ref, const SubtaskConfig& cfg) {
  if (!cfg.guarded) return;
  bool all = settings_.n_grasp > 0;
  for (int i = 0; i < settings_.n_grasp; ++i) {
    if (!out_.squeeze_latched[i] && ref.grasp_force[i] > settings_.guard_force) {
      // Contact found: stop this grasp point where it is (the set-point becomes its pose).
      out_.squeeze_latched[i] = true;
      const int f = settings_.grasp_frame[i];
      latched_pose_[i].R = data_.oRf[f];
      latched_pose_[i].p = data_.opf[f];
    }
    all = all && out_.squeeze_latched[i];
  }
  out_.squeeze_complete = all;
}

template <typename S, int NB, int NF>
void WholeBodyController<S, NB, NF>::build_contact_map(const SubtaskConfig& cfg) {
  const int m = settings_.generators;
  JtK_.setZero();
  for (int foot = 0; foot < kFeet; ++foot) {
    const int frame = settings_.foot_frame[foot];
    const Mat3& R = data_.oRf[frame];
    friction_generators<S>(Vec3(R.col(2)), settings_.friction_coefficient, m, G_[foot]);
    if (!cfg.contact[foot]) continue;  // columns stay zero: those lambda are driven to 0 by eq. 29
    const Jacobian& J = J_[foot == 0 ? kSlotLeft : kSlotRight];
    for (int c = 0; c < kFootCorners; ++c) {
      const Vec3 r = R * settings_.foot_corners[foot][c];  // corner relative to the sole centre, world
      const int col0 = (foot * kFootCorners + c) * m;
      for (int i = 0; i < nv_; ++i) {
        // Point Jacobian column: v_lin + w x r, then projected on each generator.
        const Vec3 jp = J.template block<3, 1>(0, i) + J.template block<3, 1>(3, i).cross(r);
        for (int k = 0; k < m; ++k) JtK_(i, col0 + k) = jp.dot(G_[foot].col(k));
      }
    }
  }
}

template <typename S, int NB, int NF>
void WholeBodyController<S, NB, NF>::add_task_rows(int dim, S weight) {
  add_least_squares(qp_.H, qp_.g, task_A_, task_b_, dim, nv_, weight, nonzero_);
}

template <typename S, int NB, int NF>
void WholeBodyController<S, NB, NF>::add_frame_task(int slot, FrameTaskMode mode, const Pose& target,
                                                    const Vec6& vel_des, const Vec6& acc_des,
                                                    const TaskGains<S>& gains, S weight) {
  const int frame = slot == kSlotLeft    ? settings_.foot_frame[0]
                    : slot == kSlotRight ? settings_.foot_frame[1]
                    : slot == kSlotTorso ? settings_.torso_frame
                                         : settings_.grasp_frame[slot - kSlotGrasp0];
  const Jacobian& J = J_[slot];
  Vec6 vel;
  vel.noalias() = J.leftCols(nv_).lazyProduct(v_.head(nv_));
  Vec6 err;
  err.template head<3>() = target.p - data_.opf[frame];
  err.template tail<3>() = orientation_error<S>(target.R, data_.oRf[frame]);
  const Vec6 a_des = desired_acceleration<S, 6>(err, vel_des, vel, acc_des, gains.stiffness, gains.b());
  const int first = mode == FrameTaskMode::kOrientation ? 3 : 0;
  const int dim = mode == FrameTaskMode::kPose6D ? 6 : 3;
  for (int r = 0; r < dim; ++r) {
    task_A_.row(r).head(nv_) = J.row(first + r).head(nv_);
    task_b_(r) = a_des(first + r) - bias_[slot](first + r);  // J qdd = a_des - Jdot qdot (eq. 39-40)
  }
  add_task_rows(dim, weight);
}

template <typename S, int NB, int NF>
void WholeBodyController<S, NB, NF>::build_objective(const References& ref, const SubtaskConfig& cfg) {
  const Vec6 zero6 = Vec6::Zero();
  // CoM (eq. 40 walking, eq. 41 to the middle of the feet otherwise).
  {
    Vec3 c_des = ref.com, v_des = ref.com_vel, a_ff = ref.com_acc;
    if (!cfg.com_tracking) {
      const Vec3 mid = S(0.5) * (data_.opf[settings_.foot_frame[0]] + data_.opf[settings_.foot_frame[1]]);
      c_des = Vec3(mid.x(), mid.y(), ref.com.z());
      v_des.setZero();
      a_ff.setZero();
    }
    const Vec3 a_des = desired_acceleration<S, 3>(Vec3(c_des - com_), v_des, com_vel_, a_ff, settings_.com.stiffness,
                                                  settings_.com.b());
    task_A_.template topRows<3>().leftCols(nv_) = Jcom_.leftCols(nv_);
    task_b_.template head<3>() = a_des - com_bias_;
    add_task_rows(3, settings_.w_com);
  }
  if (cfg.torso) {
    Pose t;
    t.R = ref.torso_R;
    add_frame_task(kSlotTorso, FrameTaskMode::kOrientation, t, zero6, zero6, settings_.torso, settings_.w_torso);
  }
  if (cfg.swing && cfg.contact[0] != cfg.contact[1]) {
    const int slot = cfg.contact[0] ? kSlotRight : kSlotLeft;
    Pose t;
    t.R = core::rotation_z<S>(ref.swing_yaw);
    t.p = ref.swing_pos;
    Vec6 vd, ad;
    vd << ref.swing_vel, S(0), S(0), ref.swing_yaw_rate;
    ad << ref.swing_acc, S(0), S(0), S(0);
    add_frame_task(slot, FrameTaskMode::kPose6D, t, vd, ad, settings_.swing, settings_.w_swing);
  }
  if (cfg.grasp_setpoints) {
    for (int i = 0; i < settings_.n_grasp; ++i) {
      const Pose& target = (cfg.guarded && out_.squeeze_latched[i]) ? latched_pose_[i] : ref.grasp[i];
      add_frame_task(kSlotGrasp0 + i, FrameTaskMode::kPose6D, target, zero6, zero6, settings_.grasp,
                     settings_.w_grasp);
    }
  }
  if (cfg.object && settings_.n_grasp > 0) {
    // Object frame o rigidly attached to the anchor grasp frame: J_o = [J_lin - [r]x J_ang; J_ang],
    // bias a_o = a_a + alpha x r + w x (w x r) (the bias part of alpha is bias_ang).
    const int slot = kSlotGrasp0 + settings_.object_anchor;
    const int frame = settings_.grasp_frame[settings_.object_anchor];
    const Jacobian& J = J_[slot];
    const Vec3 r = data_.oRf[frame] * settings_.object_p;
    const Mat3 Ro = data_.oRf[frame] * settings_.object_R;
    const Vec3 po = data_.opf[frame] + r;
    Vec6 vel_a;
    vel_a.noalias() = J.leftCols(nv_).lazyProduct(v_.head(nv_));
    const Vec3 w = vel_a.template tail<3>();
    for (int i = 0; i < nv_; ++i) {
      task_A_.template block<3, 1>(0, i) = J.template block<3, 1>(0, i) + J.template block<3, 1>(3, i).cross(r);
      task_A_.template block<3, 1>(3, i) = J.template block<3, 1>(3, i);
    }
    // Element-wise (no comma initialisers of 3-vectors: see detail::cross).
    const Vec3 alpha_bias = bias_[slot].template tail<3>();
    const Vec3 wr = detail::cross<S>(w, r);
    const Vec3 lin_bias = detail::cross<S>(alpha_bias, r) + detail::cross<S>(w, wr);
    const Vec3 rot_err = orientation_error<S>(ref.object.R, Ro);
    Vec6 vel_o, bias_o, err;
    for (int i = 0; i < 3; ++i) {
      vel_o(i) = vel_a(i) + wr(i);
      vel_o(3 + i) = w(i);
      bias_o(i) = bias_[slot](i) + lin_bias(i);
      bias_o(3 + i) = alpha_bias(i);
      err(i) = ref.object.p(i) - po(i);
      err(3 + i) = rot_err(i);
    }
    const Vec6 a_des =
        desired_acceleration<S, 6>(err, zero6, vel_o, zero6, settings_.object.stiffness, settings_.object.b());
    task_b_ = a_des - bias_o;
    add_task_rows(6, settings_.w_object);
  }
  // Posture (eq. 28), joints only: K (q_des - q) - B qdot - qddot, diagonal.
  const S Kp = settings_.posture.stiffness, Bp = settings_.posture.b(), wp = settings_.w_posture;
  for (int j = 0; j < nj_; ++j) {
    const S b = Kp * (ref.posture(j) - q_(7 + j)) - Bp * v_(6 + j);
    const S w = wp * ref.posture_weight(j);
    qp_.H(6 + j, 6 + j) += w;
    qp_.g(6 + j) -= w * b;
  }
  for (int i = 0; i < nv_; ++i) qp_.H(i, i) += settings_.w_regularisation;
  for (int i = 0; i < n_lambda_; ++i) qp_.H(nv_ + i, nv_ + i) += settings_.w_lambda;  // eq. 29
  mirror_lower(qp_.H, nv_);
}

template <typename S, int NB, int NF>
void WholeBodyController<S, NB, NF>::build_constraints(const SubtaskConfig& cfg) {
  const ModelT& m = *model_;
  const auto& M = data_.M;
  const auto& nle = data_.nle;
  int r = 0;
  // Floating base: the first 6 rows of eq. 33 with zero actuation, M_b qdd - (J'K)_b lambda = -nle_b.
  for (int i = 0; i < 6; ++i, ++r) {
    for (int c = 0; c < nv_; ++c) qp_.A(r, c) = M(i, c);
    for (int l = 0; l < n_lambda_; ++l) qp_.A(r, nv_ + l) = -JtK_(i, l);
    qp_.b(r) = -nle(i);
  }
  // Contact constraints (eq. 43): J qdd = -Jdot qdot (- kd J qdot + kp (anchor - pose)).
  for (int foot = 0; foot < kFeet; ++foot) {
    const int frame = settings_.foot_frame[foot];
    if (!cfg.contact[foot]) {
      anchor_valid_[foot] = false;
      continue;
    }
    if (!anchor_valid_[foot]) {  // contact begins here: this pose is where the foot stays
      contact_anchor_[foot].R = data_.oRf[frame];
      contact_anchor_[foot].p = data_.opf[frame];
      anchor_valid_[foot] = true;
    }
    const int slot = foot == 0 ? kSlotLeft : kSlotRight;
    Vec6 vel;
    vel.noalias() = J_[slot].leftCols(nv_).lazyProduct(v_.head(nv_));
    Vec6 drift = Vec6::Zero();
    if (settings_.contact_position_gain > S(0)) {
      drift.template head<3>() = contact_anchor_[foot].p - data_.opf[frame];
      drift.template tail<3>() = orientation_error<S>(contact_anchor_[foot].R, data_.oRf[frame]);
    }
    for (int k = 0; k < 6; ++k) {
      if ((settings_.contact_mask[foot] & (1u << k)) == 0) continue;  // released by the selection
      for (int c = 0; c < nv_; ++c) qp_.A(r, c) = J_[slot](k, c);
      qp_.b(r) = -bias_[slot](k) - settings_.contact_velocity_damping * vel(k) +
                 settings_.contact_position_gain * drift(k);
      ++r;
    }
  }
  // Grasp hold (Sect. 4.3.5): p''_gr,i - p''_gr,i+1 = 0 for the n - 1 consecutive pairs.
  if (cfg.hold) {
    const int held = settings_.n_hold < 0 ? settings_.n_grasp : settings_.n_hold;
    for (int i = 0; i + 1 < held; ++i) {
      const int a = kSlotGrasp0 + i, b = kSlotGrasp0 + i + 1;
      Vec6 rel;
      rel.noalias() = (J_[a].leftCols(nv_) - J_[b].leftCols(nv_)).lazyProduct(v_.head(nv_));
      for (int k = 0; k < 6; ++k, ++r) {
        for (int c = 0; c < nv_; ++c) qp_.A(r, c) = J_[a](k, c) - J_[b](k, c);
        qp_.b(r) = -(bias_[a](k) - bias_[b](k)) - settings_.hold_velocity_damping * rel(k);
      }
    }
  }
  // Joint torques (eq. 34): tau_min - nle <= [M  -J'K] x <= tau_max - nle.
  if (settings_.torque_limits) {
    for (int j = 0; j < nj_; ++j) {
      for (int c = 0; c < nv_; ++c) qp_.C(j, c) = M(6 + j, c);
      for (int l = 0; l < n_lambda_; ++l) qp_.C(j, nv_ + l) = -JtK_(6 + j, l);
      const S tmax = settings_.torque_limit_scale * m.effort_limit[j + 1];
      qp_.set_row_range(j, -tmax - nle(6 + j), tmax - nle(6 + j));
    }
  }
  // Joint velocity and position limits through eq. 35 (eq. 36): bounds on each joint's qddot.
  if (settings_.joint_limits) {
    const S dt = settings_.dt;
    for (int j = 0; j < nj_; ++j) {
      const S q = q_(7 + j), qd = v_(6 + j);
      const S vmax = m.velocity_limit[j + 1];
      S lo = std::max((-vmax - qd) / dt, S(2) * (m.lower[j + 1] - q - qd * dt) / (dt * dt));
      S hi = std::min((vmax - qd) / dt, S(2) * (m.upper[j + 1] - q - qd * dt) / (dt * dt));
      if (lo > hi) lo = hi = S(0.5) * (lo + hi);  // state outside its limits: the least violating qdd
      qp_.set_var_range(6 + j, lo, hi);
    }
  }
  for (int l = 0; l < n_lambda_; ++l) qp_.set_var_lower(nv_ + l, S(0));  // eq. 30: lambda >= 0
}

template <typename S, int NB, int NF>
void WholeBodyController<S, NB, NF>::extract_solution(const SubtaskConfig& cfg) {
  const int m = settings_.generators;
  out_.qdd.setZero();
  out_.qdd.head(nv_) = sol_.x.head(nv_);
  for (int foot = 0; foot < kFeet; ++foot) {
    out_.foot_wrench[foot].setZero();
    const Mat3& R = data_.oRf[settings_.foot_frame[foot]];
    for (int c = 0; c < kFootCorners; ++c) {
      Vec3 f = Vec3::Zero();
      if (cfg.contact[foot]) {
        const int col0 = nv_ + (foot * kFootCorners + c) * m;
        for (int k = 0; k < m; ++k) f += G_[foot].col(k) * sol_.x(col0 + k);
      }
      out_.contact_force[foot][c] = f;
      out_.foot_wrench[foot].template head<3>() += f;
      out_.foot_wrench[foot].template tail<3>() += (R * settings_.foot_corners[foot][c]).cross(f);
    }
  }
  for (int j = 0; j < nj_; ++j) {
    S t = data_.nle(6 + j);
    for (int c = 0; c < nv_; ++c) t += data_.M(6 + j, c) * out_.qdd(c);
    for (int l = 0; l < n_lambda_; ++l) t -= JtK_(6 + j, l) * sol_.x(nv_ + l);
    out_.tau(j) = t;
  }
}

template <typename S, int NB, int NF>
void WholeBodyController<S, NB, NF>::integrate_and_publish() {
  // eq. 35: v+ = v + qdd dt, q+ = q (+) (v dt + qdd dt^2 / 2).
  const S dt = settings_.dt;
  TangentVector dv = v_ * dt + S(0.5) * dt * dt * out_.qdd;
  ConfigVector q_next;
  model::integrate(*model_, q_, dv, q_next);
  TangentVector v_next = v_ + out_.qdd * dt;
  if (!ok(model::check_state(*model_, q_next, v_next))) {
    q_ = q_last_good_;
    v_.setZero();
    out_.status = WbcStatus::kInvalidState;
  } else {
    q_ = q_next;
    v_ = v_next;
    q_last_good_ = q_;
  }
  out_.q = q_;
  out_.v = v_;
  out_.q_cmd = q_.template tail<kNj>();
  out_.qdot_cmd = v_.template tail<kNj>();
}

template <typename S, int NB, int NF>
void WholeBodyController<S, NB, NF>::apply_failure(WbcStatus why) {
  out_.qdd = -settings_.failure_damping * v_;
  for (auto& foot : out_.contact_force)
    for (auto& f : foot) f.setZero();
  out_.foot_wrench[0].setZero();
  out_.foot_wrench[1].setZero();
  ++out_.consecutive_failures;
  out_.status = why;
  integrate_and_publish();
}

template <typename S, int NB, int NF>
const typename WholeBodyController<S, NB, NF>::Output& WholeBodyController<S, NB, NF>::update(const References& ref) {
  if (!configured_) {
    out_.status = WbcStatus::kNotConfigured;
    return out_;
  }
  ++out_.tick;
  out_.state = state_;
  if (!references_finite(ref)) {
    apply_failure(WbcStatus::kInvalidReference);
    return out_;
  }
  const SubtaskConfig& cfg = subtask(state_);
  compute_kinematics(cfg);
  if (settings_.external_forces) add_external_forces(ref);
  update_guard(ref, cfg);
  build_contact_map(cfg);

  int neq = 6;
  for (int foot = 0; foot < kFeet; ++foot) {
    if (!cfg.contact[foot]) continue;
    for (int k = 0; k < 6; ++k) neq += static_cast<int>((settings_.contact_mask[foot] >> k) & 1u);
  }
  const int held = settings_.n_hold < 0 ? settings_.n_grasp : settings_.n_hold;
  if (cfg.hold && held > 1) neq += 6 * (held - 1);
  const int nineq = settings_.torque_limits ? nj_ : 0;
  qp_.resize(nv_ + n_lambda_, neq, nineq);  // within the fixed capacity: never allocates
  build_objective(ref, cfg);
  build_constraints(cfg);

  const qp::QpStatus st = qp::solve(qp_, settings_.qp, ws_, sol_, out_.qp_info);
  out_.qp_status = st;
  if (st != qp::QpStatus::kOptimal) {
    apply_failure(WbcStatus::kQpFailed);
    return out_;
  }
  extract_solution(cfg);
  out_.consecutive_failures = 0;
  out_.status = WbcStatus::kOk;
  integrate_and_publish();
  return out_;
}

}  // namespace cocarry::wbc

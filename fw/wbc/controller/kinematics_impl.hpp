#pragma once
// WholeBodyController: the tick's model quantities (M, nle, Jacobians, bias accelerations),
// the measured hand forces and the squeeze guard.
#include "fw/wbc/whole_body_controller.hpp"

namespace cocarry::wbc {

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

}  // namespace cocarry::wbc

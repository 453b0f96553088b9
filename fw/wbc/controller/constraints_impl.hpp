#pragma once
// WholeBodyController: the contact map (eq. 26) and the QP constraints: base (eqs. 30-36) and
// contacts (eq. 43).
#include <algorithm>
#include <cmath>

#include "fw/wbc/friction_cone.hpp"
#include "fw/wbc/whole_body_controller.hpp"

namespace cocarry::wbc {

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

}  // namespace cocarry::wbc

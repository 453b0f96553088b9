#pragma once
// WholeBodyController: the solution's accelerations, forces and torques, the integration
// (eq. 35) and the failure policy (damped stop from the last good state).
#include "fw/wbc/whole_body_controller.hpp"

namespace cocarry::wbc {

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

}  // namespace cocarry::wbc

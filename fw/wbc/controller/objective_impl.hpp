#pragma once
// WholeBodyController: the QP objective: posture and lambda terms (eqs. 28-29) and the weighted
// tracking / set-point tasks (eqs. 39-41).
#include <Eigen/Geometry>

#include "fw/core/spatial/rotation.hpp"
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
  const bool height_only = !cfg.object && cfg.object_height && ref.object_height;
  if ((cfg.object || height_only) && settings_.n_grasp > 0) {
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
    if (height_only) {
      // The height row alone (world z): the hands free to move with the walk horizontally and
      // to turn with the object, held at the height the lift left them.
      task_A_.row(0) = task_A_.row(2);
      task_b_(0) = task_b_(2);
      add_task_rows(1, settings_.w_object);
    } else {
      add_task_rows(6, settings_.w_object);
    }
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

}  // namespace cocarry::wbc

#pragma once
// Parameters of the whole-body controller, read at initialisation (configure()).
#include <cmath>
#include <cstdint>

#include <Eigen/Core>

#include "fw/core/status.hpp"
#include "fw/core/time.hpp"
#include "fw/wbc/config.hpp"
#include "solvers/qp/qp_types.hpp"

namespace cocarry::wbc {

/// Task gains (eq. 40): K stiffness, B damping; B < 0 means B = 2 sqrt(K) (critically damped).
template <typename S>
struct TaskGains {
  S stiffness = S(50);
  S damping = S(-1);
  S b() const { return damping < S(0) ? S(2) * std::sqrt(stiffness) : damping; }
};

template <typename S>
struct WbcSettings {
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  using Mat3 = Eigen::Matrix<S, 3, 3>;
  S dt = core::control_period_seconds<S>();  ///< [s] control period (eq. 35)

  // Frames of the model (indices into Model::frame_*).
  int foot_frame[kFeet] = {-1, -1};          ///< [left, right] sole frames: origin at the sole centre, z = normal
  Vec3 foot_corners[kFeet][kFootCorners] = {};  ///< contact points in the sole frame
  int torso_frame = -1;
  int n_grasp = 0;                            ///< number of grasp points p_gr,i
  int grasp_frame[kMaxGraspPoints] = {-1, -1, -1, -1};
  int object_anchor = 0;                      ///< grasp point the object frame o is attached to
  /// Grasp points the hold constraints (Sect. 4.3.5) tie together: the first n_hold; -1: all
  /// n_grasp (the spec). A body contact (chest) left out slides on the object instead.
  int n_hold = -1;
  Mat3 object_R = Mat3::Identity();           ///< o in the anchor frame
  Vec3 object_p = Vec3::Zero();               ///< [m]

  // Weights of eq. 27 and the subtasks (44-50).
  S w_com = S(1000), w_torso = S(100), w_swing = S(1000), w_grasp = S(100), w_object = S(100);
  S w_posture = S(1);
  S w_lambda = S(1e-6);        ///< eq. 29
  S w_regularisation = S(1e-8);  ///< on qddot: keeps H positive definite on the base block
  TaskGains<S> com{S(100), S(-1)}, torso{S(100), S(-1)}, swing{S(400), S(-1)}, grasp{S(50), S(-1)},
      object{S(50), S(-1)}, posture{S(10), S(-1)};

  S friction_coefficient = S(0.5);
  int generators = 4;                 ///< per contact point (<= kMaxGenerators)
  /// Contact selection (eq. 43 with a selection matrix, Vaillant et al. 2016): bit k constrains
  /// axis k of [v; w] (world-aligned); 0x3F = all six. A cleared bit releases that DOF.
  std::uint8_t contact_mask[kFeet] = {0x3F, 0x3F};
  S contact_velocity_damping = S(0);  ///< [1/s] eq. 43 + kd J qdot (0: eq. 43 exactly)
  /// [1/s^2] Baumgarte position term: eq. 43 + kp (anchor - pose), the anchor latched when the
  /// foot enters contact; corrects the model's second-order foot drift (0: eq. 43 exactly).
  S contact_position_gain = S(0);
  /// Measured hand forces in the dynamics: eq. 33 becomes tau = H qdd + C qdot + tau_g - J_con' f_con
  /// - sum_i J_gr,i' f_gr,i, so the contact forces, the ZMP and the joint torques of the solution
  /// carry the object's weight and the partner's pull (the spec leaves this to the position servos).
  bool external_forces = false;
  S hold_velocity_damping = S(0);     ///< [1/s] same for the grasp pairs
  S guard_force = S(15);              ///< [N] squeeze: a grasp point stops above this force
  S failure_damping = S(20);          ///< [1/s] QP failure: qddot = -k qdot
  bool torque_limits = true;          ///< eq. 34
  bool joint_limits = true;           ///< eq. 36
  S torque_limit_scale = S(1);        ///< multiplies the model's effort limits
  qp::Settings qp = default_qp_settings();  ///< warm-started by default

  static qp::Settings default_qp_settings() {
    qp::Settings s;
    s.warm_start = true;
    return s;
  }

  [[nodiscard]] Status validate() const {
    const bool pos = dt > S(0) && w_com >= S(0) && w_torso >= S(0) && w_swing >= S(0) && w_grasp >= S(0) &&
                     w_object >= S(0) && w_posture >= S(0) && w_lambda > S(0) && w_regularisation >= S(0) &&
                     friction_coefficient > S(0) && guard_force > S(0) && failure_damping >= S(0) &&
                     torque_limit_scale > S(0) && contact_velocity_damping >= S(0) && hold_velocity_damping >= S(0) &&
                     contact_position_gain >= S(0) && std::isfinite(contact_position_gain);
    const bool masks = contact_mask[kLeft] <= 0x3F && contact_mask[kRight] <= 0x3F;
    const bool counts = masks && generators >= 3 && generators <= kMaxGenerators && n_grasp >= 0 &&
                        n_grasp <= kMaxGraspPoints && (n_grasp == 0 || (object_anchor >= 0 && object_anchor < n_grasp)) &&
                        n_hold >= -1 && n_hold <= n_grasp;
    const TaskGains<S> all[] = {com, torso, swing, grasp, object, posture};
    bool gains = true;
    for (const auto& g : all) gains = gains && g.stiffness >= S(0) && std::isfinite(g.stiffness + g.damping);
    if (!pos || !counts || !gains || !std::isfinite(dt + w_com + w_torso + w_swing + w_grasp + w_object + w_posture +
                                                    w_lambda + friction_coefficient)) {
      return Status::kInvalidInput;
    }
    return qp.validate();
  }
};

}  // namespace cocarry::wbc

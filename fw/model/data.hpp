// Data: the workspace of the algorithms for one Model type. Every member has a compile-time
// size: a Data never allocates and can live in static storage (.bss). Matrices are sized to the
// capacity (kMaxNv); algorithms fill the top-left nv x nv part (all of it for the firmware robot,
// whose capacity is exact).
#pragma once

#include <Eigen/Core>

#include "fw/model/model.hpp"

namespace cocarry::model {

template <typename S, int NB, int NF>
struct Data {
  using ModelType = Model<S, NB, NF>;
  static constexpr int kMaxNv = ModelType::kMaxNv;
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  using Mat3 = Eigen::Matrix<S, 3, 3>;
  using Vector6 = Eigen::Matrix<S, 6, 1>;
  using TangentVector = typename ModelType::TangentVector;
  using MatrixNv = Eigen::Matrix<S, kMaxNv, kMaxNv>;
  using Matrix6xNv = Eigen::Matrix<S, 6, kMaxNv>;
  using Matrix3xNv = Eigen::Matrix<S, 3, kMaxNv>;

  // Kinematics (forward_kinematics).
  Mat3 liR[NB];   ///< parent_R_body at q
  Vec3 lip[NB];   ///< [m] body origin in the parent frame at q
  Mat3 oR[NB];    ///< world_R_body
  Vec3 op[NB];    ///< [m] body origin in the world
  Vec3 v[NB];     ///< [m/s] body twist, linear part, body frame
  Vec3 w[NB];     ///< [rad/s] body twist, angular part, body frame
  Vec3 a[NB];     ///< [m/s^2] spatial acceleration, linear part, body frame (rnea: includes -g)
  Vec3 alpha[NB]; ///< [rad/s^2] angular acceleration, body frame
  Vec3 f[NB];     ///< [N] rnea: body wrench force, body frame (then accumulated over the subtree)
  Vec3 n[NB];     ///< [N m] rnea: body wrench moment about the body origin

  // Frames (update_frame_placements).
  Mat3 oRf[NF];   ///< world_R_frame
  Vec3 opf[NF];   ///< [m] frame origin in the world

  // Composite and subtree quantities.
  S Yc_m[NB];     ///< crba: composite mass [kg] (subtree of b)
  Vec3 Yc_h[NB];  ///< crba: composite first moment [kg m], world axes, about the base origin
  Mat3 Yc_I[NB];  ///< crba: composite rotational inertia [kg m^2]
  Vec3 S_lin[NB]; ///< crba: joint motion column, linear part (world axes, about the base origin)
  Vec3 S_ang[NB]; ///< crba: joint motion column, angular part (world axes)
  S sub_mass[NB];    ///< [kg] subtree mass (com, gravity)
  Vec3 sub_moment[NB];  ///< [kg m] subtree sum of m_i * com_i, world frame

  // Results.
  MatrixNv M;      ///< crba: joint-space mass matrix (symmetric, full). Read-only for users: crba
                   ///< never rewrites the structural zeros (set here, at construction)
  TangentVector tau;  ///< rnea
  TangentVector nle;  ///< nonlinear_effects: C(q, v) v + g(q)
  TangentVector g;    ///< gravity_torques
  Matrix6xNv J;    ///< compute_joint_jacobians: joint motion columns, world frame, at the world origin
  Matrix3xNv Jcom; ///< com_jacobian: d com / d v (world frame)
  Vec3 com;        ///< [m] centre of mass, world
  Vec3 vcom;       ///< [m/s] centre-of-mass velocity, world
  S mass = S(0);   ///< [kg] total mass

  explicit Data(const ModelType& /*model*/) { clear(); }
  Data() { clear(); }

  void clear() {
    for (int b = 0; b < NB; ++b) {
      liR[b].setIdentity();
      oR[b].setIdentity();
      lip[b].setZero();
      op[b].setZero();
      v[b].setZero();
      w[b].setZero();
      a[b].setZero();
      alpha[b].setZero();
      f[b].setZero();
      n[b].setZero();
      Yc_m[b] = S(0);
      Yc_h[b].setZero();
      Yc_I[b].setZero();
      S_lin[b].setZero();
      S_ang[b].setZero();
      sub_mass[b] = S(0);
      sub_moment[b].setZero();
    }
    for (int i = 0; i < NF; ++i) {
      oRf[i].setIdentity();
      opf[i].setZero();
    }
    M.setZero();
    tau.setZero();
    nle.setZero();
    g.setZero();
    J.setZero();
    Jcom.setZero();
    com.setZero();
    vcom.setZero();
  }
};

}  // namespace cocarry::model

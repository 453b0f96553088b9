// Forward kinematics: poses, twists and accelerations of every body (conventions: algorithms.hpp).
#pragma once

#include "fw/model/algorithm/passes.hpp"

namespace cocarry::model {

/// Poses of every body (data.oR, data.op, data.liR, data.lip).
template <typename S, int NB, int NF>
void forward_kinematics(const Model<S, NB, NF>& m, Data<S, NB, NF>& d,
                        const typename Model<S, NB, NF>::ConfigVector& q) {
  detail::kinematics_pass(m, d, q);
}

/// Poses and body twists; data.a / data.alpha receive the bias accelerations (qdd = 0), which
/// frame_bias_acceleration (Jdot * qdot) uses.
template <typename S, int NB, int NF>
void forward_kinematics(const Model<S, NB, NF>& m, Data<S, NB, NF>& d,
                        const typename Model<S, NB, NF>::ConfigVector& q,
                        const typename Model<S, NB, NF>::TangentVector& v) {
  using TV = typename Model<S, NB, NF>::TangentVector;
  detail::kinematics_pass(m, d, q);
  const Eigen::Matrix<S, 3, 1> zero = Eigen::Matrix<S, 3, 1>::Zero();
  detail::motion_pass(m, d, v, static_cast<const TV*>(nullptr), zero, zero);
}

/// Poses, twists and spatial accelerations (no gravity) of every body.
template <typename S, int NB, int NF>
void forward_kinematics(const Model<S, NB, NF>& m, Data<S, NB, NF>& d,
                        const typename Model<S, NB, NF>::ConfigVector& q,
                        const typename Model<S, NB, NF>::TangentVector& v,
                        const typename Model<S, NB, NF>::TangentVector& a) {
  detail::kinematics_pass(m, d, q);
  detail::motion_pass(m, d, v, &a, Eigen::Matrix<S, 3, 1>(a.template segment<3>(0)),
                      Eigen::Matrix<S, 3, 1>(a.template segment<3>(3)));
}

}  // namespace cocarry::model

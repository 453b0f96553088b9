// Centre of mass, its velocity and its Jacobian (conventions: algorithms.hpp).
#pragma once

#include "fw/model/algorithm/kinematics.hpp"
#include "fw/model/algorithm/passes.hpp"

namespace cocarry::model {

/// Centre of mass (data.com) and total mass (data.mass). Runs forward_kinematics(q).
template <typename S, int NB, int NF>
const Eigen::Matrix<S, 3, 1>& center_of_mass(const Model<S, NB, NF>& m, Data<S, NB, NF>& d,
                                             const typename Model<S, NB, NF>::ConfigVector& q) {
  detail::kinematics_pass(m, d, q);
  detail::subtree_moments(m, d);
  return d.com;
}

/// Centre of mass and its velocity (data.com, data.vcom). Runs forward_kinematics(q, v).
template <typename S, int NB, int NF>
const Eigen::Matrix<S, 3, 1>& center_of_mass(const Model<S, NB, NF>& m, Data<S, NB, NF>& d,
                                             const typename Model<S, NB, NF>::ConfigVector& q,
                                             const typename Model<S, NB, NF>::TangentVector& v) {
  forward_kinematics(m, d, q, v);
  detail::subtree_moments(m, d);
  Eigen::Matrix<S, 3, 1> momentum = Eigen::Matrix<S, 3, 1>::Zero();
  for (int b = 0; b < m.nbodies; ++b) {
    // m v_com,b = R (m v + w x h)
    momentum.noalias() += d.oR[b] * (m.mass[b] * d.v[b] + d.w[b].cross(m.first_moment[b]));
  }
  d.vcom = momentum / d.mass;
  return d.com;
}

/// CoM Jacobian (data.Jcom, 3 x nv, world frame) and data.com. Runs forward_kinematics(q).
template <typename S, int NB, int NF>
const typename Data<S, NB, NF>::Matrix3xNv& com_jacobian(const Model<S, NB, NF>& m, Data<S, NB, NF>& d,
                                                         const typename Model<S, NB, NF>::ConfigVector& q) {
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  center_of_mass(m, d, q);
  const S inv_mass = S(1) / d.mass;
  d.Jcom.template block<3, 3>(0, 0) = d.oR[0];
  d.Jcom.template block<3, 3>(0, 3).noalias() = -detail::skew<S>(d.com - d.op[0]) * d.oR[0];
  for (int b = 1; b < m.nbodies; ++b) {
    const Vec3 u = d.oR[b] * m.axis[b];
    if (m.type[b] == JointType::kRevolute) {
      d.Jcom.col(5 + b) = u.cross(d.sub_moment[b] - d.sub_mass[b] * d.op[b]) * inv_mass;
    } else {
      d.Jcom.col(5 + b) = u * (d.sub_mass[b] * inv_mass);
    }
  }
  return d.Jcom;
}

}  // namespace cocarry::model

// Inverse dynamics (RNEA), nonlinear effects and generalized gravity (conventions:
// algorithms.hpp).
#pragma once

#include "fw/model/algorithm/center_of_mass.hpp"
#include "fw/model/algorithm/passes.hpp"

namespace cocarry::model {

/// Inverse dynamics tau = M(q) a + C(q, v) v + g(q) (data.tau), recursive Newton-Euler with gravity
/// as a fictitious base acceleration. The base entries are the wrench [f; n] on the base in its frame.
template <typename S, int NB, int NF>
const typename Model<S, NB, NF>::TangentVector& rnea(const Model<S, NB, NF>& m, Data<S, NB, NF>& d,
                                                     const typename Model<S, NB, NF>::ConfigVector& q,
                                                     const typename Model<S, NB, NF>::TangentVector& v,
                                                     const typename Model<S, NB, NF>::TangentVector& a) {
  detail::kinematics_pass(m, d, q);
  const Eigen::Matrix<S, 3, 1> a0 = a.template segment<3>(0) - d.oR[0].transpose() * m.gravity;
  detail::rnea_pass(m, d, v, &a, a0, Eigen::Matrix<S, 3, 1>(a.template segment<3>(3)));
  return d.tau;
}

/// Nonlinear effects C(q, v) v + g(q) (data.nle) = rnea(q, v, 0).
template <typename S, int NB, int NF>
const typename Model<S, NB, NF>::TangentVector& nonlinear_effects(
    const Model<S, NB, NF>& m, Data<S, NB, NF>& d, const typename Model<S, NB, NF>::ConfigVector& q,
    const typename Model<S, NB, NF>::TangentVector& v) {
  using TV = typename Model<S, NB, NF>::TangentVector;
  detail::kinematics_pass(m, d, q);
  const Eigen::Matrix<S, 3, 1> a0 = -(d.oR[0].transpose() * m.gravity);
  detail::rnea_pass(m, d, v, static_cast<const TV*>(nullptr), a0, Eigen::Matrix<S, 3, 1>(Eigen::Matrix<S, 3, 1>::Zero()));
  d.nle = d.tau;
  return d.nle;
}

/// Generalized gravity g(q) (data.g) from subtree masses and centres of mass (not through RNEA,
/// so that the two check each other). Also sets data.com.
template <typename S, int NB, int NF>
const typename Model<S, NB, NF>::TangentVector& gravity_torques(
    const Model<S, NB, NF>& m, Data<S, NB, NF>& d, const typename Model<S, NB, NF>::ConfigVector& q) {
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  center_of_mass(m, d, q);
  const Vec3 up = -m.gravity;  // support force per unit mass
  const Eigen::Matrix<S, 3, 3> R0T = d.oR[0].transpose();
  d.g.template segment<3>(0).noalias() = R0T * (d.mass * up);
  d.g.template segment<3>(3).noalias() = R0T * (d.sub_moment[0] - d.mass * d.op[0]).cross(up);
  for (int b = 1; b < m.nbodies; ++b) {
    const Vec3 u = d.oR[b] * m.axis[b];
    d.g[5 + b] = m.type[b] == JointType::kRevolute
                     ? u.dot((d.sub_moment[b] - d.sub_mass[b] * d.op[b]).cross(up))
                     : u.dot(d.sub_mass[b] * up);
  }
  return d.g;
}

}  // namespace cocarry::model

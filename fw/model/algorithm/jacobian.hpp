// Joint and frame Jacobians, and the frame bias acceleration Jdot * qdot (conventions:
// algorithms.hpp).
#pragma once

#include <cstdint>

#include "fw/model/algorithm/frames.hpp"
#include "fw/model/algorithm/passes.hpp"

namespace cocarry::model {

enum class ReferenceFrame : std::uint8_t { kWorldAligned = 0, kLocal = 1 };

template <typename S, int NB, int NF>
using Matrix6xNv = typename Data<S, NB, NF>::Matrix6xNv;

/// All joint motion columns in the world frame at the world origin (data.J, Pinocchio's
/// computeJointJacobians). Runs forward_kinematics(q).
template <typename S, int NB, int NF>
const typename Data<S, NB, NF>::Matrix6xNv& compute_joint_jacobians(
    const Model<S, NB, NF>& m, Data<S, NB, NF>& d, const typename Model<S, NB, NF>::ConfigVector& q) {
  detail::kinematics_pass(m, d, q);
  const Eigen::Matrix<S, 3, 3>& R0 = d.oR[0];
  d.J.template block<3, 3>(0, 0) = R0;
  d.J.template block<3, 3>(3, 0).setZero();
  d.J.template block<3, 3>(0, 3).noalias() = detail::skew(d.op[0]) * R0;
  d.J.template block<3, 3>(3, 3) = R0;
  for (int b = 1; b < m.nbodies; ++b) {
    const Eigen::Matrix<S, 3, 1> u = d.oR[b] * m.axis[b];
    if (m.type[b] == JointType::kRevolute) {
      d.J.template block<3, 1>(0, 5 + b) = d.op[b].cross(u);
      d.J.template block<3, 1>(3, 5 + b) = u;
    } else {
      d.J.template block<3, 1>(0, 5 + b) = u;
      d.J.template block<3, 1>(3, 5 + b).setZero();
    }
  }
  return d.J;
}

/// Jacobian of a frame (6 x nv, [linear; angular], see ReferenceFrame), written to J (columns of
/// joints that do not move the frame are zero). Requires forward_kinematics; also updates the
/// frame's placement.
template <typename S, int NB, int NF>
void frame_jacobian(const Model<S, NB, NF>& m, Data<S, NB, NF>& d, int frame, ReferenceFrame rf,
                    typename Data<S, NB, NF>::Matrix6xNv& J) {
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  update_frame_placement(m, d, frame);
  const Vec3 x = d.opf[frame];
  J.setZero();
  int b = m.frame_body[frame];
  while (b > 0) {
    const Vec3 u = d.oR[b] * m.axis[b];
    if (m.type[b] == JointType::kRevolute) {
      J.template block<3, 1>(0, 5 + b) = u.cross(x - d.op[b]);
      J.template block<3, 1>(3, 5 + b) = u;
    } else {
      J.template block<3, 1>(0, 5 + b) = u;
    }
    b = m.parent[b];
  }
  const Eigen::Matrix<S, 3, 3>& R0 = d.oR[0];
  J.template block<3, 3>(0, 0) = R0;
  J.template block<3, 3>(0, 3).noalias() = -detail::skew<S>(x - d.op[0]) * R0;
  J.template block<3, 3>(3, 3) = R0;
  if (rf == ReferenceFrame::kLocal) {
    const Eigen::Matrix<S, 3, 3> RT = d.oRf[frame].transpose();
    for (int c = 0; c < m.nv; ++c) {
      const Vec3 lin = J.template block<3, 1>(0, c);
      const Vec3 ang = J.template block<3, 1>(3, c);
      J.template block<3, 1>(0, c).noalias() = RT * lin;
      J.template block<3, 1>(3, c).noalias() = RT * ang;
    }
  }
}

/// Classical acceleration of the frame origin and angular acceleration at qdd = 0, i.e. Jdot * qdot
/// for the kWorldAligned Jacobian ([linear; angular], in the axes of `rf`). Requires
/// forward_kinematics(q, v) as the last kinematics call.
template <typename S, int NB, int NF>
Eigen::Matrix<S, 6, 1> frame_bias_acceleration(const Model<S, NB, NF>& m, Data<S, NB, NF>& d, int frame,
                                               ReferenceFrame rf) {
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  const int b = m.frame_body[frame];
  const Vec3& r = m.frame_p[frame];
  const Vec3 vf = d.v[b] + d.w[b].cross(r);
  const Vec3 af = d.a[b] + d.alpha[b].cross(r) + d.w[b].cross(vf);  // spatial -> classical
  Eigen::Matrix<S, 6, 1> out;
  if (rf == ReferenceFrame::kWorldAligned) {
    out.template head<3>().noalias() = d.oR[b] * af;
    out.template tail<3>().noalias() = d.oR[b] * d.alpha[b];
  } else {
    out.template head<3>().noalias() = m.frame_R[frame].transpose() * af;
    out.template tail<3>().noalias() = m.frame_R[frame].transpose() * d.alpha[b];
  }
  return out;
}

}  // namespace cocarry::model

// Rigid-body algorithms over (const Model&, Data&), floating base on SE(3), Featherstone's
// body-coordinate spatial algebra with [linear; angular] ordering.
//
// Configuration convention (Pinocchio's):
//   q = [base position (3, world); base quaternion x y z w (4); joint positions (model order)]
//   v = [base linear velocity (3); base angular velocity (3), both in the base frame; joint velocities]
//   a = dv/dt (base part: body-frame spatial acceleration).
// Jacobians come in two flavours (ReferenceFrame): kWorldAligned = velocity of the frame origin and
// angular velocity, both in world coordinates (Pinocchio's LOCAL_WORLD_ALIGNED); kLocal = the same
// in the frame's own axes (Pinocchio's LOCAL).
//
// The functions are total: they never fail, allocate or throw. Inputs must be finite with a unit
// base quaternion: check untrusted inputs once with check_state() (returns a Status).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <cmath>

#include "fw/core/status.hpp"
#include "fw/model/data.hpp"
#include "fw/model/model.hpp"

namespace cocarry::model {

enum class ReferenceFrame : std::uint8_t { kWorldAligned = 0, kLocal = 1 };

template <typename S, int NB, int NF>
using Matrix6xNv = typename Data<S, NB, NF>::Matrix6xNv;

namespace detail {

template <typename S>
inline Eigen::Matrix<S, 3, 3> skew(const Eigen::Matrix<S, 3, 1>& x) {
  Eigen::Matrix<S, 3, 3> m;
  m << S(0), -x.z(), x.y(), x.z(), S(0), -x.x(), -x.y(), x.x(), S(0);
  return m;
}

/// Rotation of angle `angle` about unit axis `u` (Rodrigues).
template <typename S>
inline Eigen::Matrix<S, 3, 3> axis_rotation(const Eigen::Matrix<S, 3, 1>& u, S angle) {
  using std::cos;
  using std::sin;
  const S c = cos(angle), s = sin(angle), t = S(1) - c;
  Eigen::Matrix<S, 3, 3> R;
  R << t * u.x() * u.x() + c, t * u.x() * u.y() - s * u.z(), t * u.x() * u.z() + s * u.y(),  //
      t * u.x() * u.y() + s * u.z(), t * u.y() * u.y() + c, t * u.y() * u.z() - s * u.x(),   //
      t * u.x() * u.z() - s * u.y(), t * u.y() * u.z() + s * u.x(), t * u.z() * u.z() + c;
  return R;
}

/// Unit quaternion (x, y, z, w) -> rotation matrix.
template <typename S>
inline Eigen::Matrix<S, 3, 3> quaternion_matrix(S x, S y, S z, S w) {
  Eigen::Matrix<S, 3, 3> R;
  R << S(1) - S(2) * (y * y + z * z), S(2) * (x * y - z * w), S(2) * (x * z + y * w),  //
      S(2) * (x * y + z * w), S(1) - S(2) * (x * x + z * z), S(2) * (y * z - x * w),   //
      S(2) * (x * z - y * w), S(2) * (y * z + x * w), S(1) - S(2) * (x * x + y * y);
  return R;
}

/// Joint placement parent_X_body at joint position qj.
template <typename S, int NB, int NF>
inline void joint_transform(const Model<S, NB, NF>& m, int b, S qj, Eigen::Matrix<S, 3, 3>& R,
                            Eigen::Matrix<S, 3, 1>& p) {
  if (m.type[b] == JointType::kRevolute) {
    R.noalias() = m.placement_R[b] * axis_rotation(m.axis[b], qj);
    p = m.placement_p[b];
  } else {
    R = m.placement_R[b];
    p.noalias() = m.placement_p[b] + m.placement_R[b] * (m.axis[b] * qj);
  }
}

/// Poses only: liR, lip, oR, op of every body. Revolute joints about +x/+y/+z with an identity
/// placement rotation (all of JVRC-1's) take a fast path: two columns of the parent rotation mix.
template <typename S, int NB, int NF, typename Q>
inline void kinematics_pass(const Model<S, NB, NF>& m, Data<S, NB, NF>& d, const Q& q) {
  using std::cos;
  using std::sin;
  d.oR[0] = quaternion_matrix<S>(q[3], q[4], q[5], q[6]);
  d.op[0] = q.template head<3>();
  for (int b = 1; b < m.nbodies; ++b) {
    const int p = m.parent[b];
    const int k = m.axis_code[b];
    if (m.type[b] == JointType::kRevolute && k >= 0 && m.placement_identity[b]) {
      const S qj = q[6 + b];
      const S c = cos(qj), s = sin(qj);
      // Elementary rotation about axis k: columns i = k+1, j = k+2 (cyclic) rotate in their plane.
      const int i = (k + 1) % 3, j = (k + 2) % 3;
      Eigen::Matrix<S, 3, 3>& L = d.liR[b];
      L.setIdentity();
      L(i, i) = c;
      L(j, i) = s;
      L(i, j) = -s;
      L(j, j) = c;
      d.lip[b] = m.placement_p[b];
      const Eigen::Matrix<S, 3, 3>& P = d.oR[p];
      Eigen::Matrix<S, 3, 3>& O = d.oR[b];
      O.col(k) = P.col(k);
      O.col(i) = c * P.col(i) + s * P.col(j);
      O.col(j) = c * P.col(j) - s * P.col(i);
    } else {
      joint_transform(m, b, q[6 + b], d.liR[b], d.lip[b]);
      d.oR[b].noalias() = d.oR[p] * d.liR[b];
    }
    d.op[b].noalias() = d.op[p] + d.oR[p] * d.lip[b];
  }
}

/// Velocities and accelerations of every body (poses must be current). The base acceleration is
/// (a0_lin, a0_ang); qdd == nullptr means joint accelerations of zero (bias accelerations).
template <typename S, int NB, int NF, typename V, typename A>
inline void motion_pass(const Model<S, NB, NF>& m, Data<S, NB, NF>& d, const V& v, const A* qdd,
                        const Eigen::Matrix<S, 3, 1>& a0_lin, const Eigen::Matrix<S, 3, 1>& a0_ang) {
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  d.v[0] = v.template segment<3>(0);
  d.w[0] = v.template segment<3>(3);
  d.a[0] = a0_lin;
  d.alpha[0] = a0_ang;
  for (int b = 1; b < m.nbodies; ++b) {
    const int p = m.parent[b];
    const Eigen::Matrix<S, 3, 3>& R = d.liR[b];
    const Vec3& r = d.lip[b];
    const S qd = v[5 + b];
    const Vec3 s = m.axis[b] * qd;
    // X * parent motion: w_c = R^T w_p, v_c = R^T (v_p + w_p x r).
    Vec3 wc = R.transpose() * d.w[p];
    Vec3 vc = R.transpose() * (d.v[p] + d.w[p].cross(r));
    Vec3 alc = R.transpose() * d.alpha[p];
    Vec3 ac = R.transpose() * (d.a[p] + d.alpha[p].cross(r));
    if (m.type[b] == JointType::kRevolute) {
      wc += s;
      // v x (S qd) with S qd = (0, s): (v x s, w x s).
      ac += vc.cross(s);
      alc += wc.cross(s);
      if (qdd != nullptr) alc += m.axis[b] * (*qdd)[5 + b];
    } else {
      vc += s;
      ac += wc.cross(s);  // (w x s, 0)
      if (qdd != nullptr) ac += m.axis[b] * (*qdd)[5 + b];
    }
    d.w[b] = wc;
    d.v[b] = vc;
    d.alpha[b] = alc;
    d.a[b] = ac;
  }
}

/// Subtree mass and first moment (world frame) of every body; poses must be current.
template <typename S, int NB, int NF>
inline void subtree_moments(const Model<S, NB, NF>& m, Data<S, NB, NF>& d) {
  for (int b = 0; b < m.nbodies; ++b) {
    d.sub_mass[b] = m.mass[b];
    d.sub_moment[b].noalias() = m.mass[b] * d.op[b] + d.oR[b] * m.first_moment[b];
  }
  for (int b = m.nbodies - 1; b > 0; --b) {
    d.sub_mass[m.parent[b]] += d.sub_mass[b];
    d.sub_moment[m.parent[b]] += d.sub_moment[b];
  }
  d.mass = d.sub_mass[0];
  d.com = d.sub_moment[0] / d.mass;
}

/// RNEA with the base acceleration a0 (which carries -g), results in d.tau.
template <typename S, int NB, int NF, typename V, typename A>
inline void rnea_pass(const Model<S, NB, NF>& m, Data<S, NB, NF>& d, const V& v, const A* qdd,
                      const Eigen::Matrix<S, 3, 1>& a0_lin, const Eigen::Matrix<S, 3, 1>& a0_ang) {
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  motion_pass(m, d, v, qdd, a0_lin, a0_ang);
  for (int b = 0; b < m.nbodies; ++b) {
    const Vec3& h = m.first_moment[b];
    // f = I a + v x* (I v), I (v, w) = (m v + w x h, I_o w + h x v).
    const Vec3 fv = m.mass[b] * d.v[b] + d.w[b].cross(h);
    const Vec3 nv = m.inertia_origin[b] * d.w[b] + h.cross(d.v[b]);
    d.f[b] = m.mass[b] * d.a[b] + d.alpha[b].cross(h) + d.w[b].cross(fv);
    d.n[b] = m.inertia_origin[b] * d.alpha[b] + h.cross(d.a[b]) + d.w[b].cross(nv) + d.v[b].cross(fv);
  }
  for (int b = m.nbodies - 1; b > 0; --b) {
    const int p = m.parent[b];
    d.tau[5 + b] = m.type[b] == JointType::kRevolute ? m.axis[b].dot(d.n[b]) : m.axis[b].dot(d.f[b]);
    const Vec3 fp = d.liR[b] * d.f[b];
    d.f[p] += fp;
    d.n[p] += d.liR[b] * d.n[b] + d.lip[b].cross(fp);
  }
  d.tau.template segment<3>(0) = d.f[0];
  d.tau.template segment<3>(3) = d.n[0];
}

}  // namespace detail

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

/// World placement of every frame (data.oRf, data.opf). Requires forward_kinematics.
template <typename S, int NB, int NF>
void update_frame_placements(const Model<S, NB, NF>& m, Data<S, NB, NF>& d) {
  for (int f = 0; f < m.nframes; ++f) {
    const int b = m.frame_body[f];
    d.oRf[f].noalias() = d.oR[b] * m.frame_R[f];
    d.opf[f].noalias() = d.op[b] + d.oR[b] * m.frame_p[f];
  }
}

/// World placement of one frame. Requires forward_kinematics.
template <typename S, int NB, int NF>
void update_frame_placement(const Model<S, NB, NF>& m, Data<S, NB, NF>& d, int frame) {
  const int b = m.frame_body[frame];
  d.oRf[frame].noalias() = d.oR[b] * m.frame_R[frame];
  d.opf[frame].noalias() = d.op[b] + d.oR[b] * m.frame_p[frame];
}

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

/// Joint-space mass matrix (data.M, full symmetric nv x nv), composite-rigid-body algorithm in
/// world-aligned axes about the base origin (composites are then plain sums, and M_ij = S_j . F_i
/// needs no frame change per ancestor). Runs forward_kinematics(q).
template <typename S, int NB, int NF>
const typename Data<S, NB, NF>::MatrixNv& crba(const Model<S, NB, NF>& m, Data<S, NB, NF>& d,
                                               const typename Model<S, NB, NF>::ConfigVector& q) {
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  using Mat3 = Eigen::Matrix<S, 3, 3>;
  detail::kinematics_pass(m, d, q);
  // Entries of joints on different branches are structural zeros, set when Data is constructed and
  // never written here: data.M belongs to crba (copy it before modifying it).
  const Vec3 o = d.op[0];
  for (int b = 0; b < m.nbodies; ++b) {
    // Body inertia moved to world axes (R) and to the base origin (p), with h_r = R h:
    // h' = h_r + m p,  I' = R I R^T + 2 (h_r.p) 1 - p h_r^T - h_r p^T + m (|p|^2 1 - p p^T).
    const Mat3& R = d.oR[b];
    const Vec3 p = d.op[b] - o;
    const Vec3 hr = R * m.first_moment[b];
    Mat3 RI;
    RI.noalias() = R * m.inertia_origin[b];
    Mat3 I;
    I.noalias() = RI * R.transpose();
    const S mb = m.mass[b];
    I.noalias() -= p * hr.transpose() + hr * p.transpose() + mb * (p * p.transpose());
    I.diagonal().array() += S(2) * hr.dot(p) + mb * p.squaredNorm();
    d.Yc_m[b] = mb;
    d.Yc_h[b] = hr + mb * p;
    d.Yc_I[b] = I;
    // Joint motion column about the base origin, world axes.
    const Vec3 u = R * m.axis[b];
    if (m.type[b] == JointType::kRevolute) {
      d.S_lin[b] = p.cross(u);
      d.S_ang[b] = u;
    } else {
      d.S_lin[b] = u;
      d.S_ang[b].setZero();
    }
  }
  for (int b = m.nbodies - 1; b > 0; --b) {
    const int p = m.parent[b];
    d.Yc_m[p] += d.Yc_m[b];
    d.Yc_h[p] += d.Yc_h[b];
    d.Yc_I[p] += d.Yc_I[b];
  }
  const Mat3 R0T = d.oR[0].transpose();
  for (int b = m.nbodies - 1; b > 0; --b) {
    // F = Yc S, with Y (v, w) = (m v + w x h, I w + h x v).
    const Vec3& sl = d.S_lin[b];
    const Vec3& sa = d.S_ang[b];
    const Vec3 f = d.Yc_m[b] * sl + sa.cross(d.Yc_h[b]);
    const Vec3 n = d.Yc_I[b] * sa + d.Yc_h[b].cross(sl);
    const int ib = 5 + b;
    d.M(ib, ib) = sl.dot(f) + sa.dot(n);
    for (int j = m.parent[b]; j > 0; j = m.parent[j]) {
      const S mij = d.S_lin[j].dot(f) + d.S_ang[j].dot(n);
      d.M(5 + j, ib) = mij;
      d.M(ib, 5 + j) = mij;
    }
    // Base columns: the base twist (base axes) is blockdiag(R0) times the world-aligned one.
    const Vec3 fb = R0T * f;
    const Vec3 nb = R0T * n;
    d.M.template block<3, 1>(0, ib) = fb;
    d.M.template block<3, 1>(3, ib) = nb;
    d.M.template block<1, 3>(ib, 0) = fb.transpose();
    d.M.template block<1, 3>(ib, 3) = nb.transpose();
  }
  // Base block: [[m 1, -[h]], [[h], I]] in base axes.
  const Vec3 h0 = R0T * d.Yc_h[0];
  const Mat3 Hs = detail::skew<S>(h0);
  d.M.template block<3, 3>(0, 0) = d.Yc_m[0] * Mat3::Identity();
  d.M.template block<3, 3>(0, 3) = -Hs;
  d.M.template block<3, 3>(3, 0) = Hs;
  Mat3 I0;
  I0.noalias() = R0T * d.Yc_I[0];
  d.M.template block<3, 3>(3, 3).noalias() = I0 * d.oR[0];
  return d.M;
}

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

/// q_out = q (+) dv: base by the SE(3) exponential of the body twist dv[0:6] (right
/// multiplication, as Pinocchio), joints by addition. q_out may alias q.
template <typename S, int NB, int NF>
void integrate(const Model<S, NB, NF>& m, const typename Model<S, NB, NF>::ConfigVector& q,
               const typename Model<S, NB, NF>::TangentVector& dv, typename Model<S, NB, NF>::ConfigVector& q_out) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  using Mat3 = Eigen::Matrix<S, 3, 3>;
  const Vec3 nu = dv.template segment<3>(0);
  const Vec3 om = dv.template segment<3>(3);
  const S t2 = om.squaredNorm();
  const S t = sqrt(t2);
  S b, c, hs, hc;  // (1 - cos t) / t^2, (t - sin t) / t^3, sin(t/2)/t, cos(t/2)
  if (t2 < S(1e-6)) {
    b = S(0.5) - t2 / S(24);
    c = S(1) / S(6) - t2 / S(120);
    hs = S(0.5) - t2 / S(48);
    hc = S(1) - t2 / S(8);
  } else {
    b = (S(1) - cos(t)) / t2;
    c = (t - sin(t)) / (t2 * t);
    hs = sin(t / S(2)) / t;
    hc = cos(t / S(2));
  }
  const Mat3 W = detail::skew<S>(om);
  const Vec3 dp = nu + b * W * nu + c * W * (W * nu);  // V(om) nu
  const Mat3 R = detail::quaternion_matrix<S>(q[3], q[4], q[5], q[6]);
  const Vec3 p_new = q.template head<3>() + R * dp;
  // Quaternion product q * exp(om / 2), (x, y, z, w) storage.
  const S x1 = q[3], y1 = q[4], z1 = q[5], w1 = q[6];
  const S x2 = hs * om.x(), y2 = hs * om.y(), z2 = hs * om.z(), w2 = hc;
  S xn = w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2;
  S yn = w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2;
  S zn = w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2;
  S wn = w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2;
  const S inv = S(1) / sqrt(xn * xn + yn * yn + zn * zn + wn * wn);
  for (int i = 7; i < m.nq; ++i) q_out[i] = q[i] + dv[i - 1];
  q_out.template head<3>() = p_new;
  q_out[3] = xn * inv;
  q_out[4] = yn * inv;
  q_out[5] = zn * inv;
  q_out[6] = wn * inv;
}

/// kInvalidInput if q or v has a non-finite entry in its first nq / nv entries or the base
/// quaternion's norm is off by more than 1e-3; data is not touched.
template <typename S, int NB, int NF>
[[nodiscard]] Status check_state(const Model<S, NB, NF>& m, const typename Model<S, NB, NF>::ConfigVector& q,
                   const typename Model<S, NB, NF>::TangentVector& v) {
  for (int i = 0; i < m.nq; ++i)
    if (!(q[i] - q[i] == S(0))) return Status::kInvalidInput;
  for (int i = 0; i < m.nv; ++i)
    if (!(v[i] - v[i] == S(0))) return Status::kInvalidInput;
  const S n2 = q.template segment<4>(3).squaredNorm();
  if (n2 < S(0.998) || n2 > S(1.002)) return Status::kInvalidInput;
  return Status::kOk;
}

}  // namespace cocarry::model

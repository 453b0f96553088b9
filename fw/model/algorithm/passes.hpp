// The recursive passes the algorithms share (Featherstone, body coordinates, [linear; angular]):
// poses, motion, subtree moments and RNEA. Internal: include the algorithm headers instead.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <cmath>

#include "fw/model/data.hpp"
#include "fw/model/model.hpp"

namespace cocarry::model {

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

}  // namespace cocarry::model

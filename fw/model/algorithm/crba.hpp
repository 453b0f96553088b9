// Joint-space mass matrix by the composite-rigid-body algorithm (conventions: algorithms.hpp).
#pragma once

#include "fw/model/algorithm/passes.hpp"

namespace cocarry::model {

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

}  // namespace cocarry::model

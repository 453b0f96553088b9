#pragma once
// Rigid transform (SE(3)) aXb: the pose of frame b in frame a, x_a = R x_b + p.
// Acting on motions and forces changes the frame they are expressed in, from b to a (the
// adjoint and its dual); act_inv goes back from a to b.
#include "fw/core/spatial/motion_force.hpp"

namespace cocarry::core {

template <typename S>
struct Transform {
  Matrix3<S> R = Matrix3<S>::Identity();  ///< orientation of b in a
  Vector3<S> p = Vector3<S>::Zero();      ///< origin of b in a [m]

  static Transform identity() { return Transform{}; }
  /// From a position and an xyzw quaternion; kInvalidInput (out untouched) when non-finite or
  /// the quaternion is not unit within tolerance.
  [[nodiscard]] static Status from_position_quaternion(const Vector3<S>& position, Vector4<S> xyzw, Transform& out) {
    if (!position.allFinite() || !ok(normalize_quaternion_checked(xyzw))) return Status::kInvalidInput;
    out.R = quaternion_to_matrix(xyzw);
    out.p = position;
    return Status::kOk;
  }
  bool is_finite() const { return R.allFinite() && p.allFinite(); }

  /// (aXb * bXc) = aXc.
  Transform operator*(const Transform& o) const { return Transform{R * o.R, R * o.p + p}; }
  Transform inverse() const {
    const Matrix3<S> Rt = R.transpose();
    return Transform{Rt, -(Rt * p)};
  }

  Vector3<S> act_point(const Vector3<S>& x) const { return R * x + p; }
  Vector3<S> act_inv_point(const Vector3<S>& x) const { return R.transpose() * (x - p); }

  /// Motion in b -> motion in a: w_a = R w, v_a = R v + p x (R w).
  Motion<S> act(const Motion<S>& m) const {
    const Vector3<S> w = R * m.w;
    return Motion<S>{R * m.v + p.cross(w), w};
  }
  Motion<S> act_inv(const Motion<S>& m) const {
    const Matrix3<S> Rt = R.transpose();
    return Motion<S>{Rt * (m.v - p.cross(m.w)), Rt * m.w};
  }
  /// Force in b -> force in a: f_a = R f, n_a = R n + p x (R f).
  Force<S> act(const Force<S>& fo) const {
    const Vector3<S> f = R * fo.f;
    return Force<S>{f, R * fo.n + p.cross(f)};
  }
  Force<S> act_inv(const Force<S>& fo) const {
    const Matrix3<S> Rt = R.transpose();
    return Force<S>{Rt * fo.f, Rt * (fo.n - p.cross(fo.f))};
  }

  /// 6x6 motion transform (adjoint): act(m).vector() == action_matrix() * m.vector().
  Matrix6<S> action_matrix() const {
    Matrix6<S> X = Matrix6<S>::Zero();
    X.template topLeftCorner<3, 3>() = R;
    X.template topRightCorner<3, 3>() = skew(p) * R;
    X.template bottomRightCorner<3, 3>() = R;
    return X;
  }
  /// 4x4 homogeneous matrix.
  Eigen::Matrix<S, 4, 4> homogeneous() const {
    Eigen::Matrix<S, 4, 4> T = Eigen::Matrix<S, 4, 4>::Identity();
    T.template topLeftCorner<3, 3>() = R;
    T.template topRightCorner<3, 1>() = p;
    return T;
  }
};

}  // namespace cocarry::core

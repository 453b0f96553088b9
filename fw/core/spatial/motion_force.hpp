#pragma once
// Spatial motion [v; w] and force [f; n] vectors (Featherstone's algebra, ordered [linear;
// angular] as Pinocchio and the spec's h_ext = [f; n]), both expressed in one frame, about that
// frame's origin.
#include "fw/core/spatial/rotation.hpp"

namespace cocarry::core {

template <typename S>
struct Force;

/// Spatial velocity / acceleration: linear part v (of the frame origin), angular part w.
template <typename S>
struct Motion {
  Vector3<S> v = Vector3<S>::Zero();  ///< linear [m/s]
  Vector3<S> w = Vector3<S>::Zero();  ///< angular [rad/s]

  static Motion from_vector(const Vector6<S>& x) { return Motion{x.template head<3>(), x.template tail<3>()}; }
  Vector6<S> vector() const {
    Vector6<S> x;
    x << v, w;
    return x;
  }
  bool is_finite() const { return v.allFinite() && w.allFinite(); }

  Motion operator+(const Motion& o) const { return Motion{v + o.v, w + o.w}; }
  Motion operator-(const Motion& o) const { return Motion{v - o.v, w - o.w}; }
  Motion operator-() const { return Motion{-v, -w}; }
  Motion operator*(S k) const { return Motion{v * k, w * k}; }

  /// Motion cross product (this x m): the rate of change of m seen from a frame moving with this.
  /// [w x v2 + v x w2; w x w2].
  Motion cross(const Motion& m) const { return Motion{w.cross(m.v) + v.cross(m.w), w.cross(m.w)}; }
  /// Dual cross product (this x* f): [w x f; w x n + v x f].
  Force<S> cross(const Force<S>& f) const;
  /// Power (this . f) = v . f + w . n.
  S dot(const Force<S>& f) const;
};

/// Spatial force (wrench): force f and moment n about the frame origin.
template <typename S>
struct Force {
  Vector3<S> f = Vector3<S>::Zero();  ///< force [N]
  Vector3<S> n = Vector3<S>::Zero();  ///< moment about the origin [N m]

  static Force from_vector(const Vector6<S>& x) { return Force{x.template head<3>(), x.template tail<3>()}; }
  Vector6<S> vector() const {
    Vector6<S> x;
    x << f, n;
    return x;
  }
  bool is_finite() const { return f.allFinite() && n.allFinite(); }

  Force operator+(const Force& o) const { return Force{f + o.f, n + o.n}; }
  Force operator-(const Force& o) const { return Force{f - o.f, n - o.n}; }
  Force operator-() const { return Force{-f, -n}; }
  Force operator*(S k) const { return Force{f * k, n * k}; }
  S dot(const Motion<S>& m) const { return m.dot(*this); }
};

template <typename S>
Force<S> Motion<S>::cross(const Force<S>& fo) const {
  return Force<S>{w.cross(fo.f), w.cross(fo.n) + v.cross(fo.f)};
}
template <typename S>
S Motion<S>::dot(const Force<S>& fo) const {
  return v.dot(fo.f) + w.dot(fo.n);
}

/// 6x6 matrix of (m x): crm(m) * x == m.cross(Motion(x)).
template <typename S>
Matrix6<S> motion_cross_matrix(const Motion<S>& m) {
  Matrix6<S> X = Matrix6<S>::Zero();
  X.template topLeftCorner<3, 3>() = skew(m.w);
  X.template topRightCorner<3, 3>() = skew(m.v);
  X.template bottomRightCorner<3, 3>() = skew(m.w);
  return X;
}
/// 6x6 matrix of (m x*) = -crm(m)^T.
template <typename S>
Matrix6<S> force_cross_matrix(const Motion<S>& m) {
  return -motion_cross_matrix(m).transpose();
}

}  // namespace cocarry::core

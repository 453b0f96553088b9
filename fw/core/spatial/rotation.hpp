#pragma once
// Rotations: skew matrices, quaternions in the project's (x, y, z, w) storage order, and the
// exponential / logarithm maps of SO(3). Scalar-generic (double, float). Yaw helpers (rotation_z,
// yaw_of): yaw.hpp.
//
// NaN handling: the plain functions propagate NaN (NaN in, NaN out); the *_checked variants
// return kInvalidInput for non-finite input or a quaternion too far from unit norm and leave
// their output untouched.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "fw/core/spatial/yaw.hpp"
#include "fw/core/status.hpp"

namespace cocarry::core {

template <typename S>
using Vector3 = Eigen::Matrix<S, 3, 1>;
template <typename S>
using Vector4 = Eigen::Matrix<S, 4, 1>;
template <typename S>
using Vector6 = Eigen::Matrix<S, 6, 1>;
template <typename S>
using Matrix3 = Eigen::Matrix<S, 3, 3>;
template <typename S>
using Matrix6 = Eigen::Matrix<S, 6, 6>;

/// [a]x such that [a]x b = a x b.
template <typename S>
Matrix3<S> skew(const Vector3<S>& a) {
  Matrix3<S> m;
  m << S(0), -a.z(), a.y(), a.z(), S(0), -a.x(), -a.y(), a.x(), S(0);
  return m;
}

/// Inverse of skew() for a skew-symmetric matrix (antisymmetric part of any matrix).
template <typename S>
Vector3<S> unskew(const Matrix3<S>& m) {
  return Vector3<S>(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1)) * S(0.5);
}

/// Quaternion from the (x, y, z, w) layout used in q (CONVENTIONS: base quaternion).
template <typename S>
Eigen::Quaternion<S> quaternion_from_xyzw(const Vector4<S>& xyzw) {
  return Eigen::Quaternion<S>(xyzw(3), xyzw(0), xyzw(1), xyzw(2));
}
template <typename S>
Vector4<S> quaternion_to_xyzw(const Eigen::Quaternion<S>& q) {
  return Vector4<S>(q.x(), q.y(), q.z(), q.w());
}

/// Normalises xyzw in place. kInvalidInput when non-finite or |q| is not within `tolerance` of 1
/// (a quaternion that far off is a corrupted input, not rounding).
template <typename S>
[[nodiscard]] Status normalize_quaternion_checked(Vector4<S>& xyzw, S tolerance = S(1e-3)) {
  if (!xyzw.allFinite()) return Status::kInvalidInput;
  const S n = xyzw.norm();
  if (!(std::abs(n - S(1)) <= tolerance)) return Status::kInvalidInput;
  xyzw /= n;
  return Status::kOk;
}

/// Rotation matrix of a (unit) quaternion in xyzw layout.
template <typename S>
Matrix3<S> quaternion_to_matrix(const Vector4<S>& xyzw) {
  return quaternion_from_xyzw(xyzw).toRotationMatrix();
}

/// Unit quaternion (xyzw, w >= 0) of a rotation matrix (Shepperd's method, via Eigen).
template <typename S>
Vector4<S> matrix_to_quaternion(const Matrix3<S>& R) {
  Eigen::Quaternion<S> q(R);
  q.normalize();
  if (q.w() < S(0)) q.coeffs() = -q.coeffs();
  return quaternion_to_xyzw(q);
}

/// exp: so(3) -> SO(3), Rodrigues' formula R = I + sin(t)/t [w]x + (1 - cos(t))/t^2 [w]x^2,
/// t = |w|, with Taylor series of both coefficients near t = 0.
template <typename S>
Matrix3<S> so3_exp(const Vector3<S>& w) {
  const S t2 = w.squaredNorm();
  const S t = std::sqrt(t2);
  S a, b;  // sin(t)/t, (1 - cos(t))/t^2
  if (t < S(1e-4)) {
    a = S(1) - t2 / S(6);
    b = S(0.5) - t2 / S(24);
  } else {
    a = std::sin(t) / t;
    b = (S(1) - std::cos(t)) / t2;
  }
  const Matrix3<S> K = skew(w);
  return Matrix3<S>::Identity() + a * K + b * (K * K);
}

/// log: SO(3) -> so(3), the rotation vector w with so3_exp(w) == R and |w| in [0, pi].
/// Near t = 0 uses the antisymmetric part; near t = pi recovers the axis from R + I (the sine
/// vanishes there, so the antisymmetric part carries no axis information).
template <typename S>
Vector3<S> so3_log(const Matrix3<S>& R) {
  const S c = std::max(S(-1), std::min(S(1), (R.trace() - S(1)) * S(0.5)));  // cos(t)
  const Vector3<S> s = unskew(R);  // sin(t) * axis
  const S sin_t = s.norm();
  const S t = std::atan2(sin_t, c);
  if (t < S(1e-4)) return s * (S(1) + t * t / S(6));  // t / sin(t) ~ 1 + t^2/6
  if (t < S(3.1)) return s * (t / sin_t);
  // t near pi: R = I + 2 [axis]x^2 (up to sin terms), so axis axis^T = (R + I) / 2 - ...
  // take the column of the largest diagonal entry of B = (R + R^T)/2 - c I = (1 - c) a a^T.
  const Matrix3<S> B = (R + R.transpose()) * S(0.5) - c * Matrix3<S>::Identity();
  Eigen::Index k = 0;
  B.diagonal().maxCoeff(&k);
  Vector3<S> axis = B.col(k) / std::sqrt(B(k, k) * (S(1) - c));
  axis.normalize();
  if (axis.dot(s) < S(0)) axis = -axis;  // sign from the (small) sine part
  return axis * t;
}

/// True when R is a rotation within tol: R^T R = I and det R = +1.
template <typename S>
bool is_rotation(const Matrix3<S>& R, S tol = S(1e-6)) {
  if (!R.allFinite()) return false;
  return (R.transpose() * R - Matrix3<S>::Identity()).cwiseAbs().maxCoeff() <= tol &&
         std::abs(R.determinant() - S(1)) <= tol;
}

}  // namespace cocarry::core

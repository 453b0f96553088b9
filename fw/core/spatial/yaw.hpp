#pragma once
// Yaw (heading about the world z axis): wrapping, the mean of two yaws, the planar and spatial
// rotations of a yaw, and the yaw of a rotation. The one home of these for fw/ (the WPG plans
// feet and the CoM in the ground plane, eqs. 1-7; the FSM and WBC turn frames by a yaw).
// Scalar-generic (double, float); bounded time for every input.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace cocarry::core {

/// Angle wrapped to (-pi, pi] in constant time, whatever its magnitude (the remainder is exact,
/// so 1e300 rad wraps correctly). Non-finite input (inf, NaN) gives NaN: it has no angle.
template <typename S>
S wrap_angle(S a) {
  using std::remainder;
  const S pi = S(3.14159265358979323846);
  S r = remainder(a, S(2) * pi);  // [-pi, pi], NaN for non-finite a
  if (r <= -pi) r += S(2) * pi;
  return r;
}

/// Mean of two yaws the shorter way round, expressed next to a (a + half the wrapped
/// difference; not wrapped itself, so a continuous yaw stays continuous).
template <typename S>
S mean_yaw(S a, S b) {
  return a + wrap_angle(b - a) / S(2);
}

/// Planar rotation by yaw (local -> world): [c -s; s c].
template <typename S>
Eigen::Matrix<S, 2, 2> rotation_2d(S yaw) {
  using std::cos;
  using std::sin;
  const S c = cos(yaw), s = sin(yaw);
  Eigen::Matrix<S, 2, 2> R;
  R << c, -s, s, c;
  return R;
}

/// Rotation about the world z axis by yaw [rad]: rotation_2d in the ground plane, z kept.
template <typename S>
Eigen::Matrix<S, 3, 3> rotation_z(S yaw) {
  Eigen::Matrix<S, 3, 3> R = Eigen::Matrix<S, 3, 3>::Identity();
  R.template topLeftCorner<2, 2>() = rotation_2d(yaw);
  return R;
}

/// Yaw [rad] of a rotation matrix (its x axis projected on the ground plane).
template <typename S>
S yaw_of(const Eigen::Matrix<S, 3, 3>& R) {
  using std::atan2;
  return atan2(R(1, 0), R(0, 0));
}

/// Yaw [rad] of a rotation given as a quaternion (its x axis projected on the ground plane).
template <typename S>
S yaw_of(const Eigen::Quaternion<S>& q) {
  using std::atan2;
  const Eigen::Matrix<S, 3, 1> x = q * Eigen::Matrix<S, 3, 1>::UnitX();
  return atan2(x.y(), x.x());
}

}  // namespace cocarry::core

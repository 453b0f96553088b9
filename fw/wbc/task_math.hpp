#pragma once
// Pure pieces of the task library (eq. 37-43), independent of the robot model.
#include <cmath>
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "fw/core/spatial/rotation.hpp"

namespace cocarry::wbc {

/// Which part of a frame a task servoes.
enum class FrameTaskMode : std::uint8_t { kPose6D = 0, kPosition, kOrientation };

/// Orientation error as a world-frame rotation vector: log(R_des R^T) (zero when aligned; for a
/// unit-mass critically damped task it converges like a position error on each axis).
template <typename S>
Eigen::Matrix<S, 3, 1> orientation_error(const Eigen::Matrix<S, 3, 3>& R_des, const Eigen::Matrix<S, 3, 3>& R) {
  const Eigen::Matrix<S, 3, 3> Re = R_des * R.transpose();
  return core::so3_log<S>(Re);
}

/// Desired task acceleration of eq. 40: K (e_des - e) + B (edot_des - edot) + eddot_des.
/// eq. 41 (set-point) is the case edot_des = eddot_des = 0.
template <typename S, int N>
Eigen::Matrix<S, N, 1> desired_acceleration(const Eigen::Matrix<S, N, 1>& error, const Eigen::Matrix<S, N, 1>& vel_des,
                                            const Eigen::Matrix<S, N, 1>& vel, const Eigen::Matrix<S, N, 1>& acc_des,
                                            S K, S B) {
  return K * error + B * (vel_des - vel) + acc_des;
}

/// H(0:nv, 0:nv) += w A^T A and g(0:nv) -= w A^T b for the first `dim` rows of A (eq. 5), lower
/// triangle only (the QP reads the lower triangle; mirror() completes it). Columns of A that are
/// zero (joints that do not move the task) are skipped. Explicit loops: no Eigen GEMM temporaries.
template <typename MatH, typename VecG, typename MatA, typename VecB>
void add_least_squares(MatH& H, VecG& g, const MatA& A, const VecB& b, int dim, int nv,
                       typename MatH::Scalar w, bool* nonzero_scratch) {
  using S = typename MatH::Scalar;
  for (int i = 0; i < nv; ++i) {
    bool nz = false;
    for (int r = 0; r < dim; ++r) nz = nz || A(r, i) != S(0);
    nonzero_scratch[i] = nz;
  }
  for (int i = 0; i < nv; ++i) {
    if (!nonzero_scratch[i]) continue;
    S gi = S(0);
    for (int r = 0; r < dim; ++r) gi += A(r, i) * b(r);
    g(i) -= w * gi;
    for (int j = i; j < nv; ++j) {
      if (!nonzero_scratch[j]) continue;
      S s = S(0);
      for (int r = 0; r < dim; ++r) s += A(r, j) * A(r, i);
      H(j, i) += w * s;
    }
  }
}

/// Copies the lower triangle of the leading n x n block to the upper one.
template <typename MatH>
void mirror_lower(MatH& H, int n) {
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) H(i, j) = H(j, i);
}

}  // namespace cocarry::wbc

#pragma once
// The condensed MPC of eq. 10: every future CoM state and every future ZMP (eq. 7, in the local
// frame of its support foot) as an affine function of x = [u~; r~ (; f~)] (eq. 9).
//  - U_d (N x N, lower triangular) and P_d (N x 3) map the jerks and the initial state of one axis
//    to the derivative d (0 position, 1 velocity, 2 acceleration) at samples 1..N. They depend
//    only on T and are built once.
//  - Z_u = U_0 - diag(zeta) U_2 and Z_x = P_0 - diag(zeta) P_2 are the ZMP rows; zeta depends on
//    the predicted f_z and on c^z, so they are rebuilt only when those change.
// The dense S, s, S_z, s_z of eq. 10 are available for inspection (tests, tools); the MPC itself
// works on the sparse rows.
#include <Eigen/Core>

#include "fw/wpg/config.hpp"
#include "fw/wpg/lipm.hpp"
#include "fw/wpg/schedule.hpp"
#include "fw/wpg/sparse_row.hpp"

namespace cocarry::wpg {

/// Index of each decision variable in x (eq. 9); the same for every gait phase.
struct VarLayout {
  bool wrench{false};
  int n() const { return kJerkVars + kFootstepVars + (wrench ? kWrenchVars * kHorizon : 0); }
  static int jerk(int axis, int k) { return axis * kHorizon + k; }
  static int step(int j, int comp) { return kJerkVars + 2 * (j - 1) + comp; }  ///< j = 1..kMaxFootsteps
  static int wrench_var(int k, int comp) { return kJerkVars + kFootstepVars + kWrenchVars * k + comp; }
};

/// Predicted external wrench at the samples 1..N (index k = sample k + 1).
template <typename S>
struct WrenchPrediction {
  Vec3<S> force[kHorizon];
  Vec3<S> torque[kHorizon];
};

template <typename S>
class Condensing {
 public:
  using Mat = Eigen::Matrix<S, kHorizon, kHorizon>;
  using MatX = Eigen::Matrix<S, kHorizon, 3>;

  Condensing();

  /// Updates zeta/beta/gamma per sample (eq. 7); rebuilds Z_u, Z_x only when a value changed.
  /// Returns true when the ZMP rows were rebuilt.
  bool set_zmp_coefficients(const ZmpCoefficients<S> (&c)[kHorizon]);

  /// CoM derivative d of one axis at sample k + 1 (eq. 10, rows of S and s).
  SparseRow<S> com_row(int k, int d, int axis, const AxisState<S>& x0) const;

  /// World-frame ZMP of sample k + 1 relative to the origin of its support frame, axis a:
  /// z_world - r_frame, with r_frame = origin + sum_{i <= j} R_{i-1} r_i (footsteps in x).
  /// wrench_in_x: the wrench components of sample k are decision variables, else predicted.
  SparseRow<S> zmp_relative_row(int k, int axis, const AxisState<S> (&x0)[2], const Schedule<S>& sc,
                                const WrenchPrediction<S>& pred, bool wrench_in_x) const;

  const Mat& U(int d) const { return U_[d]; }
  const MatX& P(int d) const { return P_[d]; }
  const Mat& Zu() const { return Zu_; }
  const MatX& Zx() const { return Zx_; }
  const ZmpCoefficients<S>& coefficients(int k) const { return coef_[k]; }

 private:
  Mat U_[3];
  MatX P_[3];
  Mat Zu_;
  MatX Zx_;
  ZmpCoefficients<S> coef_[kHorizon];
  bool have_coef_{false};
};

/// Dense eq. 10 for inspection: S (6N x n, rows [axis][derivative][sample]), s, and the local ZMP
/// S_z (2N x n, rows [sample][local axis]), s_z. Fills caller-owned matrices (no allocation).
template <typename S, typename MS, typename VS, typename MZ, typename VZ>
void dense_condensed(const Condensing<S>& cd, const VarLayout& lay, const AxisState<S> (&x0)[2],
                     const Schedule<S>& sc, const WrenchPrediction<S>& pred, MS& Sm, VS& s, MZ& Sz, VZ& sz) {
  const int n = lay.n();
  Sm.setZero(6 * kHorizon, n);
  s.setZero(6 * kHorizon);
  Sz.setZero(2 * kHorizon, n);
  sz.setZero(2 * kHorizon);
  for (int axis = 0; axis < 2; ++axis) {
    for (int d = 0; d < 3; ++d) {
      for (int k = 0; k < kHorizon; ++k) {
        const SparseRow<S> r = cd.com_row(k, d, axis, x0[axis]);
        const int row = (axis * 3 + d) * kHorizon + k;
        for (int i = 0; i < r.nnz; ++i) Sm(row, r.idx[i]) += r.val[i];
        s(row) = r.constant;
      }
    }
  }
  for (int k = 0; k < kHorizon; ++k) {
    const SparseRow<S> ex = cd.zmp_relative_row(k, 0, x0, sc, pred, lay.wrench);
    const SparseRow<S> ey = cd.zmp_relative_row(k, 1, x0, sc, pred, lay.wrench);
    const Eigen::Matrix<S, 2, 2> R = core::rotation_2d(sc.sample[k].yaw);
    for (int a = 0; a < 2; ++a) {
      const int row = 2 * k + a;
      for (int i = 0; i < ex.nnz; ++i) Sz(row, ex.idx[i]) += R(0, a) * ex.val[i];
      for (int i = 0; i < ey.nnz; ++i) Sz(row, ey.idx[i]) += R(1, a) * ey.val[i];
      sz(row) = R(0, a) * ex.constant + R(1, a) * ey.constant;
    }
  }
}

}  // namespace cocarry::wpg

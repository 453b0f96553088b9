#include "fw/wpg/condensing.hpp"

namespace cocarry::wpg {

template <typename S>
Condensing<S>::Condensing() {
  const S T = S(kSamplePeriodUs) / S(1000000);
  const Eigen::Matrix<S, 3, 3> A = integrator_A(T);
  const Eigen::Matrix<S, 3, 1> B = integrator_B(T);
  for (int d = 0; d < 3; ++d) {
    U_[d].setZero();
    P_[d].setZero();
  }
  // Column i of U: response at samples i+1.. to a unit jerk during interval i (A^{k-i} B).
  Eigen::Matrix<S, 3, 1> impulse[kHorizon];
  impulse[0] = B;
  for (int m = 1; m < kHorizon; ++m) impulse[m] = A * impulse[m - 1];
  Eigen::Matrix<S, 3, 3> Ak = A;
  for (int k = 0; k < kHorizon; ++k) {
    for (int d = 0; d < 3; ++d) {
      P_[d].row(k) = Ak.row(d);
      for (int i = 0; i <= k; ++i) U_[d](k, i) = impulse[k - i](d);
    }
    Ak = A * Ak;
  }
  for (int k = 0; k < kHorizon; ++k) coef_[k] = {S(0), S(0), S(0)};
}

template <typename S>
bool Condensing<S>::set_zmp_coefficients(const ZmpCoefficients<S> (&c)[kHorizon]) {
  bool changed = !have_coef_;
  for (int k = 0; k < kHorizon && !changed; ++k) {
    changed = c[k].zeta != coef_[k].zeta || c[k].beta != coef_[k].beta || c[k].gamma != coef_[k].gamma;
  }
  if (!changed) return false;
  for (int k = 0; k < kHorizon; ++k) {
    coef_[k] = c[k];
    Zu_.row(k) = U_[0].row(k) - c[k].zeta * U_[2].row(k);
    Zx_.row(k) = P_[0].row(k) - c[k].zeta * P_[2].row(k);
  }
  have_coef_ = true;
  return true;
}

template <typename S>
SparseRow<S> Condensing<S>::com_row(int k, int d, int axis, const AxisState<S>& x0) const {
  SparseRow<S> r;
  for (int i = 0; i <= k; ++i) r.push(VarLayout::jerk(axis, i), U_[d](k, i));
  r.constant = P_[d].row(k).dot(x0);
  return r;
}

template <typename S>
SparseRow<S> Condensing<S>::zmp_relative_row(int k, int axis, const AxisState<S> (&x0)[2], const Schedule<S>& sc,
                                             const WrenchPrediction<S>& pred, bool wrench_in_x) const {
  SparseRow<S> r;
  for (int i = 0; i <= k; ++i) r.push(VarLayout::jerk(axis, i), Zu_(k, i));
  r.constant = Zx_.row(k).dot(x0[axis]);
  // Wrench terms of eq. 7: beta f^{x,y} + gamma [n^y; -n^x].
  const ZmpCoefficients<S>& c = coef_[k];
  const int torque_comp = axis == 0 ? 3 : 2;  // n^y for x, n^x for y
  const S torque_sign = axis == 0 ? S(1) : S(-1);
  if (wrench_in_x) {
    r.push(VarLayout::wrench_var(k, axis), c.beta);
    r.push(VarLayout::wrench_var(k, torque_comp), torque_sign * c.gamma);
  } else {
    r.constant += c.beta * pred.force[k](axis) + torque_sign * c.gamma * pred.torque[k](torque_comp - 2);
  }
  // Support frame origin.
  const SampleFrame<S>& f = sc.sample[k];
  if (f.footstep < 0) {  // a known frame (standing, or a fixed footstep)
    r.constant -= f.origin(axis);
    return r;
  }
  r.constant -= axis == 0 ? sc.foot0_pose.x : sc.foot0_pose.y;
  S yaw_prev = sc.foot0_pose.yaw;
  for (int j = 1; j <= f.footstep; ++j) {
    const Eigen::Matrix<S, 2, 2> R = core::rotation_2d(yaw_prev);
    r.push(VarLayout::step(j, 0), -R(axis, 0));
    r.push(VarLayout::step(j, 1), -R(axis, 1));
    yaw_prev = sc.step[j].yaw;
  }
  return r;
}

template class Condensing<double>;
template class Condensing<float>;

}  // namespace cocarry::wpg

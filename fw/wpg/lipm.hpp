#pragma once
// The reduced model of Sect. 3.1-3.2: LIPM with an external wrench at the CoM (eq. 7) driven by
// a triple integrator with piecewise-constant CoM jerk (one axis; x and y are identical).
#include <Eigen/Core>

namespace cocarry::wpg {

/// Per-axis state [c, c_dot, c_ddot].
template <typename S>
using AxisState = Eigen::Matrix<S, 3, 1>;

/// Exact discretisation of the triple integrator over a duration tau with constant jerk:
/// x(t + tau) = A(tau) x(t) + B(tau) u.
template <typename S>
Eigen::Matrix<S, 3, 3> integrator_A(S tau) {
  Eigen::Matrix<S, 3, 3> A;
  A << S(1), tau, tau * tau / S(2), S(0), S(1), tau, S(0), S(0), S(1);
  return A;
}

template <typename S>
Eigen::Matrix<S, 3, 1> integrator_B(S tau) {
  return Eigen::Matrix<S, 3, 1>(tau * tau * tau / S(6), tau * tau / S(2), tau);
}

/// x(t + tau) for the constant jerk u (closed form of A(tau) x + B(tau) u).
template <typename S>
AxisState<S> integrate(const AxisState<S>& x, S u, S tau) {
  return integrator_A(tau) * x + integrator_B(tau) * u;
}

/// Coefficients of eq. 7 for one sample: z = c - zeta * c_ddot + beta * f + gamma * J n,
/// J = [0 1; -1 0]. zeta = c^z / (g - f_z / m), beta = c^z / (m g - f_z), gamma = 1 / (m g - f_z).
/// Valid only when m g - f_z > 0 (the caller checks).
template <typename S>
struct ZmpCoefficients {
  S zeta;
  S beta;
  S gamma;
};

template <typename S>
ZmpCoefficients<S> zmp_coefficients(S mass, S com_height, S gravity, S f_z) {
  const S normal = mass * gravity - f_z;
  return {com_height * mass / normal, com_height / normal, S(1) / normal};
}

/// eq. 7: ZMP from the CoM position/acceleration (x, y) and the external wrench at the CoM.
template <typename S>
Eigen::Matrix<S, 2, 1> zmp_eq7(const Eigen::Matrix<S, 2, 1>& c, const Eigen::Matrix<S, 2, 1>& c_ddot,
                               const Eigen::Matrix<S, 3, 1>& f, const Eigen::Matrix<S, 3, 1>& n, S mass,
                               S com_height, S gravity) {
  const ZmpCoefficients<S> k = zmp_coefficients(mass, com_height, gravity, f.z());
  const Eigen::Matrix<S, 2, 1> Jn(n.y(), -n.x());
  return c - k.zeta * c_ddot + k.gamma * Jn + k.beta * f.template head<2>();
}

}  // namespace cocarry::wpg

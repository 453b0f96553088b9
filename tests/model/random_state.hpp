// Test helpers: random states and SO(3) log for finite differences.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <random>

namespace cocarry::model::testing {

/// q with a random base pose and joints inside their limits (or +-1 rad when unlimited).
template <typename ModelT>
typename ModelT::ConfigVector random_configuration(const ModelT& m, std::mt19937& rng) {
  using S = typename ModelT::Scalar;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  typename ModelT::ConfigVector q = ModelT::ConfigVector::Zero();
  for (int i = 0; i < 3; ++i) q[i] = static_cast<S>(u(rng));
  Eigen::Vector4d quat(u(rng), u(rng), u(rng), u(rng));
  quat.normalize();
  for (int i = 0; i < 4; ++i) q[3 + i] = static_cast<S>(quat[i]);
  for (int b = 1; b < m.nbodies; ++b) {
    double lo = static_cast<double>(m.lower[b]), hi = static_cast<double>(m.upper[b]);
    if (!std::isfinite(lo) || !std::isfinite(hi) || hi <= lo) {
      lo = -1.0;
      hi = 1.0;
    }
    q[6 + b] = static_cast<S>(lo + (hi - lo) * 0.5 * (u(rng) + 1.0));
  }
  return q;
}

template <typename ModelT>
typename ModelT::TangentVector random_tangent(const ModelT& m, std::mt19937& rng, double scale = 1.0) {
  using S = typename ModelT::Scalar;
  std::uniform_real_distribution<double> u(-scale, scale);
  typename ModelT::TangentVector v = ModelT::TangentVector::Zero();
  for (int i = 0; i < m.nv; ++i) v[i] = static_cast<S>(u(rng));
  return v;
}

/// Rotation vector of R (log map), valid away from angle pi.
inline Eigen::Vector3d log3(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

/// Relative error ||a - b|| / max(1, ||b||).
template <typename A, typename B>
double rel_error(const A& a, const B& b) {
  return (a - b).norm() / std::max(1.0, static_cast<double>(b.norm()));
}

}  // namespace cocarry::model::testing

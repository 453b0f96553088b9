#pragma once
// Linearised friction cone (eq. 26): f = K_fc lambda, lambda >= 0. The m generators lie on the
// cone surface, g_k = normalise(n + mu (cos t_k t1 + sin t_k t2)), t_k = 2 pi k / m: their
// non-negative combinations form the pyramid inscribed in the cone (conservative).
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "fw/wbc/config.hpp"

namespace cocarry::wbc {

/// Writes m unit generators as the columns of G (3 x m) for the unit normal n.
template <typename S>
void friction_generators(const Eigen::Matrix<S, 3, 1>& n, S mu, int m, Eigen::Matrix<S, 3, kMaxGenerators>& G) {
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  // Any tangent basis: t1 orthogonal to n, t2 = n x t1.
  const Vec3 helper = std::abs(n.x()) < S(0.9) ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 t1 = (helper - n * n.dot(helper)).normalized();
  const Vec3 t2 = n.cross(t1);
  const S two_pi = S(6.283185307179586);
  for (int k = 0; k < m; ++k) {
    const S t = two_pi * static_cast<S>(k) / static_cast<S>(m);
    G.col(k) = (n + mu * (std::cos(t) * t1 + std::sin(t) * t2)).normalized();
  }
  for (int k = m; k < kMaxGenerators; ++k) G.col(k).setZero();
}

}  // namespace cocarry::wbc

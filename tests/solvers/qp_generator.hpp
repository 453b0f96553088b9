#pragma once
// The random QP families of the solver's tests and benchmark (MPC-like and WBC-like sizes,
// docs/solvers.md "Tests and benchmark"), written once. Changing the recipe changes every figure.
// Draw order: M0 (column by column), Aeq (row by row), C (row by row), unit-norm rows, x*,
// shuffle of the rows, lambda of the active rows in shuffled order, nu, slacks of the inactive
// rows in index order. H = M0 M0'/n + 1e-3 I, g = -(H x* + C' lambda + Aeq' nu), b = Aeq x*,
// d = C x* + slack (one-sided rows C x <= d). x* is the unique optimum.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include <Eigen/Dense>

namespace cocarry::qp::qptest {

struct GeneratedQp {
  int n = 0, neq = 0, m = 0;
  Eigen::MatrixXd H, Aeq, C;
  Eigen::VectorXd g, b, d;
  Eigen::VectorXd x_star, lambda, nu;  ///< known primal and dual solution
  std::vector<bool> active;            ///< rows active at x*
};

inline GeneratedQp generate_qp(std::uint64_t seed, int n, int neq, int m) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> N(0.0, 1.0);
  GeneratedQp q;
  q.n = n; q.neq = neq; q.m = m;
  Eigen::MatrixXd M0(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) M0(i, j) = N(rng);
  q.Aeq.resize(neq, n);
  for (int i = 0; i < neq; ++i)
    for (int j = 0; j < n; ++j) q.Aeq(i, j) = N(rng);
  q.C.resize(m, n);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) q.C(i, j) = N(rng);
  for (int i = 0; i < neq; ++i) q.Aeq.row(i) /= q.Aeq.row(i).norm();
  for (int i = 0; i < m; ++i) q.C.row(i) /= q.C.row(i).norm();
  q.x_star.resize(n);
  for (int i = 0; i < n; ++i) q.x_star(i) = N(rng);
  std::vector<int> perm(static_cast<std::size_t>(m));
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), rng);
  const int k = static_cast<int>(std::lround(0.2 * m));
  q.active.assign(static_cast<std::size_t>(m), false);
  q.lambda = Eigen::VectorXd::Zero(m);
  std::uniform_real_distribution<double> U_lambda(0.1, 1.0);
  for (int i = 0; i < k; ++i) {
    q.active[static_cast<std::size_t>(perm[static_cast<std::size_t>(i)])] = true;
    q.lambda(perm[static_cast<std::size_t>(i)]) = U_lambda(rng);
  }
  q.nu.resize(neq);
  for (int i = 0; i < neq; ++i) q.nu(i) = N(rng);
  std::uniform_real_distribution<double> U_slack(0.05, 1.0);
  Eigen::VectorXd slack = Eigen::VectorXd::Zero(m);
  for (int i = 0; i < m; ++i)
    if (!q.active[static_cast<std::size_t>(i)]) slack(i) = U_slack(rng);
  q.H = M0 * M0.transpose() / n + 1e-3 * Eigen::MatrixXd::Identity(n, n);
  q.g = -(q.H * q.x_star + q.C.transpose() * q.lambda + q.Aeq.transpose() * q.nu);
  q.b = q.Aeq * q.x_star;
  q.d = q.C * q.x_star + slack;
  return q;
}

/// Copy a generated problem into a solver Problem (rows C x <= d, no simple bounds).
template <typename P>
bool load_into(const GeneratedQp& q, P& p) {
  using S = typename P::MatrixH::Scalar;
  if (!ok(p.resize(q.n, q.neq, q.m))) return false;
  p.H = q.H.cast<S>();
  p.g = q.g.cast<S>();
  p.A = q.Aeq.cast<S>();
  p.b = q.b.cast<S>();
  p.C = q.C.cast<S>();
  for (int i = 0; i < q.m; ++i) p.set_row_upper(i, static_cast<S>(q.d(i)));
  return true;
}

}  // namespace cocarry::qp::qptest

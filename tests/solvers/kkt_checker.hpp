#pragma once
// Independent KKT checker for the solver's output: recomputes every residual from the
// Problem data in long double, without any solver code. Convention (docs/solvers.md):
//   H x + g + A'y + C'z + w = 0, A x = b, l <= C x <= u, xl <= x <= xu,
//   z_i <= 0 only if the lower side of row i is active, z_i >= 0 only if its upper side is.
#include <algorithm>
#include <cmath>

#include "solvers/qp/qp_types.hpp"

namespace cocarry::qp::qptest {

struct KktResiduals {
  double stationarity = 0;     ///< ||H x + g + A'y + C'z + w||_inf
  double primal = 0;           ///< max violation of equalities, rows, bounds
  double dual_sign = 0;        ///< max multiplier of the wrong sign (or on an absent side)
  double complementarity = 0;  ///< max |multiplier * distance to its side|
  double worst() const { return std::max(std::max(stationarity, primal), std::max(dual_sign, complementarity)); }
};

template <typename P, typename Sol>
KktResiduals check_kkt(const P& p, const Sol& s) {
  using LD = long double;
  KktResiduals r;
  const int n = p.n;
  for (int i = 0; i < n; ++i) {
    LD acc = static_cast<LD>(p.g(i)) + static_cast<LD>(s.w(i));
    for (int j = 0; j < n; ++j) acc += static_cast<LD>(p.H(i, j)) * static_cast<LD>(s.x(j));
    for (int k = 0; k < p.neq; ++k) acc += static_cast<LD>(p.A(k, i)) * static_cast<LD>(s.y(k));
    for (int k = 0; k < p.m; ++k) acc += static_cast<LD>(p.C(k, i)) * static_cast<LD>(s.z(k));
    r.stationarity = std::max(r.stationarity, static_cast<double>(std::fabs(acc)));
  }
  auto side_check = [&](LD value, std::uint8_t flags, LD lo, LD hi, LD mult) {
    if (flags & kLower) r.primal = std::max(r.primal, static_cast<double>(lo - value));
    if (flags & kUpper) r.primal = std::max(r.primal, static_cast<double>(value - hi));
    if (mult < 0) {
      if (!(flags & kLower)) r.dual_sign = std::max(r.dual_sign, static_cast<double>(-mult));
      else r.complementarity = std::max(r.complementarity, static_cast<double>(std::fabs(mult * (value - lo))));
    }
    if (mult > 0) {
      if (!(flags & kUpper)) r.dual_sign = std::max(r.dual_sign, static_cast<double>(mult));
      else r.complementarity = std::max(r.complementarity, static_cast<double>(std::fabs(mult * (hi - value))));
    }
  };
  for (int k = 0; k < p.neq; ++k) {
    LD v = 0;
    for (int j = 0; j < n; ++j) v += static_cast<LD>(p.A(k, j)) * static_cast<LD>(s.x(j));
    r.primal = std::max(r.primal, static_cast<double>(std::fabs(v - static_cast<LD>(p.b(k)))));
  }
  for (int k = 0; k < p.m; ++k) {
    LD v = 0;
    for (int j = 0; j < n; ++j) v += static_cast<LD>(p.C(k, j)) * static_cast<LD>(s.x(j));
    side_check(v, p.row_flags[static_cast<std::size_t>(k)], static_cast<LD>(p.l(k)), static_cast<LD>(p.u(k)),
               static_cast<LD>(s.z(k)));
  }
  for (int i = 0; i < n; ++i)
    side_check(static_cast<LD>(s.x(i)), p.bound_flags[static_cast<std::size_t>(i)], static_cast<LD>(p.xl(i)),
               static_cast<LD>(p.xu(i)), static_cast<LD>(s.w(i)));
  return r;
}

}  // namespace cocarry::qp::qptest

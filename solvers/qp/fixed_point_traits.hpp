#pragma once
// The dense QP solver's traits for fw/core's Q32.32 fixed-point scalar (Fixed64): a firmware
// without an FPU instantiates the solver with it (see docs/solvers.md). Include before
// dense_qp_core_impl.hpp in the translation unit that instantiates the core for Fixed64.
#include "fw/core/fixed_point.hpp"
#include "solvers/qp/scalar_traits.hpp"

namespace cocarry::qp {
/// Fixed64 for the solver: plain loops, no vector kernels; inputs limited to |v| <= 2^15 so
/// that a product of two inputs (and the scaled problem's intermediates) stays inside Q32.32.
template <>
struct ScalarTraits<core::Fixed64> {
  using F = core::Fixed64;
  static constexpr double kMaxMagnitude = 32768.0;
  static constexpr double kInfinityThreshold = 1e9;
  static constexpr bool kVectorise = false;
  static F from_double(double v) { return F(v); }
  static double to_double(F v) { return static_cast<double>(v); }
  static F epsilon() { return F::epsilon(); }
  static F tiny() { return F::from_raw(16); }  // 3.7e-9: smallest accepted divisor / pivot
  static F sqrt(F v) { return core::sqrt(v); }
  static F abs(F v) { return core::abs(v); }
  static F max_input() { return F(kMaxMagnitude); }
  static bool is_usable(F v) { return core::isfinite(v) && core::abs(v) <= max_input(); }
  static bool is_plus_infinity(F v) { return !(v < F(kInfinityThreshold)); }
  static bool is_minus_infinity(F v) { return !(v > F(-kInfinityThreshold)); }
};
}  // namespace cocarry::qp

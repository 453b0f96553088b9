#pragma once
// The few scalar operations the QP solver needs beyond + - * / and comparisons. The
// primary template serves float and double; another scalar (the fw/core fixed-point type)
// specialises ScalarTraits. The solver never produces or tests for inf/NaN internally: these
// traits are used only to validate input and to convert tolerances.
#include <cmath>
#include <limits>
#include <type_traits>

namespace cocarry::qp {

template <typename S>
struct ScalarTraits {
  static_assert(std::is_floating_point<S>::value, "specialise ScalarTraits for this scalar");
  /// Values beyond this magnitude are refused as input (keeps products of two inputs finite).
  static constexpr double kMaxMagnitude = 1e150;
  /// set_*_bounds_inf(): a bound at or beyond this magnitude means "no side".
  static constexpr double kInfinityThreshold = 1e20;
  static constexpr bool kVectorise = true;  ///< use Eigen's packet kernels

  static S from_double(double v) { return static_cast<S>(v); }
  static double to_double(S v) { return static_cast<double>(v); }
  static S epsilon() { return std::numeric_limits<S>::epsilon(); }
  /// Smallest magnitude accepted as a divisor or pivot (guards every division).
  static S tiny() { return epsilon() * epsilon(); }
  static S sqrt(S v) { return std::sqrt(v); }
  static S abs(S v) { return std::fabs(v); }
  /// Usable input: finite and not larger than kMaxMagnitude (float: its own max / 1e4).
  static bool is_usable(S v) {
    const S cap = max_input();
    return v == v && v <= cap && v >= -cap;  // false for NaN and +-inf
  }
  static S max_input() {
    return std::is_same<S, float>::value ? static_cast<S>(1e30f) : static_cast<S>(kMaxMagnitude);
  }
  static bool is_plus_infinity(S v) { return !(v < static_cast<S>(kInfinityThreshold)); }
  static bool is_minus_infinity(S v) { return !(v > static_cast<S>(-kInfinityThreshold)); }
};

}  // namespace cocarry::qp

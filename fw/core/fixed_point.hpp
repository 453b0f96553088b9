#pragma once
// Fixed64: a signed Q32.32 fixed-point scalar (64-bit raw integer, value = raw / 2^32).
//
// For boards without an FPU (codecs, filters) and for the solvers' fixed-point-safety tests, where
// it is used as an Eigen scalar. Range [-2^31, 2^31 - 2^-32], resolution 2^-32 (about 2.3e-10).
//
// Every operation is total and defined (no UB, no traps):
//  - + - * / and conversions saturate to lowest()/highest() on overflow and raise kOverflow;
//  - x / 0 gives highest() (x > 0), lowest() (x < 0) or 0 (x == 0) and raises kDivByZero;
//  - sqrt(x < 0) and conversion from NaN give 0 and raise kInvalid.
// The flags are sticky (like a floating-point status register): queried with fixed_flags(),
// cleared with clear_fixed_flags(). They are process-wide (one "register" per program, atomic,
// relaxed: code on several threads sees the union of their events).
// A saturated value behaves as an infinity: isinf()/isfinite() report it.
// Rounding: * and / and from-float conversion round to nearest (ties away from zero); sqrt floors.
#include <atomic>
#include <cstdint>
#include <limits>
#include <type_traits>

#include <Eigen/Core>

#include "fw/core/wide_int.hpp"

namespace cocarry::core {

enum class FixedFlag : std::uint32_t {
  kOverflow = 1u << 0,   ///< a result or conversion was saturated
  kDivByZero = 1u << 1,  ///< division by zero
  kInvalid = 1u << 2,    ///< sqrt of a negative value, conversion from NaN
};

namespace detail {
inline std::atomic<std::uint32_t> g_fixed_flags{0};
inline void raise(FixedFlag f) { g_fixed_flags.fetch_or(static_cast<std::uint32_t>(f), std::memory_order_relaxed); }
}  // namespace detail

/// Bit set of the FixedFlag values raised since the last clear.
inline std::uint32_t fixed_flags() { return detail::g_fixed_flags.load(std::memory_order_relaxed); }
inline bool fixed_flag_raised(FixedFlag f) { return (fixed_flags() & static_cast<std::uint32_t>(f)) != 0; }
inline void clear_fixed_flags() { detail::g_fixed_flags.store(0, std::memory_order_relaxed); }

class Fixed64 {
 public:
  static constexpr int kFracBits = 32;
  static constexpr std::int64_t kRawOne = std::int64_t{1} << kFracBits;
  static constexpr std::int64_t kRawMax = std::numeric_limits<std::int64_t>::max();
  static constexpr std::int64_t kRawMin = std::numeric_limits<std::int64_t>::min();

  constexpr Fixed64() : raw_(0) {}

  /// From an integer: exact within range, else saturated (kOverflow). Implicit so that Eigen's
  /// Scalar(0), Scalar(1) and literal integers work.
  template <typename I, typename std::enable_if<std::is_integral<I>::value, int>::type = 0>
  constexpr Fixed64(I v) : raw_(from_integer(v)) {}  // NOLINT(google-explicit-constructor)

  /// From floating point: rounded to nearest, saturated (kOverflow), NaN -> 0 (kInvalid).
  explicit Fixed64(double v) : raw_(from_double(v)) {}
  explicit Fixed64(float v) : raw_(from_double(static_cast<double>(v))) {}

  static constexpr Fixed64 from_raw(std::int64_t raw) { return Fixed64(RawTag{}, raw); }
  constexpr std::int64_t raw() const { return raw_; }

  static constexpr Fixed64 highest() { return from_raw(kRawMax); }
  static constexpr Fixed64 lowest() { return from_raw(kRawMin); }
  static constexpr Fixed64 epsilon() { return from_raw(1); }

  explicit operator double() const { return static_cast<double>(raw_) * (1.0 / 4294967296.0); }
  explicit operator float() const { return static_cast<float>(static_cast<double>(*this)); }
  /// Integer part, truncated toward zero.
  constexpr std::int32_t to_int() const {
    const std::int64_t whole = static_cast<std::int64_t>(magnitude(raw_) >> kFracBits);
    return static_cast<std::int32_t>(raw_ >= 0 ? whole : -whole);
  }

  // ---------------------------------------------------------------- arithmetic
  friend Fixed64 operator+(Fixed64 a, Fixed64 b) {
    std::int64_t r = 0;
    if (__builtin_add_overflow(a.raw_, b.raw_, &r)) return saturated(a.raw_ > 0);
    return from_raw(r);
  }
  friend Fixed64 operator-(Fixed64 a, Fixed64 b) {
    std::int64_t r = 0;
    if (__builtin_sub_overflow(a.raw_, b.raw_, &r)) return saturated(a.raw_ >= 0);
    return from_raw(r);
  }
  friend Fixed64 operator-(Fixed64 a) {
    if (a.raw_ == kRawMin) return saturated(true);
    return from_raw(-a.raw_);
  }
  friend constexpr Fixed64 operator+(Fixed64 a) { return a; }

  friend Fixed64 operator*(Fixed64 a, Fixed64 b) {
    const bool negative = (a.raw_ < 0) != (b.raw_ < 0);
    detail::U128 p = detail::mul_u64(magnitude(a.raw_), magnitude(b.raw_));
    // round to nearest: add half an ulp of the result (2^31) before dropping 32 bits
    const std::uint64_t lo = p.lo + (std::uint64_t{1} << 31);
    p.hi += lo < p.lo ? 1u : 0u;
    p.lo = lo;
    if ((p.hi >> 32) != 0) return saturated(!negative);
    return from_magnitude((p.hi << 32) | (p.lo >> 32), negative);
  }

  friend Fixed64 operator/(Fixed64 a, Fixed64 b) {
    if (b.raw_ == 0) {
      detail::raise(FixedFlag::kDivByZero);
      if (a.raw_ == 0) return Fixed64();
      return a.raw_ > 0 ? highest() : lowest();
    }
    const bool negative = (a.raw_ < 0) != (b.raw_ < 0);
    const std::uint64_t ua = magnitude(a.raw_);
    const std::uint64_t ub = magnitude(b.raw_);
    const detail::U128 n{ua >> 32, ua << 32};  // ua * 2^32
    if (n.hi >= ub) return saturated(!negative);  // quotient needs more than 64 bits
    std::uint64_t rem = 0;
    std::uint64_t q = detail::div_u128(n, ub, &rem);
    if (rem >= ub - rem) {  // round to nearest (2 * rem >= ub without overflow)
      if (q == ~std::uint64_t{0}) return saturated(!negative);
      ++q;
    }
    return from_magnitude(q, negative);
  }

  Fixed64& operator+=(Fixed64 b) { return *this = *this + b; }
  Fixed64& operator-=(Fixed64 b) { return *this = *this - b; }
  Fixed64& operator*=(Fixed64 b) { return *this = *this * b; }
  Fixed64& operator/=(Fixed64 b) { return *this = *this / b; }

  // ---------------------------------------------------------------- comparisons
  friend constexpr bool operator==(Fixed64 a, Fixed64 b) { return a.raw_ == b.raw_; }
  friend constexpr bool operator!=(Fixed64 a, Fixed64 b) { return a.raw_ != b.raw_; }
  friend constexpr bool operator<(Fixed64 a, Fixed64 b) { return a.raw_ < b.raw_; }
  friend constexpr bool operator<=(Fixed64 a, Fixed64 b) { return a.raw_ <= b.raw_; }
  friend constexpr bool operator>(Fixed64 a, Fixed64 b) { return a.raw_ > b.raw_; }
  friend constexpr bool operator>=(Fixed64 a, Fixed64 b) { return a.raw_ >= b.raw_; }

 private:
  struct RawTag {};
  constexpr Fixed64(RawTag, std::int64_t raw) : raw_(raw) {}

  static Fixed64 saturated(bool positive) {
    detail::raise(FixedFlag::kOverflow);
    return positive ? highest() : lowest();
  }
  static constexpr std::uint64_t magnitude(std::int64_t v) {
    return v >= 0 ? static_cast<std::uint64_t>(v) : ~static_cast<std::uint64_t>(v) + 1u;
  }
  /// sign * m, saturated when m does not fit (2^63 fits only as a negative value).
  static Fixed64 from_magnitude(std::uint64_t m, bool negative) {
    constexpr std::uint64_t kMaxPos = static_cast<std::uint64_t>(kRawMax);
    if (!negative) return m > kMaxPos ? saturated(true) : from_raw(static_cast<std::int64_t>(m));
    if (m > kMaxPos + 1u) return saturated(false);
    return from_raw(m == kMaxPos + 1u ? kRawMin : -static_cast<std::int64_t>(m));
  }

  template <typename I>
  static constexpr std::int64_t from_integer(I v) {
    constexpr std::int64_t kMaxInt = (std::int64_t{1} << 31) - 1;
    if constexpr (std::is_signed<I>::value) {
      if (static_cast<std::int64_t>(v) < -kMaxInt - 1) {
        detail::raise(FixedFlag::kOverflow);
        return kRawMin;
      }
      if (static_cast<std::int64_t>(v) > kMaxInt) {
        detail::raise(FixedFlag::kOverflow);
        return kRawMax;
      }
      return static_cast<std::int64_t>(v) * kRawOne;
    } else {
      if (static_cast<std::uint64_t>(v) > static_cast<std::uint64_t>(kMaxInt)) {
        detail::raise(FixedFlag::kOverflow);
        return kRawMax;
      }
      return static_cast<std::int64_t>(v) * kRawOne;
    }
  }

  static std::int64_t from_double(double v) {
    if (v != v) {
      detail::raise(FixedFlag::kInvalid);
      return 0;
    }
    const double scaled = v * 4294967296.0;
    constexpr double kTwo63 = 9223372036854775808.0;
    if (scaled >= kTwo63) {
      detail::raise(FixedFlag::kOverflow);
      return kRawMax;
    }
    if (scaled < -kTwo63) {
      detail::raise(FixedFlag::kOverflow);
      return kRawMin;
    }
    // |scaled| >= 2^52 is already an integer: adding 0.5 cannot push it past 2^63.
    return static_cast<std::int64_t>(scaled >= 0.0 ? scaled + 0.5 : scaled - 0.5);
  }

  std::int64_t raw_;
};

// ------------------------------------------------------------------ math functions (found by ADL)
inline Fixed64 abs(Fixed64 x) { return x.raw() < 0 ? -x : x; }
inline Fixed64 abs2(Fixed64 x) { return x * x; }
inline Fixed64 min(Fixed64 a, Fixed64 b) { return b < a ? b : a; }
inline Fixed64 max(Fixed64 a, Fixed64 b) { return a < b ? b : a; }
/// floor(sqrt(x)) to the last bit; sqrt(x < 0) = 0 and raises kInvalid.
inline Fixed64 sqrt(Fixed64 x) {
  if (x.raw() < 0) {
    detail::raise(FixedFlag::kInvalid);
    return Fixed64();
  }
  // result raw = sqrt(raw * 2^32): the square root halves the 2^32 scale, so pre-multiply by it.
  const std::uint64_t r = static_cast<std::uint64_t>(x.raw());
  return Fixed64::from_raw(static_cast<std::int64_t>(detail::isqrt_u128(detail::U128{r >> 32, r << 32})));
}
inline bool isinf(Fixed64 x) { return x.raw() == Fixed64::kRawMax || x.raw() == Fixed64::kRawMin; }
inline bool isfinite(Fixed64 x) { return !isinf(x); }
inline constexpr bool isnan(Fixed64) { return false; }
inline Fixed64 conj(Fixed64 x) { return x; }
inline Fixed64 real(Fixed64 x) { return x; }
inline Fixed64 imag(Fixed64) { return Fixed64(); }

using Q32_32 = Fixed64;

}  // namespace cocarry::core

namespace Eigen {
template <>
struct NumTraits<cocarry::core::Fixed64> : GenericNumTraits<cocarry::core::Fixed64> {
  using Real = cocarry::core::Fixed64;
  using NonInteger = cocarry::core::Fixed64;
  using Nested = cocarry::core::Fixed64;
  using Literal = cocarry::core::Fixed64;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1,
    AddCost = 2,
    MulCost = 8,
  };
  static inline Real epsilon() { return Real::epsilon(); }
  /// 2^-20 (about 1e-6): what Eigen's isApprox-style comparisons tolerate.
  static inline Real dummy_precision() { return Real::from_raw(std::int64_t{1} << 12); }
  static inline Real highest() { return Real::highest(); }
  static inline Real lowest() { return Real::lowest(); }
  static inline Real infinity() { return Real::highest(); }
  static inline Real quiet_NaN() { return Real(); }
  static inline int digits10() { return 9; }
  static inline int digits() { return 63; }
};
}  // namespace Eigen

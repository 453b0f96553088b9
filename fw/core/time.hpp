#pragma once
// Time for the firmware: THE time type (Nanoseconds, a signed 64-bit count: +-292 years, arithmetic
// saturates instead of wrapping), THE control period (kControlPeriod, 5 ms minor frame;
// kMinorPerMajor = 20 minor frames per 100 ms major frame) and the cyclic executive's tick
// arithmetic. Every other period in the firmware derives from kControlPeriod and kMinorPerMajor
// (hal::kFramePeriod, wpg::kTickUs / kSamplePeriodUs, WbcSettings::dt, StabilizerSettings::dt).
// The WPG still counts integer microseconds: to_micros() / Nanoseconds::from_micros() are the one
// conversion (docs/core.md).
#include <cstdint>
#include <limits>

namespace cocarry::core {

class Nanoseconds {
 public:
  constexpr Nanoseconds() = default;
  constexpr explicit Nanoseconds(std::int64_t count) : count_(count) {}

  static constexpr Nanoseconds max() { return Nanoseconds(std::numeric_limits<std::int64_t>::max()); }
  static constexpr Nanoseconds min() { return Nanoseconds(std::numeric_limits<std::int64_t>::min()); }
  static constexpr Nanoseconds from_micros(std::int64_t us) { return Nanoseconds(us) * 1000; }
  static constexpr Nanoseconds from_millis(std::int64_t ms) { return Nanoseconds(ms) * 1000000; }

  constexpr std::int64_t count() const { return count_; }
  /// Seconds as a floating-point value (exact below 2^53 ns, about 104 days).
  template <typename S = double>
  constexpr S seconds() const {
    return static_cast<S>(count_) / static_cast<S>(1e9);
  }

  friend constexpr Nanoseconds operator+(Nanoseconds a, Nanoseconds b) {
    std::int64_t r = 0;
    if (__builtin_add_overflow(a.count_, b.count_, &r)) return b.count_ > 0 ? max() : min();
    return Nanoseconds(r);
  }
  friend constexpr Nanoseconds operator-(Nanoseconds a, Nanoseconds b) {
    std::int64_t r = 0;
    if (__builtin_sub_overflow(a.count_, b.count_, &r)) return b.count_ < 0 ? max() : min();
    return Nanoseconds(r);
  }
  friend constexpr Nanoseconds operator*(Nanoseconds a, std::int64_t k) {
    std::int64_t r = 0;
    if (__builtin_mul_overflow(a.count_, k, &r)) return (a.count_ < 0) != (k < 0) ? min() : max();
    return Nanoseconds(r);
  }
  constexpr Nanoseconds& operator+=(Nanoseconds b) { return *this = *this + b; }
  constexpr Nanoseconds& operator-=(Nanoseconds b) { return *this = *this - b; }

  friend constexpr bool operator==(Nanoseconds a, Nanoseconds b) { return a.count_ == b.count_; }
  friend constexpr bool operator!=(Nanoseconds a, Nanoseconds b) { return a.count_ != b.count_; }
  friend constexpr bool operator<(Nanoseconds a, Nanoseconds b) { return a.count_ < b.count_; }
  friend constexpr bool operator<=(Nanoseconds a, Nanoseconds b) { return a.count_ <= b.count_; }
  friend constexpr bool operator>(Nanoseconds a, Nanoseconds b) { return a.count_ > b.count_; }
  friend constexpr bool operator>=(Nanoseconds a, Nanoseconds b) { return a.count_ >= b.count_; }

 private:
  std::int64_t count_ = 0;
};

/// Minor/major frame counter of the cyclic executive. Tick k starts at k * kMinorPeriod; a major
/// frame is kMinorPerMajor consecutive minor frames, the first of which is its "major tick"
/// (the WPG's MPC runs there). 64-bit: at 5 ms it wraps after 2.9e9 years.
template <std::int64_t MinorPeriodNs, std::uint32_t MinorPerMajor>
class BasicTickCounter {
  static_assert(MinorPeriodNs > 0 && MinorPerMajor > 0, "periods must be positive");

 public:
  static constexpr Nanoseconds kMinorPeriod{MinorPeriodNs};
  static constexpr Nanoseconds kMajorPeriod{MinorPeriodNs * MinorPerMajor};
  static constexpr std::uint32_t kMinorPerMajor = MinorPerMajor;

  constexpr BasicTickCounter() = default;
  constexpr explicit BasicTickCounter(std::uint64_t tick) : tick_(tick) {}
  /// The tick whose minor frame contains t (t < 0 maps to tick 0).
  static constexpr BasicTickCounter at(Nanoseconds t) {
    return BasicTickCounter(t.count() <= 0 ? 0u : static_cast<std::uint64_t>(t.count() / MinorPeriodNs));
  }

  constexpr void advance() { ++tick_; }
  constexpr std::uint64_t tick() const { return tick_; }
  constexpr std::uint64_t major_index() const { return tick_ / MinorPerMajor; }
  /// Position of this minor frame in its major frame, 0 .. kMinorPerMajor - 1.
  constexpr std::uint32_t minor_index() const { return static_cast<std::uint32_t>(tick_ % MinorPerMajor); }
  constexpr bool is_major_tick() const { return minor_index() == 0; }

  /// Start of this minor frame, and its deadline (start of the next one).
  constexpr Nanoseconds start() const { return kMinorPeriod * static_cast<std::int64_t>(tick_); }
  constexpr Nanoseconds deadline() const { return start() + kMinorPeriod; }
  /// Start of the major frame containing this tick.
  constexpr Nanoseconds major_start() const { return kMajorPeriod * static_cast<std::int64_t>(major_index()); }
  /// Minor frames from this tick until the next major tick (0 when this is one).
  constexpr std::uint32_t ticks_to_next_major() const {
    return minor_index() == 0 ? 0u : MinorPerMajor - minor_index();
  }

 private:
  std::uint64_t tick_ = 0;
};

/// Integer microseconds of t, truncated toward zero (the WPG's time unit). Exact for every
/// multiple of 1 us; from_micros(to_micros(t)) == t then.
constexpr std::int64_t to_micros(Nanoseconds t) { return t.count() / 1000; }

/// The control period: one tick of the controller = one minor frame of the cyclic executive
/// (DESIGN: 5 ms). The single definition in the firmware.
inline constexpr Nanoseconds kControlPeriod = Nanoseconds::from_millis(5);
/// Minor frames per major frame: the WPG's MPC samples every kMinorPerMajor ticks (100 ms, Sect. 5).
inline constexpr std::uint32_t kMinorPerMajor = 20;
/// The major frame = the WPG's sample period T.
inline constexpr Nanoseconds kMajorPeriod = kControlPeriod * static_cast<std::int64_t>(kMinorPerMajor);
static_assert(kControlPeriod.count() % 1000 == 0, "the control period must be a whole number of microseconds");

/// The control period in seconds as a scalar of the controller (dt of eq. 35, the stabilizer's tick).
template <typename S>
constexpr S control_period_seconds() {
  return static_cast<S>(kControlPeriod.seconds<double>());
}

/// The controller's timing (DESIGN: one tick = 5 ms minor frame, 100 ms major frame).
using TickCounter = BasicTickCounter<kControlPeriod.count(), kMinorPerMajor>;

}  // namespace cocarry::core

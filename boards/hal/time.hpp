#pragma once
// Time stamps of board samples.
// PLACEHOLDER until fw/core/time.hpp lands: a signed 64-bit count of nanoseconds on the board's
// monotonic clock (5 ms frame = 5'000'000). Switch this alias to the core type when it exists.
#include <cstdint>

namespace cocarry::hal {

using Nanoseconds = std::int64_t;  ///< [ns] on the board's monotonic clock

constexpr Nanoseconds kFramePeriod{5'000'000};  ///< the 5 ms minor frame [ns]

/// Raw count of a stamp [ns] (host transports need it for system calls).
constexpr std::int64_t count_ns(Nanoseconds t) { return t; }
constexpr Nanoseconds from_ns(std::int64_t n) { return Nanoseconds{n}; }

}  // namespace cocarry::hal

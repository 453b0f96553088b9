#pragma once
// Time stamps of board samples: the core's Nanoseconds (signed 64-bit, saturating arithmetic) on
// the board's monotonic clock.
#include <cstdint>

#include "fw/core/time.hpp"

namespace cocarry::hal {

using Nanoseconds = core::Nanoseconds;  ///< [ns] on the board's monotonic clock

constexpr Nanoseconds kFramePeriod = core::kControlPeriod;  ///< the minor frame [ns] (fw/core/time.hpp)

/// Raw count of a stamp [ns] (host transports need it for system calls).
constexpr std::int64_t count_ns(Nanoseconds t) { return t.count(); }
constexpr Nanoseconds from_ns(std::int64_t n) { return Nanoseconds{n}; }

}  // namespace cocarry::hal

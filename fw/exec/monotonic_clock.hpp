#pragma once
// MonotonicClock: CLOCK_MONOTONIC through clock_gettime (Linux builds only, never bare metal).
#include <time.h>

#include "fw/core/time.hpp"

namespace cocarry::exec {

class MonotonicClock {
 public:
  core::Nanoseconds now() const {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return from_timespec(ts);
  }
  static constexpr core::Nanoseconds from_timespec(const timespec& ts) {
    return core::Nanoseconds(static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + static_cast<std::int64_t>(ts.tv_nsec));
  }
  static constexpr timespec to_timespec(core::Nanoseconds t) {
    timespec ts{};
    ts.tv_sec = static_cast<time_t>(t.count() / 1000000000);
    ts.tv_nsec = static_cast<long>(t.count() % 1000000000);
    return ts;
  }
};

}  // namespace cocarry::exec

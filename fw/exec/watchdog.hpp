#pragma once
// Software watchdog of the executive: kicked at the end of each completed frame, checked at the
// start of the next one (and by the drivers between frames). Armed by the first kick, so the
// time spent in initialisation before the first frame never trips it.
#include <cstdint>

#include "fw/core/time.hpp"

namespace cocarry::exec {

class Watchdog {
 public:
  constexpr Watchdog() = default;
  constexpr explicit Watchdog(core::Nanoseconds timeout) : timeout_(timeout) {}

  constexpr void kick(core::Nanoseconds now) {
    last_kick_ = now;
    armed_ = true;
    ++kicks_;
  }
  /// True when armed and more than the timeout has passed since the last kick.
  constexpr bool expired(core::Nanoseconds now) const { return armed_ && now - last_kick_ > timeout_; }

  constexpr bool armed() const { return armed_; }
  constexpr core::Nanoseconds timeout() const { return timeout_; }
  constexpr core::Nanoseconds last_kick() const { return last_kick_; }
  constexpr std::uint64_t kicks() const { return kicks_; }

 private:
  core::Nanoseconds timeout_{0};
  core::Nanoseconds last_kick_{0};
  std::uint64_t kicks_ = 0;
  bool armed_ = false;
};

}  // namespace cocarry::exec

#pragma once
// A clock that shows the time it was set to: the time base of a deterministic lockstep run
// (LockstepDriver sets it to each frame's start, so every task measures 0 ns and no decision of
// the executive depends on the host machine's timing).
#include "fw/core/time.hpp"

namespace cocarry::exec {

class SimulatedClock {
 public:
  constexpr core::Nanoseconds now() const { return now_; }
  constexpr void set(core::Nanoseconds t) { now_ = t; }
  constexpr void advance(core::Nanoseconds d) { now_ += d; }

 private:
  core::Nanoseconds now_{0};
};

}  // namespace cocarry::exec

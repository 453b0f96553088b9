#pragma once
// ExecSettings: the executive's safety thresholds (docs/exec.md explains the defaults).
#include <cstdint>

#include "fw/core/status.hpp"
#include "fw/core/time.hpp"
#include "fw/exec/frame_table.hpp"

namespace cocarry::exec {

struct ExecSettings {
  /// N consecutive overrunning runs of one task (policy kCount or kKeepPreviousPlan) -> safe
  /// stop (kRepeatedOverrun). 3: one or two in a row happen under a bursty interrupt load;
  /// three in a row (15 ms for the whole-body tick) means its cost has changed. 0 disables.
  std::uint32_t max_consecutive_overruns = 3;
  /// A single minor frame longer than k x the 5 ms period -> safe stop (kGrossOverrun).
  /// 2: at least one whole board command period was lost. Integer, 1..kMaxGrossOverrunFactor.
  std::uint32_t gross_overrun_factor = 2;
  /// Longest gap from the end of one frame to the start of the next -> safe stop (kWatchdog).
  /// Nominally below one period; 15 ms = 3 periods, i.e. two frames lost to the scheduler.
  /// Must exceed one period and be at most kMaxWatchdogTimeout.
  core::Nanoseconds watchdog_timeout = kMinorPeriod * 3;

  static constexpr std::uint32_t kMaxGrossOverrunFactor = 100;
  static constexpr core::Nanoseconds kMaxWatchdogTimeout = core::Nanoseconds::from_millis(1000);

  /// kOk, or kInvalidInput when a field is outside the ranges above.
  constexpr Status validate() const {
    if (gross_overrun_factor < 1 || gross_overrun_factor > kMaxGrossOverrunFactor) return Status::kInvalidInput;
    if (watchdog_timeout <= kMinorPeriod || watchdog_timeout > kMaxWatchdogTimeout) return Status::kInvalidInput;
    return Status::kOk;
  }
};

}  // namespace cocarry::exec

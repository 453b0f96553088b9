#pragma once
// Real-time set-up of the calling thread on Linux: mlockall(MCL_CURRENT | MCL_FUTURE) and
// SCHED_FIFO where permitted. Where not, ONE clear message on stderr (once per process) and
// the caller continues with what it got.
#include "fw/core/status.hpp"

namespace cocarry::exec {

struct RealtimeSettings {
  bool lock_memory = true;  ///< mlockall(MCL_CURRENT | MCL_FUTURE) + pre-faulted stack
  bool fifo = true;         ///< SCHED_FIFO for the calling thread
  int fifo_priority = 80;   ///< 1..99 (clamped to the system's range)
  bool quiet = false;       ///< suppress the degradation message
};

struct RealtimeSetup {
  bool memory_locked = false;
  bool fifo = false;
  int mlock_errno = 0;  ///< errno of a failed mlockall (0: succeeded or not asked)
  int sched_errno = 0;  ///< errno of a failed sched_setscheduler (0: succeeded or not asked)
  /// kOk when everything asked for was granted, kNotReady when degraded (not an error).
  Status status() const { return (mlock_errno == 0 && sched_errno == 0) ? Status::kOk : Status::kNotReady; }
};

RealtimeSetup enter_realtime(const RealtimeSettings& settings);

/// Back to SCHED_OTHER and munlockall (tests, tools that leave the loop).
void leave_realtime(const RealtimeSetup& setup);

}  // namespace cocarry::exec

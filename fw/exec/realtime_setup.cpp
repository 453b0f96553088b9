#include "fw/exec/realtime_setup.hpp"

#include <errno.h>
#include <sched.h>
#include <stdio.h>
#include <string.h>
#include <sys/mman.h>

#include <atomic>

namespace cocarry::exec {
namespace {

std::atomic<bool> g_message_printed{false};

// Touch a stack region now so that the loop never page-faults on its own stack.
void prefault_stack() {
  constexpr int kBytes = 64 * 1024;
  unsigned char stack[kBytes];
  memset(stack, 0, sizeof(stack));
  __asm__ volatile("" : : "r"(stack) : "memory");  // keep the writes
}

}  // namespace

RealtimeSetup enter_realtime(const RealtimeSettings& settings) {
  RealtimeSetup r;
  if (settings.lock_memory) {
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
      r.memory_locked = true;
      prefault_stack();
    } else {
      r.mlock_errno = errno;
    }
  }
  if (settings.fifo) {
    sched_param p{};
    const int lo = sched_get_priority_min(SCHED_FIFO);
    const int hi = sched_get_priority_max(SCHED_FIFO);
    p.sched_priority = settings.fifo_priority < lo ? lo : (settings.fifo_priority > hi ? hi : settings.fifo_priority);
    if (sched_setscheduler(0, SCHED_FIFO, &p) == 0) {
      r.fifo = true;
    } else {
      r.sched_errno = errno;
    }
  }
  if (!ok(r.status()) && !settings.quiet && !g_message_printed.exchange(true)) {
    fprintf(stderr,
            "cocarry exec: real-time degraded, continuing: mlockall %s%s, SCHED_FIFO %s%s "
            "(deadlines are not guaranteed; grant CAP_IPC_LOCK/CAP_SYS_NICE or raise RLIMIT_MEMLOCK/RTPRIO)\n",
            r.memory_locked ? "ok" : (settings.lock_memory ? "refused: " : "not asked"),
            r.mlock_errno != 0 ? strerror(r.mlock_errno) : "", r.fifo ? "ok" : (settings.fifo ? "refused: " : "not asked"),
            r.sched_errno != 0 ? strerror(r.sched_errno) : "");
  }
  return r;
}

void leave_realtime(const RealtimeSetup& setup) {
  if (setup.fifo) {
    sched_param p{};
    p.sched_priority = 0;
    sched_setscheduler(0, SCHED_OTHER, &p);
  }
  if (setup.memory_locked) munlockall();
}

}  // namespace cocarry::exec

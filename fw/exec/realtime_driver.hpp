#pragma once
// RealtimeDriver (Linux only): runs an Executive on an absolute 5 ms grid of CLOCK_MONOTONIC
// with clock_nanosleep(TIMER_ABSTIME). A frame that ends after the next grid point skips ahead
// to the first grid point still in the future (missed grid points counted, never a burst of
// catch-up frames). The watchdog is checked by run_frame at the start of every frame.
// Call enter_realtime() (realtime_setup.hpp) first for mlockall + SCHED_FIFO.
#include <errno.h>
#include <time.h>

#include <atomic>
#include <cstdint>

#include "fw/core/perf_counter.hpp"
#include "fw/core/status.hpp"
#include "fw/core/time.hpp"
#include "fw/exec/executive.hpp"
#include "fw/exec/monotonic_clock.hpp"

namespace cocarry::exec {

struct RealtimeFrame {
  core::Nanoseconds scheduled{0};  ///< grid point the frame was due at [ns, CLOCK_MONOTONIC]
  core::Nanoseconds woke{0};       ///< when the thread woke up
  core::Nanoseconds latency{0};    ///< woke - scheduled (wake-up jitter, >= 0)
  std::uint32_t missed = 0;        ///< grid points skipped after this frame
  Status sleep_status = Status::kOk;  ///< kFault when clock_nanosleep failed (not EINTR)
  FrameOutcome outcome{};
};

class RealtimeDriver {
 public:
  RealtimeDriver(Executive<MonotonicClock>& executive, MonotonicClock& clock)
      : executive_(executive), clock_(clock) {}

  /// Places the grid: the first frame is due one period from now.
  void start() {
    next_ = clock_.now() + kMinorPeriod;
    origin_ = next_;
    started_ = true;
  }

  /// Sleeps until the next grid point, runs one frame, places the next grid point.
  template <class App>
  RealtimeFrame next_frame(App& app) {
    if (!started_) start();
    RealtimeFrame f;
    f.scheduled = next_;
    f.sleep_status = sleep_until(next_);
    f.woke = clock_.now();
    f.latency = f.woke - next_;
    wake_latency_.record(f.latency);
    f.outcome = executive_.run_frame(app, next_);
    ++frames_;
    // Next grid point after the end of this frame: skip every one already passed.
    const core::Nanoseconds end = clock_.now();
    next_ += kMinorPeriod;
    if (end >= next_) {
      const std::int64_t behind = (end - next_).count() / kMinorPeriod.count() + 1;
      f.missed = static_cast<std::uint32_t>(behind > 1000000 ? 1000000 : behind);
      next_ += kMinorPeriod * behind;
      missed_ += f.missed;
    }
    return f;
  }

  /// Runs `frames` frames (or until request_stop()). kFault if a sleep failed, else kOk.
  template <class App>
  Status run(App& app, std::uint64_t frames) {
    Status s = Status::kOk;
    for (std::uint64_t i = 0; i < frames && !stop_.load(std::memory_order_relaxed); ++i) {
      const RealtimeFrame f = next_frame(app);
      if (!ok(f.sleep_status)) s = f.sleep_status;
    }
    return s;
  }

  /// Async-signal-safe: the loop of run() ends after the current frame.
  void request_stop() { stop_.store(true, std::memory_order_relaxed); }

  std::uint64_t frames() const { return frames_; }
  std::uint64_t missed_frames() const { return missed_; }
  core::Nanoseconds origin() const { return origin_; }
  /// Wake-up latency per frame (min / mean / max, histogram); budget 0: no overrun counting.
  const core::PerfCounter& wake_latency() const { return wake_latency_; }

 private:
  static Status sleep_until(core::Nanoseconds t) {
    const timespec ts = MonotonicClock::to_timespec(t);
    for (int attempt = 0; attempt < 1000; ++attempt) {  // EINTR retries, bounded
      const int rc = clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
      if (rc == 0) return Status::kOk;
      if (rc != EINTR) return Status::kFault;
    }
    return Status::kIterationLimit;
  }

  Executive<MonotonicClock>& executive_;
  MonotonicClock& clock_;
  core::Nanoseconds next_{0};
  core::Nanoseconds origin_{0};
  bool started_ = false;
  std::uint64_t frames_ = 0;
  std::uint64_t missed_ = 0;
  core::PerfCounter wake_latency_{"wake_latency", core::Nanoseconds(0)};
  std::atomic<bool> stop_{false};
};

}  // namespace cocarry::exec

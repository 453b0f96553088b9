#pragma once
// Test doubles for the executive: a clock that only moves when told, and an app that advances it
// by a scripted duration inside run_task and logs every call (fixed storage, no allocation).
#include <cstdint>

#include "fw/core/status.hpp"
#include "fw/core/time.hpp"
#include "fw/exec/executive.hpp"

namespace cocarry::exec::testing {

struct FakeClock {
  core::Nanoseconds t{1000000000};  // 1 s: a non-zero origin, as a real monotonic clock
  core::Nanoseconds now() const { return t; }
  void advance(core::Nanoseconds d) { t += d; }
};

struct Call {
  TaskId id;
  std::uint64_t tick;
  std::uint32_t minor_index;
  bool major_tick;
  core::Nanoseconds frame_start;
  bool safe_stopped;
};

class FakeApp {
 public:
  static constexpr int kMaxCalls = 4096;
  explicit FakeApp(FakeClock& clock) : clock_(clock) {
    for (int k = 0; k < kTaskCount; ++k) duration_[k] = core::Nanoseconds::from_micros(10);
  }

  /// Default duration of a task.
  void set_duration(TaskId id, core::Nanoseconds d) { duration_[index_of(id)] = d; }
  /// Duration of a task in one specific tick (overrides the default; up to 16 overrides).
  void set_duration_at(TaskId id, std::uint64_t tick, core::Nanoseconds d) {
    if (n_overrides_ < 16) overrides_[n_overrides_++] = Override{id, tick, d};
  }
  void set_status(TaskId id, Status s) { status_[index_of(id)] = s; }

  Status run_task(TaskId id, const FrameContext& ctx) {
    if (n_calls_ < kMaxCalls) {
      calls_[n_calls_++] = Call{id, ctx.tick, ctx.minor_index, ctx.major_tick, ctx.frame_start, ctx.safe_stopped};
    }
    clock_.advance(duration_of(id, ctx.tick));
    return status_[index_of(id)];
  }
  void enter_safe_stop(SafeStopReason why) {
    ++safe_stop_calls_;
    reason_ = why;
    safe_stop_at_call_ = n_calls_;
  }

  int calls() const { return n_calls_; }
  const Call& call(int i) const { return calls_[i]; }
  int count(TaskId id) const {
    int c = 0;
    for (int i = 0; i < n_calls_; ++i) c += calls_[i].id == id ? 1 : 0;
    return c;
  }
  int safe_stop_calls() const { return safe_stop_calls_; }
  SafeStopReason reason() const { return reason_; }
  int safe_stop_at_call() const { return safe_stop_at_call_; }
  void clear_log() { n_calls_ = 0; }

 private:
  struct Override {
    TaskId id;
    std::uint64_t tick;
    core::Nanoseconds d;
  };
  core::Nanoseconds duration_of(TaskId id, std::uint64_t tick) const {
    for (int i = 0; i < n_overrides_; ++i) {
      if (overrides_[i].id == id && overrides_[i].tick == tick) return overrides_[i].d;
    }
    return duration_[index_of(id)];
  }

  FakeClock& clock_;
  core::Nanoseconds duration_[kTaskCount];
  Status status_[kTaskCount] = {};
  Override overrides_[16] = {};
  int n_overrides_ = 0;
  Call calls_[kMaxCalls] = {};
  int n_calls_ = 0;
  int safe_stop_calls_ = 0;
  SafeStopReason reason_ = SafeStopReason::kNone;
  int safe_stop_at_call_ = -1;
};

}  // namespace cocarry::exec::testing

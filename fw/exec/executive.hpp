#pragma once
// Executive<Clock>: runs one minor frame of a frame table (frame_table.hpp) on an App, measures
// every task on the Clock, and applies the declared overrun policies, the repeated / gross
// overrun rules and the watchdog (docs/exec.md). No allocation, no OS, bounded loops.
//
// An App is any class with
//   Status run_task(TaskId id, const FrameContext& ctx);  // non-ok from a kSafeStop task ->
//                                                         // safe stop (kTaskFault); else counted
//   void enter_safe_stop(SafeStopReason why);             // called once; afterwards only
//                                                         // kBoardRead, kBoardWrite, kTelemetry run
// and optionally
//   SafeStopReason safe_stop_reason() const;              // a safe stop the App entered itself
//                                                         // (an operator's abort): the executive
//                                                         // follows it after the task that did it
// A Clock is any class with  core::Nanoseconds now();  (steady).
// Single-threaded: every member is called from the executive's own thread (an operator's stop
// request from another thread reaches it through a queue the application drains in a task).
#include <cstdint>
#include <type_traits>
#include <utility>

#include "fw/core/perf_counter.hpp"
#include "fw/core/status.hpp"
#include "fw/core/time.hpp"
#include "fw/exec/frame_table.hpp"
#include "fw/exec/safe_stop.hpp"
#include "fw/exec/settings.hpp"
#include "fw/exec/table_check.hpp"
#include "fw/exec/watchdog.hpp"

namespace cocarry::exec {

struct FrameContext {
  std::uint64_t tick;          ///< minor frames since start
  std::uint32_t minor_index;   ///< 0..19
  bool major_tick;             ///< minor_index == 0
  core::Nanoseconds frame_start;  ///< as given by the driver (lockstep: tick x 5 ms; real time: grid point)
  bool safe_stopped;           ///< the executive is in safe stop (only read/write/telemetry run)
};

struct FrameOutcome {
  Status status = Status::kNotReady;  ///< kOk: the frame ran; kNotReady: executive not configured
  std::uint64_t tick = 0;
  std::uint32_t minor_index = 0;
  std::uint32_t tasks_run = 0;
  std::uint32_t tasks_skipped = 0;  ///< skipped by a kKeepPreviousPlan overrun (not by safe stop)
  std::uint32_t overruns = 0;       ///< tasks over their budget in this frame
  std::uint32_t task_faults = 0;    ///< tasks that returned a non-ok Status in this frame
  core::Nanoseconds duration{0};    ///< the frame's execution time on the Clock
  bool entered_safe_stop = false;   ///< the safe stop was entered during this frame
  SafeStopReason safe_stop_reason = SafeStopReason::kNone;  ///< latched reason (kNone: running)
};

/// True when App reports a safe stop of its own (safe_stop_reason(), see above).
template <class App, class = void>
struct reports_safe_stop : std::false_type {};
template <class App>
struct reports_safe_stop<App, std::void_t<decltype(std::declval<const App&>().safe_stop_reason())>>
    : std::is_same<decltype(std::declval<const App&>().safe_stop_reason()), SafeStopReason> {};

template <class Clock>
class Executive {
 public:
  /// Validates and copies the table (execution order = table order), resets every counter.
  /// kInvalidInput (see last_check() for the rule and entry) leaves the executive unconfigured.
  Status configure(const TaskSpec* table, int n, const ExecSettings& s, Clock& clock) {
    reset();
    check_ = check_frame_table(table, n, s);
    if (!ok(check_.status)) return check_.status;
    settings_ = s;
    n_tasks_ = n;
    for (int i = 0; i < n; ++i) {
      tasks_[i] = table[i];
      perf_[index_of(table[i].id)] = core::PerfCounter(table[i].name, table[i].budget);
    }
    frame_perf_ = core::PerfCounter("frame", kMinorPeriod);
    watchdog_ = Watchdog(s.watchdog_timeout);
    clock_ = &clock;
    return Status::kOk;
  }

  /// Runs the tasks of minor frame ticks() % 20 in table order. Before them: a pending safe-stop
  /// request or an expired watchdog enters the safe stop. After them: frame time recorded,
  /// gross-overrun check, watchdog kicked, tick advanced.
  template <class App>
  FrameOutcome run_frame(App& app, core::Nanoseconds frame_start) {
    FrameOutcome out;
    if (clock_ == nullptr) return out;
    const core::Nanoseconds t0 = clock_->now();
    if (watchdog_.expired(t0)) request_safe_stop(SafeStopReason::kWatchdog);
    apply_pending(app, out);

    const core::TickCounter tc(tick_);
    FrameContext ctx{tick_, tc.minor_index(), tc.is_major_tick(), frame_start, safe_stopped_};
    out.status = Status::kOk;
    out.tick = tick_;
    out.minor_index = ctx.minor_index;
    for (int i = 0; i < n_tasks_; ++i) {  // n_tasks_ <= kTaskCount
      const TaskSpec& t = tasks_[i];
      if (!scheduled_in(t, ctx.minor_index)) continue;
      if (safe_stopped_ && !runs_in_safe_stop(t.id)) continue;
      const int k = index_of(t.id);
      if (skip_next_[k]) {  // kKeepPreviousPlan: the run after an overrun is skipped
        skip_next_[k] = false;
        ++skipped_[k];
        ++out.tasks_skipped;
        continue;
      }
      ctx.safe_stopped = safe_stopped_;
      const core::Nanoseconds a = clock_->now();
      const Status st = app.run_task(t.id, ctx);
      const core::Nanoseconds d = clock_->now() - a;
      perf_[k].record(d);
      ++out.tasks_run;
      last_status_[k] = st;
      follow_app_stop(app, out);
      if (!ok(st)) {
        ++faults_[k];
        ++out.task_faults;
        if (t.policy == OverrunPolicy::kSafeStop) enter(app, SafeStopReason::kTaskFault, out);
      }
      if (d > t.budget) {
        ++out.overruns;
        on_overrun(app, t, out);
      } else {
        consecutive_[k] = 0;
      }
    }

    const core::Nanoseconds t1 = clock_->now();
    out.duration = t1 - t0;
    frame_perf_.record(out.duration);
    if (out.duration > kMinorPeriod * static_cast<std::int64_t>(settings_.gross_overrun_factor)) {
      enter(app, SafeStopReason::kGrossOverrun, out);
    }
    watchdog_.kick(t1);
    ++tick_;
    out.safe_stop_reason = reason_;
    return out;
  }

  /// Latches a safe stop entered at the start of the next frame (first request wins).
  void request_safe_stop(SafeStopReason why) {
    if (why == SafeStopReason::kNone || safe_stopped_ || pending_ != SafeStopReason::kNone) return;
    pending_ = why;
  }
  /// For drivers between frames (e.g. a board that stopped giving frames): true when the
  /// watchdog has expired; the safe stop (kWatchdog) is then entered at the next frame.
  bool check_watchdog() {
    if (clock_ == nullptr || !watchdog_.expired(clock_->now())) return false;
    request_safe_stop(SafeStopReason::kWatchdog);
    return true;
  }

  bool configured() const { return clock_ != nullptr; }
  const TableCheck& last_check() const { return check_; }
  const ExecSettings& settings() const { return settings_; }
  int task_count() const { return n_tasks_; }
  const TaskSpec& task(int i) const { return tasks_[(i >= 0 && i < n_tasks_) ? i : 0]; }

  /// Per task (an id not in the table, or kCount, gives an empty counter).
  const core::PerfCounter& perf(TaskId id) const { return valid(id) ? perf_[index_of(id)] : empty_; }
  const core::PerfCounter& frame_perf() const { return frame_perf_; }
  bool safe_stopped() const { return safe_stopped_; }
  SafeStopReason safe_stop_reason() const { return reason_; }
  std::uint64_t ticks() const { return tick_; }
  /// Runs skipped by the kKeepPreviousPlan policy.
  std::uint32_t skipped(TaskId id) const { return valid(id) ? skipped_[index_of(id)] : 0u; }
  /// Runs that returned a non-ok Status, and the Status of the latest run.
  std::uint32_t faults(TaskId id) const { return valid(id) ? faults_[index_of(id)] : 0u; }
  Status last_status(TaskId id) const { return valid(id) ? last_status_[index_of(id)] : Status::kOk; }
  /// Current run of consecutive overruns (reset by a run within budget).
  std::uint32_t consecutive_overruns(TaskId id) const { return valid(id) ? consecutive_[index_of(id)] : 0u; }
  const Watchdog& watchdog() const { return watchdog_; }

 private:
  static constexpr bool valid(TaskId id) { return index_of(id) >= 0 && index_of(id) < kTaskCount; }

  // Member by member (no whole-object temporary on a small bare-metal stack).
  void reset() {
    for (int k = 0; k < kTaskCount; ++k) {
      tasks_[k] = TaskSpec{};
      perf_[k] = core::PerfCounter{};
      skipped_[k] = 0;
      faults_[k] = 0;
      consecutive_[k] = 0;
      last_status_[k] = Status::kOk;
      skip_next_[k] = false;
    }
    n_tasks_ = 0;
    settings_ = ExecSettings{};
    clock_ = nullptr;
    frame_perf_ = core::PerfCounter{};
    watchdog_ = Watchdog{};
    tick_ = 0;
    safe_stopped_ = false;
    reason_ = SafeStopReason::kNone;
    pending_ = SafeStopReason::kNone;
  }

  template <class App>
  void on_overrun(App& app, const TaskSpec& t, FrameOutcome& out) {
    const int k = index_of(t.id);
    if (t.policy == OverrunPolicy::kSafeStop) {
      enter(app, SafeStopReason::kTaskOverrun, out);
      return;
    }
    if (consecutive_[k] < UINT32_MAX) ++consecutive_[k];
    if (t.policy == OverrunPolicy::kKeepPreviousPlan) skip_next_[k] = true;
    if (settings_.max_consecutive_overruns > 0 && consecutive_[k] >= settings_.max_consecutive_overruns) {
      enter(app, SafeStopReason::kRepeatedOverrun, out);
    }
  }

  template <class App>
  void apply_pending(App& app, FrameOutcome& out) {
    if (pending_ == SafeStopReason::kNone) return;
    const SafeStopReason why = pending_;
    pending_ = SafeStopReason::kNone;
    enter(app, why, out);
  }

  /// The App stopped itself inside a task (an abort command drained in kBoardRead): the
  /// executive enters the same safe stop, so that the rest of the frame, the overrun policies and
  /// the outcome agree with it (the App's enter_safe_stop() is called once more and ignores it).
  template <class App>
  void follow_app_stop(App& app, FrameOutcome& out) {
    if constexpr (reports_safe_stop<App>::value) {
      const SafeStopReason why = app.safe_stop_reason();
      if (why != SafeStopReason::kNone && !safe_stopped_) enter(app, why, out);
    } else {
      (void)app;
      (void)out;
    }
  }

  template <class App>
  void enter(App& app, SafeStopReason why, FrameOutcome& out) {
    if (safe_stopped_) return;
    safe_stopped_ = true;
    reason_ = why;
    pending_ = SafeStopReason::kNone;
    out.entered_safe_stop = true;
    app.enter_safe_stop(why);
  }

  TaskSpec tasks_[kTaskCount] = {};
  int n_tasks_ = 0;
  ExecSettings settings_{};
  TableCheck check_{Status::kNotReady, TableError::kNone, -1};
  Clock* clock_ = nullptr;
  core::PerfCounter perf_[kTaskCount] = {};
  core::PerfCounter frame_perf_{};
  core::PerfCounter empty_{};
  std::uint32_t skipped_[kTaskCount] = {};
  std::uint32_t faults_[kTaskCount] = {};
  std::uint32_t consecutive_[kTaskCount] = {};
  Status last_status_[kTaskCount] = {};
  bool skip_next_[kTaskCount] = {};
  Watchdog watchdog_{};
  std::uint64_t tick_ = 0;
  bool safe_stopped_ = false;
  SafeStopReason reason_ = SafeStopReason::kNone;
  SafeStopReason pending_ = SafeStopReason::kNone;
};

}  // namespace cocarry::exec

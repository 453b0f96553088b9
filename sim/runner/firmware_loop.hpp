#pragma once
// The firmware in the SIL loop: the controller application (fw/app) over the SIL board, scheduled
// by the cyclic executive (fw/exec) in lockstep with the Bullet plant: each step is
// SilBoard::wait_next_frame() (the plant advances 5 ms), then one minor frame of the frame table,
// whose board-read and board-write tasks use the same bus frames as on the robot. The firmware
// learns the robot's state only from those frames.
//
// Task times are measured on the simulating thread's CPU clock (a descheduled thread does not count
// as a task's cost) and kept in this loop's own counters (measured()). The executive itself runs
// on exec::SimulatedClock (set to each frame's start by the lockstep driver), on which a task
// takes no time unless the fault campaign injects some (the clock is advanced by it): its
// overrun policies (a skipped WPG plan, a safe stop) then act only on injected overruns, so what
// the firmware does in lockstep SIL does not depend on the host's load (on a shared virtual
// machine the thread's CPU time also absorbs the hypervisor's steal: one WPG plan of 0.46 ms read
// 1.77 ms under load, a plan was skipped, and the run diverged). The real-time driver
// (realtime_firmware.hpp) is where the executive runs on the real clock.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "boards/sil/sil_board.hpp"
#include "fw/app/controller.hpp"
#include "fw/exec/lockstep_driver.hpp"
#include "fw/exec/simulated_clock.hpp"

namespace cocarry::sim {

/// CLOCK_THREAD_CPUTIME_ID: CPU time of the calling thread (the tasks' measured times).
struct ThreadCpuClock {
  core::Nanoseconds now() const;
};

/// Counts heap allocations of the whole process (an interposer the host tool links, e.g.
/// toolchain/alloc_guard/alloc_guard); nullptr: not counted (reported as -1).
using AllocationProbe = std::uint64_t (*)();
void set_allocation_probe(AllocationProbe probe);

/// The executive's thresholds in lockstep SIL (firmware_loop.cpp says why they differ).
exec::ExecSettings lockstep_exec_settings();
AllocationProbe allocation_probe();

/// A mode request at a scenario time.
struct ModeEvent {
  double t = 0;  ///< [s] simulated time
  app::ModeCommand mode{};
};

class FirmwareLoop {
 public:
  using App = app::Controller<sil::SilBoard>;
  /// The application as the executive sees it, keeping each task's last duration for the
  /// per-tick timing log (the executive's perf counters keep the statistics).
  struct TimedApp {
    App* app = nullptr;
    exec::SimulatedClock* clock = nullptr;  ///< the executive's: advanced by an injected overrun
    std::int64_t inject_ns[exec::kTaskCount] = {};  ///< added to the task's next run (then cleared)
    std::int64_t last_ns[exec::kTaskCount] = {};
    std::uint64_t allocations = 0;  ///< inside the tasks since start (the plant's steps excluded)
    std::function<void()> before_read;  ///< set_before_read()
    Status run_task(exec::TaskId id, const exec::FrameContext& ctx) {
      if (id == exec::TaskId::kBoardRead && before_read) before_read();
      const AllocationProbe probe = allocation_probe();
      const std::uint64_t a0 = probe ? probe() : 0;
      const core::Nanoseconds t0 = ThreadCpuClock{}.now();
      const Status s = app->run_task(id, ctx);
      last_ns[exec::index_of(id)] = (ThreadCpuClock{}.now() - t0).count();
      if (clock != nullptr && inject_ns[exec::index_of(id)] > 0) {
        clock->advance(core::Nanoseconds(inject_ns[exec::index_of(id)]));
        last_ns[exec::index_of(id)] += inject_ns[exec::index_of(id)];
        inject_ns[exec::index_of(id)] = 0;
      }
      if (probe) allocations += probe() - a0;
      return s;
    }
    void enter_safe_stop(exec::SafeStopReason why) { app->enter_safe_stop(why); }
    exec::SafeStopReason safe_stop_reason() const { return app->safe_stop_reason(); }  // an abort
  };
  using Exec = exec::Executive<exec::SimulatedClock>;

  /// Initialises the application (model, solvers, plan slots) and the executive. Not real-time:
  /// allocates the application once. nullptr with a message on failure.
  /// tune: applied to the firmware's default settings before init (sim/runner/scenario.hpp).
  template <class Tune>
  static std::unique_ptr<FirmwareLoop> create(sil::SilBoard& board, const app::ModeCommand& initial, double ramp_time,
                                              std::vector<ModeEvent> events, const Tune& tune, std::string& error) {
    std::unique_ptr<FirmwareLoop> f(new FirmwareLoop(board));
    if (!f->init_app(initial, ramp_time, error)) return nullptr;
    app::AppSettings<double> s = f->app_->settings();
    tune(s);
    if (!f->finish_init(s, std::move(events), error)) return nullptr;
    return f;
  }

  /// One minor frame at simulated time t (the board's wait steps the plant first).
  exec::FrameOutcome step(double t);
  /// Called in every frame after the board's wait (the plant's frame is in) and before the
  /// tasks: a two-process run's side channel (perception, operator requests) enters there, where
  /// the in-process runner calls them before step().
  void set_before_read(std::function<void()> f) { timed_.before_read = std::move(f); }

  App& app() { return *app_; }
  const App& app() const { return *app_; }
  const Exec& executive() const { return exec_; }
  /// Last duration of each task in the last frame [ns] (0 when it did not run).
  std::int64_t last_task_ns(exec::TaskId id) const { return timed_.last_ns[exec::index_of(id)]; }
  std::uint32_t rejected_mode_events() const { return rejected_events_; }
  /// Fault campaign: the task's next run measures `ns` longer on the executive's clock (an
  /// injected overrun, lockstep only; the firmware's own computation is unchanged).
  void inject_task_time(exec::TaskId id, std::int64_t ns) { timed_.inject_ns[exec::index_of(id)] += ns; }
  /// The tasks' measured CPU times (budgets from the frame table; overruns against them are
  /// figures, not events: the executive saw none of them). Same interface as the executive's
  /// perf counters (app::timing_of).
  struct MeasuredTiming {
    core::PerfCounter task[exec::kTaskCount];
    core::PerfCounter frame;  ///< the sum of the frame's task times, against the 5 ms minor period
    const core::PerfCounter& perf(exec::TaskId id) const { return task[exec::index_of(id)]; }
    const core::PerfCounter& frame_perf() const { return frame; }
  };
  const MeasuredTiming& measured() const { return measured_; }
  /// Heap allocations inside the executive's tasks since create(); -1 without a probe.
  long long allocations() const { return allocation_probe() ? static_cast<long long>(timed_.allocations) : -1; }

 private:
  bool init_app(const app::ModeCommand& initial, double ramp_time, std::string& error);
  bool finish_init(const app::AppSettings<double>& settings, std::vector<ModeEvent> events, std::string& error);
  FirmwareLoop(sil::SilBoard& board) : board_(board), driver_(board, exec_, clock_) {}
  sil::SilBoard& board_;
  std::unique_ptr<App> app_;
  exec::SimulatedClock clock_{};
  Exec exec_{};
  exec::LockstepDriver<sil::SilBoard, exec::SimulatedClock> driver_;
  std::vector<ModeEvent> events_;
  app::ModeCommand initial_{};
  double ramp_time_ = 0;
  std::size_t next_event_ = 0;
  std::uint32_t rejected_events_ = 0;
  TimedApp timed_{};
  MeasuredTiming measured_{};
};

}  // namespace cocarry::sim

#pragma once
// The SIL timing test: the firmware free-running on the executive's Linux driver
// (exec::RealtimeDriver: absolute 5 ms grid on CLOCK_MONOTONIC, clock_nanosleep, mlockall +
// SCHED_FIFO) against the Bullet plant. Each step first lets the plant compute its 5 ms
// (SilBoard::wait_next_frame() through the lockstep link, in the idle part of the period), then the
// driver sleeps to the next grid point and runs one minor frame of the controller's table, with
// the firmware's own executive settings (budgets, overrun policies, watchdog). Measured: the
// tick-start jitter (wake-up - grid point), each task's wall time, every overrun with its tick,
// task and FSM / WBC state, missed grid points.
//
// The firmware's time is the grid's: a missed grid point moves the firmware 10 ms on while the
// plant moved 5 ms (counted; a run with many is not a valid closed-loop run).
#include <cstdint>
#include <string>
#include <vector>

#include "fw/exec/monotonic_clock.hpp"
#include "fw/exec/realtime_driver.hpp"
#include "fw/exec/realtime_setup.hpp"
#include "sim/runner/firmware_loop.hpp"
#include "sim/runner/machine_info.hpp"

namespace cocarry::sim {

struct Overrun {
  std::uint64_t tick = 0;
  exec::TaskId task = exec::TaskId::kCount;
  std::int64_t ns = 0;          ///< its wall time
  std::int64_t budget_ns = 0;
  std::uint8_t fsm_state = 255;  ///< 255: no carrying FSM
  std::uint8_t wbc_state = 0;
  std::uint8_t phase = 0;
};

/// A frame that started late: woke more than kLateStart after its grid point.
struct LateStart {
  std::uint64_t tick = 0;
  std::int64_t latency_ns = 0;
  std::uint32_t missed = 0;      ///< grid points skipped after this frame
  std::uint8_t fsm_state = 255;
  std::uint8_t wbc_state = 0;
};

class RealtimeFirmware {
 public:
  using App = FirmwareLoop::App;

  /// `app` is the SIL's initialised firmware (FirmwareLoop::app()), driven from now on by this
  /// class instead of the lockstep driver; `events` its timed mode requests; `ticks` the run's
  /// length (the logs are sized for it: nothing is allocated while running).
  RealtimeFirmware(sil::SilBoard& board, App& app, std::vector<ModeEvent> events, std::size_t ticks);

  /// mlockall + SCHED_FIFO (degraded with one message when refused) and the executive's
  /// configuration. false with a message.
  bool start(std::string& error);
  /// One period: plant step, sleep to the grid point, one minor frame. `t` is the plant's time.
  exec::FrameOutcome step(double t);
  /// Back to SCHED_OTHER (the rest of the run, output writing, is not real-time).
  void stop();

  const exec::Executive<exec::MonotonicClock>& executive() const { return exec_; }
  const exec::RealtimeDriver& driver() const { return driver_; }
  const exec::RealtimeSetup& setup() const { return setup_; }
  std::uint32_t rejected_mode_events() const { return rejected_events_; }

  /// timing.json and timing.md (docs/timing.md) for the scenario `name`.
  std::string to_json(const std::string& name) const;
  std::string to_markdown(const std::string& name) const;

 private:
  struct TimedApp {
    RealtimeFirmware* self = nullptr;
    Status run_task(exec::TaskId id, const exec::FrameContext& ctx);
    void enter_safe_stop(exec::SafeStopReason why) { self->app_.enter_safe_stop(why); }
    exec::SafeStopReason safe_stop_reason() const { return self->app_.safe_stop_reason(); }  // an abort
  };
  sil::SilBoard& board_;
  App& app_;
  std::vector<ModeEvent> events_;
  std::size_t next_event_ = 0;
  std::uint32_t rejected_events_ = 0;
  exec::MonotonicClock clock_{};
  exec::Executive<exec::MonotonicClock> exec_{};
  exec::RealtimeDriver driver_;
  exec::RealtimeSetup setup_{};
  Machine machine_{};
  TimedApp timed_{};
  std::uint64_t tick_ = 0;
  std::vector<std::int64_t> task_ns_[exec::kTaskCount];
  std::vector<std::int64_t> latency_ns_;
  std::vector<std::int64_t> plant_ns_;  ///< the plant's step per period (wall)
  std::vector<Overrun> overruns_;
  std::uint64_t overrun_count_ = 0;     ///< all of them (overruns_ keeps the first kMaxLogged)
  std::uint64_t wait_failures_ = 0;
  std::vector<LateStart> late_;
  std::uint64_t late_count_ = 0;
  std::int64_t stop_tick_ = -1;  ///< the frame that entered the safe stop (-1: none)
  static constexpr std::size_t kMaxLogged = 10000;
  static constexpr std::int64_t kLateStart = 1000000;  ///< [ns] 1 ms: a fifth of the period
};

}  // namespace cocarry::sim

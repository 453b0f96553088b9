#include "sim/runner/firmware_loop.hpp"

#include <ctime>

namespace cocarry::sim {

namespace {
AllocationProbe g_probe = nullptr;
}

void set_allocation_probe(AllocationProbe probe) { g_probe = probe; }
AllocationProbe allocation_probe() { return g_probe; }

core::Nanoseconds ThreadCpuClock::now() const {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return core::Nanoseconds(static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + static_cast<std::int64_t>(ts.tv_nsec));
}

exec::ExecSettings lockstep_exec_settings() {
  // In lockstep the executive runs on a simulated clock (only the campaign's injected time), and
  // between two frames the same thread steps the plant: there is no scheduler for the watchdog to
  // time. The gross-overrun factor and the watchdog are relaxed to their widest valid values (a
  // campaign's injected 8 ms overrun is one overrun, not a gross one); budgets, per-task overrun
  // counts and the repeated-overrun stop keep the defaults (docs/sim.md).
  exec::ExecSettings e;
  e.gross_overrun_factor = exec::ExecSettings::kMaxGrossOverrunFactor;
  e.watchdog_timeout = exec::ExecSettings::kMaxWatchdogTimeout;
  return e;
}

bool FirmwareLoop::init_app(const app::ModeCommand& initial, double ramp_time, std::string& error) {
  app_ = std::make_unique<App>();  // ~15 MB: WPG plan slots, QP workspaces (once, at start-up)
  // Defaults first (they need the model), then the scenario's choices.
  const Status s = app_->init(board_);
  if (!ok(s)) {
    error = std::string("firmware init failed: ") + to_string(s);
    return false;
  }
  initial_ = initial;
  ramp_time_ = ramp_time;
  return true;
}

bool FirmwareLoop::finish_init(const app::AppSettings<double>& tuned, std::vector<ModeEvent> events,
                               std::string& error) {
  app::AppSettings<double> settings = tuned;
  settings.initial_mode = initial_;
  settings.ramp_time = ramp_time_;
  Status s = app_->init(board_, &settings);
  if (!ok(s)) {
    error = std::string("firmware init refused the scenario's settings: ") + to_string(s);
    return false;
  }
  s = exec_.configure(exec::kControllerFrameTable, exec::kControllerFrameTableSize, lockstep_exec_settings(), clock_);
  if (!ok(s)) {
    error = std::string("executive configuration failed: ") + to_string(s);
    return false;
  }
  for (int i = 0; i < exec::kControllerFrameTableSize; ++i) {
    const exec::TaskSpec& t = exec::kControllerFrameTable[i];
    measured_.task[exec::index_of(t.id)] = core::PerfCounter(t.name, t.budget);
  }
  measured_.frame = core::PerfCounter("frame", exec::kMinorPeriod);
  events_ = std::move(events);
  timed_.app = app_.get();
  timed_.clock = &clock_;
  return true;
}

exec::FrameOutcome FirmwareLoop::step(double t) {
  // Mode requests due by the time this frame starts (validated by the application).
  while (next_event_ < events_.size() && events_[next_event_].t <= t + 1e-9) {
    if (!ok(app_->request_mode(events_[next_event_].mode))) ++rejected_events_;
    ++next_event_;
  }
  for (auto& v : timed_.last_ns) v = 0;
  const exec::FrameOutcome out = driver_.step(timed_);
  std::int64_t frame_ns = 0;
  for (int k = 0; k < exec::kTaskCount; ++k) {
    if (timed_.last_ns[k] <= 0) continue;  // did not run this frame
    measured_.task[k].record(core::Nanoseconds(timed_.last_ns[k]));
    frame_ns += timed_.last_ns[k];
  }
  if (frame_ns > 0) measured_.frame.record(core::Nanoseconds(frame_ns));
  return out;
}

}  // namespace cocarry::sim

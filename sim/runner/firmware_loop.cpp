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

std::unique_ptr<FirmwareLoop> FirmwareLoop::create(sil::SilBoard& board, const app::ModeCommand& initial,
                                                   double ramp_time, std::vector<ModeEvent> events,
                                                   std::string& error) {
  std::unique_ptr<FirmwareLoop> f(new FirmwareLoop(board));
  f->app_ = std::make_unique<App>();  // ~15 MB: WPG plan slots, QP workspaces (once, at start-up)
  App& a = *f->app_;
  // Defaults first (they need the model), then the scenario's choices.
  Status s = a.init(board);
  if (!ok(s)) {
    error = std::string("firmware init failed: ") + to_string(s);
    return nullptr;
  }
  app::AppSettings<double> settings = a.settings();
  settings.initial_mode = initial;
  settings.ramp_time = ramp_time;
  s = a.init(board, &settings);
  if (!ok(s)) {
    error = std::string("firmware init refused the scenario's settings: ") + to_string(s);
    return nullptr;
  }
  s = f->exec_.configure(exec::kControllerFrameTable, exec::kControllerFrameTableSize, exec::ExecSettings{}, f->clock_);
  if (!ok(s)) {
    error = std::string("executive configuration failed: ") + to_string(s);
    return nullptr;
  }
  f->events_ = std::move(events);
  f->timed_.app = f->app_.get();
  return f;
}

exec::FrameOutcome FirmwareLoop::step(double t) {
  // Mode requests due by the time this frame starts (validated by the application).
  while (next_event_ < events_.size() && events_[next_event_].t <= t + 1e-9) {
    if (!ok(app_->request_mode(events_[next_event_].mode))) ++rejected_events_;
    ++next_event_;
  }
  for (auto& v : timed_.last_ns) v = 0;
  return driver_.step(timed_);
}

}  // namespace cocarry::sim

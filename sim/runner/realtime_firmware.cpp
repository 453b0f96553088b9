#include "sim/runner/realtime_firmware.hpp"

#include <cstdio>
#include <sstream>

#include "fw/fsm/states.hpp"
#include "fw/wbc/config.hpp"
#include "sim/runner/timing_stats.hpp"
#include "toolchain/common/host_io.hpp"

namespace cocarry::sim {

namespace {

std::int64_t budget_ns(exec::TaskId id) {
  for (int i = 0; i < exec::kControllerFrameTableSize; ++i)
    if (exec::kControllerFrameTable[i].id == id) return exec::kControllerFrameTable[i].budget.count();
  return 0;
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string fsm_name(std::uint8_t s) { return s == 255 ? "no FSM" : fsm::to_string(static_cast<fsm::State>(s)); }
std::string phase_name(std::uint8_t p) { return app::to_string(static_cast<app::Phase>(p)); }

void json_summary(std::ostringstream& o, const Summary& s) {
  o << "{\"n\": " << s.n << ", \"min_us\": " << fmt("%.3f", s.min_us) << ", \"median_us\": " << fmt("%.3f", s.median_us)
    << ", \"p99_us\": " << fmt("%.3f", s.p99_us) << ", \"p999_us\": " << fmt("%.3f", s.p999_us)
    << ", \"max_us\": " << fmt("%.3f", s.max_us) << "}";
}

void md_row(std::ostringstream& o, const std::string& name, const Summary& s, double budget_us, std::uint64_t overruns) {
  o << "| " << name << " | " << s.n << " | " << fmt("%.1f", s.min_us) << " | " << fmt("%.1f", s.median_us) << " | "
    << fmt("%.1f", s.p99_us) << " | " << fmt("%.1f", s.p999_us) << " | " << fmt("%.1f", s.max_us) << " | ";
  if (budget_us > 0)
    o << fmt("%.0f", budget_us) << " | " << overruns << " | " << (s.p999_us > 0 ? fmt("%.1f", budget_us / s.p999_us) : "-");
  else
    o << "- | - | -";
  o << " |\n";
}

}  // namespace

RealtimeFirmware::RealtimeFirmware(sil::SilBoard& board, App& app, std::vector<ModeEvent> events, std::size_t ticks)
    : board_(board), app_(app), events_(std::move(events)), driver_(exec_, clock_) {
  timed_.self = this;
  for (auto& v : task_ns_) v.reserve(ticks + 1);
  latency_ns_.reserve(ticks + 1);
  plant_ns_.reserve(ticks + 1);
  overruns_.reserve(kMaxLogged);
  late_.reserve(kMaxLogged);
}

bool RealtimeFirmware::start(std::string& error) {
  machine_ = describe_machine();
  // The firmware's own executive settings: budgets, overrun policies, the 15 ms watchdog.
  const Status s = exec_.configure(exec::kControllerFrameTable, exec::kControllerFrameTableSize, exec::ExecSettings{}, clock_);
  if (!ok(s)) {
    error = std::string("executive configuration failed: ") + to_string(s);
    return false;
  }
  setup_ = exec::enter_realtime(exec::RealtimeSettings{});
  machine_.scheduling = std::string(setup_.fifo ? "SCHED_FIFO" : "SCHED_OTHER (FIFO refused)") +
                        (setup_.memory_locked ? ", mlockall" : ", memory not locked");
  driver_.start();
  return true;
}

void RealtimeFirmware::stop() { exec::leave_realtime(setup_); }

Status RealtimeFirmware::TimedApp::run_task(exec::TaskId id, const exec::FrameContext& ctx) {
  RealtimeFirmware& f = *self;
  const core::Nanoseconds t0 = f.clock_.now();
  const Status s = f.app_.run_task(id, ctx);
  const std::int64_t ns = (f.clock_.now() - t0).count();
  std::vector<std::int64_t>& log = f.task_ns_[exec::index_of(id)];
  if (log.size() < log.capacity()) log.push_back(ns);
  const std::int64_t budget = budget_ns(id);
  if (ns > budget) {
    ++f.overrun_count_;
    if (f.overruns_.size() < kMaxLogged) {
      Overrun o;
      o.tick = ctx.tick;
      o.task = id;
      o.ns = ns;
      o.budget_ns = budget;
      o.fsm_state = f.app_.carry().enabled() ? static_cast<std::uint8_t>(f.app_.carry().output().state) : 255;
      o.wbc_state = static_cast<std::uint8_t>(f.app_.tick_output().state);
      o.phase = static_cast<std::uint8_t>(f.app_.phase());
      f.overruns_.push_back(o);
    }
  }
  return s;
}

exec::FrameOutcome RealtimeFirmware::step(double t) {
  // Mode requests due by this frame (the rule of FirmwareLoop::step).
  while (next_event_ < events_.size() && events_[next_event_].t <= t + 1e-9) {
    if (!ok(app_.request_mode(events_[next_event_].mode))) ++rejected_events_;
    ++next_event_;
  }
  const core::Nanoseconds p0 = clock_.now();
  const Status w = board_.wait_next_frame();  // the plant computes its 5 ms here
  if (plant_ns_.size() < plant_ns_.capacity()) plant_ns_.push_back((clock_.now() - p0).count());
  if (!ok(w)) {
    ++wait_failures_;
    exec::FrameOutcome failed;
    failed.status = w;
    failed.tick = exec_.ticks();
    failed.safe_stop_reason = exec_.safe_stop_reason();
    return failed;
  }
  const exec::RealtimeFrame f = driver_.next_frame(timed_);
  if (latency_ns_.size() < latency_ns_.capacity()) latency_ns_.push_back(f.latency.count());
  if (f.latency.count() > kLateStart) {
    ++late_count_;
    if (late_.size() < kMaxLogged) {
      LateStart l;
      l.tick = f.outcome.tick;
      l.latency_ns = f.latency.count();
      l.missed = f.missed;
      l.fsm_state = app_.carry().enabled() ? static_cast<std::uint8_t>(app_.carry().output().state) : 255;
      l.wbc_state = static_cast<std::uint8_t>(app_.tick_output().state);
      late_.push_back(l);
    }
  }
  if (f.outcome.entered_safe_stop && stop_tick_ < 0) stop_tick_ = static_cast<std::int64_t>(f.outcome.tick);
  ++tick_;
  return f.outcome;
}

std::string RealtimeFirmware::to_json(const std::string& name) const {
  std::ostringstream o;
  o << "{\n  \"scenario\": " << hostio::json_string(name) << ",\n  \"machine\": " << sim::to_json(machine_)
    << ",\n  \"frames\": " << driver_.frames() << ", \"missed_grid_points\": " << driver_.missed_frames()
    << ", \"wait_failures\": " << wait_failures_ << ", \"overruns\": " << overrun_count_
    << ", \"safe_stop_reason\": " << hostio::json_string(exec::to_string(exec_.safe_stop_reason()))
    << ", \"safe_stop_tick\": " << stop_tick_ << ", \"late_starts\": " << late_count_ << ",\n  \"tick_start_jitter\": ";
  json_summary(o, summarize(latency_ns_));
  o << ",\n  \"plant_step\": ";
  json_summary(o, summarize(plant_ns_));
  o << ",\n  \"tasks\": [";
  for (int i = 0; i < exec::kTaskCount; ++i) {
    const auto id = static_cast<exec::TaskId>(i);
    o << (i ? "," : "") << "\n    {\"name\": \"" << exec::to_string(id) << "\", \"budget_us\": "
      << fmt("%.1f", 1e-3 * static_cast<double>(budget_ns(id))) << ", \"overruns\": " << exec_.perf(id).overruns()
      << ", \"time\": ";
    json_summary(o, summarize(task_ns_[i]));
    o << "}";
  }
  o << "\n  ],\n  \"overrun_log\": [";
  for (std::size_t i = 0; i < overruns_.size(); ++i) {
    const Overrun& r = overruns_[i];
    o << (i ? "," : "") << "\n    {\"tick\": " << r.tick << ", \"task\": \"" << exec::to_string(r.task) << "\", \"us\": "
      << fmt("%.1f", 1e-3 * static_cast<double>(r.ns)) << ", \"budget_us\": " << fmt("%.0f", 1e-3 * static_cast<double>(r.budget_ns))
      << ", \"phase\": \"" << phase_name(r.phase) << "\", \"wbc_state\": \""
      << wbc::to_string(static_cast<wbc::WbcState>(r.wbc_state)) << "\", \"fsm_state\": \"" << fsm_name(r.fsm_state) << "\"}";
  }
  o << "\n  ],\n  \"late_start_log\": [";
  for (std::size_t i = 0; i < late_.size(); ++i) {
    const LateStart& l = late_[i];
    o << (i ? "," : "") << "\n    {\"tick\": " << l.tick << ", \"latency_us\": " << fmt("%.1f", 1e-3 * static_cast<double>(l.latency_ns))
      << ", \"missed\": " << l.missed << ", \"wbc_state\": \"" << wbc::to_string(static_cast<wbc::WbcState>(l.wbc_state))
      << "\", \"fsm_state\": \"" << fsm_name(l.fsm_state) << "\"}";
  }
  o << "\n  ]\n}\n";
  return o.str();
}

std::string RealtimeFirmware::to_markdown(const std::string& name) const {
  std::ostringstream o;
  o << "# SIL timing test: " << name << "\n\nMachine: " << to_text(machine_) << ".\n\n";
  o << "The firmware ran free on the executive's real-time driver (5 ms grid on CLOCK_MONOTONIC) against the Bullet "
       "plant, which computed each 5 ms in the idle part of the period. "
    << driver_.frames() << " frames, " << driver_.missed_frames() << " missed grid points, " << wait_failures_
    << " failed plant waits, " << overrun_count_ << " task overruns; safe stop: "
    << exec::to_string(exec_.safe_stop_reason());
  if (stop_tick_ >= 0) o << " (entered in the frame of tick " << stop_tick_ << ")";
  o << "; " << late_count_ << " tick starts later than 1 ms.\n\n";
  o << "| what [us] | n | min | median | p99 | p99.9 | max | budget | overruns | budget / p99.9 |\n"
       "|---|---|---|---|---|---|---|---|---|---|\n";
  md_row(o, "tick start jitter (wake-up - grid point)", summarize(latency_ns_), 0, 0);
  md_row(o, "plant step (5 ms of Bullet)", summarize(plant_ns_), 0, 0);
  for (int i = 0; i < exec::kTaskCount; ++i) {
    const auto id = static_cast<exec::TaskId>(i);
    md_row(o, exec::to_string(id), summarize(task_ns_[i]), 1e-3 * static_cast<double>(budget_ns(id)),
           exec_.perf(id).overruns());
  }
  const core::PerfCounter& fp = exec_.frame_perf();
  o << "\nFrame (all tasks and the executive): max " << fmt("%.1f", 1e-3 * static_cast<double>(fp.max().count()))
    << " us, mean " << fmt("%.1f", 1e-3 * static_cast<double>(fp.mean().count())) << " us of 5000 us.\n";
  o << "\n## Overruns (tick, task, state)\n\n";
  if (overruns_.empty()) o << "None.\n";
  else o << "| tick | task | time [us] | budget [us] | phase | WBC state | FSM state |\n|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < overruns_.size() && i < 200; ++i) {
    const Overrun& r = overruns_[i];
    o << "| " << r.tick << " | " << exec::to_string(r.task) << " | " << fmt("%.1f", 1e-3 * static_cast<double>(r.ns)) << " | "
      << fmt("%.0f", 1e-3 * static_cast<double>(r.budget_ns)) << " | " << phase_name(r.phase) << " | "
      << wbc::to_string(static_cast<wbc::WbcState>(r.wbc_state)) << " | " << fsm_name(r.fsm_state) << " |\n";
  }
  if (overruns_.size() > 200) o << "\n(" << overruns_.size() - 200 << " more in timing.json)\n";
  o << "\n## Late tick starts (woke > 1 ms after the grid point)\n\n";
  if (late_.empty()) o << "None.\n";
  else o << "| tick | wake-up latency [us] | grid points missed after it | WBC state | FSM state |\n|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < late_.size() && i < 100; ++i) {
    const LateStart& l = late_[i];
    o << "| " << l.tick << " | " << fmt("%.1f", 1e-3 * static_cast<double>(l.latency_ns)) << " | " << l.missed << " | "
      << wbc::to_string(static_cast<wbc::WbcState>(l.wbc_state)) << " | " << fsm_name(l.fsm_state) << " |\n";
  }
  if (late_.size() > 100) o << "\n(" << late_.size() - 100 << " more in timing.json)\n";
  return o.str();
}

}  // namespace cocarry::sim

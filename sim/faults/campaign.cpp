#include "sim/faults/campaign.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <sstream>

#include "fw/fsm/transitions.hpp"
#include "sim/faults/injector.hpp"
#include "sim/runner/runner.hpp"
#include "toolchain/common/host_io.hpp"

namespace cocarry::faults {
namespace {

std::string stem(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  std::string s = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::size_t dot = s.rfind('.');
  return dot == std::string::npos ? s : s.substr(0, dot);
}

std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

/// The destination of `from`'s row for `g` in the firmware's own transition table, or kCount.
fsm::State destination(fsm::State from, fsm::Guard g) {
  for (const fsm::Transition& t : fsm::kTransitions)
    if (t.from == from && t.guard == g) return t.to;
  return fsm::State::kCount;
}

std::uint64_t row_seed(std::uint64_t seed, const std::string& key) {
  std::uint64_t h = 1469598103934665603ull ^ seed;  // FNV-1a: a fixed, portable seed per row
  for (char c : key) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return h;
}

}  // namespace

double phase_offset(Phase p) {
  switch (p) {
    case Phase::kWalk: return 1.0;   // walking to the object, stepping
    case Phase::kGrasp: return 0.1;  // the guarded squeeze (short)
    case Phase::kLift: return 0.2;   // the object is going up
    case Phase::kCarry: return 3.0;  // walking with the partner
    case Phase::kPlace: return 0.2;  // the object is going down
    case Phase::kCount: break;
  }
  return 0.0;
}

bool RowResult::pass() const {
  if (!applicable) return true;
  if (!reached) return false;
  for (const Check& c : checks)
    if (!c.pass) return false;
  return true;
}

RowResult run_row(const std::string& scenario_path, const FaultSpec& f, Phase p, const CampaignOptions& o) {
  RowResult row;
  row.scenario = stem(scenario_path);
  row.fault = f.name;
  row.phase = to_string(p);
  if ((f.phases & bit(p)) == 0) {
    row.applicable = false;
    row.not_applicable = "not a phase of this fault";
    return row;
  }
  std::string error;
  sim::Scenario sc;
  if (!sim::load_scenario(scenario_path, sc, error) || !sc.carry) {
    row.checks.push_back({"scenario", false, error.empty() ? "not a carrying-FSM scenario" : error});
    return row;
  }
  std::unique_ptr<sim::Runner> runner = sim::Runner::create(sc, error);
  if (!runner || runner->firmware() == nullptr) {
    row.checks.push_back({"scenario", false, error.empty() ? "not a firmware scenario" : error});
    return row;
  }
  sim::Runner& rn = *runner;
  Injector inj(f, rn, row_seed(o.seed, row.scenario + "/" + row.fault + "/" + row.phase));
  if (!inj.applicable(row.not_applicable)) {
    row.applicable = false;
    return row;
  }
  rn.set_plant_hooks(&inj);
  const auto& app = rn.firmware()->app();
  const auto& ex = rn.firmware()->executive();
  const fsm::State trig = trigger_state(p);
  const exec::TaskId task = static_cast<exec::TaskId>(f.param);

  double t_seen = -1, t_stop = std::numeric_limits<double>::infinity();
  std::uint64_t tick0 = 0;
  hal::BusHealth bus0{};
  std::uint32_t fsm_total0 = 0, telemetry_faults0 = 0;
  unsigned long overruns0 = 0, skipped0 = 0;
  double hext0[3] = {0, 0, 0}, hext_change = 0;
  bool input_fault_seen = false, safe_stop_after = false;
  long plan_failures = 0;  ///< ticks after the injection whose latest plan's status was not ok
  int last_state = -1;
  double above_s = 0, above_max_s = 0;
  const double window = std::min(f.duration_s, o.open_window_s);
  // A let-go over a stand: the stand may take the partner's share, and then nothing changes at the
  // robot's wrists (docs/faults.md). The plant's truth: the partner's vertical force just before,
  // the stands' force on the object before and over the last second of the row.
  const bool let_go_row = f.kind == Kind::kPartnerLetGo;
  double support0 = 0, support_sum = 0;
  long support_n = 0;

  sim::RunOptions ro;
  ro.stop_when = [&](double t) {
    const app::TelemetryRecord& rec = app.last_record();
    if (rn.partner_gripping() && rn.human() != nullptr) {
      const double fn = rn.human()->last_wrench().f.norm();
      row.force_max_N = std::max(row.force_max_N, fn);
      above_s = fn > o.force.quasi_static_N ? above_s + hal::kFramePeriod.seconds() : 0.0;
      above_max_s = std::max(above_max_s, above_s);
    }
    if (t_seen < 0 && rn.fsm_state() == static_cast<int>(trig)) t_seen = t;
    if (row.t_inject < 0 && t_seen >= 0 && t >= t_seen + phase_offset(p) - 1e-9) {
      inj.start();
      row.t_inject = t;
      t_stop = t + window + o.settle_s;
      tick0 = rec.tick;
      bus0 = rec.bus;
      fsm_total0 = app.carry().output().faults.total();
      telemetry_faults0 = rec.fsm_faults;
      overruns0 = ex.perf(task).overruns();
      skipped0 = ex.skipped(task);
      for (int i = 0; i < 3; ++i) hext0[i] = rec.h_ext[i];
      if (let_go_row && rn.human() != nullptr) row.partner_share_N = rn.human()->last_wrench().f.z();
      if (let_go_row) support0 = rn.object_support_force();
    }
    inj.tick();
    if (let_go_row && row.t_inject >= 0 && t >= t_stop - 1.0) {
      support_sum += rn.object_support_force();
      ++support_n;
    }
    if (row.t_inject >= 0) {
      if (rn.fsm_state() != last_state && rn.fsm_state() >= 0) {
        if (last_state >= 0) {
          row.states_after += row.states_after.empty() ? "" : ", ";
          row.states_after += std::string(fsm::to_string(static_cast<fsm::State>(rn.fsm_state()))) + fmt(" %.2f", t);
        }
        last_state = rn.fsm_state();
      }
      input_fault_seen = input_fault_seen || rec.input_faults > 0;
      if (rec.plan_status != static_cast<std::uint8_t>(wpg::WpgStatus::kOk)) ++plan_failures;
      hext_change = std::max(hext_change, std::hypot(rec.h_ext[0] - hext0[0], rec.h_ext[1] - hext0[1], rec.h_ext[2] - hext0[2]));
      safe_stop_after = safe_stop_after || ex.safe_stopped();
      const fsm::FaultLog& fl = app.carry().output().faults;
      if (row.fault_taken.empty() && fl.total() > fsm_total0) {
        row.fault_taken = fsm::to_string(fl.last);
        row.fault_from = fsm::to_string(fl.last_from);
        row.fault_to = fsm::to_string(app.carry().output().state);
        row.fault_tick = fl.last_tick;
        // the expected destination, from the firmware's table (kept for the transition check)
        const fsm::State want = f.fsm_fault == fsm::Fault::kNone
                                    ? fsm::State::kCount
                                    : destination(fl.last_from, static_cast<fsm::Guard>(f.fsm_fault));
        if (fl.last == f.fsm_fault && app.carry().output().state != want)
          row.fault_to += std::string(" (table: ") + (want == fsm::State::kCount ? "no row" : fsm::to_string(want)) + ")";
        if (rec.fsm_faults <= telemetry_faults0) row.fault_to += " (not in telemetry)";
      }
    }
    return t >= t_stop;
  };
  const auto wall0 = std::chrono::steady_clock::now();
  sim::RunLog log;
  const sim::RunSummary sum = rn.run(ro, o.log_dir.empty() ? nullptr : &log);
  row.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (!o.log_dir.empty()) {
    const std::string path = o.log_dir + "/" + row.scenario + "_" + row.fault + "_" + row.phase + ".csv";
    if (log.write_csv(path)) {
      row.log_path = path;
    } else {
      row.checks.push_back({"log", false, "cannot write " + path});
    }
  }
  row.t_end = sum.duration;
  row.reached = row.t_inject >= 0;
  if (!row.reached) {
    row.checks.push_back({"reached", false,
                          std::string("the FSM never entered ") + fsm::to_string(trig) + " (final state " +
                              sum.carry.final_state + ")"});
    return row;
  }
  const app::TelemetryRecord& rec = app.last_record();

  // The physical outcome (plant truth).
  row.checks.push_back({"no_fall", !sum.fell && !sum.diverged,
                        sum.diverged ? fmt("diverged at %.3f s", sum.diverged_time) : sum.fell ? "fell" : "standing"});
  row.checks.push_back({"commands_in_limits", inj.bad_commands() == 0 && inj.commands_checked() > 0,
                        inj.bad_commands() == 0 ? fmt("%.0f joint commands checked", double(inj.commands_checked()))
                                                : fmt("%.0f out of limits, first: ", double(inj.bad_commands())) +
                                                      inj.first_bad_command()});
  const bool force_ok = row.force_max_N <= o.force.transient_N && above_max_s <= o.force.transient_max_s;
  row.checks.push_back({"partner_force", force_ok,
                        fmt("max %.1f N, %.2f s above %.0f N", row.force_max_N, above_max_s, o.force.quasi_static_N)});
  row.checks.push_back({"object_kept", !sum.carry.dropped || f.may_drop,
                        sum.carry.dropped ? (f.may_drop ? "dropped (the partner let go)" : "dropped") : "held or placed"});

  // Detection (the firmware's own counters / telemetry).
  bool detected = false;
  std::string how;
  switch (f.detect) {
    case Detect::kFsmFault:
      detected = row.fault_taken == fsm::to_string(f.fsm_fault);
      how = row.fault_taken.empty() ? "no FSM fault" : "FSM fault " + row.fault_taken;
      break;
    case Detect::kInputFault:
      detected = input_fault_seen;
      how = input_fault_seen ? "input_faults > 0" : "no rejected sample";
      break;
    case Detect::kCrcErrors:
      detected = rec.bus.crc_errors > bus0.crc_errors;
      how = fmt("crc_errors +%.0f", double(rec.bus.crc_errors - bus0.crc_errors));
      break;
    case Detect::kFramesLost:
      detected = rec.bus.frames_lost > bus0.frames_lost;
      how = fmt("frames_lost +%.0f, stale_events +%.0f", double(rec.bus.frames_lost - bus0.frames_lost),
                double(rec.bus.stale_events - bus0.stale_events));
      break;
    case Detect::kStale:
      detected = rec.bus.stale_events > bus0.stale_events;
      how = fmt("stale_events +%.0f", double(rec.bus.stale_events - bus0.stale_events));
      break;
    case Detect::kOverrun:
      detected = ex.perf(task).overruns() > overruns0;
      how = std::string(exec::to_string(task)) + fmt(" overruns +%.0f", double(ex.perf(task).overruns() - overruns0));
      break;
    case Detect::kSkipped:
      detected = ex.skipped(task) > skipped0;
      how = std::string(exec::to_string(task)) + fmt(" skipped +%.0f", double(ex.skipped(task) - skipped0));
      break;
    case Detect::kCommandRejected: {
      // A flood may pass its rate limit's share (one command per 20 ms), nothing more; a bad
      // command may pass none.
      const long allowed = f.param == 2 ? static_cast<long>(std::ceil(window / 0.02)) + 1 : 0;
      detected = inj.commands_refused() > 0 && inj.commands_accepted() <= allowed;
      how = fmt("%.0f offered, %.0f refused, %.0f accepted", double(inj.commands_offered()),
                double(inj.commands_refused()), double(inj.commands_accepted()));
      break;
    }
    case Detect::kPlanFailed:
      detected = plan_failures > 0;
      how = fmt("%.0f ticks on a failed plan's status", double(plan_failures));
      break;
    case Detect::kWrench:
      detected = hext_change >= kWrenchSeen;
      how = fmt("h_ext moved %.1f N", hext_change);
      break;
    case Detect::kFiltered:
      detected = true;
      how = "below every detector by design";
      break;
    case Detect::kUnobservable:
      detected = true;
      how = "no firmware signal (outcome checks only)";
      break;
  }
  // The stand took at least half the partner's share: the robot's load did not change, nothing to detect.
  if (let_go_row) row.support_gain_N = (support_n > 0 ? support_sum / double(support_n) : 0.0) - support0;
  const bool absorbed = let_go_row && row.partner_share_N > 0 && row.support_gain_N >= 0.5 * row.partner_share_N;
  if (absorbed) {
    const bool quiet = row.fault_taken.empty() || row.fault_taken == fsm::to_string(f.fsm_fault);
    row.checks.push_back({"detected", true,
                          fmt("absorbed: a stand took %.1f N of the partner's %.1f N, no load change at the wrists",
                              row.support_gain_N, row.partner_share_N)});
    row.checks.push_back({"transition", quiet && !safe_stop_after,
                          row.fault_taken.empty() ? "none needed (absorbed by the stand)" : "took " + row.fault_taken});
    return row;
  }
  row.checks.push_back({"detected", detected, std::string(to_string(f.detect)) + ": " + how});
  if (let_go_row)
    row.checks.back().detail +=
        fmt(" (partner %.1f N up before; stands +%.1f N after)", row.partner_share_N, row.support_gain_N);

  // The declared transition (the FSM's own table gives the destination).
  if (f.fsm_fault == fsm::Fault::kNone) {
    const bool ok = row.fault_taken.empty() && !safe_stop_after;
    std::string d = row.fault_taken.empty() ? "no fault transition" : "took " + row.fault_taken + " from " + row.fault_from;
    if (safe_stop_after) d += std::string(", executive safe stop: ") + exec::to_string(ex.safe_stop_reason());
    row.checks.push_back({"transition", ok, d});
  } else {
    bool ok = row.fault_taken == fsm::to_string(f.fsm_fault) && row.fault_tick >= tick0 &&
              row.fault_to.find('(') == std::string::npos;
    std::string d = std::string("expected ") + fsm::to_string(f.fsm_fault) + "; ";
    d += row.fault_taken.empty() ? "none taken"
                                 : row.fault_taken + " " + row.fault_from + " -> " + row.fault_to +
                                       fmt(" at tick %.0f (%.3f s after the injection)", double(row.fault_tick),
                                           double(row.fault_tick - tick0) * hal::kFramePeriod.seconds());
    row.checks.push_back({"transition", ok, d});
  }
  return row;
}

std::string to_markdown(const std::vector<RowResult>& rows, const CampaignOptions& o) {
  std::ostringstream m;
  int pass = 0, fail = 0, na = 0;
  for (const RowResult& r : rows) (r.applicable ? (r.pass() ? pass : fail) : na)++;
  m << "# Fault campaign\n\n";
  m << pass << " rows pass, " << fail << " fail, " << na << " not applicable. Partner force limits: "
    << o.force.quasi_static_N << " N quasi-static, " << o.force.transient_N << " N transient (at most "
    << o.force.transient_max_s << " s above " << o.force.quasi_static_N << " N). Runs end " << o.settle_s
    << " s after the fault's window.\n\n";
  m << "| scenario | fault | phase | result | t inject [s] | fault taken | states after [s] | failed checks | partner max [N] | wall [s] |\n";
  m << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const RowResult& r : rows) {
    m << "| " << r.scenario << " | " << r.fault << " | " << r.phase << " | ";
    if (!r.applicable) {
      m << "n/a | | | | " << r.not_applicable << " | | |\n";
      continue;
    }
    m << (r.pass() ? "pass" : "**FAIL**") << " | " << (r.reached ? fmt("%.2f", r.t_inject) : "-") << " | "
      << (r.fault_taken.empty() ? "-" : r.fault_taken + " " + r.fault_from + " -> " + r.fault_to) << " | "
      << r.states_after << " | ";
    bool first = true;
    for (const Check& c : r.checks)
      if (!c.pass) {
        m << (first ? "" : "; ") << c.name << ": " << c.detail;
        first = false;
      }
    m << " | " << fmt("%.1f", r.force_max_N) << " | " << fmt("%.1f", r.wall_s) << " |\n";
  }
  return m.str();
}

std::string to_json(const std::vector<RowResult>& rows, const CampaignOptions& o) {
  namespace hio = hostio;
  std::ostringstream j;
  j << "{\n  \"force_limits_N\": {\"quasi_static\": " << o.force.quasi_static_N << ", \"transient\": " << o.force.transient_N
    << ", \"transient_max_s\": " << o.force.transient_max_s << "},\n  \"settle_s\": " << o.settle_s << ",\n  \"rows\": [";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const RowResult& r = rows[i];
    j << (i ? ",\n" : "\n") << "    {\"scenario\": " << hio::json_string(r.scenario) << ", \"fault\": " << hio::json_string(r.fault)
      << ", \"phase\": " << hio::json_string(r.phase) << ", \"applicable\": " << (r.applicable ? "true" : "false");
    if (!r.applicable) {
      j << ", \"not_applicable\": " << hio::json_string(r.not_applicable) << "}";
      continue;
    }
    j << ", \"pass\": " << (r.pass() ? "true" : "false") << ", \"reached\": " << (r.reached ? "true" : "false")
      << ", \"t_inject_s\": " << hio::json_number(r.t_inject, "%.3f") << ", \"t_end_s\": " << hio::json_number(r.t_end, "%.3f")
      << ", \"partner_force_max_N\": " << hio::json_number(r.force_max_N, "%.2f")
      << ", \"fault_taken\": " << hio::json_string(r.fault_taken) << ", \"fault_from\": " << hio::json_string(r.fault_from)
      << ", \"fault_to\": " << hio::json_string(r.fault_to) << ", \"fault_tick\": " << r.fault_tick
      << ", \"states_after\": " << hio::json_string(r.states_after)
      << ", \"partner_share_N\": " << hio::json_number(r.partner_share_N, "%.2f")
      << ", \"support_gain_N\": " << hio::json_number(r.support_gain_N, "%.2f")
      << ", \"wall_s\": " << hio::json_number(r.wall_s, "%.2f") << ", \"checks\": {";
    for (std::size_t k = 0; k < r.checks.size(); ++k)
      j << (k ? ", " : "") << hio::json_string(r.checks[k].name) << ": {\"pass\": " << (r.checks[k].pass ? "true" : "false")
        << ", \"detail\": " << hio::json_string(r.checks[k].detail) << "}";
    j << "}}";
  }
  j << "\n  ]\n}\n";
  return j.str();
}

}  // namespace cocarry::faults

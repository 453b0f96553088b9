#include "toolchain/wcet/report.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>

#include "fw/exec/table_check.hpp"
#include "toolchain/common/host_io.hpp"
#include "fw/fsm/states.hpp"
#include "fw/wbc/config.hpp"
#include "sim/runner/timing_stats.hpp"

namespace cocarry::wcet {
using sim::Summary;
using sim::summarize;

namespace {

using Filter = std::function<bool(const TickRecord&)>;

enum Pass { kWarm = 0, kCold = 1, kWarmCpu = 2, kObserved = 3 };
const char* const kPassNames[] = {"warm", "cold", "warm_cpu", "observed"};

std::int64_t value(const TickRecord& t, int probe, int pass) {
  return pass == kCold ? t.cold[probe] : pass == kWarmCpu ? t.warm_cpu[probe] : pass == kObserved ? t.observed[probe] : t.warm[probe];
}

std::vector<std::int64_t> collect(const Measurement& m, int probe, int pass, const Filter& f = nullptr) {
  std::vector<std::int64_t> v;
  for (const TickRecord& t : m.ticks) {
    const std::int64_t ns = value(t, probe, pass);
    if (ns >= 0 && (!f || f(t))) v.push_back(ns);
  }
  return v;
}

/// The tick where a piece took longest (warm or cold).
const TickRecord* worst_tick(const Measurement& m, int probe, int pass) {
  const TickRecord* w = nullptr;
  for (const TickRecord& t : m.ticks) {
    const std::int64_t ns = value(t, probe, pass);
    if (ns >= 0 && (!w || ns > value(*w, probe, pass))) w = &t;
  }
  return w;
}

/// The declared budget of a piece [us] (fw/exec's frame table); the WPG sample runs inside the
/// whole-body task's budget; the executive has what the tasks of the fullest frame leave of 5 ms.
double budget_us(int p) {
  const Probe probe = static_cast<Probe>(p);
  for (int i = 0; i < exec::kControllerFrameTableSize; ++i) {
    const exec::TaskSpec& s = exec::kControllerFrameTable[i];
    if (probe_of(s.id) == probe) return 1e-3 * static_cast<double>(s.budget.count());
  }
  if (probe == Probe::kWpgSample) return budget_us(static_cast<int>(Probe::kWholeBody));
  if (probe == Probe::kExecutive) {
    const core::Nanoseconds major = exec::frame_budget(exec::kControllerFrameTable, exec::kControllerFrameTableSize, 0);
    return 1e-3 * static_cast<double>((exec::kMinorPeriod - major).count());
  }
  return 0;
}

std::string state_name(const TickRecord& t, bool fsm) {
  if (fsm) return t.fsm_state == 255 ? "no FSM" : fsm::to_string(static_cast<fsm::State>(t.fsm_state));
  return wbc::to_string(static_cast<wbc::WbcState>(t.wbc_state));
}

std::string phase_name(std::uint8_t p) {
  static const char* const kNames[] = {"startup", "ramp", "active", "safe_stop"};
  return p < 4 ? kNames[p] : "?";
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

void json_summary(std::ostringstream& o, const Summary& s) {
  o << "{\"n\": " << s.n << ", \"min_us\": " << fmt("%.3f", s.min_us) << ", \"median_us\": " << fmt("%.3f", s.median_us)
    << ", \"p99_us\": " << fmt("%.3f", s.p99_us) << ", \"p999_us\": " << fmt("%.3f", s.p999_us)
    << ", \"max_us\": " << fmt("%.3f", s.max_us) << ", \"mean_us\": " << fmt("%.3f", s.mean_us) << ", \"log2_ns\": [";
  for (std::size_t b = 0; b < s.log2_counts.size(); ++b) o << (b ? ", " : "") << s.log2_counts[b];
  o << "]}";
}

struct InputClass {
  const char* name;
  const char* what;
  int probe;
  Filter filter;
};

std::vector<InputClass> input_classes(const Measurement& m) {
  // The QP ticks with the most active-set iterations: the top 0.5 % of the active ticks.
  std::vector<std::uint16_t> it;
  for (const TickRecord& t : m.ticks)
    if (t.phase == 2) it.push_back(t.qp_iterations);
  std::sort(it.begin(), it.end());
  const std::uint16_t cut = it.empty() ? 0 : it[it.size() - 1 - (it.size() - 1) / 200];
  const int wb = static_cast<int>(Probe::kWholeBody), wp = static_cast<int>(Probe::kWpgPlan),
            md = static_cast<int>(Probe::kMode);
  return {
      {"most_qp_iterations", "whole-body ticks in the top 0.5 % of QP active-set iterations", wb,
       [cut](const TickRecord& t) { return t.phase == 2 && t.qp_iterations >= cut && cut > 0; }},
      {"state_switch", "whole-body ticks where the WBC subtask or FSM state changed", wb,
       [](const TickRecord& t) { return t.state_switch; }},
      {"qp_not_ok", "whole-body ticks whose QP did not solve (status not ok: infeasible or at its limit)", wb,
       [](const TickRecord& t) { return t.phase == 2 && !t.qp_ok; }},
      {"fsm_state_switch", "mode/FSM steps on a state change", md, [](const TickRecord& t) { return t.state_switch; }},
      {"cold_wpg_first_plan", "the WPG's first plan at activation (every phase slot cold)", wp,
       [](const TickRecord& t) { return t.first_plan; }},
      {"wpg_mode_switch", "WPG plans in the major tick where the walking mode changed", wp,
       [](const TickRecord& t) { return t.mode_switch; }},
  };
}

}  // namespace

std::string to_json(const Measurement& m, const Machine& mc) {
  std::ostringstream o;
  o << "{\n  \"machine\": " << sim::to_json(mc) << ",\n";
  o << "  \"warm_passes\": " << m.warm_passes << ", \"cold_every\": " << m.cold_every << ", \"evict_bytes\": " << m.evict_bytes << ",\n  \"recordings\": [";
  for (std::size_t i = 0; i < m.recordings.size(); ++i) {
    const RecordingInfo& r = m.recordings[i];
    o << (i ? "," : "") << "\n    {\"path\": " << hostio::json_string(r.path) << ", \"scenario\": " << hostio::json_string(r.scenario) << ", \"ticks\": " << r.ticks
      << ", \"exact\": " << (r.exact ? "true" : "false") << ", \"frames_compared\": " << r.frames_compared
      << ", \"frame_mismatches\": " << r.frame_mismatches << ", \"schedule_mismatches\": " << r.schedule_mismatches << "}";
  }
  o << "\n  ],\n  \"pieces\": [";
  for (int p = 0; p < kProbeCount; ++p) {
    o << (p ? "," : "") << "\n    {\"name\": \"" << probe_name(p) << "\", \"budget_us\": " << fmt("%.1f", budget_us(p));
    for (int pass = 0; pass < 4; ++pass) {
      o << ",\n     \"" << kPassNames[pass] << "\": ";
      json_summary(o, summarize(collect(m, p, pass)));
    }
    const TickRecord* w = worst_tick(m, p, kWarm);
    if (w)
      o << ",\n     \"warm_worst\": {\"recording\": " << w->recording << ", \"tick\": " << w->tick << ", \"phase\": \""
        << phase_name(w->phase) << "\", \"wbc_state\": \"" << state_name(*w, false) << "\", \"fsm_state\": \""
        << state_name(*w, true) << "\"}";
    o << "}";
  }
  o << "\n  ],\n  \"input_classes\": [";
  bool first = true;
  for (const InputClass& c : input_classes(m)) {
    o << (first ? "" : ",") << "\n    {\"name\": \"" << c.name << "\", \"piece\": \"" << probe_name(c.probe) << "\", \"warm\": ";
    json_summary(o, summarize(collect(m, c.probe, kWarm, c.filter)));
    o << ", \"cold\": ";
    json_summary(o, summarize(collect(m, c.probe, kCold, c.filter)));
    o << ", \"warm_cpu\": ";
    json_summary(o, summarize(collect(m, c.probe, kWarmCpu, c.filter)));
    o << "}";
    first = false;
  }
  o << "\n  ]\n}\n";
  return o.str();
}

std::string to_markdown(const Measurement& m, const Machine& mc) {
  std::ostringstream o;
  o << "# cocarry-wcet report\n\n";
  o << "Machine: " << sim::to_text(mc) << ".\n\n";
  o << "Wall time (CLOCK_MONOTONIC) of each piece over every replayed tick. warm: the smallest of " << m.warm_passes
    << " replays of each tick back to back (the input's own cost: a preemption or a host stall hits one replay, not all), "
       "observed: the largest of them (with the host's interference), warm_cpu: the thread's CPU time (smallest), cold: every "
    << m.cold_every << "th tick with the caches evicted before each piece (" << m.evict_bytes / (1024 * 1024)
    << " MiB written and read).\n\n";
  o << "| recording | scenario | ticks | replay exact | command frames compared | mismatches |\n|---|---|---|---|---|---|\n";
  for (const RecordingInfo& r : m.recordings)
    o << "| " << r.path << " | " << r.scenario << " | " << r.ticks << " | " << (r.exact ? "yes" : "NO") << " | "
      << r.frames_compared << " | " << r.frame_mismatches << " frames, " << r.schedule_mismatches << " schedules |\n";
  o << "\n## Per piece [us]\n\n| piece | pass | n | min | median | p99 | p99.9 | max |\n|---|---|---|---|---|---|---|---|\n";
  Summary warm[kProbeCount], cold[kProbeCount], cpu[kProbeCount], seen[kProbeCount];
  for (int p = 0; p < kProbeCount; ++p) {
    warm[p] = summarize(collect(m, p, kWarm));
    cold[p] = summarize(collect(m, p, kCold));
    cpu[p] = summarize(collect(m, p, kWarmCpu));
    seen[p] = summarize(collect(m, p, kObserved));
    for (int c = 0; c < 4; ++c) {
      const Summary& s = c == kCold ? cold[p] : c == kWarmCpu ? cpu[p] : c == kObserved ? seen[p] : warm[p];
      o << "| " << probe_name(p) << " | " << kPassNames[c] << " | " << s.n << " | " << fmt("%.1f", s.min_us)
        << " | " << fmt("%.1f", s.median_us) << " | " << fmt("%.1f", s.p99_us) << " | " << fmt("%.1f", s.p999_us)
        << " | " << fmt("%.1f", s.max_us) << " |\n";
    }
  }
  o << "\n## Budget table\n\nWorst case measured (the larger of warm and cold) against each piece's declared budget "
       "(fw/exec/frame_table.hpp; the WPG sample runs inside the whole-body budget, the executive has what the major "
       "tick's tasks leave of the 5 ms frame).\n\n";
  o << "| piece | budget [us] | worst warm [us] | worst cold [us] | margin [us] | margin [%] | at (recording, tick, state) "
       "| worst observed [us] | observed margin [%] |\n|---|---|---|---|---|---|---|---|---|\n";
  for (int p = 0; p < kProbeCount; ++p) {
    const double worst = std::max(warm[p].max_us, cold[p].max_us), b = budget_us(p);
    const TickRecord* w = worst_tick(m, p, cold[p].max_us > warm[p].max_us ? kCold : kWarm);
    o << "| " << probe_name(p) << " | " << fmt("%.0f", b) << " | " << fmt("%.1f", warm[p].max_us) << " | "
      << fmt("%.1f", cold[p].max_us) << " | " << fmt("%.1f", b - worst) << " | " << fmt("%.0f", b > 0 ? 100 * (b - worst) / b : 0)
      << " |";
    if (w)
      o << " " << m.recordings[static_cast<std::size_t>(w->recording)].scenario << ", " << w->tick << ", "
        << phase_name(w->phase) << " / " << state_name(*w, false) << " / " << state_name(*w, true);
    o << " | " << fmt("%.1f", seen[p].max_us) << " | " << fmt("%.0f", b > 0 ? 100 * (b - seen[p].max_us) / b : 0) << " |\n";
  }
  // Frames: the sum of one tick's pieces (the WPG sample is part of the whole-body task) against
  // the 5 ms minor frame; a major frame's 20 ticks against 100 ms.
  double frame_max[2] = {0, 0}, major_max[2] = {0, 0}, major[2] = {0, 0};
  std::uint64_t frame_at[2] = {0, 0};
  for (const TickRecord& t : m.ticks) {
    for (int c = 0; c < 2; ++c) {
      double s = 0;
      for (int p = 0; p < kProbeCount; ++p) {
        const std::int64_t v = c ? t.warm_cpu[p] : t.warm[p];
        if (p != static_cast<int>(Probe::kWpgSample) && v > 0) s += 1e-3 * static_cast<double>(v);
      }
      if (s > frame_max[c]) {
        frame_max[c] = s;
        frame_at[c] = t.tick;
      }
      if (t.tick % exec::kMinorPerMajor == 0) major[c] = 0;
      major[c] += s;
      major_max[c] = std::max(major_max[c], major[c]);
    }
  }
  for (int c = 0; c < 2; ++c)
    o << (c ? "" : "\n") << "Whole frame (warm, " << (c ? "CPU time" : "wall time") << ", the sum of its pieces): worst "
      << fmt("%.1f", frame_max[c]) << " us at tick " << frame_at[c] << " of 5000 us (margin "
      << fmt("%.0f", 100 * (5000 - frame_max[c]) / 5000) << " %); worst major frame " << fmt("%.2f", major_max[c] / 1000)
      << " ms of 100 ms.\n\n";
  o << "\n## Searched worst-case inputs [us]\n\n| class | piece | what | n | warm median | warm max | cold max |\n"
       "|---|---|---|---|---|---|---|\n";
  for (const InputClass& c : input_classes(m)) {
    const Summary w = summarize(collect(m, c.probe, kWarm, c.filter)), k = summarize(collect(m, c.probe, kCold, c.filter));
    o << "| " << c.name << " | " << probe_name(c.probe) << " | " << c.what << " | " << w.n << " | "
      << fmt("%.1f", w.median_us) << " | " << fmt("%.1f", w.max_us) << " | " << (k.n ? fmt("%.1f", k.max_us) : "-") << " |\n";
  }
  for (int fsm = 0; fsm < 2; ++fsm) {
    const int p = fsm ? static_cast<int>(Probe::kMode) : static_cast<int>(Probe::kWholeBody);
    o << "\n## " << probe_name(p) << " per " << (fsm ? "FSM state" : "WBC subtask state")
      << " (active ticks, warm) [us]\n\n| state | n | median | p99 | max |\n|---|---|---|---|---|\n";
    std::vector<std::string> names;
    for (const TickRecord& t : m.ticks)
      if (t.phase == 2 && std::find(names.begin(), names.end(), state_name(t, fsm)) == names.end())
        names.push_back(state_name(t, fsm));
    for (const std::string& n : names) {
      const Summary s = summarize(collect(m, p, kWarm, [&](const TickRecord& t) { return t.phase == 2 && state_name(t, fsm) == n; }));
      o << "| " << n << " | " << s.n << " | " << fmt("%.1f", s.median_us) << " | " << fmt("%.1f", s.p99_us) << " | "
        << fmt("%.1f", s.max_us) << " |\n";
    }
  }
  o << "\n## Histograms (log2 buckets of ns)\n\n";
  for (int p = 0; p < kProbeCount; ++p) o << "![" << probe_name(p) << "](plots/" << probe_name(p) << ".png)\n";
  return o.str();
}

}  // namespace cocarry::wcet

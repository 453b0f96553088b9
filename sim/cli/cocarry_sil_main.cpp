// cocarry-sil: runs a SIL scenario against the Bullet plant, or lists the shipped scenarios.
//   cocarry-sil list [--dir DIR]
//   cocarry-sil run SCENARIO.yaml --out DIR [--realtime] [--quiet] [--duration S] [--record FILE] [--timing]
// writes DIR/log.csv (one row per logged 5 ms tick), DIR/summary.json and the animation's
// DIR/frames.csv (10 fps) + DIR/skeleton.json.
// Exit status (docs/sim.md "Exit status"): 0 ok, 1 the robot fell, 2 bad usage / scenario / robot,
// 3 cannot write the output, 4 stopped by the tip-over guard, 5 firmware safe stop,
// 6 the simulation diverged (non-finite plant state: no figure of the run can be trusted).
#include <fstream>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "sim/runner/runner.hpp"
#include "sim/runner/scenario_list.hpp"
#include "toolchain/alloc_guard/alloc_guard.hpp"
#include "toolchain/common/host_io.hpp"

namespace {

constexpr int kExitOk = 0, kExitFell = 1, kExitUsage = 2, kExitOutput = 3, kExitGuardStop = 4, kExitSafeStop = 5,
              kExitDiverged = 6, kExitDegraded = 7;

void print_usage(std::ostream& o) {
  o << "usage: cocarry-sil list [--dir DIR]\n"
       "       cocarry-sil run SCENARIO.yaml --out DIR [--realtime] [--quiet] [--duration S] [--record FILE] [--timing]\n"
       "  list           the scenarios of DIR (default: the shipped sim/scenarios), one line each\n"
       "  SCENARIO.yaml  a scenario file (see sim/scenarios/, docs/sim.md)\n"
       "  --out DIR      output folder (created; must be writable): log.csv, summary.json, frames.csv, skeleton.json\n"
       "  --realtime     free-running: pace the simulation to the wall clock\n"
       "  --quiet        no progress output\n"
       "  --duration S   override the scenario's duration [s], a number in (0, 3600]\n"
       "  --record FILE  firmware runs: record the firmware's inputs of every tick (replay: cocarry-wcet)\n"
       "  --timing       firmware runs: the SIL timing test, the firmware on the executive's real-time\n"
       "                 driver (SCHED_FIFO, 5 ms grid) against the plant: DIR/timing.json, timing.md\n"
       "exit status: 0 ok, 1 the robot fell, 2 bad usage, scenario or robot, 3 cannot write output,\n"
       "             4 stopped by the tip-over guard (the robot was being dragged over: summary.json stop_reason),\n"
       "             5 the firmware entered its safe stop (summary.json firmware.safe_stop_reason),\n"
       "             6 the simulation diverged (non-finite plant state: summary.json diverged),\n"
       "             7 the robot stayed up but the firmware ran degraded (WPG plans failed or the whole-body\n"
       "               failure policy acted: summary.json firmware.plan_failures, controller_fault_ticks)\n";
}

int usage_error(const std::string& message) {
  std::cerr << "cocarry-sil: " << message << "\n";
  print_usage(std::cerr);
  return kExitUsage;
}

// cocarry-sil list: every scenario of the folder must parse and describe itself, else nothing is
// listed (a catalogue with a broken entry would hide it).
int list_command(cocarry::hostio::Options& o) {
  std::string dir = COCARRY_SIM_SCENARIO_DIR, a;
  while (o.next(a)) {
    if (a == "--dir") {
      if (!o.value(a, dir)) return usage_error(o.error());
      if (dir.empty()) return usage_error("--dir: empty folder name");
    } else if (a.size() > 1 && a[0] == '-') {
      o.unknown(a);
      return usage_error(o.error());
    } else {
      return usage_error("list: unexpected argument '" + a + "' (a folder is given with --dir)");
    }
  }
  std::vector<cocarry::sim::ScenarioEntry> entries;
  std::vector<std::string> errors;
  if (!cocarry::sim::list_scenarios(dir, entries, errors)) {
    for (const auto& e : errors) std::cerr << "cocarry-sil: list: " << e << "\n";
    return kExitUsage;
  }
  std::cout << cocarry::sim::format_scenario_list(entries);
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace cocarry::sim;
  namespace hio = cocarry::hostio;
  // Heap allocations inside the firmware's tasks are counted and reported (summary.json).
  set_allocation_probe(+[]() -> std::uint64_t { return cocarry::testing::allocation_totals().allocations; });
  hio::Options o(argc, argv, 1);
  std::string command;
  if (!o.next(command)) return usage_error("missing command (run or list)");
  if (command == "--help" || command == "-h") {
    print_usage(std::cout);
    return kExitOk;
  }
  if (command == "list") return list_command(o);
  if (command != "run") return usage_error("unknown command '" + command + "' (expected run or list)");
  std::string scenario_path, out_dir, record_path, a;
  bool realtime = false, quiet = false, timing = false;
  double duration = -1;
  while (o.next(a)) {
    if (a == "--out") {
      if (!o.value(a, out_dir)) return usage_error(o.error());
      if (out_dir.empty()) return usage_error("--out: empty folder name");
    } else if (a == "--record") {
      if (!o.value(a, record_path)) return usage_error(o.error());
      if (record_path.empty()) return usage_error("--record: empty file name");
    } else if (a == "--timing") {
      timing = true;
    } else if (a == "--realtime") {
      realtime = true;
    } else if (a == "--quiet") {
      quiet = true;
    } else if (a == "--duration") {
      if (!o.number(a, hio::Range::positive(3600), duration)) return usage_error(o.error());
    } else if (a.size() > 1 && a[0] == '-') {
      o.unknown(a);
      return usage_error(o.error());
    } else if (scenario_path.empty()) {
      scenario_path = a;
    } else {
      return usage_error("more than one scenario ('" + scenario_path + "', '" + a + "')");
    }
  }
  if (scenario_path.empty()) return usage_error("missing SCENARIO.yaml");
  if (out_dir.empty()) return usage_error("missing --out DIR");
  // A recording replays on the lockstep time base; the real-time driver's grid is another.
  if (timing && !record_path.empty()) return usage_error("--record and --timing exclude each other");

  Scenario sc;
  std::string error;
  if (!load_scenario(scenario_path, sc, error)) {
    std::cerr << "cocarry-sil: " << error << "\n";
    return kExitUsage;
  }
  if (duration > 0) sc.duration = duration;
  if (!check_scenario(sc, error)) {
    std::cerr << "cocarry-sil: " << error << (duration > 0 ? " (after --duration)" : "") << "\n";
    return kExitUsage;
  }
  // The output folder is proved writable before any simulation time is spent.
  if (!hio::prepare_output_dir(out_dir, error)) {
    std::cerr << "cocarry-sil: --out " << error << "\n";
    return kExitOutput;
  }
  auto runner = Runner::create(sc, error);
  if (!runner) {
    std::cerr << "cocarry-sil: " << error << "\n";
    return kExitUsage;
  }
  if (timing && !runner->use_realtime_driver(error)) {
    std::cerr << "cocarry-sil: " << error << "\n";
    return kExitUsage;
  }
  if (!record_path.empty() && !runner->record_to(record_path, error)) {
    std::cerr << "cocarry-sil: " << error << "\n";
    return runner->firmware() ? kExitOutput : kExitUsage;
  }
  RunOptions opt;
  opt.realtime = realtime;
  opt.progress = quiet ? nullptr : &std::cerr;
  RunLog log, frames;
  opt.frames = &frames;
  const RunSummary s = runner->run(opt, &log);
  if (!runner->finish_recording(error)) {
    std::cerr << "cocarry-sil: " << error << "\n";
    return kExitOutput;
  }
  const std::string csv = out_dir + "/log.csv", json = out_dir + "/summary.json";
  if (!log.write_csv(csv)) {
    std::cerr << "cocarry-sil: cannot write " << csv << "\n";
    return kExitOutput;
  }
  // The animation's input (plot_run.py): frames.csv at 10 fps and the skeleton it is drawn with.
  const std::string frames_csv = out_dir + "/frames.csv", skeleton = out_dir + "/skeleton.json";
  if (!frames.write_csv(frames_csv)) {
    std::cerr << "cocarry-sil: cannot write " << frames_csv << "\n";
    return kExitOutput;
  }
  const std::string text = s.to_json();
  for (const auto& [path, body] : {std::pair<std::string, std::string>{json, text}, {skeleton, runner->skeleton_json(opt.frames_every_ticks)}}) {
    std::ofstream f(path);
    f << body;
    f.close();
    if (!f) {
      std::cerr << "cocarry-sil: cannot write " << path << "\n";
      return kExitOutput;
    }
  }
  if (const RealtimeFirmware* rt = runner->realtime_firmware()) {
    const std::string tj = out_dir + "/timing.json", tm = out_dir + "/timing.md";
    std::ofstream fj(tj), fm(tm);
    fj << rt->to_json(sc.name);
    fm << rt->to_markdown(sc.name);
    fj.close();
    fm.close();
    if (!fj || !fm) {
      std::cerr << "cocarry-sil: cannot write " << tj << " / " << tm << "\n";
      return kExitOutput;
    }
    std::cerr << "cocarry-sil: wrote " << tj << " and " << tm << "\n";
  }
  if (!quiet) std::cout << text;
  std::cerr << "cocarry-sil: wrote " << csv << " and " << json << "\n";
  if (s.diverged) {
    std::cerr << "cocarry-sil: the simulation diverged at t = " << s.diverged_time
              << " s (non-finite plant state); the run's figures are not valid\n";
    return kExitDiverged;
  }
  if (s.stopped) std::cerr << "cocarry-sil: " << s.stop_reason << "\n";
  if (s.fell) return kExitFell;
  if (s.stopped) return kExitGuardStop;
  if (s.safe_stopped) return kExitSafeStop;
  if (s.fw.plan_failures > 0 || s.fw.controller_fault_ticks > 0) {
    std::cerr << "cocarry-sil: the firmware ran degraded: " << s.fw.plan_failures << " failed WPG plans, "
              << s.fw.controller_fault_ticks << " ticks under the whole-body failure policy\n";
    return kExitDegraded;
  }
  return kExitOk;
}

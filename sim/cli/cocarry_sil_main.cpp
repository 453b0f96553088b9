// cocarry-sil: runs a SIL scenario against the Bullet plant.
//   cocarry-sil run SCENARIO.yaml --out DIR [--realtime] [--quiet] [--duration S] [--record FILE] [--timing]
// writes DIR/log.csv (one row per logged 5 ms tick) and DIR/summary.json.
// Exit status (docs/sim.md "Exit status"): 0 ok, 1 the robot fell, 2 bad usage / scenario / robot,
// 3 cannot write the output, 4 stopped by the tip-over guard, 5 firmware safe stop,
// 6 the simulation diverged (non-finite plant state: no figure of the run can be trusted).
#include <fstream>
#include <iostream>
#include <string>

#include "sim/runner/runner.hpp"
#include "toolchain/alloc_guard/alloc_guard.hpp"
#include "toolchain/common/host_io.hpp"

namespace {

constexpr int kExitOk = 0, kExitFell = 1, kExitUsage = 2, kExitOutput = 3, kExitGuardStop = 4, kExitSafeStop = 5,
              kExitDiverged = 6, kExitDegraded = 7;

void print_usage(std::ostream& o) {
  o << "usage: cocarry-sil run SCENARIO.yaml --out DIR [--realtime] [--quiet] [--duration S] [--record FILE] [--timing]\n"
       "  SCENARIO.yaml  a scenario file (see sim/scenarios/, docs/sim.md)\n"
       "  --out DIR      output folder (created; must be writable): log.csv, summary.json\n"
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

}  // namespace

int main(int argc, char** argv) {
  using namespace cocarry::sim;
  namespace hio = cocarry::hostio;
  // Heap allocations inside the firmware's tasks are counted and reported (summary.json).
  set_allocation_probe(+[]() -> std::uint64_t { return cocarry::testing::allocation_totals().allocations; });
  hio::Options o(argc, argv, 1);
  std::string command;
  if (!o.next(command)) return usage_error("missing command (run)");
  if (command == "--help" || command == "-h") {
    print_usage(std::cout);
    return kExitOk;
  }
  if (command != "run") return usage_error("unknown command '" + command + "' (expected run)");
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
  RunLog log;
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
  const std::string text = s.to_json();
  {
    std::ofstream f(json);
    f << text;
    f.close();
    if (!f) {
      std::cerr << "cocarry-sil: cannot write " << json << "\n";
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

// cocarry-sil: runs a SIL scenario against the Bullet plant.
//   cocarry-sil run SCENARIO.yaml --out DIR [--realtime] [--quiet] [--duration S]
// writes DIR/log.csv (one row per logged 5 ms tick) and DIR/summary.json.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <cstdlib>
#include <string>

#include "fw/core/testing/alloc_guard.hpp"
#include "sim/runner/runner.hpp"

namespace {

int usage() {
  std::cerr << "usage: cocarry-sil run SCENARIO.yaml --out DIR [--realtime] [--quiet] [--duration S]\n"
               "  SCENARIO.yaml  a scenario file (see sim/scenarios/, docs/sim.md)\n"
               "  --out DIR      output folder: log.csv, summary.json\n"
               "  --realtime     free-running: pace the simulation to the wall clock\n"
               "  --quiet        no progress output\n"
               "  --duration S   override the scenario's duration [s]\n"
               "exit status: 0 ok, 1 the robot fell, 2 bad usage or scenario, 3 cannot write output,\n"
               "             4 stopped by the tip-over guard (the robot was being dragged over: summary.json stop_reason),\n"
               "             5 the firmware entered its safe stop (summary.json firmware.safe_stop_reason)\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace cocarry::sim;
  // Heap allocations inside the firmware's tasks are counted and reported (summary.json).
  set_allocation_probe(+[]() -> std::uint64_t { return cocarry::testing::allocation_totals().allocations; });
  if (argc < 3 || std::string(argv[1]) != "run") return usage();
  std::string scenario_path = argv[2], out_dir;
  bool realtime = false, quiet = false;
  double duration = -1;
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) out_dir = argv[++i];
    else if (a == "--realtime") realtime = true;
    else if (a == "--quiet") quiet = true;
    else if (a == "--duration" && i + 1 < argc) {
      char* end = nullptr;
      const char* v = argv[++i];
      duration = std::strtod(v, &end);
      if (end == v || *end != '\0' || !(duration > 0) || duration > 3600) {
        std::cerr << "cocarry-sil: --duration must be a number of seconds in (0, 3600], got '" << v << "'\n";
        return 2;
      }
    }
    else return usage();
  }
  if (out_dir.empty()) return usage();

  Scenario sc;
  std::string error;
  if (!load_scenario(scenario_path, sc, error)) {
    std::cerr << "cocarry-sil: " << error << "\n";
    return 2;
  }
  if (duration > 0) sc.duration = duration;
  auto runner = Runner::create(sc, error);
  if (!runner) {
    std::cerr << "cocarry-sil: " << error << "\n";
    return 2;
  }
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  RunOptions opt;
  opt.realtime = realtime;
  opt.progress = quiet ? nullptr : &std::cerr;
  RunLog log;
  const RunSummary s = runner->run(opt, &log);
  const std::string csv = out_dir + "/log.csv", json = out_dir + "/summary.json";
  if (!log.write_csv(csv)) {
    std::cerr << "cocarry-sil: cannot write " << csv << "\n";
    return 3;
  }
  std::ofstream(json) << s.to_json();
  if (!quiet) std::cout << s.to_json();
  std::cerr << "cocarry-sil: wrote " << csv << " and " << json << "\n";
  if (s.stopped) std::cerr << "cocarry-sil: " << s.stop_reason << "\n";
  return s.fell ? 1 : s.stopped ? 4 : s.safe_stopped ? 5 : 0;
}

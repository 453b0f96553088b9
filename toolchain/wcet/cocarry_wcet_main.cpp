// cocarry-wcet: worst-case execution-time profile of the firmware's tasks, replayed from SIL
// recordings (cocarry-sil run ... --record FILE).
//   cocarry-wcet measure REC... --out DIR [--cold-every N] [--evict-mib M] [--passes P] [--fifo]
//       DIR/wcet.json, DIR/wcet.md (plots: plot_wcet.py DIR)
//   cocarry-wcet count REC
//       one replay through never-inlined count_<task>() functions, for callgrind (docs/timing.md)
// Exit status: 0 ok, 1 a replay was not exact (the figures are written, but they are not the
// recorded states'), 2 bad usage or recording, 3 cannot write the output.
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "fw/exec/realtime_setup.hpp"
#include "toolchain/common/host_io.hpp"
#include "toolchain/wcet/measure.hpp"
#include "toolchain/wcet/report.hpp"

namespace {

constexpr int kExitOk = 0, kExitNotExact = 1, kExitUsage = 2, kExitOutput = 3;

void print_usage(std::ostream& o) {
  o << "usage: cocarry-wcet measure REC... --out DIR [--cold-every N] [--evict-mib M] [--passes P] [--fifo]\n"
       "       cocarry-wcet count REC\n"
       "  REC            a SIL recording (cocarry-sil run SCENARIO --out D --record REC)\n"
       "  --out DIR      output folder: wcet.json, wcet.md\n"
       "  --cold-every N cold-cache measurement every N-th tick (default 10; 0: none)\n"
       "  --evict-mib M  bytes written and read to evict the caches [MiB] (default 64)\n"
       "  --passes P     warm replays per recording; per tick the smallest time is the input's cost (default 3)\n"
       "  --fifo         measure under mlockall + SCHED_FIFO (fw/exec's enter_realtime): other processes\n"
       "                 cannot preempt the replay (a refusal is reported once and the run continues)\n"
       "exit status: 0 ok, 1 a replay was not bit-exact, 2 bad usage or recording, 3 cannot write output\n";
}

int usage_error(const std::string& m) {
  std::cerr << "cocarry-wcet: " << m << "\n";
  print_usage(std::cerr);
  return kExitUsage;
}

bool write_file(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  f.close();
  return static_cast<bool>(f);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace cocarry::wcet;
  namespace hio = cocarry::hostio;
  hio::Options o(argc, argv, 1);
  std::string command, a, out_dir;
  if (!o.next(command)) return usage_error("missing command (measure, count)");
  if (command == "--help" || command == "-h") {
    print_usage(std::cout);
    return kExitOk;
  }
  if (command != "measure" && command != "count") return usage_error("unknown command '" + command + "'");
  std::vector<std::string> recs;
  long long cold_every = 10, evict_mib = 64, passes = 3;
  bool fifo = false;
  while (o.next(a)) {
    if (a == "--out") {
      if (!o.value(a, out_dir)) return usage_error(o.error());
    } else if (a == "--cold-every") {
      if (!o.integer(a, 0, 100000, cold_every)) return usage_error(o.error());
    } else if (a == "--evict-mib") {
      if (!o.integer(a, 1, 4096, evict_mib)) return usage_error(o.error());
    } else if (a == "--passes") {
      if (!o.integer(a, 1, 100, passes)) return usage_error(o.error());
    } else if (a == "--fifo") {
      fifo = true;
    } else if (a.size() > 1 && a[0] == '-') {
      o.unknown(a);
      return usage_error(o.error());
    } else {
      recs.push_back(a);
    }
  }
  if (recs.empty()) return usage_error("missing recording");
  std::string error;
  if (command == "count") {
    if (recs.size() != 1) return usage_error("count takes one recording");
    std::uint64_t ticks = 0;
    bool exact = false;
    if (!count_recording(recs[0], ticks, exact, error)) {
      std::cerr << "cocarry-wcet: " << error << "\n";
      return kExitUsage;
    }
    // With another instruction set than the recording's build the commands could differ in their
    // last bits (they do not with x86-64-v3 against -march=native here); the states replayed are
    // the recorded inputs' all the same.
    std::cout << "ticks " << ticks << " exact " << (exact ? "yes" : "no") << "\n";
    return kExitOk;
  }
  if (out_dir.empty()) return usage_error("missing --out DIR");
  if (!hio::prepare_output_dir(out_dir, error)) {
    std::cerr << "cocarry-wcet: --out " << error << "\n";
    return kExitOutput;
  }
  Machine machine = cocarry::sim::describe_machine();
  if (fifo) {
    const cocarry::exec::RealtimeSetup rt = cocarry::exec::enter_realtime(cocarry::exec::RealtimeSettings{});
    std::cerr << "cocarry-wcet: mlockall " << (rt.memory_locked ? "ok" : "refused") << ", SCHED_FIFO "
              << (rt.fifo ? "ok" : "refused") << "\n";
    machine.scheduling = std::string(rt.fifo ? "SCHED_FIFO" : "SCHED_OTHER (FIFO refused)") +
                         (rt.memory_locked ? ", mlockall" : "");
  }
  Measurement m;
  m.cold_every = static_cast<int>(cold_every);
  m.warm_passes = static_cast<int>(passes);
  CacheEvictor evictor(static_cast<std::size_t>(evict_mib) << 20);
  m.evict_bytes = evictor.bytes();
  for (std::size_t i = 0; i < recs.size(); ++i) {
    std::cerr << "cocarry-wcet: replaying " << recs[i] << "\n";
    if (!measure_recording(recs[i], static_cast<int>(i), m.cold_every, &evictor, m, error)) {
      std::cerr << "cocarry-wcet: " << error << "\n";
      return kExitUsage;
    }
  }
  const std::string json = out_dir + "/wcet.json", md = out_dir + "/wcet.md";
  if (!write_file(json, to_json(m, machine)) || !write_file(md, to_markdown(m, machine))) {
    std::cerr << "cocarry-wcet: cannot write " << json << " / " << md << "\n";
    return kExitOutput;
  }
  std::cerr << "cocarry-wcet: wrote " << json << " and " << md << "\n";
  bool exact = true;
  for (const RecordingInfo& r : m.recordings) {
    if (r.exact) continue;
    exact = false;
    std::cerr << "cocarry-wcet: " << r.path << ": the replay was not exact (" << r.frame_mismatches
              << " command frames, " << r.schedule_mismatches << " schedules differ) " << r.message << "\n";
  }
  return exact ? kExitOk : kExitNotExact;
}

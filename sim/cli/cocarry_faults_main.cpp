// cocarry-faults: the fault campaign (docs/faults.md). Runs the matrix faults x scenarios x
// phases (or a subset), writes DIR/faults.md and DIR/faults.json.
// Exit status: 0 every row passes, 1 some row fails, 2 bad usage, 3 cannot write the output.
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "sim/faults/campaign.hpp"
#include "toolchain/common/host_io.hpp"

namespace {

using namespace cocarry::faults;
constexpr int kExitOk = 0, kExitRowFailed = 1, kExitUsage = 2, kExitOutput = 3;

const char* const kScenarios[] = {"carry_stretcher", "carry_table"};

/// The short subset (CI): one row per detection path, all injected while walking to the object
/// (the earliest phase: the cheapest runs).
struct SubsetRow {
  const char* scenario;
  const char* fault;
  Phase phase;
};
constexpr SubsetRow kShort[] = {
    {"carry_stretcher", "ft_dropout", Phase::kWalk},
    {"carry_stretcher", "crc_burst_15ms", Phase::kWalk},
    {"carry_stretcher", "frame_loss_1pct", Phase::kWalk},
    {"carry_stretcher", "wbc_overrun_8ms", Phase::kWalk},
    {"carry_stretcher", "ft_spike_+500N", Phase::kWalk},
};

void print_usage(std::ostream& o) {
  o << "usage: cocarry-faults --out DIR [--subset short|all] [--scenario NAME|PATH]... [--fault NAME]...\n"
       "                      [--phase walk|grasp|lift|carry|place]... [--settle S] [--log DIR] [--quiet] [--list]\n"
       "  --out DIR       output folder: faults.md, faults.json\n"
       "  --subset        short: the CI rows; all (default): the whole matrix\n"
       "  --scenario      a carrying scenario (a name in sim/scenarios or a path; default: carry_stretcher, carry_table)\n"
       "  --fault         a fault of the table (default: every fault); --list prints them\n"
       "  --phase         an injection phase (default: every phase)\n"
       "  --settle S      seconds the run goes on after the fault's window, in (0, 60] (default 3)\n"
       "  --log DIR       each row's run log as DIR/<scenario>_<fault>_<phase>.csv (columns: docs/sim.md)\n"
       "exit status: 0 every row passes, 1 a row failed, 2 bad usage, 3 cannot write the output\n";
}

int usage_error(const std::string& m) {
  std::cerr << "cocarry-faults: " << m << "\n";
  print_usage(std::cerr);
  return kExitUsage;
}

std::string scenario_path(const std::string& s) {
  if (s.find('/') != std::string::npos || s.find(".yaml") != std::string::npos) return s;
  return std::string(COCARRY_SIM_SCENARIO_DIR) + "/" + s + ".yaml";
}

bool parse_phase(const std::string& s, Phase& out) {
  for (int i = 0; i < kPhaseCount; ++i)
    if (s == to_string(static_cast<Phase>(i))) {
      out = static_cast<Phase>(i);
      return true;
    }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  namespace hio = cocarry::hostio;
  hio::Options o(argc, argv, 1);
  std::string a, out_dir, subset = "all";
  std::vector<std::string> scenarios, faults;
  std::vector<Phase> phases;
  bool quiet = false;
  CampaignOptions opt;
  while (o.next(a)) {
    if (a == "--help" || a == "-h") {
      print_usage(std::cout);
      return kExitOk;
    } else if (a == "--list") {
      for (const FaultSpec& f : kFaults) std::cout << f.name << "\n";
      return kExitOk;
    } else if (a == "--out") {
      if (!o.value(a, out_dir)) return usage_error(o.error());
      if (out_dir.empty()) return usage_error("--out: empty folder name");
    } else if (a == "--subset") {
      if (!o.value(a, subset)) return usage_error(o.error());
      if (subset != "short" && subset != "all") return usage_error("--subset: '" + subset + "' (expected short or all)");
    } else if (a == "--scenario") {
      std::string s;
      if (!o.value(a, s)) return usage_error(o.error());
      scenarios.push_back(s);
    } else if (a == "--fault") {
      std::string s;
      if (!o.value(a, s)) return usage_error(o.error());
      if (find_fault(s.c_str()) == nullptr) return usage_error("--fault: unknown fault '" + s + "' (--list)");
      faults.push_back(s);
    } else if (a == "--phase") {
      std::string s;
      Phase p{};
      if (!o.value(a, s)) return usage_error(o.error());
      if (!parse_phase(s, p)) return usage_error("--phase: '" + s + "' (expected walk, grasp, lift, carry or place)");
      phases.push_back(p);
    } else if (a == "--settle") {
      if (!o.number(a, hio::Range::positive(60), opt.settle_s)) return usage_error(o.error());
    } else if (a == "--log") {
      if (!o.value(a, opt.log_dir)) return usage_error(o.error());
      if (opt.log_dir.empty()) return usage_error("--log: empty folder name");
    } else if (a == "--quiet") {
      quiet = true;
    } else {
      o.unknown(a);
      return usage_error(o.error());
    }
  }
  if (out_dir.empty()) return usage_error("missing --out DIR");
  std::string error;
  if (!hio::prepare_output_dir(out_dir, error)) {
    std::cerr << "cocarry-faults: --out " << error << "\n";
    return kExitOutput;
  }
  if (!opt.log_dir.empty() && !hio::prepare_output_dir(opt.log_dir, error)) {
    std::cerr << "cocarry-faults: --log " << error << "\n";
    return kExitOutput;
  }

  struct Planned {
    std::string scenario;
    const FaultSpec* fault;
    Phase phase;
  };
  std::vector<Planned> plan;
  if (subset == "short") {
    for (const SubsetRow& r : kShort) plan.push_back({r.scenario, find_fault(r.fault), r.phase});
  } else {
    if (scenarios.empty()) scenarios.assign(std::begin(kScenarios), std::end(kScenarios));
    for (const std::string& s : scenarios)
      for (const FaultSpec& f : kFaults) {
        if (!faults.empty() && std::find(faults.begin(), faults.end(), f.name) == faults.end()) continue;
        for (int i = 0; i < kPhaseCount; ++i) {
          const Phase p = static_cast<Phase>(i);
          if (!phases.empty() && std::find(phases.begin(), phases.end(), p) == phases.end()) continue;
          if ((f.phases & bit(p)) == 0) continue;  // not a phase of this fault: no row
          plan.push_back({s, &f, p});
        }
      }
  }
  std::vector<RowResult> rows;
  int failed = 0;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const Planned& pl = plan[i];
    rows.push_back(run_row(scenario_path(pl.scenario), *pl.fault, pl.phase, opt));
    const RowResult& r = rows.back();
    if (!r.pass()) ++failed;
    if (!quiet) {
      std::cerr << "[" << (i + 1) << "/" << plan.size() << "] " << r.scenario << " " << r.fault << " @" << r.phase << ": "
                << (!r.applicable ? "n/a (" + r.not_applicable + ")" : r.pass() ? "pass" : "FAIL");
      for (const Check& c : r.checks)
        if (!c.pass) std::cerr << "\n    " << c.name << ": " << c.detail;
      std::cerr << "  (" << r.wall_s << " s)\n";
    }
  }
  const std::string md = out_dir + "/faults.md", js = out_dir + "/faults.json";
  std::ofstream fm(md), fj(js);
  fm << to_markdown(rows, opt);
  fj << to_json(rows, opt);
  fm.close();
  fj.close();
  if (!fm || !fj) {
    std::cerr << "cocarry-faults: cannot write " << md << " / " << js << "\n";
    return kExitOutput;
  }
  std::cerr << "cocarry-faults: " << rows.size() << " rows, " << failed << " failed; wrote " << md << " and " << js << "\n";
  return failed > 0 ? kExitRowFailed : kExitOk;
}

// cocarry-wpg: runs one WPG scenario on the host and writes a CSV and a JSON summary.
//   cocarry-wpg --mode standard|leader|leader_wrench|follower [--force fx,fy,fz] [--velocity vx]
//               [--duration s] [--stand] [--ramp s] [--stiffness k] --out DIR
// Defaults reproduce the spec's experiments: the force builds up over --ramp (4 s), and a
// standing leader tracks its reference with damping only (K = 0, Fig. 6: the CoM must lean
// against the pull, which a stiffness back to the start position would resist).
// Exit status (docs/wpg.md "cocarry-wpg"): 0 every plan ok; 1 init failure or output folder not
// writable (checked before the run); 2 bad arguments (the message names the option); 3 the run
// finished but some plan was not ok (recovery, infeasible, ...: see status_counts).
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <sys/stat.h>
#include <vector>

#include "toolchain/cli/wpg/walk_runner.hpp"
#include "toolchain/common/host_io.hpp"

namespace w = cocarry::wpg;
namespace wt = cocarry::wpg::tools;

namespace {

constexpr int kExitOk = 0, kExitFailure = 1, kExitUsage = 2, kExitPlansNotOk = 3;

int usage(const std::string& message = "") {
  if (!message.empty()) std::fprintf(stderr, "cocarry-wpg: %s\n", message.c_str());
  std::fprintf(stderr,
               "usage: cocarry-wpg --mode standard|leader|leader_wrench|follower [--force fx,fy,fz]\n"
               "                   [--velocity vx] [--duration s] [--stand] [--ramp s] [--stiffness k]\n"
               "                   --out DIR\n"
               "  --ramp s       the force grows linearly to its value over s seconds (default 4; 0: step)\n"
               "  --stiffness k  leader tracking stiffness K [1/s^2], both axes (default: 0 with --stand,\n"
               "                 else the mode's default)\n"
               "  --duration s   in (0, 600]; --velocity and --force within the generator's limits\n"
               "exit status: 0 every plan ok, 1 init failure or output not writable (checked before the run),\n"
               "             2 bad arguments (the message names the option), 3 some plan was not ok\n");
  return kExitUsage;
}

w::Wpg<double> g_wpg;  // static storage (about 10 MB: 16 QP slots of n = 102)

constexpr double kMaxDurationS = 600.0;  ///< the log holds every 5 ms sample in memory (~60 MB per 10 min)

/// JSON number, or null when not finite (JSON has no nan / inf).
std::string json_number(double v, const char* fmt = "%.6f") { return cocarry::hostio::json_number(v, fmt); }

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t i = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

}  // namespace

int main(int argc, char** argv) {
  std::string mode_s, out;
  double fx = 0, fy = 0, fz = 0, vx = 0.1, duration = 20.0;
  bool stand = false;
  double ramp_s = 4.0, stiffness = -1.0;  // stiffness < 0: default
  namespace hio = cocarry::hostio;
  hio::Options o(argc, argv, 1);
  std::string a;
  while (o.next(a)) {
    if (a == "--mode") {
      if (!o.value(a, mode_s)) return usage(o.error());
    } else if (a == "--force") {
      std::string text, why;
      std::vector<double> f;
      if (!o.value(a, text)) return usage(o.error());
      if (!hio::parse_number_list(text, ',', 3, hio::Range::any(), f, why)) return usage("--force: " + why + " (fx,fy,fz)");
      fx = f[0];
      fy = f[1];
      fz = f[2];
    } else if (a == "--velocity") {
      if (!o.number(a, hio::Range::any(), vx)) return usage(o.error());
    } else if (a == "--duration") {
      if (!o.number(a, hio::Range::positive(kMaxDurationS), duration)) return usage(o.error());
    } else if (a == "--ramp") {
      if (!o.number(a, hio::Range::non_negative(kMaxDurationS), ramp_s)) return usage(o.error());
    } else if (a == "--stiffness") {
      if (!o.number(a, hio::Range::non_negative(1e4), stiffness)) return usage(o.error());
    } else if (a == "--stand") {
      stand = true;
    } else if (a == "--out") {
      if (!o.value(a, out)) return usage(o.error());
    } else if (a == "--help" || a == "-h") {
      usage();
      return kExitOk;
    } else {
      o.unknown(a);
      return usage(o.error());
    }
  }
  std::map<std::string, w::Mode> modes = {{"standard", w::Mode::kStandard},
                                          {"leader", w::Mode::kLeader},
                                          {"leader_wrench", w::Mode::kLeaderWithWrench},
                                          {"follower", w::Mode::kFollower}};
  if (mode_s.empty()) return usage("--mode is required (standard, leader, leader_wrench or follower)");
  if (!modes.count(mode_s)) return usage("--mode: '" + mode_s + "' is not standard, leader, leader_wrench or follower");
  if (out.empty()) return usage("--out DIR is required");
  // The same limits the generator applies (Settings: max_velocity, max_force), checked up front.
  const w::Settings<double> limits{};
  if (std::abs(vx) > limits.max_velocity) {
    char b[96];
    std::snprintf(b, sizeof b, "--velocity: %g is beyond +-%.2f m/s", vx, limits.max_velocity);
    return usage(b);
  }
  if (std::abs(fx) > limits.max_force || std::abs(fy) > limits.max_force || std::abs(fz) > limits.max_force) {
    char b[96];
    std::snprintf(b, sizeof b, "--force: each component must be within +-%.0f N", limits.max_force);
    return usage(b);
  }
  const w::Mode mode = modes[mode_s];
  {
    std::string why;  // before the run: an unwritable --out is not found out after it
    if (!hio::prepare_output_dir(out, why)) {
      std::fprintf(stderr, "cocarry-wpg: --out %s\n", why.c_str());
      return kExitFailure;
    }
  }

  wt::WalkScenario sc;
  sc.settings = w::Settings<double>::for_mode(mode);
  sc.settings.walk = !stand;
  if (stiffness >= 0 || stand) {
    const double k = stiffness >= 0 ? stiffness : 0.0;
    sc.settings.lead_stiffness[0] = sc.settings.lead_stiffness[1] = k;
  }
  sc.duration_s = duration;
  sc.velocity = Eigen::Vector2d(mode == w::Mode::kFollower ? 0.0 : vx, 0.0);
  sc.time_plans = true;
  // The force builds up over ramp_s (a step input cannot be absorbed while standing, see docs).
  sc.wrench = [fx, fy, fz, ramp_s](double t, Eigen::Vector3d& f, Eigen::Vector3d&) {
    const double r = ramp_s > 0 ? std::min(1.0, t / ramp_s) : 1.0;
    f = Eigen::Vector3d(fx, fy, fz) * r;
  };
  const wt::WalkLog log = wt::run_walk(sc, g_wpg);
  if (log.init_status != w::WpgStatus::kOk) {
    std::fprintf(stderr, "cocarry-wpg: init failed: %s\n", w::to_string(log.init_status));
    return kExitFailure;
  }

  const std::string csv_path = out + "/wpg.csv";
  FILE* csv = std::fopen(csv_path.c_str(), "w");
  if (!csv) {
    std::fprintf(stderr, "cocarry-wpg: cannot write %s\n", csv_path.c_str());
    return kExitFailure;
  }
  std::fprintf(csv,
               "t,com_x,com_y,com_z,vel_x,vel_y,acc_x,acc_y,zmp_x,zmp_y,zmp_margin,phase,left_x,left_y,left_yaw,"
               "right_x,right_y,right_yaw,next_foot,next_x,next_y,swing_x,swing_y,swing_z,force_x,force_y,force_z,"
               "status,zmp_margin_applied\n");
  for (const auto& s : log.samples) {
    const auto& r = s.ref;
    const bool has_next = r.next_step_count > 0;
    std::fprintf(csv, "%.3f,%.6f,%.6f,%.4f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%s,%.6f,%.6f,%.4f,%.6f,%.6f,%.4f,%s,%.6f,%.6f,"
                 "%.6f,%.6f,%.6f,%.3f,%.3f,%.3f,%s,%.6f\n",
                 static_cast<double>(r.stamp_us) * 1e-6, r.com_pos.x(), r.com_pos.y(), r.com_pos.z(), r.com_vel.x(),
                 r.com_vel.y(), r.com_acc.x(), r.com_acc.y(), r.zmp.x(), r.zmp.y(), s.zmp_margin, w::to_string(r.phase),
                 r.left_foot.x, r.left_foot.y, r.left_foot.yaw, r.right_foot.x, r.right_foot.y, r.right_foot.yaw,
                 has_next ? w::to_string(r.next_steps[0].foot) : "none", has_next ? r.next_steps[0].pose.x : 0.0,
                 has_next ? r.next_steps[0].pose.y : 0.0, r.swing.pos.x(), r.swing.pos.y(), r.swing.pos.z(),
                 s.force.x(), s.force.y(), s.force.z(), w::to_string(r.plan_status), s.zmp_margin_applied);
  }
  if (std::fclose(csv) != 0) {
    std::fprintf(stderr, "cocarry-wpg: cannot write %s\n", csv_path.c_str());
    return kExitFailure;
  }

  // Summary.
  const auto& first = log.samples.front().ref;
  const auto& last = log.samples.back().ref;
  const double mean_v = (last.com_pos.x() - first.com_pos.x()) / duration;
  double min_margin = 1e9, min_margin_applied = 1e9, min_sole_margin = 1e9;
  for (const auto& s : log.samples) {
    min_margin = std::min(min_margin, s.zmp_margin);
    min_margin_applied = std::min(min_margin_applied, s.zmp_margin_applied);
    min_sole_margin = std::min(min_sole_margin, s.sole_margin_applied);
  }
  std::map<std::string, int> counts;
  std::vector<double> micros;
  int max_it = 0, not_ok = 0;
  for (const auto& p : log.plans) {
    not_ok += p.status != w::WpgStatus::kOk;
    counts[w::to_string(p.status)]++;
    micros.push_back(p.micros);
    max_it = std::max(max_it, p.iterations);
  }
  const std::string json_path = out + "/summary.json";
  FILE* js = std::fopen(json_path.c_str(), "w");
  if (!js) {
    std::fprintf(stderr, "cocarry-wpg: cannot write %s\n", json_path.c_str());
    return kExitFailure;
  }
  std::fprintf(js, "{\n  \"mode\": %s,\n  \"duration_s\": %.3f,\n  \"force\": [%.3f, %.3f, %.3f],\n",
               hio::json_string(mode_s).c_str(), duration, fx, fy, fz);
  std::fprintf(js, "  \"ramp_s\": %.3f,\n  \"lead_stiffness\": %.4f,\n", ramp_s, sc.settings.lead_stiffness[0]);
  std::fprintf(js, "  \"velocity_ref\": %.4f,\n  \"mean_velocity\": %s,\n  \"min_zmp_margin\": %s,\n",
               sc.velocity.x(), json_number(mean_v).c_str(), json_number(min_margin).c_str());
  std::fprintf(js, "  \"min_zmp_margin_applied\": %s,\n  \"min_sole_margin_applied\": %s,\n",
               json_number(min_margin_applied).c_str(), json_number(min_sole_margin).c_str());
  std::fprintf(js, "  \"final_com\": [%s, %s],\n  \"status_counts\": {", json_number(last.com_pos.x()).c_str(),
               json_number(last.com_pos.y()).c_str());
  bool firstc = true;
  for (const auto& kv : counts) {
    std::fprintf(js, "%s%s: %d", firstc ? "" : ", ", hio::json_string(kv.first).c_str(), kv.second);
    firstc = false;
  }
  std::fprintf(js, "},\n  \"plans\": %zu,\n  \"plans_not_ok\": %d,\n  \"max_qp_iterations\": %d,\n",
               log.plans.size(), not_ok, max_it);
  std::fprintf(js, "  \"tick_us\": {\"median\": %.2f, \"p99\": %.2f, \"max\": %.2f}\n}\n", percentile(micros, 0.5),
               percentile(micros, 0.99), micros.empty() ? 0.0 : *std::max_element(micros.begin(), micros.end()));
  if (std::fclose(js) != 0) {
    std::fprintf(stderr, "cocarry-wpg: cannot write %s\n", json_path.c_str());
    return kExitFailure;
  }
  std::printf("wrote %s and %s\n", csv_path.c_str(), json_path.c_str());
  if (not_ok > 0) {
    std::fprintf(stderr, "cocarry-wpg: %d of %zu plans were not ok (see status_counts)\n", not_ok, log.plans.size());
    return kExitPlansNotOk;
  }
  return kExitOk;
}

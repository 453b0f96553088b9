// cocarry-wpg: runs one WPG scenario on the host and writes a CSV and a JSON summary.
//   cocarry-wpg --mode standard|leader|leader_wrench|follower [--force fx,fy,fz] [--velocity vx]
//               [--duration s] [--stand] [--ramp s] [--stiffness k] --out DIR
// Defaults reproduce the spec's experiments: the force builds up over --ramp (4 s), and a
// standing leader tracks its reference with damping only (K = 0, Fig. 6: the CoM must lean
// against the pull, which a stiffness back to the start position would resist).
// Exit status: 0 every plan ok; 1 init or output failure; 2 bad arguments (with a message);
// 3 the run finished but some plan was not ok (recovery, infeasible, ...: see status_counts).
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

namespace w = cocarry::wpg;
namespace wt = cocarry::wpg::tools;

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: cocarry-wpg --mode standard|leader|leader_wrench|follower [--force fx,fy,fz]\n"
               "                   [--velocity vx] [--duration s] [--stand] [--ramp s] [--stiffness k]\n"
               "                   --out DIR\n"
               "  --ramp s       the force grows linearly to its value over s seconds (default 4; 0: step)\n"
               "  --stiffness k  leader tracking stiffness K [1/s^2], both axes (default: 0 with --stand,\n"
               "                 else the mode's default)\n");
  return 2;
}

w::Wpg<double> g_wpg;  // static storage (about 10 MB: 16 QP slots of n = 102)

constexpr double kMaxDurationS = 600.0;  ///< the log holds every 5 ms sample in memory (~60 MB per 10 min)

/// Whole-string finite number, else false (and a message naming the option).
bool parse_number(const char* opt, const char* text, double& out) {
  if (text == nullptr) {
    std::fprintf(stderr, "cocarry-wpg: %s needs a value\n", opt);
    return false;
  }
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
    std::fprintf(stderr, "cocarry-wpg: %s: '%s' is not a finite number\n", opt, text);
    return false;
  }
  out = v;
  return true;
}

/// "fx,fy,fz": three finite numbers, nothing else.
bool parse_force(const char* text, double& fx, double& fy, double& fz) {
  if (text == nullptr) {
    std::fprintf(stderr, "cocarry-wpg: --force needs fx,fy,fz\n");
    return false;
  }
  double v[3];
  const char* p = text;
  for (int i = 0; i < 3; ++i) {
    char* end = nullptr;
    errno = 0;
    v[i] = std::strtod(p, &end);
    const char want = i < 2 ? ',' : '\0';
    if (end == p || *end != want || errno == ERANGE || !std::isfinite(v[i])) {
      std::fprintf(stderr, "cocarry-wpg: --force: '%s' is not three finite numbers fx,fy,fz\n", text);
      return false;
    }
    p = end + 1;
  }
  fx = v[0];
  fy = v[1];
  fz = v[2];
  return true;
}

/// JSON number, or null when not finite (JSON has no nan / inf).
std::string json_number(double v, const char* fmt = "%.6f") {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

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
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (a == "--mode") {
      const char* v = next();
      if (!v) return usage();
      mode_s = v;
    } else if (a == "--force") {
      if (!parse_force(next(), fx, fy, fz)) return usage();
    } else if (a == "--velocity") {
      if (!parse_number("--velocity", next(), vx)) return usage();
    } else if (a == "--duration") {
      if (!parse_number("--duration", next(), duration)) return usage();
      if (!(duration > 0 && duration <= kMaxDurationS)) {
        std::fprintf(stderr, "cocarry-wpg: --duration must be in (0, %.0f] s\n", kMaxDurationS);
        return usage();
      }
    } else if (a == "--ramp") {
      if (!parse_number("--ramp", next(), ramp_s)) return usage();
      if (!(ramp_s >= 0)) {
        std::fprintf(stderr, "cocarry-wpg: --ramp must be >= 0\n");
        return usage();
      }
    } else if (a == "--stiffness") {
      if (!parse_number("--stiffness", next(), stiffness)) return usage();
      if (!(stiffness >= 0)) {
        std::fprintf(stderr, "cocarry-wpg: --stiffness must be >= 0\n");
        return usage();
      }
    } else if (a == "--stand") {
      stand = true;
    } else if (a == "--out") {
      const char* v = next();
      if (!v) return usage();
      out = v;
    } else {
      std::fprintf(stderr, "cocarry-wpg: unknown argument '%s'\n", a.c_str());
      return usage();
    }
  }
  std::map<std::string, w::Mode> modes = {{"standard", w::Mode::kStandard},
                                          {"leader", w::Mode::kLeader},
                                          {"leader_wrench", w::Mode::kLeaderWithWrench},
                                          {"follower", w::Mode::kFollower}};
  if (!modes.count(mode_s)) {
    std::fprintf(stderr, "cocarry-wpg: --mode must be standard, leader, leader_wrench or follower\n");
    return usage();
  }
  if (out.empty()) {
    std::fprintf(stderr, "cocarry-wpg: --out DIR is required\n");
    return usage();
  }
  // The same limits the generator applies (Settings: max_velocity, max_force), checked up front.
  const w::Settings<double> limits{};
  if (std::abs(vx) > limits.max_velocity) {
    std::fprintf(stderr, "cocarry-wpg: |--velocity| must be <= %.2f m/s\n", limits.max_velocity);
    return usage();
  }
  if (std::abs(fx) > limits.max_force || std::abs(fy) > limits.max_force || std::abs(fz) > limits.max_force) {
    std::fprintf(stderr, "cocarry-wpg: each --force component must be within +-%.0f N\n", limits.max_force);
    return usage();
  }
  const w::Mode mode = modes[mode_s];
  if (::mkdir(out.c_str(), 0755) != 0 && errno != EEXIST) {
    std::fprintf(stderr, "cannot create %s\n", out.c_str());
    return 1;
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
    std::fprintf(stderr, "init failed: %s\n", w::to_string(log.init_status));
    return 1;
  }

  const std::string csv_path = out + "/wpg.csv";
  FILE* csv = std::fopen(csv_path.c_str(), "w");
  if (!csv) {
    std::fprintf(stderr, "cannot write %s\n", csv_path.c_str());
    return 1;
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
  std::fclose(csv);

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
  if (!js) return 1;
  std::fprintf(js, "{\n  \"mode\": \"%s\",\n  \"duration_s\": %.3f,\n  \"force\": [%.3f, %.3f, %.3f],\n", mode_s.c_str(),
               duration, fx, fy, fz);
  std::fprintf(js, "  \"ramp_s\": %.3f,\n  \"lead_stiffness\": %.4f,\n", ramp_s, sc.settings.lead_stiffness[0]);
  std::fprintf(js, "  \"velocity_ref\": %.4f,\n  \"mean_velocity\": %s,\n  \"min_zmp_margin\": %s,\n",
               sc.velocity.x(), json_number(mean_v).c_str(), json_number(min_margin).c_str());
  std::fprintf(js, "  \"min_zmp_margin_applied\": %s,\n  \"min_sole_margin_applied\": %s,\n",
               json_number(min_margin_applied).c_str(), json_number(min_sole_margin).c_str());
  std::fprintf(js, "  \"final_com\": [%s, %s],\n  \"status_counts\": {", json_number(last.com_pos.x()).c_str(),
               json_number(last.com_pos.y()).c_str());
  bool firstc = true;
  for (const auto& kv : counts) {
    std::fprintf(js, "%s\"%s\": %d", firstc ? "" : ", ", kv.first.c_str(), kv.second);
    firstc = false;
  }
  std::fprintf(js, "},\n  \"plans\": %zu,\n  \"plans_not_ok\": %d,\n  \"max_qp_iterations\": %d,\n",
               log.plans.size(), not_ok, max_it);
  std::fprintf(js, "  \"tick_us\": {\"median\": %.2f, \"p99\": %.2f, \"max\": %.2f}\n}\n", percentile(micros, 0.5),
               percentile(micros, 0.99), micros.empty() ? 0.0 : *std::max_element(micros.begin(), micros.end()));
  std::fclose(js);
  std::printf("wrote %s and %s\n", csv_path.c_str(), json_path.c_str());
  if (not_ok > 0) {
    std::fprintf(stderr, "cocarry-wpg: %d of %zu plans were not ok (see status_counts)\n", not_ok, log.plans.size());
    return 3;
  }
  return 0;
}

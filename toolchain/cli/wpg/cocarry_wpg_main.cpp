// cocarry-wpg: runs one WPG scenario on the host and writes a CSV and a JSON summary.
//   cocarry-wpg --mode standard|leader|leader_wrench|follower [--force fx,fy,fz] [--velocity vx]
//               [--duration s] [--stand] [--ramp s] [--stiffness k] --out DIR
// Defaults reproduce the spec's experiments: the force builds up over --ramp (4 s), and a
// standing leader tracks its reference with damping only (K = 0, Fig. 6: the CoM must lean
// against the pull, which a stiffness back to the start position would resist).
#include <algorithm>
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
      const char* v = next();
      if (!v || std::sscanf(v, "%lf,%lf,%lf", &fx, &fy, &fz) != 3) return usage();
    } else if (a == "--velocity") {
      const char* v = next();
      if (!v) return usage();
      vx = std::atof(v);
    } else if (a == "--duration") {
      const char* v = next();
      if (!v) return usage();
      duration = std::atof(v);
    } else if (a == "--ramp") {
      const char* v = next();
      if (!v) return usage();
      ramp_s = std::atof(v);
      if (!(ramp_s >= 0)) return usage();
    } else if (a == "--stiffness") {
      const char* v = next();
      if (!v) return usage();
      stiffness = std::atof(v);
      if (!(stiffness >= 0)) return usage();
    } else if (a == "--stand") {
      stand = true;
    } else if (a == "--out") {
      const char* v = next();
      if (!v) return usage();
      out = v;
    } else {
      return usage();
    }
  }
  std::map<std::string, w::Mode> modes = {{"standard", w::Mode::kStandard},
                                          {"leader", w::Mode::kLeader},
                                          {"leader_wrench", w::Mode::kLeaderWithWrench},
                                          {"follower", w::Mode::kFollower}};
  if (!modes.count(mode_s) || out.empty() || !(duration > 0)) return usage();
  const w::Mode mode = modes[mode_s];
  ::mkdir(out.c_str(), 0755);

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
               "status\n");
  for (const auto& s : log.samples) {
    const auto& r = s.ref;
    const bool has_next = r.next_step_count > 0;
    std::fprintf(csv, "%.3f,%.6f,%.6f,%.4f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%s,%.6f,%.6f,%.4f,%.6f,%.6f,%.4f,%s,%.6f,%.6f,"
                 "%.6f,%.6f,%.6f,%.3f,%.3f,%.3f,%s\n",
                 static_cast<double>(r.stamp_us) * 1e-6, r.com_pos.x(), r.com_pos.y(), r.com_pos.z(), r.com_vel.x(),
                 r.com_vel.y(), r.com_acc.x(), r.com_acc.y(), r.zmp.x(), r.zmp.y(), s.zmp_margin, w::to_string(r.phase),
                 r.left_foot.x, r.left_foot.y, r.left_foot.yaw, r.right_foot.x, r.right_foot.y, r.right_foot.yaw,
                 has_next ? w::to_string(r.next_steps[0].foot) : "none", has_next ? r.next_steps[0].pose.x : 0.0,
                 has_next ? r.next_steps[0].pose.y : 0.0, r.swing.pos.x(), r.swing.pos.y(), r.swing.pos.z(),
                 s.force.x(), s.force.y(), s.force.z(), w::to_string(r.plan_status));
  }
  std::fclose(csv);

  // Summary.
  const auto& first = log.samples.front().ref;
  const auto& last = log.samples.back().ref;
  const double mean_v = (last.com_pos.x() - first.com_pos.x()) / duration;
  double min_margin = 1e9;
  for (const auto& s : log.samples) min_margin = std::min(min_margin, s.zmp_margin);
  std::map<std::string, int> counts;
  std::vector<double> micros;
  int max_it = 0;
  for (const auto& p : log.plans) {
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
  std::fprintf(js, "  \"velocity_ref\": %.4f,\n  \"mean_velocity\": %.6f,\n  \"min_zmp_margin\": %.6f,\n",
               sc.velocity.x(), mean_v, min_margin);
  std::fprintf(js, "  \"final_com\": [%.6f, %.6f],\n  \"status_counts\": {", last.com_pos.x(), last.com_pos.y());
  bool firstc = true;
  for (const auto& kv : counts) {
    std::fprintf(js, "%s\"%s\": %d", firstc ? "" : ", ", kv.first.c_str(), kv.second);
    firstc = false;
  }
  std::fprintf(js, "},\n  \"plans\": %zu,\n  \"max_qp_iterations\": %d,\n", log.plans.size(), max_it);
  std::fprintf(js, "  \"tick_us\": {\"median\": %.2f, \"p99\": %.2f, \"max\": %.2f}\n}\n", percentile(micros, 0.5),
               percentile(micros, 0.99), micros.empty() ? 0.0 : *std::max_element(micros.begin(), micros.end()));
  std::fclose(js);
  std::printf("wrote %s and %s\n", csv_path.c_str(), json_path.c_str());
  return 0;
}

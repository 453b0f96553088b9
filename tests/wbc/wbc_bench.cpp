// One whole-body tick of the firmware robot (JVRC-1): kinematics/dynamics, QP assembly,
// warm-started solve, integration. Two cases: double support holding an object with both hands
// (hold_DS, eq. 49) and single support (LSS, eq. 45).
//
//   wbc_bench                          Google Benchmark: median/p99/max per tick as counters [us]
//   wbc_bench --ticks N {ds|ss}        N ticks of one case after warm-up, for
//       valgrind --tool=callgrind --toggle-collect='*WholeBodyController*update*' wbc_bench --ticks 200 ds
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <vector>

#include <benchmark/benchmark.h>

#include "fw/wbc/robot_wbc.hpp"

using namespace cocarry;
using namespace cocarry::wbc;
using Vec3 = Eigen::Vector3d;
using Controller = RobotController<double>;

namespace {

struct Case {
  model::RobotModel<double> model;
  model::RobotData<double> data;
  Controller wbc;
  Controller::References ref;
  Vec3 c0 = Vec3::Zero();
  Vec3 swing0 = Vec3::Zero();
  bool single = false;
  int k = 0;

  bool init(bool single_support) {
    single = single_support;
    WbcSettings<double> s;
    model::RobotModel<double>::ConfigVector q0;
    if (!ok(model::build_robot_model(model)) || !ok(robot_default_settings(s)) ||
        !ok(robot_standing_configuration(model, data, q0)) || !ok(wbc.configure(model, s, q0))) {
      return false;
    }
    ref.posture = q0.tail<Controller::kNj>();
    model::forward_kinematics(model, data, q0);
    model::update_frame_placements(model, data);
    ref.torso_R = data.oRf[s.torso_frame];
    for (int i = 0; i < 2; ++i) {
      ref.grasp[i].R = data.oRf[s.grasp_frame[i]];
      ref.grasp[i].p = data.opf[s.grasp_frame[i]];
    }
    const Vec3 left = data.opf[s.foot_frame[0]];
    swing0 = data.opf[s.foot_frame[1]];
    model::center_of_mass(model, data, q0);
    c0 = data.com;
    ref.com = c0;
    wbc.set_state(WbcState::kHoldDoubleSupport);
    if (single) {
      // Move the CoM over the left sole in 2 s, then lift the right foot.
      const Vec3 c1(left.x(), left.y(), c0.z());
      const double T = 2.0, pi = 3.141592653589793;
      wbc.set_state(WbcState::kDoubleSupport);
      for (int i = 1; i <= 500; ++i) {
        const double t = std::min(i * 0.005, T);
        ref.com = c0 + (0.5 - 0.5 * std::cos(pi * t / T)) * (c1 - c0);
        ref.com_vel = (i * 0.005 < T ? 0.5 * pi / T * std::sin(pi * t / T) : 0.0) * (c1 - c0);
        ref.com_acc.setZero();
        if (wbc.update(ref).status != WbcStatus::kOk) return false;
      }
      c0 = c1;
      ref.com_vel.setZero();
      wbc.set_state(WbcState::kLeftSingleSupport);
    }
    for (int i = 0; i < 200; ++i) tick();  // warm-up: the warm start is in steady state
    return true;
  }

  // References move every tick (CoM sway / swing foot up-down), so every tick is a real solve.
  WbcStatus tick() {
    const double t = 0.005 * k++, w = 2.0 * 3.141592653589793 * 0.5;
    ref.com = c0 + Vec3(0.01 * std::sin(w * t), 0.005 * std::sin(w * t), 0.0);
    ref.com_vel = Vec3(0.01 * w * std::cos(w * t), 0.005 * w * std::cos(w * t), 0.0);
    ref.com_acc = Vec3(-0.01 * w * w * std::sin(w * t), -0.005 * w * w * std::sin(w * t), 0.0);
    if (single) {
      const double h = 0.015 * (1.0 - std::cos(w * t));
      ref.swing_pos = swing0 + Vec3(0, 0, h);
      ref.swing_vel = Vec3(0, 0, 0.015 * w * std::sin(w * t));
      ref.swing_acc = Vec3(0, 0, 0.015 * w * w * std::cos(w * t));
    }
    return wbc.update(ref).status;
  }
};

Case& the_case() {
  static auto* c = new Case();  // ~2 MB
  return *c;
}

void run(benchmark::State& state, bool single) {
  Case& c = the_case();
  if (!c.init(single)) {
    state.SkipWithError("set-up failed");
    return;
  }
  // Wall time per tick, and the thread's CPU time per tick (free of preemption on a shared VM).
  std::vector<double> us, cpu_us;
  us.reserve(200000);
  cpu_us.reserve(200000);
  auto thread_cpu = [] {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) * 1e-3;
  };
  int failures = 0, iterations = 0;
  for (auto _ : state) {
    const double c0 = thread_cpu();
    const auto t0 = std::chrono::steady_clock::now();
    failures += c.tick() == WbcStatus::kOk ? 0 : 1;
    const auto t1 = std::chrono::steady_clock::now();
    cpu_us.push_back(thread_cpu() - c0);
    const double d = std::chrono::duration<double>(t1 - t0).count();
    state.SetIterationTime(d);
    us.push_back(d * 1e6);
    iterations += c.wbc.output().qp_info.iterations;
  }
  std::sort(us.begin(), us.end());
  std::sort(cpu_us.begin(), cpu_us.end());
  auto pct = [](const std::vector<double>& x, double p) {
    return x[static_cast<std::size_t>(p * static_cast<double>(x.size() - 1))];
  };
  state.counters["median_us"] = pct(us, 0.5);
  state.counters["p99_us"] = pct(us, 0.99);
  state.counters["max_us"] = us.back();
  state.counters["cpu_median_us"] = pct(cpu_us, 0.5);
  state.counters["cpu_p99_us"] = pct(cpu_us, 0.99);
  state.counters["cpu_max_us"] = cpu_us.back();
  state.counters["qp_failures"] = failures;
  state.counters["qp_iter_mean"] = static_cast<double>(iterations) / static_cast<double>(us.size());
}

void BM_WbcTickHoldDoubleSupport(benchmark::State& state) { run(state, false); }
void BM_WbcTickSingleSupport(benchmark::State& state) { run(state, true); }
BENCHMARK(BM_WbcTickHoldDoubleSupport)->UseManualTime()->Iterations(4000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WbcTickSingleSupport)->UseManualTime()->Iterations(4000)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 4 && std::strcmp(argv[1], "--ticks") == 0) {
    const int n = std::atoi(argv[2]);
    Case& c = the_case();
    if (!c.init(std::strcmp(argv[3], "ss") == 0)) return 1;
    int failures = 0;
    for (int i = 0; i < n; ++i) failures += c.tick() == WbcStatus::kOk ? 0 : 1;
    std::printf("%d ticks (%s), %d failures\n", n, argv[3], failures);
    return failures == 0 ? 0 : 2;
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

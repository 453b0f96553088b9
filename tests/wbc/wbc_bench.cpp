// One whole-body tick of the firmware robot (JVRC-1). Four cases:
//   WbcTickHoldDoubleSupport  bare controller: kinematics/dynamics, QP assembly, warm-started
//                             solve, integration; holding with both hands in DS (eq. 49)
//   WbcTickSingleSupport      bare controller, LSS (eq. 45), swing foot moving
//   WholeBodyTickHoldDS       the firmware tick (estim + stabilizer + controller), eq. 49
//   WholeBodyTickSingleSupport the firmware tick in LSS with the stabilizer's step adjustment
// References move every tick, so every tick is a real solve. Reported per tick: wall and thread
// CPU time median / p99 / max, the FIRST timed tick separately (cold caches after set-up), the
// index of the slowest tick, minor page faults and involuntary context switches inside timed
// ticks, user-mode instructions per tick where the VM exposes a PMU, and the QP's active-set
// changes per tick (warm start: 0 in these cases, see active_constraints).
//
//   wbc_bench                                Google Benchmark, counters in us
//   wbc_bench --ticks N {ds|ss|tick|tickss}  N ticks of one case after set-up and warm-up, for
//       valgrind --tool=callgrind --toggle-collect='*WholeBodyController*update*' wbc_bench --ticks 200 ds
//       valgrind --tool=callgrind --toggle-collect='*WholeBodyTick*update*' wbc_bench --ticks 200 tick
#include <linux/perf_event.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <vector>

#include <benchmark/benchmark.h>

#include "fw/wbc/robot_wbc.hpp"
#include "tests/wbc/tick_rig.hpp"

using namespace cocarry;
using namespace cocarry::wbc;
using Vec3 = Eigen::Vector3d;
using Controller = RobotController<double>;

namespace {

constexpr double kPi = 3.141592653589793;

struct BareCase {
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
    k = 0;
    WbcSettings<double> s;
    model::RobotModel<double>::ConfigVector q0;
    if (!ok(model::build_robot_model(model)) || !ok(robot_default_settings(s)) ||
        !ok(robot_standing_configuration(model, data, q0)) || !ok(wbc.configure(model, s, q0))) {
      return false;
    }
    ref = Controller::References{};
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
    if (!ok(wbc.set_state(WbcState::kHoldDoubleSupport))) return false;
    if (single) {
      // Move the CoM over the left sole in 2 s, then lift the right foot.
      const Vec3 c1(left.x(), left.y(), c0.z());
      const double T = 2.0;
      if (!ok(wbc.set_state(WbcState::kDoubleSupport))) return false;
      for (int i = 1; i <= 500; ++i) {
        const double t = std::min(i * 0.005, T);
        ref.com = c0 + (0.5 - 0.5 * std::cos(kPi * t / T)) * (c1 - c0);
        ref.com_vel = (i * 0.005 < T ? 0.5 * kPi / T * std::sin(kPi * t / T) : 0.0) * (c1 - c0);
        ref.com_acc.setZero();
        if (wbc.update(ref).status != WbcStatus::kOk) return false;
      }
      c0 = c1;
      ref.com_vel.setZero();
      if (!ok(wbc.set_state(WbcState::kLeftSingleSupport))) return false;
    }
    for (int i = 0; i < 200; ++i) {  // warm-up: the warm start is in steady state
      if (tick() != WbcStatus::kOk) return false;
    }
    return true;
  }

  WbcStatus tick() {
    const double t = 0.005 * k++, w = 2.0 * kPi * 0.5;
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
  const qp::Info& qp_info() const { return wbc.output().qp_info; }
};

/// The firmware tick on the kinematic loop (sensors synthesised from the model state, outside
/// the timed region).
struct TickCase {
  testing::TickRig<double> rig;
  bool single = false;
  int k = 0;
  Vec3 swing0 = Vec3::Zero();

  bool init(bool single_support) {
    single = single_support;
    k = 0;
    if (!ok(rig.init([](TickSettings<double>& s) {
          s.stabilizer.zmp_gain = 0.3;
          s.stabilizer.step_gain = 1.0;
        }))) {
      return false;
    }
    if (single) {
      // CoM over the left sole in 2 s (DS), then left single support.
      const Vec3 c1(rig.ref.left_foot.x, rig.ref.left_foot.y, rig.c0.z());
      const Vec3 c0 = rig.c0;
      const double T = 2.0;
      for (int i = 1; i <= 500; ++i) {
        const double t = std::min(i * 0.005, T);
        rig.ref.com_pos = c0 + (0.5 - 0.5 * std::cos(kPi * t / T)) * (c1 - c0);
        rig.ref.com_vel = (i * 0.005 < T ? 0.5 * kPi / T * std::sin(kPi * t / T) : 0.0) * (c1 - c0);
        rig.ref.zmp = rig.ref.com_pos.head<2>();
        if (rig.step(WbcState::kDoubleSupport).wbc_status != WbcStatus::kOk) return false;
      }
      rig.c0 = c1;
      swing0 = Vec3(rig.ref.right_foot.x, rig.ref.right_foot.y, 0.0);
      rig.ref.phase = wpg::SupportPhase::kLeftSingleSupport;
      rig.ref.swing.active = true;
      rig.ref.swing.foot = wpg::Foot::kRight;
    }
    for (int i = 0; i < 200; ++i) {
      synthesise();
      if (tick() != WbcStatus::kOk) return false;
    }
    return true;
  }
  void synthesise() {
    const double t = 0.005 * k, w = 2.0 * kPi * 0.5;
    rig.sway(t, 0.01, 0.005, w);
    if (single) {
      rig.ref.swing.pos = swing0 + Vec3(0, 0, 0.015 * (1.0 - std::cos(w * t)));
      rig.ref.swing.vel = Vec3(0, 0, 0.015 * w * std::sin(w * t));
      rig.ref.swing.acc = Vec3(0, 0, 0.015 * w * w * std::cos(w * t));
      rig.ref.swing.phase = 0.5 - 0.5 * std::cos(w * t);
    }
    rig.now_us += 5000;
    rig.synthesise();
    ++k;
  }
  WbcStatus tick() {
    const WbcState s = single ? WbcState::kHoldLeftSingleSupport : WbcState::kHoldDoubleSupport;
    return rig.tick.update(rig.ref, rig.estimate(), rig.manip, s).wbc_status;
  }
  const qp::Info& qp_info() const { return rig.tick.controller().output().qp_info; }
};

BareCase& bare_case() {
  static auto* c = new BareCase();  // ~2 MB
  return *c;
}
TickCase& tick_case() {
  static auto* c = new TickCase();  // ~3 MB
  return *c;
}

double thread_cpu_us() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) * 1e-3;
}

/// User-mode retired instructions of this thread (perf_event_open; -1 when not permitted).
int open_instruction_counter() {
  perf_event_attr a{};
  a.type = PERF_TYPE_HARDWARE;
  a.size = sizeof(a);
  a.config = PERF_COUNT_HW_INSTRUCTIONS;
  a.exclude_kernel = 1;
  a.exclude_hv = 1;
  return static_cast<int>(syscall(SYS_perf_event_open, &a, 0, -1, -1, 0));
}
std::uint64_t read_counter(int fd) {
  std::uint64_t v = 0;
  if (fd < 0 || read(fd, &v, sizeof(v)) != static_cast<ssize_t>(sizeof(v))) return 0;
  return v;
}

struct Faults {
  long minor = 0, involuntary = 0;
};
Faults faults_now() {
  rusage u{};
  getrusage(RUSAGE_THREAD, &u);
  return {u.ru_minflt, u.ru_nivcsw};
}

template <typename Case, typename Before>
void measure(benchmark::State& state, Case& c, Before before) {
  // Preallocated and touched: no page fault of the recording itself.
  std::vector<double> us(200000, 0.0), cpu_us(200000, 0.0), instr(200000, 0.0);
  std::size_t n = 0;
  static const int counter_fd = open_instruction_counter();
  int failures = 0, changes = 0, changes_max = 0, reused = 0;
  long minor_faults = 0, switches = 0;
  double active = 0;
  for (auto _ : state) {
    before(c);
    const Faults f0 = faults_now();
    const std::uint64_t i0 = read_counter(counter_fd);
    const double c0 = thread_cpu_us();
    const auto t0 = std::chrono::steady_clock::now();
    failures += c.tick() == WbcStatus::kOk ? 0 : 1;
    const auto t1 = std::chrono::steady_clock::now();
    const double c1 = thread_cpu_us();
    const std::uint64_t i1 = read_counter(counter_fd);
    const Faults f1 = faults_now();
    const double d = std::chrono::duration<double>(t1 - t0).count();
    state.SetIterationTime(d);
    if (n < us.size()) {
      us[n] = d * 1e6;
      cpu_us[n] = c1 - c0;
      instr[n] = static_cast<double>(i1 - i0);
      ++n;
    }
    minor_faults += f1.minor - f0.minor;
    switches += f1.involuntary - f0.involuntary;
    const qp::Info& info = c.qp_info();
    changes += info.iterations;
    changes_max = std::max(changes_max, info.iterations);
    reused += info.active_set_reused ? 1 : 0;
    active += info.active_constraints;
  }
  if (n == 0) return;
  const double first = us[0], first_cpu = cpu_us[0];
  const std::size_t slowest = static_cast<std::size_t>(std::max_element(us.begin(), us.begin() + n) - us.begin());
  // Instructions of the slowest tick next to the median and maximum count: a deterministic code
  // path shows the same count in its slowest tick (the time went elsewhere: VM, cache, sibling).
  const double instr_slowest = instr[slowest];
  std::vector<double> w(us.begin(), us.begin() + n), cpu(cpu_us.begin(), cpu_us.begin() + n),
      ins(instr.begin(), instr.begin() + n);
  std::sort(w.begin(), w.end());
  std::sort(cpu.begin(), cpu.end());
  std::sort(ins.begin(), ins.end());
  auto pct = [](const std::vector<double>& x, double p) {
    return x[static_cast<std::size_t>(p * static_cast<double>(x.size() - 1))];
  };
  const double dn = static_cast<double>(n);
  state.counters["median_us"] = pct(w, 0.5);
  state.counters["p99_us"] = pct(w, 0.99);
  state.counters["max_us"] = w.back();
  state.counters["cpu_median_us"] = pct(cpu, 0.5);
  state.counters["cpu_p99_us"] = pct(cpu, 0.99);
  state.counters["cpu_max_us"] = cpu.back();
  if (counter_fd >= 0) {  // no PMU in most VMs: the counters are then left out
    state.counters["instr_median"] = pct(ins, 0.5);
    state.counters["instr_max"] = ins.back();
    state.counters["instr_slowest_tick"] = instr_slowest;
  }
  state.counters["first_us"] = first;
  state.counters["first_cpu_us"] = first_cpu;
  state.counters["slowest_tick"] = static_cast<double>(slowest);
  state.counters["minor_faults"] = static_cast<double>(minor_faults);
  state.counters["ctx_switches"] = static_cast<double>(switches);
  state.counters["qp_failures"] = failures;
  // Active-set changes (adds + drops) per solve: the warm start's measure of work.
  state.counters["as_changes_per_tick"] = static_cast<double>(changes) / dn;
  state.counters["as_changes_max"] = changes_max;
  state.counters["as_reused_pct"] = 100.0 * static_cast<double>(reused) / dn;
  state.counters["active_constraints"] = active / dn;
}

/// The same deterministic case (set-up, warm-up, kTicks ticks) run kRepeats times; each tick's
/// cost is its minimum over the runs (the solver benchmark's recipe, applied per tick), so a
/// host-side descheduling of the VM that lands on one run does not count as the tick's cost.
/// Reports median / p99 / max of those per-tick minima.
template <typename Case, typename Before>
void min_of_repeats(benchmark::State& state, Case& c, bool single, Before before) {
  constexpr int kRepeats = 5;
  constexpr std::size_t kTicks = 2000;
  std::vector<double> best(kTicks, 1e30);
  int failures = 0;
  for (auto _ : state) {
    for (int r = 0; r < kRepeats; ++r) {
      if (!c.init(single)) return state.SkipWithError("set-up failed");
      for (std::size_t k = 0; k < kTicks; ++k) {
        before(c);
        const auto t0 = std::chrono::steady_clock::now();
        failures += c.tick() == WbcStatus::kOk ? 0 : 1;
        const auto t1 = std::chrono::steady_clock::now();
        best[k] = std::min(best[k], std::chrono::duration<double>(t1 - t0).count() * 1e6);
      }
    }
  }
  std::vector<double> w = best;
  std::sort(w.begin(), w.end());
  auto pct = [&](double p) { return w[static_cast<std::size_t>(p * static_cast<double>(w.size() - 1))]; };
  state.counters["min5_median_us"] = pct(0.5);
  state.counters["min5_p99_us"] = pct(0.99);
  state.counters["min5_max_us"] = w.back();
  state.counters["min5_first_us"] = best[0];
  state.counters["qp_failures"] = failures;
}

void BM_WbcTickHoldDoubleSupport(benchmark::State& state) {
  BareCase& c = bare_case();
  if (!c.init(false)) return state.SkipWithError("set-up failed");
  measure(state, c, [](BareCase&) {});
}
void BM_WbcTickSingleSupport(benchmark::State& state) {
  BareCase& c = bare_case();
  if (!c.init(true)) return state.SkipWithError("set-up failed");
  measure(state, c, [](BareCase&) {});
}
void BM_WholeBodyTickHoldDS(benchmark::State& state) {
  TickCase& c = tick_case();
  if (!c.init(false)) return state.SkipWithError("set-up failed");
  measure(state, c, [](TickCase& t) { t.synthesise(); });
}
void BM_WholeBodyTickSingleSupport(benchmark::State& state) {
  TickCase& c = tick_case();
  if (!c.init(true)) return state.SkipWithError("set-up failed");
  measure(state, c, [](TickCase& t) { t.synthesise(); });
}
void BM_MinOf5WbcHoldDS(benchmark::State& state) { min_of_repeats(state, bare_case(), false, [](BareCase&) {}); }
void BM_MinOf5WbcSS(benchmark::State& state) { min_of_repeats(state, bare_case(), true, [](BareCase&) {}); }
void BM_MinOf5TickHoldDS(benchmark::State& state) {
  min_of_repeats(state, tick_case(), false, [](TickCase& t) { t.synthesise(); });
}
void BM_MinOf5TickSS(benchmark::State& state) {
  min_of_repeats(state, tick_case(), true, [](TickCase& t) { t.synthesise(); });
}
BENCHMARK(BM_WbcTickHoldDoubleSupport)->UseManualTime()->Iterations(4000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WbcTickSingleSupport)->UseManualTime()->Iterations(4000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WholeBodyTickHoldDS)->UseManualTime()->Iterations(4000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WholeBodyTickSingleSupport)->UseManualTime()->Iterations(4000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MinOf5WbcHoldDS)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MinOf5WbcSS)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MinOf5TickHoldDS)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MinOf5TickSS)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  // Firmware-like memory: every page resident and locked before the first tick (needs
  // CAP_IPC_LOCK or a large RLIMIT_MEMLOCK; reported, not required).
  const bool locked = mlockall(MCL_CURRENT | MCL_FUTURE) == 0;
  std::fprintf(stderr, "mlockall: %s\n", locked ? "ok" : std::strerror(errno));
  if (argc >= 4 && std::strcmp(argv[1], "--ticks") == 0) {
    const int n = std::atoi(argv[2]);
    const bool tick = std::strncmp(argv[3], "tick", 4) == 0;
    const bool ss = std::strcmp(argv[3], "ss") == 0 || std::strcmp(argv[3], "tickss") == 0;
    int failures = 0;
    if (tick) {
      TickCase& c = tick_case();
      if (!c.init(ss)) return 1;
      for (int i = 0; i < n; ++i) {
        c.synthesise();
        failures += c.tick() == WbcStatus::kOk ? 0 : 1;
      }
    } else {
      BareCase& c = bare_case();
      if (!c.init(ss)) return 1;
      for (int i = 0; i < n; ++i) failures += c.tick() == WbcStatus::kOk ? 0 : 1;
    }
    std::printf("%d ticks (%s), %d failures\n", n, argv[3], failures);
    return failures == 0 ? 0 : 2;
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

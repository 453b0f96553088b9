// One WPG tick (condensing update + QP assembly + warm-started solve) per mode over a 40-step
// walk. Reports median / p99 / max [us], QP iterations and heap allocations per tick.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <vector>

#include <benchmark/benchmark.h>

#include "fw/wpg/generator.hpp"
#include "toolchain/alloc_guard/alloc_guard.hpp"

namespace w = cocarry::wpg;

namespace {

/// CPU time of this thread [s]: excludes the time the VM or the scheduler took the core away.
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

w::Wpg<double> g_full;
w::Wpg<double, w::kVarsWithoutWrench> g_compact;

template <typename Gen>
void tick_walks(benchmark::State& state, Gen& g_wpg) {
  const w::Mode mode = static_cast<w::Mode>(state.range(0));
  w::Settings<double> st = w::Settings<double>::for_mode(mode);
  const std::int64_t walk_us = st.initial_double_support_us + 40 * (st.single_support_us + st.double_support_us);
  std::vector<double> us, cpu_us;
  std::vector<int> its;
  std::vector<double> full_us;  // ticks that assembled and factorised H and C (no slot reuse)
  std::uint64_t allocs = 0, ticks = 0;
  int failures = 0;
  std::uint64_t reused = 0;
  w::WpgReference<double> ref;
  std::int64_t t = 0;
  g_wpg.init(st, {0.0, 0.095, 0.0}, {0.0, -0.095, 0.0}, 0);
  for (auto _ : state) {
    if (t > walk_us) {
      t = 0;
      g_wpg.init(st, {0.0, 0.095, 0.0}, {0.0, -0.095, 0.0}, 0);
    }
    w::WpgInput<double> in;
    in.now_us = t;
    in.velocity_ref = Eigen::Vector2d(mode == w::Mode::kFollower ? 0.0 : 0.1, 0.0);
    in.force = Eigen::Vector3d(mode == w::Mode::kFollower ? 20.0 : 0.0, 0.0, mode == w::Mode::kStandard ? 0.0 : -100.0);
    cocarry::testing::AllocationCounter counter;
    const double ca = thread_cpu_s();
    const auto a = std::chrono::steady_clock::now();
    const w::WpgStatus s = g_wpg.plan(in);
    const auto b = std::chrono::steady_clock::now();
    const double cb = thread_cpu_s();
    allocs += counter.allocations();
    cpu_us.push_back((cb - ca) * 1e6);
    ++ticks;
    failures += s != w::WpgStatus::kOk;
    const double dt = std::chrono::duration<double>(b - a).count();
    state.SetIterationTime(dt);
    us.push_back(dt * 1e6);
    its.push_back(g_wpg.info().qp_iterations);
    reused += g_wpg.info().factorisation_reused;
    if (!g_wpg.info().factorisation_reused) full_us.push_back(dt * 1e6);
    for (int i = 0; i < 20; ++i) g_wpg.sample(t + i * w::kTickUs, ref);  // the 5 ms ticks in between
    t += w::kSamplePeriodUs;
  }
  std::sort(us.begin(), us.end());
  std::sort(its.begin(), its.end());
  std::sort(cpu_us.begin(), cpu_us.end());
  state.counters["cpu_median_us"] = cpu_us[cpu_us.size() / 2];
  state.counters["cpu_p99_us"] = cpu_us[static_cast<std::size_t>(0.99 * static_cast<double>(cpu_us.size() - 1))];
  state.counters["cpu_max_us"] = cpu_us.back();
  auto pct = [&](double p) { return us[static_cast<std::size_t>(p * static_cast<double>(us.size() - 1))]; };
  state.counters["median_us"] = pct(0.5);
  state.counters["p99_us"] = pct(0.99);
  state.counters["max_us"] = us.back();
  state.counters["qp_it_median"] = its[its.size() / 2];
  state.counters["qp_it_max"] = its.back();
  state.counters["n"] = g_wpg.info().n;
  state.counters["allocs_per_tick"] = static_cast<double>(allocs) / static_cast<double>(ticks);
  state.counters["failures"] = failures;
  std::sort(full_us.begin(), full_us.end());
  state.counters["full_median_us"] = full_us.empty() ? 0.0 : full_us[full_us.size() / 2];
  state.counters["full_max_us"] = full_us.empty() ? 0.0 : full_us.back();
  state.counters["reused_pct"] = 100.0 * static_cast<double>(reused) / static_cast<double>(ticks);
}

/// The same deterministic 40-step walk run kRepeats times; each tick's cost is its minimum over the
/// runs (the recipe the solver benchmark uses per problem), so a VM preemption that lands on one
/// run does not count as the tick's cost. Reports median / p99 / max of those per-tick minima.
template <typename Gen>
void min_of_repeats(benchmark::State& state, Gen& g_wpg) {
  constexpr int kRepeats = 5;
  const w::Mode mode = static_cast<w::Mode>(state.range(0));
  const w::Settings<double> st = w::Settings<double>::for_mode(mode);
  const std::int64_t walk_us = st.initial_double_support_us + 40 * (st.single_support_us + st.double_support_us);
  const std::size_t n_ticks = static_cast<std::size_t>(walk_us / w::kSamplePeriodUs) + 1;
  std::vector<double> best(n_ticks, 1e30);
  int failures = 0;
  w::WpgReference<double> ref;
  for (auto _ : state) {
    for (int r = 0; r < kRepeats; ++r) {
      g_wpg.init(st, {0.0, 0.095, 0.0}, {0.0, -0.095, 0.0}, 0);
      for (std::size_t k = 0; k < n_ticks; ++k) {
        const std::int64_t t = static_cast<std::int64_t>(k) * w::kSamplePeriodUs;
        w::WpgInput<double> in;
        in.now_us = t;
        in.velocity_ref = Eigen::Vector2d(mode == w::Mode::kFollower ? 0.0 : 0.1, 0.0);
        in.force = Eigen::Vector3d(mode == w::Mode::kFollower ? 20.0 : 0.0, 0.0, mode == w::Mode::kStandard ? 0.0 : -100.0);
        const auto a = std::chrono::steady_clock::now();
        const w::WpgStatus s = g_wpg.plan(in);
        const auto b = std::chrono::steady_clock::now();
        failures += s != w::WpgStatus::kOk;
        best[k] = std::min(best[k], std::chrono::duration<double>(b - a).count() * 1e6);
        for (int i = 0; i < 20; ++i) g_wpg.sample(t + i * w::kTickUs, ref);
      }
    }
  }
  std::vector<double> sorted = best;
  std::sort(sorted.begin(), sorted.end());
  auto pct = [&](double p) { return sorted[static_cast<std::size_t>(p * static_cast<double>(sorted.size() - 1))]; };
  state.counters["ticks"] = static_cast<double>(n_ticks);
  state.counters["min5_median_us"] = pct(0.5);
  state.counters["min5_p99_us"] = pct(0.99);
  state.counters["min5_max_us"] = sorted.back();
  state.counters["failures"] = failures;
}

void BM_WpgTick(benchmark::State& state) { tick_walks(state, g_full); }
void BM_WpgTickMinOf5(benchmark::State& state) { min_of_repeats(state, g_full); }
/// The same ticks on the generator without room for the wrench variables (less memory).
void BM_WpgTickCompact(benchmark::State& state) { tick_walks(state, g_compact); }

}  // namespace

BENCHMARK(BM_WpgTick)->ArgName("mode")->Arg(0)->Arg(1)->Arg(2)->Arg(3)->UseManualTime()->Iterations(3210)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WpgTickMinOf5)->ArgName("mode")->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WpgTickCompact)->ArgName("mode")->Arg(0)->Arg(1)->Arg(3)->UseManualTime()->Iterations(3210)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();

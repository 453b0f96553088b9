// Timing of the dense QP solver on the random problem families of qp_generator.hpp
// (targets and figures: docs/solvers.md "Measured").
// Every figure is the minimum of 5 solves of the same problem (warm cache), statistics over
// 1000 problems, reported as counters: median / p99 / max [us] and iterations.
// Run pinned: taskset -c 1 ./qp_benchmark
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <random>
#include <vector>

#include "solvers/qp/dense_qp.hpp"
#include "tests/solvers/qp_generator.hpp"

namespace {

using namespace cocarry::qp;
using Clock = std::chrono::steady_clock;

constexpr int kProblems = 1000;
constexpr int kRepeats = 5;

using MpcQp = Problem<double, 40, 1, 96>;
using MpcWs = Workspace<double, 40, 1, 96>;
using MpcSol = Solution<double, 40, 1, 96>;
using WbcQp = Problem<double, 88, 12, 200>;
using WbcWs = Workspace<double, 88, 12, 200>;
using WbcSol = Solution<double, 88, 12, 200>;

struct Stats {
  std::vector<double> us;
  std::vector<int> iterations;
  int failures = 0;
};

void report(benchmark::State& state, Stats& s) {
  std::sort(s.us.begin(), s.us.end());
  const auto at = [&](double q) { return s.us[static_cast<std::size_t>(q * static_cast<double>(s.us.size() - 1))]; };
  state.counters["median_us"] = at(0.5);
  state.counters["p99_us"] = at(0.99);
  state.counters["max_us"] = s.us.back();
  double it_sum = 0;
  int it_max = 0;
  for (int it : s.iterations) {
    it_sum += it;
    it_max = std::max(it_max, it);
  }
  state.counters["iter_mean"] = it_sum / static_cast<double>(s.iterations.size());
  state.counters["iter_max"] = it_max;
  state.counters["failures"] = s.failures;
}

template <typename P, typename W, typename Sol>
void cold_sweep(benchmark::State& state, std::uint64_t seed0, int n, int neq, int m) {
  auto problem = std::make_unique<P>();
  auto ws = std::make_unique<W>();
  auto sol = std::make_unique<Sol>();
  Settings settings;
  for (auto _ : state) {
    Stats s;
    for (int i = 0; i < kProblems; ++i) {
      const qptest::GeneratedQp q = qptest::generate_qp(seed0 + static_cast<std::uint64_t>(i), n, neq, m);
      qptest::load_into(q, *problem);
      double best = 1e30;
      Info info;
      for (int r = 0; r < kRepeats; ++r) {
        ws->reset();  // cold: scaling, Cholesky, empty active set
        const auto t0 = Clock::now();
        const QpStatus st = solve(*problem, settings, *ws, *sol, info);
        const auto t1 = Clock::now();
        benchmark::DoNotOptimize(st);
        best = std::min(best, std::chrono::duration<double, std::micro>(t1 - t0).count());
      }
      if (info.status != QpStatus::kOptimal) ++s.failures;
      s.us.push_back(best);
      s.iterations.push_back(info.iterations);
    }
    report(state, s);
  }
}

void BM_MpcCold(benchmark::State& state) { cold_sweep<MpcQp, MpcWs, MpcSol>(state, 100000, 40, 0, 96); }
void BM_WbcCold(benchmark::State& state) { cold_sweep<WbcQp, WbcWs, WbcSol>(state, 300000, 88, 12, 200); }

// Warm sequence: the MPC problem of seed 100000 with fixed H and C; g and the row bounds
// drift by small random steps (g += 0.02 N, d += 0.005 N per tick), solved with the previous
// tick's active set and factorisation (kVectorsOnly). Each tick is timed from the same
// starting workspace kRepeats times (the workspace is restored between repeats).
void BM_MpcWarmDrift(benchmark::State& state) {
  auto problem = std::make_unique<MpcQp>();
  auto ws = std::make_unique<MpcWs>();
  auto saved = std::make_unique<MpcWs>();
  auto sol = std::make_unique<MpcSol>();
  const qptest::GeneratedQp q = qptest::generate_qp(100000, 40, 0, 96);
  for (auto _ : state) {
    qptest::load_into(q, *problem);
    Settings settings;
    settings.warm_start = true;
    Info info;
    ws->reset();
    if (solve(*problem, settings, *ws, *sol, info) != QpStatus::kOptimal) {  // tick 0 (cold)
      state.SkipWithError("the cold solve of tick 0 failed");
      return;
    }
    std::mt19937_64 rng(7);
    std::normal_distribution<double> N(0.0, 1.0);
    Stats s;
    for (int k = 0; k < kProblems; ++k) {
      for (int i = 0; i < problem->n; ++i) problem->g(i) += 0.02 * N(rng);
      for (int i = 0; i < problem->m; ++i) problem->u(i) += 0.005 * N(rng);
      *saved = *ws;
      double best = 1e30;
      for (int r = 0; r < kRepeats; ++r) {
        *ws = *saved;
        const auto t0 = Clock::now();
        const QpStatus st = solve(*problem, settings, *ws, *sol, info, kVectorsOnly);
        const auto t1 = Clock::now();
        benchmark::DoNotOptimize(st);
        best = std::min(best, std::chrono::duration<double, std::micro>(t1 - t0).count());
      }
      if (info.status != QpStatus::kOptimal) ++s.failures;
      s.us.push_back(best);
      s.iterations.push_back(info.iterations);
    }
    report(state, s);
  }
}

// WBC pattern: the problem of seed 300000 with g drifting (g += 0.02 N per tick), solved with
// kAllChanged + warm_start (everything refactorised, the previous active rows re-added), each
// tick timed from the same starting workspace kRepeats times.
void BM_WbcWarmAllChanged(benchmark::State& state) {
  auto problem = std::make_unique<WbcQp>();
  auto ws = std::make_unique<WbcWs>();
  auto saved = std::make_unique<WbcWs>();
  auto sol = std::make_unique<WbcSol>();
  const qptest::GeneratedQp q = qptest::generate_qp(300000, 88, 12, 200);
  for (auto _ : state) {
    qptest::load_into(q, *problem);
    Settings settings;
    settings.warm_start = true;
    Info info;
    ws->reset();
    if (solve(*problem, settings, *ws, *sol, info) != QpStatus::kOptimal) {  // tick 0 (cold)
      state.SkipWithError("the cold solve of tick 0 failed");
      return;
    }
    std::mt19937_64 rng(7);
    std::normal_distribution<double> N(0.0, 1.0);
    Stats s;
    for (int k = 0; k < kProblems / 5; ++k) {
      for (int i = 0; i < problem->n; ++i) problem->g(i) += 0.02 * N(rng);
      *saved = *ws;
      double best = 1e30;
      for (int r = 0; r < kRepeats; ++r) {
        *ws = *saved;
        const auto t0 = Clock::now();
        const QpStatus st = solve(*problem, settings, *ws, *sol, info, kAllChanged);
        const auto t1 = Clock::now();
        benchmark::DoNotOptimize(st);
        best = std::min(best, std::chrono::duration<double, std::micro>(t1 - t0).count());
      }
      if (info.status != QpStatus::kOptimal) ++s.failures;
      s.us.push_back(best);
      s.iterations.push_back(info.iterations);
    }
    report(state, s);
  }
}

// Plain Google Benchmark loop on one problem (seed 100000), cold each time.
void BM_MpcColdOne(benchmark::State& state) {
  auto problem = std::make_unique<MpcQp>();
  auto ws = std::make_unique<MpcWs>();
  auto sol = std::make_unique<MpcSol>();
  qptest::load_into(qptest::generate_qp(100000, 40, 0, 96), *problem);
  Settings settings;
  Info info;
  for (auto _ : state) {
    ws->reset();
    benchmark::DoNotOptimize(solve(*problem, settings, *ws, *sol, info));
  }
  state.counters["iterations"] = info.iterations;
}

}  // namespace

BENCHMARK(BM_MpcCold)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WbcCold)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MpcWarmDrift)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WbcWarmAllChanged)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MpcColdOne)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();

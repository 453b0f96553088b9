// The firmware's full 5 ms tick (board read, estimation, mode, WPG share, whole-body, board write,
// telemetry) with the plant in the loop, per closed-loop scenario. Each scenario runs 5 times in
// lockstep (identical inputs: the same ticks compute the same things); a tick's cost is its
// minimum over the runs, so a descheduled VM does not count (the recipe of the solver, WPG and
// WBC benchmarks). Reports median / p99 / max over the ticks of the active phase, in thread CPU
// time, plus the CPU real-time factor of the whole SIL loop.
#include <algorithm>
#include <cmath>
#include <ctime>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "sim/runner/runner.hpp"

using namespace cocarry;
using namespace cocarry::sim;

namespace {

constexpr int kRuns = 5;

void run_scenario(benchmark::State& state, const char* file, double duration) {
  Scenario sc;
  std::string err;
  if (!load_scenario(std::string(COCARRY_SIM_SCENARIO_DIR) + "/" + file, sc, err)) {
    state.SkipWithError(err.c_str());
    return;
  }
  sc.duration = duration;
  const long ticks = std::lround(duration / 0.005);
  std::vector<double> best(static_cast<std::size_t>(ticks), 1e300);
  std::vector<char> active(static_cast<std::size_t>(ticks), 0);
  double rtf = 0;
  for (auto _ : state) {
    for (int run = 0; run < kRuns; ++run) {
      auto r = Runner::create(sc, err);
      if (!r) {
        state.SkipWithError(err.c_str());
        return;
      }
      FirmwareLoop& f = *r->firmware();
      timespec a{}, b{};
      clock_gettime(CLOCK_THREAD_CPUTIME_ID, &a);
      for (long k = 0; k < ticks; ++k) {
        r->tick();
        app::TelemetryRecord rec;
        while (ok(f.app().telemetry().pop(rec))) {
        }
        double ns = 0;
        for (int i = 0; i < exec::kTaskCount; ++i) ns += static_cast<double>(f.last_task_ns(static_cast<exec::TaskId>(i)));
        const std::size_t kk = static_cast<std::size_t>(k);
        best[kk] = std::min(best[kk], 1e-3 * ns);
        active[kk] = f.app().phase() == app::Phase::kActive;
      }
      clock_gettime(CLOCK_THREAD_CPUTIME_ID, &b);
      const double cpu = static_cast<double>(b.tv_sec - a.tv_sec) + 1e-9 * static_cast<double>(b.tv_nsec - a.tv_nsec);
      rtf = std::max(rtf, duration / cpu);
    }
  }
  std::vector<double> v;
  for (std::size_t k = 0; k < best.size(); ++k)
    if (active[k]) v.push_back(best[k]);
  if (v.empty()) {
    state.SkipWithError("the firmware never became active");
    return;
  }
  std::sort(v.begin(), v.end());
  auto at = [&](double q) { return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5))]; };
  state.counters["tick_us_median"] = at(0.5);
  state.counters["tick_us_p99"] = at(0.99);
  state.counters["tick_us_max"] = v.back();
  state.counters["sil_rtf_cpu"] = rtf;
}

}  // namespace

BENCHMARK_CAPTURE(run_scenario, stand_push, "stand_push.yaml", 10.0)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(run_scenario, fig8, "fig8.yaml", 14.0)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(run_scenario, fig6, "fig6.yaml", 10.0)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(run_scenario, follow_partner, "follow_partner.yaml", 20.0)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(run_scenario, lead_partner, "lead_partner.yaml", 20.0)->Iterations(1)->Unit(benchmark::kSecond);

BENCHMARK_MAIN();

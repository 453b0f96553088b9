// Real-time factor of the SIL plant (docs/sim.md "Benchmark"): JVRC-1 standing, bending, and holding a box with
// the partner, for several solver settings, each over a 10 s scenario run through the lockstep
// runner (SIL board codecs included, they cost < 1 % of a step). Accuracy counters per setting:
// foot creep over the run [mm], ankle F/T sum error vs the weight carried [%], and for carrying
// the wrist error vs the object's statics [%].
//   bench_sim_rtf --benchmark_repetitions=3
#include <benchmark/benchmark.h>

#include <cmath>

#include "sim/runner/runner.hpp"

using namespace cocarry::sim;

namespace {

const char* kStand = "duration: 10\ncontroller: {kind: posture_hold}\n";
const char* kBend =
    "duration: 10\ncontroller:\n  kind: posture_hold\n  start: 0.5\n  ramp: 3.0\n  target: {R_HIP_P: -0.8, L_HIP_P: -0.8, R_KNEE: 1.2, L_KNEE: 1.2,"
    " R_ANKLE_P: -0.55, L_ANKLE_P: -0.55, WAIST_P: 0.4, R_SHOULDER_P: -0.6, L_SHOULDER_P: -0.6}\n";
const char* kCarry =
    "duration: 10\nrobot:\n  posture: {R_SHOULDER_P: 0.0, L_SHOULDER_P: 0.0, R_SHOULDER_R: 0.0, L_SHOULDER_R: 0.0,"
    " R_ELBOW_P: -1.57, L_ELBOW_P: -1.57}\nobject:\n  kind: box\n  mass: 5.0\n  grasp: {type: hands}\n"
    "human:\n  behaviour: hold\ncontroller: {kind: posture_hold}\n";

void run_case(benchmark::State& state, const char* yaml) {
  Scenario sc;
  std::string err;
  if (!parse_scenario(yaml, "bench.yaml", sc, err)) {
    state.SkipWithError(err.c_str());
    return;
  }
  sc.plant.solver_iterations = static_cast<int>(state.range(0));
  sc.plant.residual_threshold = state.range(1) > 0 ? std::pow(10.0, -static_cast<double>(state.range(1))) : 0.0;
  if (state.range(2)) sc.plant.limit_activation_margin = -1;  // all 32 limit constraints every step
  sc.gravity_compensation = state.range(3) != 0;               // posture hold with static compensation
  sc.plant.articulated_warmstart = state.range(4) != 0;        // warm-started multibody contact rows
  RunSummary s;
  for (auto _ : state) {
    state.PauseTiming();
    auto r = Runner::create(sc, err);
    state.ResumeTiming();
    s = r->run(RunOptions{}, nullptr);
    state.PauseTiming();
    r.reset();
    state.ResumeTiming();
  }
  state.counters["rtf_wall"] = s.real_time_factor;
  state.counters["rtf_cpu"] = s.cpu_real_time_factor;
  state.counters["us_per_step_cpu"] = s.cpu_us_per_plant_step;
  state.counters["foot_creep_mm"] = s.max_foot_drift_mm;
  state.counters["ankle_err_pct"] = s.ankle_error_pct;
  state.counters["fell"] = s.fell ? 1 : 0;
  if (s.object_weight > 0)
    state.counters["wrist_err_pct"] = 100.0 * std::abs(-s.wrist_fz_sum + s.human_force_mean[2] - s.object_weight) / s.object_weight;
}

void settings(benchmark::internal::Benchmark* b) {
  // {solver iterations, early-exit threshold 10^-k (0 = off), all limits always in the solver,
  //  gravity-compensating posture hold, articulated warm starting}
  b->Args({50, 0, 1, 0, 0});  // the straightforward reference setup (50 cold iterations)
  for (int it : {10, 20, 30, 50}) b->Args({it, 0, 0, 0, 0});
  for (int it : {10, 15, 20}) b->Args({it, 0, 0, 0, 1});
  b->Args({20, 0, 0, 1, 0});
  b->Args({50, 6, 0, 0, 0});
  b->Args({50, 8, 0, 0, 0});
  b->Args({20, 8, 0, 0, 0});
  b->Args({50, 8, 0, 0, 1});
  b->ArgNames({"iters", "exit_1e-k", "all_limits", "gcomp", "warm"})->Iterations(1)->Unit(benchmark::kSecond);
}

void BM_Standing(benchmark::State& s) { run_case(s, kStand); }
void BM_Bending(benchmark::State& s) { run_case(s, kBend); }
void BM_CarryingWithPartner(benchmark::State& s) { run_case(s, kCarry); }

}  // namespace

BENCHMARK(BM_Standing)->Apply(settings);
BENCHMARK(BM_Bending)->Apply(settings);
BENCHMARK(BM_CarryingWithPartner)->Apply(settings);
BENCHMARK_MAIN();

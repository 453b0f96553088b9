// Google Benchmark of the firmware robot's algorithms (JVRC-1: 32 joints + floating base,
// nv = 38, compile-time sizes, double). Reference (docs/model.md "Performance"): Pinocchio 3.7 on the same reduced
// model. Also a deterministic mode for instruction counts under callgrind:
//   bench_model count <kernel> <calls>      (see count_instructions.sh)
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>

#include "fw/model/robot.hpp"
#include "tests/model/random_state.hpp"

namespace {

using namespace cocarry::model;
using Mdl = RobotModel<double>;
using Dat = RobotData<double>;

Mdl g_model;
Dat g_data;
Dat::Matrix6xNv g_J;
Mdl::ConfigVector g_q;
Mdl::TangentVector g_v, g_a;

void setup() {
  static bool done = false;
  if (done) return;
  if (build_robot_model(g_model) != cocarry::Status::kOk) std::abort();
  std::mt19937 rng(1);
  g_q = testing::random_configuration(g_model, rng);
  g_v = testing::random_tangent(g_model, rng);
  g_a = testing::random_tangent(g_model, rng);
  done = true;
}

constexpr int kFoot = robot::frames::kRightFoot;

// One kernel per Pinocchio reference figure.
void k_fk_q() { forward_kinematics(g_model, g_data, g_q); }
void k_fk_qva() { forward_kinematics(g_model, g_data, g_q, g_v, g_a); }
void k_joint_jacobians() { compute_joint_jacobians(g_model, g_data, g_q); }
void k_com_vel() { center_of_mass(g_model, g_data, g_q, g_v); }
void k_com_jacobian() { com_jacobian(g_model, g_data, g_q); }
void k_crba() { crba(g_model, g_data, g_q); }
void k_rnea() { rnea(g_model, g_data, g_q, g_v, g_a); }
void k_nle() { nonlinear_effects(g_model, g_data, g_q, g_v); }
void k_gravity() { gravity_torques(g_model, g_data, g_q); }
// Extras used by the controller.
void k_frames() {
  forward_kinematics(g_model, g_data, g_q);
  update_frame_placements(g_model, g_data);
}
void k_frame_jacobian() { frame_jacobian(g_model, g_data, kFoot, ReferenceFrame::kWorldAligned, g_J); }
void k_bias() { benchmark::DoNotOptimize(frame_bias_acceleration(g_model, g_data, kFoot, ReferenceFrame::kWorldAligned)); }

struct Kernel {
  const char* name;
  void (*fn)();
};
const Kernel kKernels[] = {{"fk_q", k_fk_q},
                           {"fk_qva", k_fk_qva},
                           {"joint_jacobians", k_joint_jacobians},
                           {"com_vel", k_com_vel},
                           {"com_jacobian", k_com_jacobian},
                           {"crba", k_crba},
                           {"rnea", k_rnea},
                           {"nle", k_nle},
                           {"gravity", k_gravity},
                           {"fk_all_frames", k_frames},
                           {"frame_jacobian_foot", k_frame_jacobian},
                           {"frame_bias_acc_foot", k_bias}};

void run_kernel(benchmark::State& state, void (*fn)()) {
  setup();
  forward_kinematics(g_model, g_data, g_q, g_v);  // frame_jacobian / bias need current kinematics
  for (auto _ : state) {
    fn();
    benchmark::ClobberMemory();
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && !std::strcmp(argv[1], "count")) {
    setup();
    forward_kinematics(g_model, g_data, g_q, g_v);
    const long calls = std::atol(argv[3]);
    for (const Kernel& k : kKernels) {
      if (std::strcmp(k.name, argv[2]) != 0) continue;
      for (long i = 0; i < calls; ++i) {
        k.fn();
        benchmark::ClobberMemory();
      }
      return 0;
    }
    std::fprintf(stderr, "unknown kernel %s\n", argv[2]);
    return 2;
  }
  for (const Kernel& k : kKernels) benchmark::RegisterBenchmark(k.name, run_kernel, k.fn);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

// Cost of one read + one write of the whole robot (controller end), and of the plant's end.
// SIL/JVRC-1: 44 command frames out, 44 status + 4 F/T + 1 IMU frames in per cycle.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>

#include "boards/bus/crc32c.hpp"
#include "boards/bus/frames.hpp"
#include "boards/sil/lockstep_link.hpp"
#include "boards/sil/plant_port.hpp"
#include "boards/sil/sil_board.hpp"

namespace cocarry::sil {
namespace {

struct Setup {
  LockstepLink link;
  SilBoard board{link.controller_end()};
  PlantPort plant{link.plant_end()};
  PlantCommands cmd;
  PlantSensors sensors;
  hal::SensorFrame s;
  hal::CommandFrame c;
  Setup() {
    c.n_joints = kJvrcModelJoints;
    c.power_on = true;
    for (int i = 0; i < kJvrcModelJoints; ++i) {
      c.joints[i].mode = hal::ControlMode::kPosition;
      c.joints[i].servo_on = true;
      c.joints[i].kp = 500.0;
    }
    for (const bus::JointSpec& j : kJvrcJointTable) {
      if (j.model_index != bus::kHeldByBoard) c.joints[j.model_index].q_ref = 0.5 * (j.lower + j.upper);
    }
    if (board.write(c) != Status::kOk) std::abort();  // the benchmark must time the accepting path
    link.to_plant().clear();
    sensors.accel[2] = 9.81;
  }
};

void BM_ControllerWrite(benchmark::State& st) {
  auto x = std::make_unique<Setup>();
  for (auto _ : st) {
    benchmark::DoNotOptimize(x->board.write(x->c));
    x->link.to_plant().clear();
  }
}
BENCHMARK(BM_ControllerWrite);

void BM_ControllerRead(benchmark::State& st) {
  auto x = std::make_unique<Setup>();
  for (auto _ : st) {
    st.PauseTiming();
    x->plant.send_sensors(x->sensors);  // fill the queue with one cycle of sensor frames
    st.ResumeTiming();
    if (x->board.read(x->s) != Status::kOk) st.SkipWithError("read not ok");
  }
}
BENCHMARK(BM_ControllerRead);

void BM_ControllerReadPlusWrite(benchmark::State& st) {
  auto x = std::make_unique<Setup>();
  for (auto _ : st) {
    st.PauseTiming();
    x->plant.send_sensors(x->sensors);
    x->link.to_plant().clear();
    st.ResumeTiming();
    benchmark::DoNotOptimize(x->board.read(x->s));
    benchmark::DoNotOptimize(x->board.write(x->c));
  }
}
BENCHMARK(BM_ControllerReadPlusWrite);

void BM_PlantCycle(benchmark::State& st) {
  auto x = std::make_unique<Setup>();
  for (auto _ : st) {
    st.PauseTiming();
    x->board.write(x->c);
    st.ResumeTiming();
    x->plant.receive_commands(x->cmd);
    x->plant.send_sensors(x->sensors);
    st.PauseTiming();
    x->link.to_controller().clear();
    st.ResumeTiming();
  }
}
BENCHMARK(BM_PlantCycle);

void BM_Crc32c36Bytes(benchmark::State& st) {
  std::uint8_t b[36] = {1, 2, 3};
  for (auto _ : st) {
    benchmark::DoNotOptimize(bus::crc32c(b, 32));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Crc32c36Bytes);

}  // namespace
}  // namespace cocarry::sil

BENCHMARK_MAIN();

// Deterministic cost of the board's read and write: run under callgrind, which counts the
// instructions inside the two measured_* functions (exactly repeatable, unlike wall clock):
//   valgrind --tool=callgrind --toggle-collect='*measured_read*' --toggle-collect='*measured_write*' \
//            boards_cycle_cost
// Build without -march=native (valgrind does not decode AVX-512).
// `boards_cycle_cost --timing 100000` instead times every read + write with CLOCK_MONOTONIC and
// prints median / p99 / p99.9 / max (wall clock on this non-RT machine: a figure, not a test).
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>
#include <memory>

#include "boards/sil/sil_board.hpp"
#include "boards/sil/lockstep_link.hpp"
#include "boards/sil/plant_port.hpp"
#include "boards/sil/sil_board.hpp"

namespace {

using namespace cocarry;

struct Plant {
  explicit Plant(bus::FrameLink& l) : port(l) {}
  sil::PlantPort port;
  sil::PlantCommands cmd;
  sil::PlantSensors sensors;
  static void step(void* self) {
    Plant& p = *static_cast<Plant*>(self);
    p.port.receive_commands(p.cmd);
    for (int i = 0; i < sil::kJvrcBusJoints; ++i) p.sensors.joints[i].q = p.cmd.joints[i].q_ref;
    p.sensors.accel[2] = 9.81;
    p.port.send_sensors(p.sensors);
  }
};

__attribute__((noinline)) Status measured_read(sil::SilBoard& b, hal::SensorFrame& s) { return b.read(s); }
__attribute__((noinline)) Status measured_write(sil::SilBoard& b, const hal::CommandFrame& c) { return b.write(c); }

}  // namespace

std::int64_t now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

int main(int argc, char** argv) {
  const bool timing = argc > 2 && std::strcmp(argv[1], "--timing") == 0;
  const int kCycles = timing ? std::atoi(argv[2]) : 100;
  std::vector<std::int64_t> read_ns, write_ns, both_ns;
  auto link = std::make_unique<sil::LockstepLink>();
  auto board = std::make_unique<sil::SilBoard>(link->controller_end());
  auto plant = std::make_unique<Plant>(link->plant_end());
  auto s = std::make_unique<hal::SensorFrame>();
  auto c = std::make_unique<hal::CommandFrame>();
  link->set_plant_step(&Plant::step, plant.get());
  c->n_joints = sil::kJvrcModelJoints;
  c->power_on = true;
  for (const bus::JointSpec& j : sil::kJvrcJointTable) {
    if (j.model_index == bus::kHeldByBoard) continue;
    hal::JointCommand& jc = c->joints[j.model_index];
    jc.q_ref = 0.5 * (j.lower + j.upper);
    jc.kp = 500.0;
    jc.kd = 5.0;
    jc.mode = hal::ControlMode::kPosition;
    jc.servo_on = true;
  }
  int ok = 0;
  for (int k = 0; k < kCycles; ++k) {
    const std::int64_t t0 = now_ns();
    ok += measured_write(*board, *c) == Status::kOk ? 1 : 0;
    const std::int64_t t1 = now_ns();
    board->wait_next_frame();
    const std::int64_t t2 = now_ns();
    ok += measured_read(*board, *s) == Status::kOk ? 1 : 0;
    const std::int64_t t3 = now_ns();
    if (timing) {
      write_ns.push_back(t1 - t0);
      read_ns.push_back(t3 - t2);
      both_ns.push_back(t1 - t0 + t3 - t2);
    }
  }
  if (timing) {
    auto report = [](const char* name, std::vector<std::int64_t>& v) {
      std::sort(v.begin(), v.end());
      auto at = [&](double q) { return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))]; };
      std::printf("%-12s median %6lld ns  p99 %6lld ns  p99.9 %7lld ns  max %8lld ns\n", name,
                  static_cast<long long>(at(0.5)), static_cast<long long>(at(0.99)),
                  static_cast<long long>(at(0.999)), static_cast<long long>(v.back()));
    };
    report("write", write_ns);
    report("read", read_ns);
    report("read+write", both_ns);
  }
  std::printf("%d cycles, %d ok calls (expect %d), frames_ok %u\n", kCycles, ok, 2 * kCycles,
              s->health.frames_ok);
  return ok == 2 * kCycles ? 0 : 1;
}

// Deterministic cost of the board's read and write: run under callgrind, which counts the
// instructions inside the two measured_* functions (exactly repeatable, unlike wall clock):
//   valgrind --tool=callgrind --toggle-collect='*measured_read*' --toggle-collect='*measured_write*' \
//            boards_cycle_cost
// Build without -march=native (valgrind does not decode AVX-512).
#include <cstdio>
#include <memory>

#include "boards/hrp4/hrp4_board.hpp"
#include "boards/sil/lockstep_link.hpp"
#include "boards/sil/plant_port.hpp"
#include "boards/sil/sil_board.hpp"

namespace {

using namespace cocarry;

struct Plant {
  explicit Plant(hrp4::FrameLink& l) : port(l) {}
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

int main() {
  constexpr int kCycles = 100;
  auto link = std::make_unique<sil::LockstepLink>();
  auto board = std::make_unique<sil::SilBoard>(link->controller_end());
  auto plant = std::make_unique<Plant>(link->plant_end());
  auto s = std::make_unique<hal::SensorFrame>();
  auto c = std::make_unique<hal::CommandFrame>();
  link->set_plant_step(&Plant::step, plant.get());
  c->n_joints = sil::kJvrcModelJoints;
  c->power_on = true;
  for (const hrp4::JointSpec& j : sil::kJvrcJointTable) {
    if (j.model_index == hrp4::kHeldByBoard) continue;
    hal::JointCommand& jc = c->joints[j.model_index];
    jc.q_ref = 0.5 * (j.lower + j.upper);
    jc.kp = 500.0;
    jc.kd = 5.0;
    jc.mode = hal::ControlMode::kPosition;
    jc.servo_on = true;
  }
  int ok = 0;
  for (int k = 0; k < kCycles; ++k) {
    ok += measured_write(*board, *c) == Status::kOk ? 1 : 0;
    board->wait_next_frame();
    ok += measured_read(*board, *s) == Status::kOk ? 1 : 0;
  }
  std::printf("%d cycles, %d ok calls (expect %d), frames_ok %u\n", kCycles, ok, 2 * kCycles,
              s->health.frames_ok);
  return ok == 2 * kCycles ? 0 : 1;
}

// A whole-robot read + write cycle (controller and plant ends) allocates nothing.
#include <gtest/gtest.h>

#include <memory>

#include "boards/sil/lockstep_link.hpp"
#include "boards/sil/plant_port.hpp"
#include "boards/sil/sil_board.hpp"
#include "toolchain/alloc_guard/alloc_guard.hpp"

namespace cocarry::sil {
namespace {

struct Plant {
  explicit Plant(bus::FrameLink& l) : port(l) {}
  PlantPort port;
  PlantCommands cmd;
  PlantSensors sensors;
  static void step(void* self) {
    Plant& p = *static_cast<Plant*>(self);
    p.port.receive_commands(p.cmd);
    for (int i = 0; i < kJvrcBusJoints; ++i) p.sensors.joints[i].q = p.cmd.joints[i].q_ref;
    p.port.send_sensors(p.sensors);
  }
};

TEST(BoardsNoAlloc, ReadWriteCycleAndFaultPathsDoNotAllocate) {
  ASSERT_TRUE(cocarry::testing::interposer_active());
  auto link = std::make_unique<LockstepLink>();
  auto board = std::make_unique<SilBoard>(link->controller_end());
  auto plant = std::make_unique<Plant>(link->plant_end());
  auto s = std::make_unique<hal::SensorFrame>();
  auto c = std::make_unique<hal::CommandFrame>();
  link->set_plant_step(&Plant::step, plant.get());
  c->n_joints = kJvrcModelJoints;
  c->power_on = true;
  for (int i = 0; i < kJvrcModelJoints; ++i) {
    c->joints[i].mode = hal::ControlMode::kPosition;
    c->joints[i].servo_on = true;
    c->joints[i].kp = 100.0;
  }
  Status w = Status::kNotReady, r = Status::kNotReady, bad = Status::kOk;
  cocarry::testing::NoAllocScope guard;
  for (int k = 0; k < 50; ++k) {
    w = board->write(*c);
    board->wait_next_frame();
    r = board->read(*s);
  }
  c->joints[0].kp = -1.0;  // the rejection path too
  bad = board->write(*c);
  const std::uint64_t allocations = guard.allocations();
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(w, Status::kOk);
  EXPECT_EQ(r, Status::kOk);
  EXPECT_EQ(bad, Status::kOutOfRange);
}

}  // namespace
}  // namespace cocarry::sil

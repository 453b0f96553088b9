// SilBoard + PlantPort over the lockstep link: the plant API the Bullet plant uses, with a toy
// plant (each joint a unit inertia driven by the decoded PD law, integrated at 1 kHz).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "boards/sil/lockstep_link.hpp"
#include "boards/sil/plant_port.hpp"
#include "boards/sil/sil_board.hpp"

namespace cocarry::sil {
namespace {

struct ToyPlant {
  explicit ToyPlant(bus::FrameLink& link) : port(link) {}
  PlantPort port;
  PlantCommands cmd;
  PlantSensors sensors;
  Status last_rx = Status::kNotReady;
  int steps = 0;

  static void step(void* self) {
    ToyPlant& p = *static_cast<ToyPlant*>(self);
    p.last_rx = p.port.receive_commands(p.cmd);
    const double dt = 0.001;
    for (int k = 0; k < 5; ++k) {  // 5 x 1 ms per 5 ms bus frame
      for (int i = 0; i < kJvrcBusJoints; ++i) {
        const PlantJointCommand& c = p.cmd.joints[i];
        PlantJointState& s = p.sensors.joints[i];
        double tau = 0.0;
        if (c.servo_on && c.mode == hal::ControlMode::kPosition) {
          tau = c.kp * (c.q_ref - s.q) + c.kd * (c.qdot_ref - s.qdot) + c.tau_ff;
        }
        s.tau = tau;
        s.qdot += dt * tau;  // unit inertia
        s.q += dt * s.qdot;
      }
    }
    p.sensors.accel[2] = 9.81;
    p.sensors.ft[hal::sensor_index(hal::ForceSensor::kLeftWrist)][2] = -25.0;  // left wrist: 2.5 kg hanging
    p.port.send_sensors(p.sensors);
    ++p.steps;
  }
};

struct SilTest : ::testing::Test {
  std::unique_ptr<LockstepLink> link = std::make_unique<LockstepLink>();
  std::unique_ptr<SilBoard> board = std::make_unique<SilBoard>(link->controller_end());
  std::unique_ptr<ToyPlant> plant = std::make_unique<ToyPlant>(link->plant_end());
  hal::SensorFrame s;
  hal::CommandFrame c;

  void SetUp() override {
    link->set_plant_step(&ToyPlant::step, plant.get());
    c.n_joints = kJvrcModelJoints;
    c.power_on = true;
    for (int i = 0; i < kJvrcModelJoints; ++i) {
      c.joints[i].kp = 400.0;  // critically damped for unit inertia: kd = 2 sqrt(kp)
      c.joints[i].kd = 40.0;
      c.joints[i].mode = hal::ControlMode::kPosition;
      c.joints[i].servo_on = true;
    }
  }
};

TEST_F(SilTest, BoardSatisfiesTheHalConcept) { EXPECT_TRUE(hal::is_board_v<SilBoard>); }

TEST_F(SilTest, ClosedLoopThroughTheBusConvergesLikeTheContinuousPd) {
  const int knee = 3, l_elbow = 28;  // model order
  c.joints[knee].q_ref = 0.8;
  c.joints[l_elbow].q_ref = -1.0;
  for (int k = 0; k < 200; ++k) {  // 1 s
    board->wait_next_frame();
    board->read(s);
    ASSERT_EQ(board->write(c), Status::kOk);
  }
  EXPECT_EQ(board->read(s), Status::kOk);
  EXPECT_TRUE(s.all_valid);
  // critically damped, wn = 20 rad/s: after ~1 s the error is e^-20 (1 + 20) ~ 4e-8 of the step
  EXPECT_NEAR(s.joints[knee].q, 0.8, 1e-4);
  EXPECT_NEAR(s.joints[l_elbow].q, -1.0, 1e-4);
  EXPECT_NEAR(s.joints[0].q, 0.0, 1e-4);
  // fingers: held by the board at 0 with hold gains, not part of the model frame
  const int thumb = jvrc_bus_index("L_UTHUMB");
  EXPECT_NEAR(plant->cmd.joints[thumb].kp, 10.0, 0.05);
  EXPECT_NEAR(plant->cmd.joints[thumb].q_ref, 0.0, 1e-5);
  EXPECT_EQ(s.n_joints, 32);
  EXPECT_NEAR(s.ft[hal::sensor_index(hal::ForceSensor::kLeftWrist)].wrench[2], -25.0, 1e-3);
  EXPECT_NEAR(s.imu.accel[2], 9.81, 1e-5);
  EXPECT_EQ(plant->port.health().crc_errors, 0u);
  EXPECT_EQ(s.health.frames_lost, 0u);
  EXPECT_EQ(s.health.frames_ok, 200u * (44u + 5u)) << "range " << s.health.range_errors << " dup " << s.health.duplicates << " crc " << s.health.crc_errors << " plant range " << plant->port.health().range_errors;
}

TEST_F(SilTest, PlantIndexingIsUrdfOrderAndModelOrderSkipsFingers) {
  c.joints[25].q_ref = 0.3;  // model 25 = L_SHOULDER_P, bus (URDF) index 31
  for (int k = 0; k < 3; ++k) {
    board->write(c);
    board->wait_next_frame();
  }
  EXPECT_EQ(jvrc_bus_index("L_SHOULDER_P"), 31);
  EXPECT_NEAR(plant->cmd.joints[31].q_ref, 0.3, 1e-5);
  EXPECT_EQ(plant->last_rx, Status::kOk);
}

TEST_F(SilTest, PlantSeesMissingCommandsAsStale) {
  board->write(c);
  board->wait_next_frame();
  EXPECT_EQ(plant->last_rx, Status::kOk);
  board->wait_next_frame();  // the controller did not write this frame
  EXPECT_EQ(plant->last_rx, Status::kStale);
  EXPECT_FALSE(plant->cmd.joints[0].fresh);
  EXPECT_TRUE(plant->cmd.joints[0].received);  // the last command is kept
}

TEST_F(SilTest, UnrepresentablePlantValuesAreNotSent) {
  board->write(c);
  board->wait_next_frame();
  plant->sensors.joints[0].q = NAN;
  link->set_plant_step(nullptr, nullptr);
  EXPECT_EQ(plant->port.send_sensors(plant->sensors), Status::kOutOfRange);
  EXPECT_EQ(plant->port.health().range_errors, 1u);
}

}  // namespace
}  // namespace cocarry::sil

// SIL over UDP loopback between two processes: the plant runs in a forked child.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <memory>

#include "boards/sil/plant_port.hpp"
#include "boards/sil/sil_board.hpp"
#include "boards/sil/udp_link.hpp"

namespace cocarry::sil {
namespace {

/// Child process: an ideal-servo plant answering every command datagram until 1 s of silence.
[[noreturn]] void run_plant(std::uint16_t plant_port, std::uint16_t controller_port) {
  auto link = std::make_unique<UdpPlantLink>();
  if (link->open(plant_port, controller_port) != Status::kOk) _exit(2);
  auto port = std::make_unique<PlantPort>(*link);
  auto cmd = std::make_unique<PlantCommands>();
  auto sensors = std::make_unique<PlantSensors>();
  sensors->accel[2] = 9.81;
  int answered = 0;
  for (;;) {
    if (!link->wait_commands(hal::Nanoseconds{answered == 0 ? 3'000'000'000 : 1'000'000'000})) {
      _exit(answered > 0 ? 0 : 3);
    }
    port->receive_commands(*cmd);
    for (int i = 0; i < kJvrcBusJoints; ++i) {
      if (cmd->joints[i].received) sensors->joints[i].q = cmd->joints[i].q_ref;
    }
    port->send_sensors(*sensors);
    ++answered;
  }
  _exit(0);
}

TEST(SilUdp, TwoProcessesExchangeFramesOverLoopback) {
  auto port = std::make_unique<UdpBusPort>();
  ASSERT_EQ(port->open(0, 0, hal::Nanoseconds{200'000'000}), Status::kOk);
  // the plant binds a free port we pick by opening and closing a probe socket
  auto probe = std::make_unique<UdpPlantLink>();
  ASSERT_EQ(probe->open(0, 0), Status::kOk);
  const std::uint16_t plant_port = probe->local_port();
  probe.reset();
  constexpr int kFrames = 100;
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) run_plant(plant_port, port->local_port());

  port->set_plant_port(plant_port);
  auto board = std::make_unique<SilBoard>(*port);
  auto s = std::make_unique<hal::SensorFrame>();
  auto c = std::make_unique<hal::CommandFrame>();
  c->n_joints = kJvrcModelJoints;
  c->power_on = true;
  for (int i = 0; i < kJvrcModelJoints; ++i) {
    c->joints[i].mode = hal::ControlMode::kPosition;
    c->joints[i].servo_on = true;
    c->joints[i].kp = 100.0;
  }
  c->joints[3].q_ref = 0.7;  // R_KNEE
  // handshake: the child may not have bound its socket yet when the first datagram leaves
  bool up = false;
  int attempts = 0;
  for (; attempts < 20 && !up; ++attempts) {
    ASSERT_EQ(board->write(*c), Status::kOk);
    up = board->wait_next_frame() == Status::kOk;
  }
  ASSERT_TRUE(up);
  // A handshake write that timed out may still be answered late (a slow child under qemu): drain
  // those answers (until one 200 ms timeout) so every frame below answers its own command.
  if (attempts > 1) {
    while (board->wait_next_frame() == Status::kOk) {
    }
  }
  board->read(*s);
  int ok = 0;
  Status last = Status::kNotReady;
  for (int k = 0; k < kFrames; ++k) {
    c->joints[21].q_ref = -0.001 * k;  // R_ELBOW_P ramps
    ASSERT_EQ(board->write(*c), Status::kOk);
    if (board->wait_next_frame() != Status::kOk) break;
    last = board->read(*s);
    ok += last == Status::kOk ? 1 : 0;
  }
  int wstatus = 0;
  waitpid(child, &wstatus, 0);
  ASSERT_TRUE(WIFEXITED(wstatus));
  EXPECT_EQ(WEXITSTATUS(wstatus), 0);
  EXPECT_EQ(ok, kFrames);
  EXPECT_EQ(last, Status::kOk);
  EXPECT_NEAR(s->joints[3].q, 0.7, 1e-5);
  EXPECT_NEAR(s->joints[21].q, -0.001 * (kFrames - 1), 1e-5);
  EXPECT_NEAR(s->imu.accel[2], 9.81, 1e-5);
  EXPECT_EQ(s->health.crc_errors + s->health.length_errors + s->health.header_errors, 0u);
}

TEST(SilUdp, SilentPlantTimesOut) {
  auto port = std::make_unique<UdpBusPort>();
  ASSERT_EQ(port->open(0, 9, hal::Nanoseconds{20'000'000}), Status::kOk);  // nobody on port 9
  auto board = std::make_unique<SilBoard>(*port);
  EXPECT_EQ(board->wait_next_frame(), Status::kTimeout);
  EXPECT_EQ(board->missed_frames(), 1u);
  hal::SensorFrame s;
  EXPECT_EQ(board->read(s), Status::kNotReady);
}

TEST(SilUdp, LateControllerCountsPiledUpFramesAsMissedAndKeepsTheNewest) {
  // Both ends in this process: the plant sends three cycles before the controller waits once.
  auto port = std::make_unique<UdpBusPort>();
  auto link = std::make_unique<UdpPlantLink>();
  ASSERT_EQ(port->open(0, 0, hal::Nanoseconds{200'000'000}), Status::kOk);
  ASSERT_EQ(link->open(0, port->local_port()), Status::kOk);
  port->set_plant_port(link->local_port());
  auto board = std::make_unique<SilBoard>(*port);
  auto plant = std::make_unique<PlantPort>(*link);
  auto sensors = std::make_unique<PlantSensors>();
  for (int k = 1; k <= 3; ++k) {
    sensors->joints[jvrc_bus_index("R_KNEE")].q = 0.1 * k;
    ASSERT_EQ(plant->send_sensors(*sensors), Status::kOk);
  }
  ASSERT_EQ(board->wait_next_frame(), Status::kOk);
  EXPECT_EQ(board->missed_frames(), 2u);
  hal::SensorFrame s;
  EXPECT_EQ(board->read(s), Status::kOk);
  EXPECT_NEAR(s.joints[3].q, 0.3, 1e-5);  // the newest cycle's value
  EXPECT_EQ(s.health.frames_ok, 3u * (44u + 5u));
  EXPECT_EQ(s.health.duplicates + s.health.frames_lost, 0u);
}

TEST(DatagramReader, SplitsFramesAndHandsOverGarbageWhole) {
  std::uint8_t d[100] = {};
  bus::ImuMsg m;
  m.address = 0x70;
  const std::size_t n = bus::encode(m, d, sizeof d);
  std::size_t len = n + bus::encode(m, d + n, sizeof d - n);
  d[len++] = 0xA5;  // a stray header byte + unknown type
  d[len++] = 0x77;
  d[len++] = 0x00;
  DatagramReader r;
  r.load(d, len);
  std::uint8_t f[64];
  EXPECT_EQ(r.next(f, sizeof f), bus::kImuSize);
  EXPECT_EQ(r.next(f, sizeof f), bus::kImuSize);
  EXPECT_EQ(r.next(f, sizeof f), 3u);
  EXPECT_EQ(r.next(f, sizeof f), 0u);
}

}  // namespace
}  // namespace cocarry::sil

// Joint servo model: PD law, torque and velocity limits, latency, encoder quantisation.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/plant/servo_bank.hpp"

using namespace cocarry::sim;

namespace {
ServoSettings one_group(double kp, double kd, double tmax) {
  ServoSettings s;
  s.groups = {{"", {kp, kd, tmax}}};
  return s;
}
JointCommand target(double q) {
  JointCommand c;
  c.q_ref = {q};
  return c;
}
}  // namespace

TEST(SimServo, PdLawAndTorqueLimit) {
  ServoBank s({"J"}, {100.0}, one_group(100.0, 2.0, 30.0));
  s.set_reference({0.0});
  s.command(target(0.1));
  std::vector<double> tau;
  // Reference jumps by 0.1 (vmax*dt = 0.1 allows it in one step): tau = 100*0.1 + 2*(0.1/0.001 - 0.5) clipped.
  s.compute({0.0}, {0.5}, 0.001, tau);
  EXPECT_DOUBLE_EQ(tau[0], 30.0);
  s.compute({0.09}, {0.5}, 0.001, tau);  // reference settled: 100*0.01 + 2*(0 - 0.5)
  EXPECT_NEAR(tau[0], 1.0 - 1.0, 1e-12);
  s.compute({0.2}, {0.0}, 0.001, tau);
  EXPECT_DOUBLE_EQ(tau[0], -10.0);
}

TEST(SimServo, ReferenceSlewsAtTheVelocityLimit) {
  ServoBank s({"J"}, {2.0}, one_group(100.0, 0.0, 1e9));
  s.set_reference({0.0});
  s.command(target(1.0));
  std::vector<double> tau;
  for (int i = 0; i < 100; ++i) s.compute({0.0}, {0.0}, 0.001, tau);
  EXPECT_NEAR(s.reference()[0], 0.2, 1e-12);  // 100 ms at 2 rad/s
  EXPECT_NEAR(tau[0], 100.0 * 0.2 + 0.0, 1e-9);
}

TEST(SimServo, LatencyDelaysCommandsByWholeTicks) {
  ServoSettings st = one_group(10.0, 0.0, 1e9);
  st.latency_ticks = 2;
  ServoBank s({"J"}, {1e3}, st);
  s.set_reference({0.0});
  std::vector<double> tau;
  s.command(target(1.0));
  s.compute({0.0}, {0.0}, 0.001, tau);
  EXPECT_DOUBLE_EQ(tau[0], 0.0);
  s.command(target(2.0));
  s.compute({0.0}, {0.0}, 0.001, tau);
  EXPECT_DOUBLE_EQ(tau[0], 0.0);
  s.command(target(3.0));  // now the first command (1.0) is applied
  s.compute({0.0}, {0.0}, 0.001, tau);
  EXPECT_DOUBLE_EQ(tau[0], 10.0);
}

TEST(SimServo, EncoderQuantisationAndServoOff) {
  ServoSettings st = one_group(1000.0, 0.0, 1e9);
  st.encoder_resolution = 2 * M_PI / (1 << 18);
  ServoBank s({"J"}, {1e3}, st);
  const double q = 0.123456789;
  const double e = s.encoder(q);
  EXPECT_LE(std::abs(e - q), st.encoder_resolution / 2);
  EXPECT_NEAR(std::fmod(e / st.encoder_resolution, 1.0), 0.0, 1e-6);
  JointCommand c = target(1.0);
  c.servo_on = {0};
  s.set_reference({0.0});
  s.command(c);
  std::vector<double> tau;
  s.compute({0.0}, {3.0}, 0.001, tau);
  EXPECT_DOUBLE_EQ(tau[0], 0.0);
}

TEST(SimServo, BusGainsOverrideGroupGains) {
  ServoBank s({"J"}, {1e3}, one_group(1000.0, 0.0, 1e9));
  JointCommand c = target(0.5);
  c.kp = {10.0};
  c.kd = {1.0};
  c.qd_ref = {0.0};
  s.set_reference({0.5});
  s.command(c);
  std::vector<double> tau;
  s.compute({0.0}, {2.0}, 0.001, tau);
  EXPECT_NEAR(tau[0], 10.0 * 0.5 - 1.0 * 2.0, 1e-12);
}

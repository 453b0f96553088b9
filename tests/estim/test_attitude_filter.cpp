// IMU -> attitude: static tilts and a constant yaw rate against their closed-form attitude.
#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "fw/estim/attitude_filter.hpp"

using namespace cocarry;
using namespace cocarry::estim;
using Vec3 = Eigen::Vector3d;

namespace {
// Specific force of a static IMU with roll r, pitch p: g R^T e_z = g (-sin p, sin r cos p, cos r cos p).
Vec3 static_accel(double r, double p) {
  return 9.81 * Vec3(-std::sin(p), std::sin(r) * std::cos(p), std::cos(r) * std::cos(p));
}
ImuSample<double> imu(const Vec3& gyro, const Vec3& acc, std::uint64_t t) {
  ImuSample<double> s;
  s.gyro = gyro;
  s.accel = acc;
  s.stamp_us = t;
  return s;
}
}  // namespace

TEST(Attitude, StaticTiltConvergesToTheAccelerometerTilt) {
  AttitudeSettings<double> cfg;
  cfg.init_from_accel = false;  // start upright: the correction alone must bring the tilt
  cfg.accel_gain = 2.0;
  AttitudeFilter<double> f;
  ASSERT_EQ(f.configure(cfg, Eigen::Quaterniond::Identity()), Status::kOk);
  const double roll = 0.1, pitch = -0.2;
  for (int k = 0; k <= 2000; ++k) {  // 10 s at 5 ms, time constant 0.5 s
    const auto t = static_cast<std::uint64_t>(k) * 5000;
    ASSERT_EQ(f.update(imu(Vec3::Zero(), static_accel(roll, pitch), t), t).status, Status::kOk);
  }
  const Vec3 rpy = roll_pitch_yaw(f.output().orientation);
  EXPECT_NEAR(rpy(0), roll, 1e-6);
  EXPECT_NEAR(rpy(1), pitch, 1e-6);
  // Yaw is unobservable from gravity: the shortest-arc correction may leave a small heading
  // offset, which roll/pitch (ZYX) do not depend on. The gravity direction itself must match.
  const Vec3 g_body = f.output().orientation.conjugate() * Vec3::UnitZ();
  EXPECT_LT((g_body - static_accel(roll, pitch).normalized()).norm(), 1e-6);
}

TEST(Attitude, InitialisesFromTheFirstAccelSample) {
  AttitudeFilter<double> f;
  ASSERT_EQ(f.configure(AttitudeSettings<double>{}, Eigen::Quaterniond::Identity()), Status::kOk);
  f.update(imu(Vec3::Zero(), static_accel(-0.3, 0.25), 10), 10);
  const Vec3 rpy = roll_pitch_yaw(f.output().orientation);
  EXPECT_NEAR(rpy(0), -0.3, 1e-12);
  EXPECT_NEAR(rpy(1), 0.25, 1e-12);
}

TEST(Attitude, ConstantYawRateIntegratesExactly) {
  AttitudeFilter<double> f;
  ASSERT_EQ(f.configure(AttitudeSettings<double>{}, Eigen::Quaterniond::Identity()), Status::kOk);
  for (int k = 0; k <= 400; ++k) {  // 2 s at 0.5 rad/s about the (vertical) base z axis
    const auto t = static_cast<std::uint64_t>(k) * 5000;
    f.update(imu(Vec3(0, 0, 0.5), static_accel(0, 0), t), t);
  }
  const Vec3 rpy = roll_pitch_yaw(f.output().orientation);
  EXPECT_NEAR(rpy(2), 1.0, 1e-9);
  EXPECT_NEAR(rpy(0), 0.0, 1e-9);
}

TEST(Attitude, ImpactAccelerationIsIgnoredAndBadSamplesHold) {
  AttitudeFilter<double> f;
  ASSERT_EQ(f.configure(AttitudeSettings<double>{}, Eigen::Quaterniond::Identity()), Status::kOk);
  f.update(imu(Vec3::Zero(), static_accel(0, 0), 0), 0);
  // A 2 g impact along x would tilt the estimate if used: it must be ignored (gyro only).
  const auto& e = f.update(imu(Vec3::Zero(), Vec3(19.62, 0, 9.81), 5000), 5000);
  EXPECT_FALSE(e.accel_used);
  EXPECT_NEAR(e.orientation.angularDistance(Eigen::Quaterniond::Identity()), 0.0, 1e-15);

  const Eigen::Quaterniond held = f.output().orientation;
  EXPECT_EQ(f.update(imu(Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0), static_accel(0, 0), 10000), 10000).status,
            Status::kInvalidInput);
  // The default range is the firmware target's gyro rating (JVRC-1 SIL: 35 rad/s).
  EXPECT_EQ(AttitudeSettings<double>{}.gyro_limit, 35.0);
  const double beyond = 1.2 * AttitudeSettings<double>{}.gyro_limit;
  EXPECT_EQ(f.update(imu(Vec3(beyond, 0, 0), static_accel(0, 0), 10000), 10000).status, Status::kOutOfRange);
  EXPECT_EQ(f.update(imu(Vec3(1, 0, 0), static_accel(0, 0), 10000), 40000).status, Status::kStale);
  EXPECT_EQ(f.update(imu(Vec3(1, 0, 0), static_accel(0, 0), 5000), 5000).status, Status::kStale);  // repeated stamp
  EXPECT_TRUE(f.output().orientation.coeffs().isApprox(held.coeffs()));
}

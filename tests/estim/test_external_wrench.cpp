// Wrist F/T -> CoM wrench, checked against wrenches computed by hand for known poses.
#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "fw/estim/external_wrench.hpp"

using namespace cocarry;
using namespace cocarry::estim;
using Vec3 = Eigen::Vector3d;

namespace {
FramePose<double> pose(const Eigen::Matrix3d& R, const Vec3& p) {
  FramePose<double> f;
  f.rotation = R;
  f.position = p;
  return f;
}
WrenchSample<double> sample(const Vec3& f, const Vec3& n, std::uint64_t t) {
  WrenchSample<double> s;
  s.force = f;
  s.torque = n;
  s.stamp_us = t;
  return s;
}
ExternalWrenchSettings<double> no_hands() {
  ExternalWrenchSettings<double> s;
  s.n_sensors = 2;
  return s;
}
}  // namespace

TEST(ExternalWrench, PureForceAtKnownPoseMapsToCoMWrench) {
  ExternalWrenchEstimator<double> est;
  ASSERT_EQ(est.configure(no_hands()), Status::kOk);
  // Right sensor rotated 90 deg about z: sensor x = world y. A 10 N push along sensor x is
  // 10 N along world y, applied at (0.3, -0.2, 1.0); the CoM is at (0, 0, 0.8).
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()).toRotationMatrix();
  WrenchSample<double> s[2] = {sample(Vec3(10, 0, 0), Vec3::Zero(), 100), sample(Vec3::Zero(), Vec3::Zero(), 100)};
  FramePose<double> p[2] = {pose(Rz, Vec3(0.3, -0.2, 1.0)), pose(Eigen::Matrix3d::Identity(), Vec3(0.3, 0.2, 1.0))};
  const auto& out = est.update(s, p, Vec3(0, 0, 0.8), 100);
  ASSERT_EQ(out.status, Status::kOk);
  // f = (0, 10, 0); n = r x f with r = (0.3, -0.2, 0.2): (-0.2*0 - 0.2*10, 0.2*0 - 0.3*0, 0.3*10 - 0) = (-2, 0, 3)
  EXPECT_NEAR(out.h_ext(0), 0.0, 1e-12);
  EXPECT_NEAR(out.h_ext(1), 10.0, 1e-12);
  EXPECT_NEAR(out.h_ext(2), 0.0, 1e-12);
  EXPECT_NEAR(out.h_ext(3), -2.0, 1e-12);
  EXPECT_NEAR(out.h_ext(4), 0.0, 1e-12);
  EXPECT_NEAR(out.h_ext(5), 3.0, 1e-12);
}

TEST(ExternalWrench, TwoHandsHoldingObjectWeightAndSensorTorque) {
  ExternalWrenchEstimator<double> est;
  ASSERT_EQ(est.configure(no_hands()), Status::kOk);
  // Each hand carries 25 N downward (sensor frames aligned with world), hands at y = +-0.2,
  // x = 0.35 in front of the CoM at the same height; the left sensor also reads a 1 N m torque
  // about world y. Hand-computed: f = (0,0,-50); n_x = sum(y f_z) = 0.2*-25 + -0.2*-25 = 0;
  // n_y = sum(-x f_z) + 1 = 0.35*25*2 + 1 = 18.5; n_z = 0.
  WrenchSample<double> s[2] = {sample(Vec3(0, 0, -25), Vec3(0, 1, 0), 5), sample(Vec3(0, 0, -25), Vec3::Zero(), 5)};
  FramePose<double> p[2] = {pose(Eigen::Matrix3d::Identity(), Vec3(0.35, 0.2, 0.8)),
                            pose(Eigen::Matrix3d::Identity(), Vec3(0.35, -0.2, 0.8))};
  const auto& out = est.update(s, p, Vec3(0, 0, 0.8), 5);
  EXPECT_NEAR(out.h_ext(2), -50.0, 1e-12);
  EXPECT_NEAR(out.h_ext(3), 0.0, 1e-12);
  EXPECT_NEAR(out.h_ext(4), 18.5, 1e-12);
  EXPECT_NEAR(out.h_ext(5), 0.0, 1e-12);
}

TEST(ExternalWrench, HandWeightIsCompensatedAtAnyOrientation) {
  ExternalWrenchSettings<double> cfg = no_hands();
  cfg.n_sensors = 1;
  cfg.compensation[0].distal_mass = 0.5;
  cfg.compensation[0].distal_com = Vec3(0, 0, -0.05);
  ExternalWrenchEstimator<double> est;
  ASSERT_EQ(est.configure(cfg), Status::kOk);
  // A free hand (no contact) rotated 30 deg about x: the sensor reads only the hand's weight,
  // F = R^T (0,0,-0.5 g), N = c x F. After compensation the external wrench must vanish.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.5236, Vec3::UnitX()).toRotationMatrix();
  const Vec3 F = R.transpose() * Vec3(0, 0, -0.5 * 9.81);
  WrenchSample<double> s[1] = {sample(F, Vec3(0, 0, -0.05).cross(F), 7)};
  FramePose<double> p[1] = {pose(R, Vec3(0.2, 0.1, 0.9))};
  const auto& out = est.update(s, p, Vec3(0, 0, 0.8), 7);
  EXPECT_LT(out.h_ext.norm(), 1e-12);
}

TEST(ExternalWrench, LoadShareLeavesOnlyThePartnerForce) {
  ExternalWrenchEstimator<double> est;
  ASSERT_EQ(est.configure(no_hands()), Status::kOk);
  // 10 kg object, robot carries half: 49.05 N down split on two hands; the partner pulls 30 N
  // forward (world x), 15 N on each hand.
  ASSERT_EQ(est.set_load_share(10.0, 0.5), Status::kOk);
  const double w = 0.5 * 10.0 * 9.81 / 2;
  WrenchSample<double> s[2] = {sample(Vec3(15, 0, -w), Vec3::Zero(), 9), sample(Vec3(15, 0, -w), Vec3::Zero(), 9)};
  FramePose<double> p[2] = {pose(Eigen::Matrix3d::Identity(), Vec3(0.35, 0.2, 0.9)),
                            pose(Eigen::Matrix3d::Identity(), Vec3(0.35, -0.2, 0.9))};
  const auto& out = est.update(s, p, Vec3(0, 0, 0.8), 9);
  EXPECT_NEAR(out.h_ext(2), -2 * w, 1e-12);  // total keeps the weight (eq. 7)
  EXPECT_NEAR(out.h_partner(0), 30.0, 1e-12);
  EXPECT_NEAR(out.h_partner(2), 0.0, 1e-12);
  // partner moment about the CoM: r = (0.35, +-0.2, 0.1), f = (15,0,0) each: n_y = 0.1*15*2 = 3
  EXPECT_NEAR(out.h_partner(4), 3.0, 1e-12);
  EXPECT_NEAR(out.h_partner(3), 0.0, 1e-12);
  EXPECT_NEAR(out.h_partner(5), 0.0, 1e-12);  // +-0.2 * 15 cancel
}

TEST(ExternalWrench, CapturedLoadIsSubtractedAfterTheHandsMove) {
  ExternalWrenchEstimator<double> est;
  ASSERT_EQ(est.configure(no_hands()), Status::kOk);
  WrenchSample<double> s[2] = {sample(Vec3(0, 0, -20), Vec3(0, 0.5, 0), 1), sample(Vec3(0, 0, -20), Vec3(0, 0.5, 0), 1)};
  FramePose<double> p[2] = {pose(Eigen::Matrix3d::Identity(), Vec3(0.3, 0.2, 0.9)),
                            pose(Eigen::Matrix3d::Identity(), Vec3(0.3, -0.2, 0.9))};
  est.update(s, p, Vec3(0, 0, 0.8), 1);
  ASSERT_EQ(est.capture_load(), Status::kOk);
  // The robot walks: hands and CoM translate by 0.5 m; same load; the partner is passive.
  p[0].position.x() += 0.5;
  p[1].position.x() += 0.5;
  s[0].stamp_us = s[1].stamp_us = 2;
  const auto& out = est.update(s, p, Vec3(0.5, 0, 0.8), 2);
  EXPECT_LT(out.h_partner.norm(), 1e-12);
  EXPECT_NEAR(out.h_ext(2), -40.0, 1e-12);
}

TEST(ExternalWrench, NaNSaturationAndStaleHoldTheLastValidReading) {
  ExternalWrenchEstimator<double> est;
  ASSERT_EQ(est.configure(no_hands()), Status::kOk);
  FramePose<double> p[2] = {pose(Eigen::Matrix3d::Identity(), Vec3(0.3, 0.2, 0.8)),
                            pose(Eigen::Matrix3d::Identity(), Vec3(0.3, -0.2, 0.8))};
  WrenchSample<double> s[2] = {sample(Vec3(5, 0, 0), Vec3::Zero(), 1000), sample(Vec3(5, 0, 0), Vec3::Zero(), 1000)};
  est.update(s, p, Vec3(0, 0, 0.8), 1000);
  ASSERT_NEAR(est.output().h_ext(0), 10.0, 1e-12);

  s[0].force.x() = std::numeric_limits<double>::quiet_NaN();
  s[0].stamp_us = s[1].stamp_us = 6000;
  s[1].force.x() = 7;
  auto out = est.update(s, p, Vec3(0, 0, 0.8), 6000);
  EXPECT_EQ(out.sensor_status[0], Status::kInvalidInput);
  EXPECT_EQ(out.sensor_status[1], Status::kOk);
  EXPECT_EQ(out.status, Status::kInvalidInput);
  EXPECT_NEAR(out.h_ext(0), 5.0 + 7.0, 1e-12);  // left held at 5 N, right fresh 7 N

  // The default range is the firmware target's wrist sensor rating (JVRC-1 SIL: 1000 N).
  EXPECT_EQ(no_hands().force_limit, hal::kFirmwareTarget.range(hal::ForceSensor::kRightWrist).force);
  EXPECT_EQ(no_hands().force_limit, 1000.0);
  s[0].force = Vec3(1.2 * no_hands().force_limit, 0, 0);  // beyond the range
  out = est.update(s, p, Vec3(0, 0, 0.8), 6000);
  EXPECT_EQ(out.sensor_status[0], Status::kOutOfRange);
  EXPECT_NEAR(out.h_ext(0), 12.0, 1e-12);

  s[0].force = Vec3(0.9 * no_hands().force_limit, 0, 0);  // within the range: accepted
  out = est.update(s, p, Vec3(0, 0, 0.8), 6000);
  EXPECT_EQ(out.sensor_status[0], Status::kOk);
  EXPECT_NEAR(out.h_ext(0), 900.0 + 7.0, 1e-9);

  s[0].force = Vec3(1, 0, 0);
  s[0].stamp_us = 1000;  // 30 ms old: stale
  out = est.update(s, p, Vec3(0, 0, 0.8), 31000);
  EXPECT_EQ(out.sensor_status[0], Status::kStale);
  EXPECT_EQ(out.sensor_status[1], Status::kStale);
  EXPECT_NEAR(out.h_ext(0), 907.0, 1e-9);  // both held at their last valid readings
  EXPECT_EQ(est.capture_load(), Status::kNotReady);  // never capture held values
}

TEST(ExternalWrench, RejectsBadSettingsAndUnconfiguredUse) {
  ExternalWrenchEstimator<double> est;
  WrenchSample<double> s[2];
  FramePose<double> p[2];
  EXPECT_EQ(est.update(s, p, Vec3::Zero(), 0).status, Status::kNotReady);
  ExternalWrenchSettings<double> cfg;
  cfg.n_sensors = 3;
  EXPECT_EQ(est.configure(cfg), Status::kInvalidInput);
  cfg.n_sensors = 2;
  cfg.compensation[1].distal_mass = -1;
  EXPECT_EQ(est.configure(cfg), Status::kInvalidInput);
  cfg.compensation[1].distal_mass = 0;
  ASSERT_EQ(est.configure(cfg), Status::kOk);
  EXPECT_EQ(est.set_load_share(5.0, 1.5), Status::kInvalidInput);
}

TEST(ExternalWrench, FloatInstantiationAgreesWithDouble) {
  ExternalWrenchEstimator<float> est;
  ASSERT_EQ(est.configure(ExternalWrenchSettings<float>{}), Status::kOk);
  WrenchSample<float> s[2];
  s[0].force = Eigen::Vector3f(0, 0, -25);
  s[1].force = Eigen::Vector3f(0, 0, -25);
  FramePose<float> p[2];
  p[0].position = Eigen::Vector3f(0.35f, 0.2f, 0.8f);
  p[1].position = Eigen::Vector3f(0.35f, -0.2f, 0.8f);
  const auto& out = est.update(s, p, Eigen::Vector3f(0, 0, 0.8f), 0);
  EXPECT_NEAR(out.h_ext(4), 17.5f, 1e-4f);
}

// Ankle F/T -> ZMP, checked against centres of pressure computed by hand.
#include <limits>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "fw/estim/zmp_estimator.hpp"

using namespace cocarry;
using namespace cocarry::estim;
using Vec3 = Eigen::Vector3d;

namespace {
// Ankle sensors 0.1 m above the ground, frames aligned with the world.
struct Feet {
  WrenchSample<double> s[2];
  FramePose<double> p[2];
  Feet() {
    p[0].position = Vec3(0.0, 0.1, 0.1);
    p[1].position = Vec3(0.0, -0.1, 0.1);
  }
};
}  // namespace

TEST(Zmp, SingleSupportCentreOfPressureFromSensorWrench) {
  ZmpEstimator<double> est;
  ASSERT_EQ(est.configure(ZmpSettings<double>{}), Status::kOk);
  Feet f;
  // Left foot: 600 N vertical acting at (0.03, 0.12, 0) on the sole, plus 10 N forward shear.
  // At the sensor (0, 0.1, 0.1): r = (0.03, 0.02, -0.1), F = (10, 0, 600):
  // n = r x F = (0.02*600 - (-0.1)*0, -0.1*10 - 0.03*600, 0.03*0 - 0.02*10) = (12, -19, -0.2).
  f.s[0].force = Vec3(10, 0, 600);
  f.s[0].torque = Vec3(12, -19, -0.2);
  const auto& z = est.update(f.s, f.p, 0);
  ASSERT_EQ(z.status, Status::kOk);
  EXPECT_EQ(z.support, MeasuredSupport::kLeft);
  EXPECT_NEAR(z.zmp.x(), 0.03, 1e-12);
  EXPECT_NEAR(z.zmp.y(), 0.12, 1e-12);
  EXPECT_NEAR(z.zmp.z(), 0.0, 1e-12);
}

TEST(Zmp, DoubleSupportIsTheForceWeightedMeanOfCentresOfPressure) {
  ZmpEstimator<double> est;
  ASSERT_EQ(est.configure(ZmpSettings<double>{}), Status::kOk);
  Feet f;
  // Left: 400 N under its sensor (CoP (0, 0.1)); right: 200 N at 0.05 ahead of its sensor:
  // torque about the right sensor n_y = r_z... r = (0.05, 0, -0.1), F = (0,0,200): n = (0, -10, 0).
  // ZMP = (400*(0,0.1) + 200*(0.05,-0.1)) / 600 = (0.016667, 0.033333).
  f.s[0].force = Vec3(0, 0, 400);
  f.s[1].force = Vec3(0, 0, 200);
  f.s[1].torque = Vec3(0, -10, 0);
  const auto& z = est.update(f.s, f.p, 0);
  ASSERT_EQ(z.status, Status::kOk);
  EXPECT_EQ(z.support, MeasuredSupport::kDouble);
  EXPECT_NEAR(z.zmp.x(), 10.0 / 600.0, 1e-12);
  EXPECT_NEAR(z.zmp.y(), 20.0 / 600.0, 1e-12);
  EXPECT_NEAR(z.cop[1].x(), 0.05, 1e-12);
  EXPECT_NEAR(z.force.z(), 600.0, 1e-12);
}

TEST(Zmp, TiltedSensorFrameIsRotatedToTheWorld) {
  ZmpEstimator<double> est;
  ASSERT_EQ(est.configure(ZmpSettings<double>{}), Status::kOk);
  Feet f;
  // Right sensor yawed 90 deg: the world moment (0, -10, 0) reads as R^T n = (-10, 0, 0).
  const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()).toRotationMatrix();
  f.p[1].rotation = R;
  f.s[1].force = Vec3(0, 0, 200);
  f.s[1].torque = R.transpose() * Vec3(0, -10, 0);
  const auto& z = est.update(f.s, f.p, 0);
  EXPECT_EQ(z.support, MeasuredSupport::kRight);
  EXPECT_NEAR(z.zmp.x(), 0.05, 1e-12);
  EXPECT_NEAR(z.zmp.y(), -0.1, 1e-12);
}

TEST(Zmp, NoContactNaNAndStaleKeepThePreviousZmp) {
  ZmpEstimator<double> est;
  ASSERT_EQ(est.configure(ZmpSettings<double>{}), Status::kOk);
  Feet f;
  f.s[0].force = Vec3(0, 0, 400);
  f.s[1].force = Vec3(0, 0, 400);
  ASSERT_EQ(est.update(f.s, f.p, 0).status, Status::kOk);
  const Vec3 before = est.output().zmp;
  EXPECT_NEAR(before.y(), 0.0, 1e-12);

  f.s[0].force = Vec3(0, 0, 5);
  f.s[1].force = Vec3(0, 0, 5);  // both below the 20 N contact threshold
  EXPECT_EQ(est.update(f.s, f.p, 0).status, Status::kNotReady);
  EXPECT_EQ(est.output().support, MeasuredSupport::kNone);
  EXPECT_EQ(est.output().zmp, before);

  f.s[0].force = Vec3(0, 0, 400);
  f.s[1].force = Vec3(0, 0, 800);
  f.s[1].torque.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(est.update(f.s, f.p, 0).status, Status::kInvalidInput);
  EXPECT_EQ(est.output().zmp, before);

  f.s[1].torque.x() = 0;
  // The default range is the firmware target's ankle F/T rating (JVRC-1 SIL: 3000 N).
  EXPECT_EQ(ZmpSettings<double>{}.force_limit, 3000.0);
  f.s[1].force.z() = 1.2 * ZmpSettings<double>{}.force_limit;  // beyond the sensor range
  EXPECT_EQ(est.update(f.s, f.p, 0).status, Status::kOutOfRange);
  f.s[1].force.z() = 800;
  EXPECT_EQ(est.update(f.s, f.p, 50000).status, Status::kStale);  // stamps 0, now 50 ms
  EXPECT_EQ(est.output().zmp, before);
}

// Stabilizer feedback law: DCM error -> ZMP correction, saturation, convergence on an ideal LIPM.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "fw/wbc/stabilizer.hpp"

using namespace cocarry;
using namespace cocarry::wbc;
using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

namespace {
StabilizerInput<double> standing(double cz) {
  StabilizerInput<double> in;
  in.com_ref = Vec3(0.0, 0.0, cz);
  in.com = in.com_ref;
  return in;
}
}  // namespace

TEST(Stabilizer, DcmErrorGivesTheHandComputedZmpCorrection) {
  StabilizerSettings<double> cfg;
  cfg.dcm_gain = 3.0;
  cfg.max_zmp_correction = 1.0;  // no saturation here
  Stabilizer<double> st;
  ASSERT_EQ(st.configure(cfg), Status::kOk);
  auto in = standing(0.8);
  in.com.x() = 0.01;        // 1 cm ahead
  in.com_vel.y() = -0.035;  // moving right
  const auto& out = st.update(in);
  ASSERT_EQ(out.status, Status::kOk);
  const double omega = std::sqrt(9.81 / 0.8);                // 3.5017 1/s
  const Vec2 e(0.01, -0.035 / omega);                        // xi - xi_ref
  const double gain = 1.0 + 3.0 / omega;                     // 1.8567
  EXPECT_NEAR(out.dcm_error.x(), e.x(), 1e-15);
  EXPECT_NEAR(out.dcm_error.y(), e.y(), 1e-15);
  EXPECT_NEAR(out.zmp_correction.x(), gain * e.x(), 1e-15);
  EXPECT_NEAR(out.zmp_correction.y(), gain * e.y(), 1e-15);
  EXPECT_FALSE(out.saturated);
  // The CoM reference acceleration absorbs -omega^2 dz (the LIPM's answer to a ZMP shift).
  EXPECT_NEAR(out.com_acc_ref.x(), -omega * omega * gain * e.x(), 1e-12);
}

TEST(Stabilizer, ZmpCorrectionAndOffsetSaturate) {
  StabilizerSettings<double> cfg;
  cfg.max_zmp_correction = 0.02;
  cfg.max_com_offset = 1e-4;
  Stabilizer<double> st;
  ASSERT_EQ(st.configure(cfg), Status::kOk);
  auto in = standing(0.8);
  in.com.x() = 0.2;  // 20 cm DCM error
  in.com.y() = -0.2;
  const auto& out = st.update(in);
  EXPECT_TRUE(out.saturated);
  EXPECT_DOUBLE_EQ(out.zmp_correction.x(), 0.02);
  EXPECT_DOUBLE_EQ(out.zmp_correction.y(), -0.02);
  for (int k = 0; k < 100; ++k) st.update(in);
  EXPECT_LE(std::abs(st.output().com_ref.x() - in.com_ref.x()), 1e-4 + 1e-15);
  EXPECT_LE(std::abs(st.output().com_ref.y() - in.com_ref.y()), 1e-4 + 1e-15);
}

TEST(Stabilizer, DcmErrorDecaysAtTheGainOnAnIdealLipm) {
  // Plant: LIPM c'' = omega^2 (c - z) whose ZMP follows the command exactly. With the law,
  // e_xi(t) = e0 exp(-k t); integrate finely and compare with the closed form.
  const double cz = 0.8, g = 9.81, k = 2.5, omega = std::sqrt(g / cz);
  double c = 0.02, cd = 0.0;  // reference: standing at 0
  const double e0 = c + cd / omega;
  const double h = 1e-5;
  for (int i = 0; i < 100000; ++i) {  // 1 s
    const Vec2 dz = dcm_zmp_correction<double>(Vec2(c + cd / omega, 0), Vec2::Zero(), omega, k);
    const double cdd = omega * omega * (c - dz.x());
    cd += cdd * h;
    c += cd * h;
  }
  const double e1 = c + cd / omega;
  EXPECT_NEAR(e1 / e0, std::exp(-k * 1.0), 1e-3);
}

TEST(Stabilizer, DisabledPassesReferencesThroughAndNaNIsRejected) {
  StabilizerSettings<double> cfg;
  cfg.enabled = false;
  Stabilizer<double> st;
  ASSERT_EQ(st.configure(cfg), Status::kOk);
  auto in = standing(0.8);
  in.com.x() = 0.05;
  in.com_acc_ref = Vec3(0.1, 0.2, 0);
  const auto& out = st.update(in);
  EXPECT_EQ(out.com_ref, in.com_ref);
  EXPECT_EQ(out.com_acc_ref, in.com_acc_ref);
  EXPECT_EQ(out.zmp_correction, Vec2::Zero());

  cfg.enabled = true;
  ASSERT_EQ(st.configure(cfg), Status::kOk);
  in.com.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(st.update(in).status, Status::kInvalidInput);
  EXPECT_EQ(st.output().com_ref, in.com_ref);
  cfg.dcm_gain = -1;
  EXPECT_EQ(st.configure(cfg), Status::kInvalidInput);
}

TEST(Stabilizer, MeasuredTiltCorrectsTheTorsoAndSaturates) {
  StabilizerSettings<double> cfg;
  cfg.attitude_gain = 0.5;
  cfg.max_attitude_correction = 0.1;
  Stabilizer<double> st;
  ASSERT_EQ(st.configure(cfg), Status::kOk);
  auto in = standing(0.8);
  in.attitude_valid = true;
  in.tilt_measured = Vec2(0.04, -0.02);
  in.tilt_model = Vec2(0.0, 0.0);
  const auto& out = st.update(in);
  EXPECT_NEAR(out.torso_correction.x(), -0.02, 1e-15);
  EXPECT_NEAR(out.torso_correction.y(), 0.01, 1e-15);
  in.tilt_measured = Vec2(0.5, 0);
  EXPECT_DOUBLE_EQ(st.update(in).torso_correction.x(), -0.1);
  EXPECT_TRUE(st.output().saturated);
}

TEST(Stabilizer, RetuneChangesTheGainKeepsTheStateAndRefusesBadGains) {
  StabilizerSettings<double> cfg;
  cfg.max_zmp_correction = 1.0;
  Stabilizer<double> st;
  EXPECT_EQ(st.retune(cfg), Status::kNotReady);  // before configure()
  ASSERT_EQ(st.configure(cfg), Status::kOk);
  auto in = standing(0.8);
  in.com.x() = 0.01;
  for (int k = 0; k < 10; ++k) st.update(in);
  const Vec3 before = st.output().com_ref;  // an offset has built up
  ASSERT_GT(std::abs(before.x() - in.com_ref.x()), 0.0);
  StabilizerSettings<double> bad = cfg;
  bad.dcm_gain = -1.0;
  EXPECT_EQ(st.retune(bad), Status::kInvalidInput);
  EXPECT_EQ(st.settings().dcm_gain, cfg.dcm_gain);
  StabilizerSettings<double> next = cfg;
  next.dcm_gain = 6.0;
  ASSERT_EQ(st.retune(next), Status::kOk);
  EXPECT_EQ(st.settings().dcm_gain, 6.0);
  // The next correction uses the new gain on the same DCM error (the law of the first test).
  const auto& out = st.update(in);
  const double omega = std::sqrt(9.81 / 0.8);
  EXPECT_NEAR(out.zmp_correction.x(), (1.0 + 6.0 / omega) * out.dcm_error.x(), 1e-15);
  // The offset was not reset: the corrected reference moved on from where it was, not from zero.
  EXPECT_GT(std::abs(out.com_ref.x() - in.com_ref.x()), 0.5 * std::abs(before.x() - in.com_ref.x()));
}

// Each task in isolation converges as a unit-mass critically damped system (eq. 40-41 with
// B = 2 sqrt(K)): set-point step response on the kinematic loop that integrates the QP's own
// output (eq. 35), compared with the analytic curve e(t) = e0 (1 + w t) exp(-w t), w = sqrt(K).
#include <cmath>
#include <functional>

#include "tests/wbc/wbc_fixture.hpp"

using namespace cocarry;
using namespace cocarry::wbc;
using namespace cocarry::wbc::testing;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

namespace {

// Only the task under test has weight; posture becomes a pure (K = 0) acceleration regulariser.
WbcSettings<double> isolated(double w_com, double w_torso, double w_swing, double w_grasp, double w_object,
                             double w_posture = 1e-3) {
  auto s = test_settings();
  s.w_com = w_com;
  s.w_torso = w_torso;
  s.w_swing = w_swing;
  s.w_grasp = w_grasp;
  s.w_object = w_object;
  s.w_posture = w_posture;
  if (w_posture < 1.0) s.posture.stiffness = 0.0;
  return s;
}

double analytic(double e0, double K, double t) {
  const double w = std::sqrt(K);
  return e0 * (1.0 + w * t) * std::exp(-w * t);
}

// Runs `ticks` ticks and returns the largest |e_k - e(t_k)| / |e0|.
double max_deviation(Rig& rig, double K, int ticks, const std::function<double()>& error) {
  const double e0 = error();
  double worst = 0.0;
  for (int k = 1; k <= ticks; ++k) {
    const auto& out = rig.wbc->update(rig.ref);
    EXPECT_EQ(out.status, WbcStatus::kOk) << "tick " << k << " " << to_string(out.qp_status);
    if (out.status != WbcStatus::kOk) return 1e9;
    const double t = k * rig.wbc->settings().dt;
    worst = std::max(worst, std::abs(error() - analytic(e0, K, t)) / std::abs(e0));
  }
  return worst;
}

struct Kin {
  TestData d;
  void at(const TestModel& m, const TestModel::ConfigVector& q) {
    model::forward_kinematics(m, d, q);
    model::update_frame_placements(m, d);
    model::center_of_mass(m, d, q);
  }
};

}  // namespace

TEST(WbcTasks, CoMStepIsCriticallyDamped) {
  Rig rig(isolated(1000, 0, 0, 0, 0));
  const double K = rig.wbc->settings().com.stiffness;
  const Vec3 target = rig.ref.com + Vec3(0.02, 0.0, 0.0);
  rig.ref.com = target;
  Kin kin;
  const double dev = max_deviation(rig, K, 400, [&] {
    kin.at(rig.model, rig.wbc->output().q);
    return target.x() - kin.d.com.x();
  });
  EXPECT_LT(dev, 0.05);
}

TEST(WbcTasks, TorsoOrientationStepIsCriticallyDamped) {
  Rig rig(isolated(0, 1000, 0, 0, 0));
  const double K = rig.wbc->settings().torso.stiffness;
  const Mat3 target = Eigen::AngleAxisd(0.1, Vec3::UnitY()).toRotationMatrix() * rig.ref.torso_R;
  rig.ref.torso_R = target;
  Kin kin;
  const double dev = max_deviation(rig, K, 400, [&] {
    kin.at(rig.model, rig.wbc->output().q);
    return orientation_error<double>(target, kin.d.oRf[kTorso]).y();
  });
  EXPECT_LT(dev, 0.05);
}

TEST(WbcTasks, HandPositionStepIsCriticallyDamped) {
  Rig rig(isolated(0, 0, 0, 1000, 0));
  ASSERT_EQ(rig.wbc->set_state(WbcState::kPregrasp), Status::kOk);
  const double K = rig.wbc->settings().grasp.stiffness;
  rig.ref.grasp[0].p += Vec3(0.03, 0.0, 0.0);
  const Vec3 target = rig.ref.grasp[0].p;
  Kin kin;
  const double dev = max_deviation(rig, K, 400, [&] {
    kin.at(rig.model, rig.wbc->output().q);
    return target.x() - kin.d.opf[kRightHand].x();
  });
  EXPECT_LT(dev, 0.05);
}

TEST(WbcTasks, JointPostureStepIsCriticallyDamped) {
  auto s = isolated(0, 0, 0, 0, 0, 1000);
  s.posture.stiffness = 25.0;
  Rig rig(s);
  const int j = joint("R_ELB");
  rig.ref.posture(j) += 0.2;
  const double target = rig.ref.posture(j);
  const double dev = max_deviation(rig, 25.0, 400, [&] { return target - rig.wbc->output().q(7 + j); });
  EXPECT_LT(dev, 0.05);
}

TEST(WbcTasks, SwingFootStepIsCriticallyDamped) {
  Rig rig(isolated(1000, 0, 1000, 0, 0));
  // Shift the CoM over the left foot in double support first, then lift the right foot.
  Kin kin;
  kin.at(rig.model, rig.q0);
  // Smooth (cosine) 1.5 s transfer: a step of 9 cm would ask for a ZMP outside the feet (infeasible).
  const Vec3 c0 = kin.d.com, c1(kin.d.opf[kLeftFoot].x(), kin.d.opf[kLeftFoot].y(), kin.d.com.z());
  const double T = 1.5, pi = 3.141592653589793;
  for (int k = 1; k <= 500; ++k) {
    const double t = std::min(k * 0.005, T), s = 0.5 - 0.5 * std::cos(pi * t / T);
    const double sd = k * 0.005 < T ? 0.5 * pi / T * std::sin(pi * t / T) : 0.0;
    const double sdd = k * 0.005 < T ? 0.5 * (pi / T) * (pi / T) * std::cos(pi * t / T) : 0.0;
    rig.ref.com = c0 + s * (c1 - c0);
    rig.ref.com_vel = sd * (c1 - c0);
    rig.ref.com_acc = sdd * (c1 - c0);
    ASSERT_EQ(rig.wbc->update(rig.ref).status, WbcStatus::kOk) << k;
  }
  ASSERT_EQ(rig.wbc->set_state(WbcState::kLeftSingleSupport), Status::kOk);
  kin.at(rig.model, rig.wbc->output().q);
  rig.ref.swing_pos = kin.d.opf[kRightFoot] + Vec3(0, 0, 0.03);
  rig.ref.swing_yaw = 0.0;
  const double target = rig.ref.swing_pos.z();
  const double dev = max_deviation(rig, rig.wbc->settings().swing.stiffness, 300, [&] {
    kin.at(rig.model, rig.wbc->output().q);
    return target - kin.d.opf[kRightFoot].z();
  });
  EXPECT_LT(dev, 0.05);
}

TEST(WbcTasks, HeldObjectStepIsCriticallyDampedAndTheGraspKeepsItsShape) {
  Rig rig(isolated(0, 0, 0, 0, 1000));
  ASSERT_EQ(rig.wbc->set_state(WbcState::kHoldLift), Status::kOk);
  const double K = rig.wbc->settings().object.stiffness;
  rig.ref.object.p += Vec3(0.0, 0.0, 0.03);  // lift by 3 cm
  const Vec3 target = rig.ref.object.p;
  Kin kin;
  kin.at(rig.model, rig.q0);
  const Vec3 gap0 = kin.d.opf[kRightHand] - kin.d.opf[kLeftHand];
  const double dev = max_deviation(rig, K, 400, [&] {
    kin.at(rig.model, rig.wbc->output().q);
    const Vec3 po = kin.d.opf[kRightHand] + kin.d.oRf[kRightHand] * rig.wbc->settings().object_p;
    return target.z() - po.z();
  });
  EXPECT_LT(dev, 0.05);
  kin.at(rig.model, rig.wbc->output().q);
  // Hold constraints (Sect. 4.3.5): the hands moved together (relative acceleration zero each tick).
  EXPECT_LT((kin.d.opf[kRightHand] - kin.d.opf[kLeftHand] - gap0).norm(), 1e-4);
}

TEST(WbcTasks, WalkingHoldServoesTheObjectHeightAloneAndOnlyWhenAsked) {
  // hold_DS (eq. 49: CoM, torso, posture) has no object task; with References::object_height its
  // one height row brings the object frame to the target's height, and the target's horizontal
  // position plays no part (the same motion with or without a 5 cm offset in x).
  auto run = [&](const Vec3& offset, bool height, Vec3& moved) {
    Rig rig(isolated(1000, 100, 0, 0, 1000, 1.0));
    ASSERT_EQ(rig.wbc->set_state(WbcState::kHoldDoubleSupport), Status::kOk);
    Kin kin;
    kin.at(rig.model, rig.q0);
    const Vec3 p0 = kin.d.opf[kRightHand] + kin.d.oRf[kRightHand] * rig.wbc->settings().object_p;
    rig.ref.object.p += offset;
    rig.ref.object_height = height;
    for (int k = 0; k < 400; ++k) ASSERT_EQ(rig.wbc->update(rig.ref).status, WbcStatus::kOk) << k;
    kin.at(rig.model, rig.wbc->output().q);
    moved = kin.d.opf[kRightHand] + kin.d.oRf[kRightHand] * rig.wbc->settings().object_p - p0;
  };
  const double dz = 0.03;
  Vec3 without, with, with_x;
  run(Vec3(0.05, 0.0, dz), false, without);
  run(Vec3(0.0, 0.0, dz), true, with);
  run(Vec3(0.05, 0.0, dz), true, with_x);
  EXPECT_LT(without.norm(), 0.002);         // eq. 49 as written: the object is not servoed
  EXPECT_NEAR(with.z(), dz, 0.1 * dz);      // 2 s at K = 50: within 10 % of the 3 cm
  EXPECT_LT((with_x - with).norm(), 1e-9);  // the target's x offset is not pursued
}

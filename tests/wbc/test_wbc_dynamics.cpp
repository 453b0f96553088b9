// One QP tick against physics computed independently: contact accelerations vanish (eq. 42),
// the solution satisfies the full dynamics M qdd + nle = S' tau + J' f (checked with RNEA, not
// with the CRBA/nle the controller used), lambda >= 0 keeps forces in the friction cone, torque
// and joint limits hold.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tests/wbc/physics_check.hpp"
#include "tests/wbc/wbc_fixture.hpp"

using namespace cocarry;
using namespace cocarry::wbc;
using namespace cocarry::wbc::testing;
using Vec3 = Eigen::Vector3d;


TEST(WbcDynamics, DoubleSupportTickSatisfiesContactAndDynamics) {
  Rig rig;
  rig.ref.com += Vec3(0.02, -0.01, -0.01);  // make the QP move
  TestModel::ConfigVector q = rig.wbc->output().q;
  TestModel::TangentVector v = rig.wbc->output().v;
  for (int k = 0; k < 40; ++k) {
    rig.wbc->update(rig.ref);
    ASSERT_EQ(rig.wbc->output().status, WbcStatus::kOk);
    const auto r = check_tick_physics(rig.model, *rig.wbc, q, v, subtask(WbcState::kDoubleSupport));
    EXPECT_LT(r.foot_acc, 1e-9);
    EXPECT_LT(r.dynamics, 1e-8);
    if (HasFailure()) return;
    q = rig.wbc->output().q;
    v = rig.wbc->output().v;
  }
  // The feet barely move in the model over 40 integrated ticks: each tick's foot acceleration is
  // zero, what remains is the second-order error of eq. 35 (linear in q) on the nonlinear foot
  // kinematics, O(|v|^2 dt^2) per tick: measured 1.7e-5 m over 0.2 s of a 2 cm CoM motion.
  TestData d;
  model::forward_kinematics(rig.model, d, q);
  model::update_frame_placements(rig.model, d);
  TestData d0;
  model::forward_kinematics(rig.model, d0, rig.q0);
  model::update_frame_placements(rig.model, d0);
  EXPECT_LT((d.opf[kLeftFoot] - d0.opf[kLeftFoot]).norm(), 5e-5);
  EXPECT_LT((d.opf[kRightFoot] - d0.opf[kRightFoot]).norm(), 5e-5);
}

TEST(WbcDynamics, BaumgarteTermRemovesTheFootDrift) {
  // Same motion with the position-level contact term (kp = 400 1/s^2, kd = 2 sqrt(kp) = 40 1/s):
  // the second-order drift of eq. 35 is pulled back to the anchor every tick instead of summing.
  auto drift_after = [](double kp) {
    WbcSettings<double> s = test_settings();
    s.contact_position_gain = kp;
    s.contact_velocity_damping = 2.0 * std::sqrt(kp);
    Rig rig(s);
    rig.ref.com += Vec3(0.02, -0.01, -0.01);
    double worst_dyn = 0;
    TestModel::ConfigVector q = rig.wbc->output().q;
    TestModel::TangentVector v = rig.wbc->output().v;
    for (int k = 0; k < 200; ++k) {
      rig.wbc->update(rig.ref);
      EXPECT_EQ(rig.wbc->output().status, WbcStatus::kOk);
      worst_dyn = std::max(worst_dyn, check_tick_physics(rig.model, *rig.wbc, q, v, subtask(WbcState::kDoubleSupport)).dynamics);
      q = rig.wbc->output().q;
      v = rig.wbc->output().v;
    }
    EXPECT_LT(worst_dyn, 1e-8);  // the term changes the contact rows only, not the physics
    TestData d, d0;
    model::forward_kinematics(rig.model, d, q);
    model::update_frame_placements(rig.model, d);
    model::forward_kinematics(rig.model, d0, rig.q0);
    model::update_frame_placements(rig.model, d0);
    return std::max((d.opf[kLeftFoot] - d0.opf[kLeftFoot]).norm(), (d.opf[kRightFoot] - d0.opf[kRightFoot]).norm());
  };
  const double plain = drift_after(0.0), corrected = drift_after(400.0);
  std::printf("foot drift after 1 s: eq. 43 %.3e m, with the Baumgarte term %.3e m\n", plain, corrected);
  EXPECT_GT(plain, 1e-6);  // the drift exists without the term
  EXPECT_LT(corrected, 1e-8);  // measured 2.8e-10 m (plain: 2.0e-5 m)
}

TEST(WbcDynamics, SingleSupportTickCarriesTheRobotOnOneFoot) {
  Rig rig;
  ASSERT_EQ(rig.wbc->set_state(WbcState::kLeftSingleSupport), Status::kOk);
  TestData d;
  model::forward_kinematics(rig.model, d, rig.q0);
  model::update_frame_placements(rig.model, d);
  rig.ref.swing_pos = d.opf[kRightFoot] + Vec3(0, 0, 0.02);  // lift the right foot
  model::center_of_mass(rig.model, d, rig.q0);
  rig.ref.com = Vec3(d.opf[kLeftFoot].x(), d.opf[kLeftFoot].y(), d.com.z());
  TestModel::ConfigVector q = rig.wbc->output().q;
  TestModel::TangentVector v = rig.wbc->output().v;
  for (int k = 0; k < 20; ++k) {
    rig.wbc->update(rig.ref);
    ASSERT_EQ(rig.wbc->output().status, WbcStatus::kOk);
    const auto r = check_tick_physics(rig.model, *rig.wbc, q, v, subtask(WbcState::kLeftSingleSupport));
    EXPECT_LT(r.foot_acc, 1e-9);
    EXPECT_LT(r.dynamics, 1e-8);
    if (HasFailure()) return;
    q = rig.wbc->output().q;
    v = rig.wbc->output().v;
  }
  // All the weight on the left foot.
  EXPECT_GT(rig.wbc->output().foot_wrench[0](2), 0.5 * rig.model.total_mass * 9.81);
  EXPECT_EQ(rig.wbc->output().foot_wrench[1].norm(), 0.0);
}

TEST(WbcDynamics, JointLimitsAreNeverViolated) {
  Rig rig;
  // Posture far beyond the knee's upper limit (2.5 rad) with a strong gain: the bounds of eq. 36 stop it.
  const int knee = joint("R_ELB");
  rig.ref.posture(knee) = 6.0;
  for (int k = 0; k < 400; ++k) {
    const auto& out = rig.wbc->update(rig.ref);
    ASSERT_EQ(out.status, WbcStatus::kOk);
    for (int j = 0; j < Controller::kNj; ++j) {
      EXPECT_LE(out.q(7 + j), rig.model.upper[j + 1] + 1e-12);
      EXPECT_GE(out.q(7 + j), rig.model.lower[j + 1] - 1e-12);
      EXPECT_LE(std::abs(out.v(6 + j)), rig.model.velocity_limit[j + 1] + 1e-9);
    }
  }
  EXPECT_NEAR(rig.wbc->output().q(7 + knee), rig.model.upper[knee + 1], 1e-3);  // it did reach the limit
}

TEST(WbcDynamics, ContactSelectionReleasesOnlyTheClearedAxis) {
  // Left sole: yaw (bit 5) released. A yaw-rate posture demand on the left hip yaw may now turn
  // the foot about its normal; the five selected axes keep zero acceleration.
  auto s = test_settings();
  s.contact_mask[0] = 0x1F;
  Rig rig(s);
  rig.ref.posture(joint("L_HIP_Y")) += 0.3;
  const auto q = rig.wbc->output().q;
  const auto v = rig.wbc->output().v;
  const auto& out = rig.wbc->update(rig.ref);
  ASSERT_EQ(out.status, WbcStatus::kOk);
  EXPECT_EQ(rig.wbc->problem().neq, 6 + 5 + 6);
  TestData d;
  model::forward_kinematics(rig.model, d, q, v, out.qdd);
  const auto acc = model::frame_bias_acceleration(rig.model, d, kLeftFoot, model::ReferenceFrame::kWorldAligned);
  EXPECT_LT(acc.head<5>().cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_GT(std::abs(acc(5)), 1e-3);  // the released yaw does accelerate
}

// Subtask switching, hold constraints, guarded squeeze, QP failure policy, zero allocations.
#include <cmath>
#include <limits>

#include "tests/wbc/wbc_fixture.hpp"
#include "toolchain/alloc_guard/alloc_guard.hpp"

using namespace cocarry;
using namespace cocarry::wbc;
using namespace cocarry::wbc::testing;
using Vec3 = Eigen::Vector3d;

namespace {
Eigen::Matrix<double, 6, 1> frame_acc(const TestModel& m, const Controller::Output& prev, const Controller::Output& out,
                                      int frame) {
  TestData d;
  model::forward_kinematics(m, d, prev.q, prev.v, out.qdd);
  return model::frame_bias_acceleration(m, d, frame, model::ReferenceFrame::kWorldAligned);
}
}  // namespace

TEST(WbcFailure, InfeasibleQpKeepsTheLastCommandAndReportsIt) {
  auto s = test_settings();
  // 0.2 N m per joint and (almost) locked joints: the robot can neither hold nor collapse, no x exists.
  s.torque_limit_scale = 1e-3;
  Rig rig(s);
  for (int b = 1; b < rig.model.nbodies; ++b) rig.model.velocity_limit[b] = 1e-9;
  const auto q_before = rig.wbc->output().q_cmd;
  for (int k = 1; k <= 3; ++k) {
    const auto& out = rig.wbc->update(rig.ref);
    EXPECT_EQ(out.status, WbcStatus::kQpFailed) << to_string(out.qp_status);
    EXPECT_NE(out.qp_status, qp::QpStatus::kOptimal);
    EXPECT_EQ(out.consecutive_failures, static_cast<std::uint32_t>(k));
    EXPECT_EQ(out.q_cmd, q_before);  // at rest: exactly the last command
    EXPECT_EQ(out.contact_force[0][0].norm(), 0.0);
  }
}

TEST(WbcFailure, MovingRobotIsDampedToItsCurrentPosture) {
  auto s = test_settings();
  s.torque_limit_scale = 1e-3;
  Rig rig(s);
  for (int b = 1; b < rig.model.nbodies; ++b) rig.model.velocity_limit[b] = 1e-9;
  TestModel::TangentVector v = TestModel::TangentVector::Zero();
  v(6 + joint("R_ELB")) = 0.5;
  ASSERT_EQ(rig.wbc->reset_state(rig.q0, v), Status::kOk);
  const double k = s.failure_damping, dt = s.dt;
  double vel = 0.5, pos = rig.q0(7 + joint("R_ELB"));
  for (int i = 0; i < 50; ++i) {
    const auto& out = rig.wbc->update(rig.ref);
    ASSERT_EQ(out.status, WbcStatus::kQpFailed);
    // qdd = -k v integrated by eq. 35.
    pos += vel * dt - 0.5 * k * vel * dt * dt;
    vel *= 1.0 - k * dt;
    EXPECT_NEAR(out.qdot_cmd(joint("R_ELB")), vel, 1e-12);
    EXPECT_NEAR(out.q_cmd(joint("R_ELB")), pos, 1e-12);
  }
  EXPECT_LT(std::abs(rig.wbc->output().qdot_cmd(joint("R_ELB"))), 0.5 * 0.01);  // stopping
}

TEST(WbcFailure, NonFiniteReferenceIsRejectedAndRecoveryClearsTheCount) {
  Rig rig;
  auto bad = rig.ref;
  bad.com.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(rig.wbc->update(bad).status, WbcStatus::kInvalidReference);
  EXPECT_EQ(rig.wbc->update(bad).consecutive_failures, 2u);
  EXPECT_TRUE(rig.wbc->output().q.allFinite());
  const auto& out = rig.wbc->update(rig.ref);
  EXPECT_EQ(out.status, WbcStatus::kOk);
  EXPECT_EQ(out.consecutive_failures, 0u);
}

TEST(WbcFailure, BadConfigurationIsRefused) {
  TestModel model;
  ASSERT_EQ(build(model), Status::kOk);
  TestData d;
  const auto q0 = standing(model, d);
  auto ctl = std::make_unique<Controller>();
  auto s = test_settings();
  s.generators = 2;
  EXPECT_EQ(ctl->configure(model, s, q0), Status::kInvalidInput);
  s = test_settings();
  s.foot_frame[1] = 99;
  EXPECT_EQ(ctl->configure(model, s, q0), Status::kInvalidInput);
  s = test_settings();
  auto qbad = q0;
  qbad(3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(ctl->configure(model, s, qbad), Status::kInvalidInput);
  Controller::References ref;
  EXPECT_EQ(ctl->update(ref).status, WbcStatus::kNotConfigured);
}

TEST(WbcHold, HandsKeepZeroRelativeAccelerationWhileWalkingInDoubleSupport) {
  Rig rig;
  ASSERT_EQ(rig.wbc->set_state(WbcState::kHoldDoubleSupport), Status::kOk);
  for (int k = 0; k < 100; ++k) {
    const auto prev = rig.wbc->output();
    rig.ref.com.x() += 0.1 * 0.005;  // 0.1 m/s forward
    rig.ref.com_vel.x() = 0.1;
    const auto& out = rig.wbc->update(rig.ref);
    ASSERT_EQ(out.status, WbcStatus::kOk);
    const Eigen::Matrix<double, 6, 1> a = frame_acc(rig.model, prev, out, kRightHand) - frame_acc(rig.model, prev, out, kLeftHand);
    EXPECT_LT(a.cwiseAbs().maxCoeff(), 1e-9);
  }
}

// A third grasp point (a body contact: the torso frame) with n_hold = 2: the hands stay held
// together (zero relative acceleration) and the QP has one hold pair (6 rows) instead of the
// spec's two (n_hold = -1: all points). n_hold > n_grasp is refused.
TEST(WbcHold, NHoldTiesOnlyTheFirstGraspPoints) {
  int eq_rows[2] = {0, 0};
  for (int n_hold : {2, -1}) {
    auto s = test_settings();
    s.n_grasp = 3;
    s.grasp_frame[2] = kTorso;
    s.n_hold = n_hold;
    Rig rig(s);
    rig.ref.grasp[2].R = rig.data.oRf[kTorso];
    rig.ref.grasp[2].p = rig.data.opf[kTorso];
    ASSERT_EQ(rig.wbc->set_state(WbcState::kHoldDoubleSupport), Status::kOk);
    double body_rel = 0.0;
    for (int k = 0; k < 100; ++k) {
      const auto prev = rig.wbc->output();
      rig.ref.com.x() += 0.1 * 0.005;
      rig.ref.com_vel.x() = 0.1;
      const auto& out = rig.wbc->update(rig.ref);
      ASSERT_EQ(out.status, WbcStatus::kOk);
      const Eigen::Matrix<double, 6, 1> hands = frame_acc(rig.model, prev, out, kRightHand) - frame_acc(rig.model, prev, out, kLeftHand);
      EXPECT_LT(hands.cwiseAbs().maxCoeff(), 1e-9) << n_hold;
      const Eigen::Matrix<double, 6, 1> body = frame_acc(rig.model, prev, out, kLeftHand) - frame_acc(rig.model, prev, out, kTorso);
      body_rel = std::fmax(body_rel, body.cwiseAbs().maxCoeff());
    }
    if (n_hold == -1) {
      EXPECT_LT(body_rel, 1e-9);  // all three held
    }
    eq_rows[n_hold == 2 ? 0 : 1] = rig.wbc->problem().neq;
  }
  EXPECT_EQ(eq_rows[1] - eq_rows[0], 6);  // one hold pair fewer
  TestModel model;
  ASSERT_EQ(build(model), Status::kOk);
  TestData d;
  const auto q0 = standing(model, d);
  auto ctl = std::make_unique<Controller>();
  auto s = test_settings();
  s.n_hold = 3;  // more than n_grasp (2)
  EXPECT_EQ(ctl->configure(model, s, q0), Status::kInvalidInput);
}

TEST(WbcSqueeze, GuardedMoveStopsEachHandAtContact) {
  Rig rig;
  ASSERT_EQ(rig.wbc->set_state(WbcState::kSqueeze), Status::kOk);
  rig.ref.grasp[0].p += Vec3(0, 0.05, 0);  // close inwards
  rig.ref.grasp[1].p += Vec3(0, -0.05, 0);
  for (int k = 0; k < 30; ++k) ASSERT_EQ(rig.wbc->update(rig.ref).status, WbcStatus::kOk);
  rig.ref.grasp_force[0] = 20.0;  // right hand touches the object
  rig.wbc->update(rig.ref);
  ASSERT_TRUE(rig.wbc->output().squeeze_latched[0]);
  EXPECT_FALSE(rig.wbc->output().squeeze_complete);
  TestData d;
  model::forward_kinematics(rig.model, d, rig.wbc->output().q);
  model::update_frame_placements(rig.model, d);
  const Vec3 at_contact = d.opf[kRightHand];
  for (int k = 0; k < 300; ++k) rig.wbc->update(rig.ref);
  model::forward_kinematics(rig.model, d, rig.wbc->output().q);
  model::update_frame_placements(rig.model, d);
  // The right hand stopped near where it touched (it only brakes); the left hand went on closing
  // (80 % of its 5 cm: the rest is the weighted compromise with the posture and CoM tasks).
  EXPECT_LT((d.opf[kRightHand] - at_contact).norm(), 0.01);
  EXPECT_GT((d.opf[kRightHand] - rig.ref.grasp[0].p).norm(), 0.02);
  EXPECT_LT((d.opf[kLeftHand] - rig.ref.grasp[1].p).norm(), 0.01);
  rig.ref.grasp_force[1] = 20.0;
  EXPECT_TRUE(rig.wbc->update(rig.ref).squeeze_complete);
  // Re-entering squeeze clears the latches.
  ASSERT_EQ(rig.wbc->set_state(WbcState::kHoldLift), Status::kOk);
  ASSERT_EQ(rig.wbc->set_state(WbcState::kSqueeze), Status::kOk);
  EXPECT_FALSE(rig.wbc->output().squeeze_latched[0]);
}

TEST(WbcStates, EveryStateSolvesAndSwitchingNeverAllocates) {
  Rig rig;
  TestData d;
  model::forward_kinematics(rig.model, d, rig.q0);
  model::update_frame_placements(rig.model, d);
  rig.ref.swing_pos = d.opf[kRightFoot];
  std::uint64_t allocations = 0;
  int failures = 0;
  {
    cocarry::testing::NoAllocScope guard;
    for (int round = 0; round < 2; ++round) {
      for (int s = 0; s < static_cast<int>(WbcState::kCount); ++s) {
        const auto st = static_cast<WbcState>(s);
        failures += ok(rig.wbc->set_state(st)) ? 0 : 1;  // counted: no gtest macro inside the scope
        if (st == WbcState::kLeftSingleSupport || st == WbcState::kHoldLeftSingleSupport) {
          rig.ref.swing_pos = d.opf[kRightFoot];
        } else if (st == WbcState::kRightSingleSupport || st == WbcState::kHoldRightSingleSupport) {
          rig.ref.swing_pos = d.opf[kLeftFoot];
        }
        for (int k = 0; k < 5; ++k) failures += rig.wbc->update(rig.ref).status == WbcStatus::kOk ? 0 : 1;
      }
    }
    allocations = guard.allocations();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(failures, 0);
}

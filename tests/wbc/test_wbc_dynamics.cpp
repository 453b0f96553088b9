// One QP tick against physics computed independently: contact accelerations vanish (eq. 42),
// the solution satisfies the full dynamics M qdd + nle = S' tau + J' f (checked with RNEA, not
// with the CRBA/nle the controller used), lambda >= 0 keeps forces in the friction cone, torque
// and joint limits hold.
#include "tests/wbc/wbc_fixture.hpp"

using namespace cocarry;
using namespace cocarry::wbc;
using namespace cocarry::wbc::testing;
using Vec3 = Eigen::Vector3d;

namespace {

// Classical acceleration of a frame for the given (q, v, qdd), from a fresh forward pass.
Eigen::Matrix<double, 6, 1> frame_acceleration(const TestModel& m, const TestModel::ConfigVector& q,
                                               const TestModel::TangentVector& v, const TestModel::TangentVector& a,
                                               int frame) {
  TestData d;
  model::forward_kinematics(m, d, q, v, a);
  return model::frame_bias_acceleration(m, d, frame, model::ReferenceFrame::kWorldAligned);
}

void check_tick_physics(const TestModel& m, const Controller& wbc, const TestModel::ConfigVector& q,
                        const TestModel::TangentVector& v, const SubtaskConfig& cfg, const WbcSettings<double>& s) {
  const auto& out = wbc.output();
  ASSERT_EQ(out.status, WbcStatus::kOk) << to_string(out.qp_status);
  // Contact accelerations (eq. 42).
  for (int foot = 0; foot < 2; ++foot) {
    if (!cfg.contact[foot]) continue;
    const auto acc = frame_acceleration(m, q, v, out.qdd, s.foot_frame[foot]);
    EXPECT_LT(acc.cwiseAbs().maxCoeff(), 1e-9) << "foot " << foot << ": " << acc.transpose();
  }
  // Full dynamics through RNEA: tau_full = [0; tau] + sum_corners J_c' f_c.
  TestData d;
  const TestModel::TangentVector tau_full = model::rnea(m, d, q, v, out.qdd);
  TestModel::TangentVector rhs = TestModel::TangentVector::Zero();
  rhs.tail<Controller::kNj>() = out.tau;
  model::forward_kinematics(m, d, q);
  for (int foot = 0; foot < 2; ++foot) {
    TestData::Matrix6xNv J;
    model::frame_jacobian(m, d, s.foot_frame[foot], model::ReferenceFrame::kWorldAligned, J);
    for (int c = 0; c < 4; ++c) {
      const Vec3 r = d.oRf[s.foot_frame[foot]] * s.foot_corners[foot][c];
      const Vec3& f = out.contact_force[foot][c];
      // J_point' f = J_lin' f + J_ang' (r x f)
      rhs += J.topRows<3>().transpose() * f + J.bottomRows<3>().transpose() * r.cross(f);
      if (!cfg.contact[foot]) EXPECT_EQ(f.norm(), 0.0);
      // Friction cone: tangential <= mu normal (normal = sole z).
      const Vec3 n = d.oRf[s.foot_frame[foot]].col(2);
      const double fn = f.dot(n);
      EXPECT_GE(fn, -1e-9);
      EXPECT_LE((f - fn * n).norm(), s.friction_coefficient * fn + 1e-9);
    }
  }
  const double scale = std::max(1.0, tau_full.cwiseAbs().maxCoeff());
  EXPECT_LT((tau_full - rhs).cwiseAbs().maxCoeff() / scale, 1e-8) << (tau_full - rhs).transpose();
  // Torque limits.
  for (int j = 0; j < Controller::kNj; ++j) EXPECT_LE(std::abs(out.tau(j)), m.effort_limit[j + 1] + 1e-9);
}

}  // namespace

TEST(WbcDynamics, DoubleSupportTickSatisfiesContactAndDynamics) {
  Rig rig;
  rig.ref.com += Vec3(0.02, -0.01, -0.01);  // make the QP move
  TestModel::ConfigVector q = rig.wbc->output().q;
  TestModel::TangentVector v = rig.wbc->output().v;
  for (int k = 0; k < 40; ++k) {
    rig.wbc->update(rig.ref);
    check_tick_physics(rig.model, *rig.wbc, q, v, subtask(WbcState::kDoubleSupport), rig.wbc->settings());
    if (HasFatalFailure() || HasFailure()) return;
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
    check_tick_physics(rig.model, *rig.wbc, q, v, subtask(WbcState::kLeftSingleSupport), rig.wbc->settings());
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
  auto s = test_settings();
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

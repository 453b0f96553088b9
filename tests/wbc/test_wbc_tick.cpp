// The whole-body tick (estim -> stabilizer -> QP) on the firmware robot (JVRC-1), on the kinematic
// loop of tick_rig.hpp (no plant: the ankle F/T read the QP's own contact forces, so these tests
// check the stages' arithmetic and laws, not robustness to a physical robot):
// bit-for-bit equal to the bare controller with the stabilizer off; measured ZMP offset -> CoM
// target moved as the DCM/ZMP law predicts; a CoM perturbation decays as the discrete closed-loop
// law predicts; NaN sensors and references give their defined outcomes; no allocation per tick.
#include <cmath>
#include <cstring>
#include <limits>

#include <gtest/gtest.h>

#include "tests/wbc/tick_rig.hpp"
#include "toolchain/alloc_guard/alloc_guard.hpp"

using namespace cocarry;
using namespace cocarry::wbc;
using Rig = cocarry::wbc::testing::TickRig<double>;
using Vec3 = Eigen::Vector3d;

namespace {

// ~3 MB each: static storage, created once for the executable.
Rig& rig() {
  static auto* r = new Rig();
  return *r;
}
Rig& twin() {
  static auto* r = new Rig();
  return *r;
}
RobotController<double>& bare() {
  static auto* c = new RobotController<double>();
  return *c;
}

void stabilizer_off(TickSettings<double>& s) { s.stabilizer.enabled = false; }

}  // namespace

TEST(WbcTick, StabilizerOffEqualsTheBareControllerBitForBit) {
  Rig& r = rig();
  ASSERT_EQ(r.init(stabilizer_off), Status::kOk);
  RobotController<double>& c = bare();
  ASSERT_EQ(c.configure(r.model, r.settings.wbc, r.q0), Status::kOk);
  // The bare controller's references, built here from the WPG sample: CoM as is, torso at its
  // standing orientation (feet yaw 0), grasp targets from the manipulation reference.
  RobotController<double>::References ref;
  ref.posture = r.q0.tail<RobotController<double>::kNj>();
  model::forward_kinematics(r.model, r.data, r.q0);
  model::update_frame_placements(r.model, r.data);
  ref.torso_R = r.data.oRf[r.settings.wbc.torso_frame];
  for (int i = 0; i < 2; ++i) ref.grasp[i] = r.manip.grasp[i];
  ref.object = r.manip.object;
  int differing = 0;
  double moved = 0;
  for (int k = 0; k < 200; ++k) {
    const WbcState state = k < 100 ? WbcState::kDoubleSupport : WbcState::kHoldDoubleSupport;
    r.sway(0.005 * k, 0.02, 0.01, 3.0);
    const auto& out = r.step(state);
    ref.com = r.ref.com_pos;
    ref.com_vel = r.ref.com_vel;
    ref.com_acc = r.ref.com_acc;
    if (c.state() != state) {
      ASSERT_EQ(c.set_state(state), Status::kOk) << k;
    }
    const auto& b = c.update(ref);
    ASSERT_EQ(b.status, WbcStatus::kOk) << k;
    ASSERT_EQ(out.wbc_status, WbcStatus::kOk) << k;
    if (k > 0) {
      EXPECT_EQ(out.status, TickStatus::kOk) << k << " zmp " << static_cast<int>(r.est().zmp_status);
    }
    moved = std::max(moved, std::abs(r.est().com.x() - r.c0.x()));
    differing += std::memcmp(out.q_cmd.data(), b.q_cmd.data(), sizeof(double) * out.q_cmd.size()) != 0;
    differing += std::memcmp(out.qdot_cmd.data(), b.qdot_cmd.data(), sizeof(double) * out.qdot_cmd.size()) != 0;
  }
  EXPECT_EQ(differing, 0);
  // The loop is not trivial: the CoM moved and the estimators saw it.
  EXPECT_GT(moved, 0.015);
  EXPECT_NEAR(r.est().zmp.x(), r.est().com.x(), 0.05);
}

TEST(WbcTick, MeasuredZmpOffsetMovesTheComTargetAsTheLawPredicts) {
  // Stabilizer with the measured-ZMP term (k_z = 0.5) on top of the DCM term (k_xi = 3).
  Rig& r = rig();
  ASSERT_EQ(r.init([](TickSettings<double>& s) { s.stabilizer.zmp_gain = 0.5; }), Status::kOk);
  for (int k = 0; k < 100; ++k) ASSERT_NE(r.step().status, TickStatus::kControllerFault);
  ASSERT_EQ(r.tick.output().status, TickStatus::kOk);
  Rig& t = twin();
  t = r;  // identical history
  const double delta = 0.01;  // the measured CoP 1 cm ahead of where the forces put it
  t.cop_shift = Vec3(delta, 0.0, 0.0);
  const auto& a = r.step();
  const auto& b = t.step();
  ASSERT_EQ(a.status, TickStatus::kOk);
  ASSERT_EQ(b.status, TickStatus::kOk);
  EXPECT_NEAR(t.est().zmp.x() - r.est().zmp.x(), delta, 1e-9);
  // dz = dz_xi + k_z (z_ref + dz_xi - z_meas): d(dz) = -k_z delta. The offset is a LIPM driven by
  // dz, dcdd = omega^2 (dc - dz), integrated semi-implicitly: d(dc) = omega^2 k_z delta dt^2, and
  // the CoM acceleration reference moves by omega^2 k_z delta.
  const double omega2 = 9.81 / r.ref.com_pos.z(), dt = 0.005, kz = 0.5;
  EXPECT_NEAR(b.zmp_correction.x() - a.zmp_correction.x(), -kz * delta, 1e-12);
  EXPECT_NEAR(b.com_target.x() - a.com_target.x(), omega2 * kz * delta * dt * dt, 1e-12);
  EXPECT_GT(b.com_target.x(), a.com_target.x());  // ZMP measured ahead -> CoM target pushed ahead
  EXPECT_NEAR(t.tick.last_references().com_acc.x() - r.tick.last_references().com_acc.x(), omega2 * kz * delta, 1e-9);
  EXPECT_NEAR(b.com_target.y() - a.com_target.y(), 0.0, 1e-12);
}

namespace {

// Discrete closed-loop law, one axis: model CoM c (tracked by the QP's CoM task, eq. 40, and
// integrated with eq. 35) and the stabilizer's offset dc (semi-implicit Euler), in the tick's order.
struct ClosedLoopLaw {
  double omega, k_xi, K, B, dt;
  bool stabilizer;
  double c, cd = 0, dc = 0, dcd = 0;
  double step(double c_ref) {
    const double e = (c - c_ref) + cd / omega;  // DCM error the tick reports
    double rdd = 0;
    if (stabilizer) {
      const double dz = (1.0 + k_xi / omega) * e;
      rdd = omega * omega * (dc - dz);
      dcd += rdd * dt;
      dc += dcd * dt;
    }
    const double a = rdd + B * (dcd - cd) + K * (c_ref + dc - c);
    c += cd * dt + 0.5 * a * dt * dt;
    cd += a * dt;
    return e;
  }
};

void perturbation_decay(bool with_stabilizer) {
  Rig& r = rig();
  ASSERT_EQ(r.init([&](TickSettings<double>& s) { s.stabilizer.enabled = with_stabilizer; }), Status::kOk);
  for (int k = 0; k < 20; ++k) r.step();
  // Perturbation: the CoM is displaced 5 mm ahead of the reference (the reference steps back).
  // (1 cm asks for K d = 1 m/s^2 at once: a ZMP 10 cm ahead, beyond the toes — the unilateral
  // contact forces then cap the acceleration and the linear law no longer applies.)
  const double d = 0.005;
  const double c_ref = r.c0.x() - d;
  r.ref.com_pos.x() = c_ref;
  r.ref.zmp.x() = c_ref;
  const double omega = std::sqrt(9.81 / r.ref.com_pos.z());
  const double K = r.settings.wbc.com.stiffness;
  ClosedLoopLaw law{omega, r.settings.stabilizer.dcm_gain, K, 2.0 * std::sqrt(K), 0.005, with_stabilizer,
                    r.est().com.x()};
  double worst = 0, e0 = 0, e_end = 0, peak = 0;
  for (int k = 0; k < 400; ++k) {  // 2 s
    const auto& out = r.step();
    ASSERT_EQ(out.wbc_status, WbcStatus::kOk) << k;
    const double predicted = law.step(c_ref);
    if (k == 0) e0 = predicted;
    peak = std::max(peak, std::abs(predicted));
    worst = std::max(worst, std::abs(out.dcm_error.x() - predicted));
    e_end = out.dcm_error.x();
  }
  EXPECT_NEAR(e0, d, 2e-4);
  EXPECT_LT(worst, 0.05 * d) << "max deviation from the closed-loop law";
  EXPECT_LT(std::abs(e_end), 0.05 * d);  // decayed
  std::printf("%s: e0 %.4f m, peak |e| %.4f m, max |e - law| %.2e m, e(2 s) %.2e m\n",
              with_stabilizer ? "stabilizer on" : "stabilizer off", e0, peak, worst, e_end);
}

}  // namespace

TEST(WbcTick, KinematicLoopComPerturbationDecaysAsTheDiscreteLawPredicts) {
  perturbation_decay(false);
  perturbation_decay(true);
}

TEST(WbcTick, NanSensorReadingsAndReferencesGiveTheirDefinedOutcomes) {
  Rig& r = rig();
  ASSERT_EQ(r.init([](TickSettings<double>& s) { s.stabilizer.zmp_gain = 0.5; }), Status::kOk);
  for (int k = 0; k < 50; ++k) r.step();
  ASSERT_EQ(r.tick.output().status, TickStatus::kOk);
  const double nan = std::numeric_limits<double>::quiet_NaN();

  // Ankle F/T NaN: ZMP estimate held, ZMP term dropped, command still computed by the QP.
  const Vec3 zmp_before = r.est().zmp;
  r.now_us += 5000;
  r.synthesise();
  r.sensors.ankle[0].force.x() = nan;
  const auto& a = r.tick.update(r.ref, r.estimate(), r.manip, WbcState::kDoubleSupport);
  EXPECT_EQ(a.status, TickStatus::kSensorFault);
  EXPECT_EQ(r.est().zmp_status, Status::kInvalidInput);
  EXPECT_EQ(a.wbc_status, WbcStatus::kOk);
  EXPECT_EQ(r.est().zmp, zmp_before);
  EXPECT_TRUE(a.q_cmd.allFinite());

  // IMU NaN: attitude held, the tilt term of the CoM estimate held (no jump).
  const Vec3 com_est_before = r.est().com;
  r.now_us += 5000;
  r.synthesise();
  r.sensors.imu.gyro.y() = nan;
  const auto& b = r.tick.update(r.ref, r.estimate(), r.manip, WbcState::kDoubleSupport);
  EXPECT_EQ(b.status, TickStatus::kSensorFault);
  EXPECT_EQ(r.est().attitude_status, Status::kInvalidInput);
  EXPECT_LT((r.est().com - com_est_before).norm(), 1e-4);
  EXPECT_TRUE(b.q_cmd.allFinite());

  // Wrist NaN and encoder NaN: flagged; the encoders are not fed back.
  r.now_us += 5000;
  r.synthesise();
  r.sensors.wrist[1].torque.z() = nan;
  r.sensors.encoders(3) = nan;
  const auto& c = r.tick.update(r.ref, r.estimate(), r.manip, WbcState::kDoubleSupport);
  EXPECT_EQ(c.status, TickStatus::kSensorFault);
  EXPECT_EQ(r.est().wrench_status, Status::kInvalidInput);
  EXPECT_EQ(r.est().encoder_status, Status::kInvalidInput);
  EXPECT_TRUE(r.est().h_ext.allFinite());

  // NaN in the WPG reference: the controller's failure policy keeps the last command (damped).
  const auto q_prev = r.tick.output().q_cmd;
  const auto v_prev = r.tick.controller().output().v;
  r.ref.com_pos.y() = nan;
  r.now_us += 5000;
  r.synthesise();
  const auto& d = r.tick.update(r.ref, r.estimate(), r.manip, WbcState::kDoubleSupport);
  EXPECT_EQ(d.status, TickStatus::kControllerFault);
  EXPECT_EQ(d.wbc_status, WbcStatus::kInvalidReference);
  EXPECT_LE((d.q_cmd - q_prev).cwiseAbs().maxCoeff(), v_prev.cwiseAbs().maxCoeff() * 0.005 + 1e-15);
  // Valid again: the QP solves again at once; the tick after that has fresh contact forces
  // (the failed tick had none, so its ankle readings showed no contact: kNotReady, a sensor fault).
  r.ref.com_pos.y() = r.c0.y();
  EXPECT_EQ(r.step().wbc_status, WbcStatus::kOk);
  EXPECT_EQ(r.step().status, TickStatus::kOk);
  // An FSM state out of range keeps the previous one.
  r.now_us += 5000;
  r.synthesise();
  EXPECT_EQ(r.tick.update(r.ref, r.estimate(), r.manip, static_cast<WbcState>(200)).status,
            TickStatus::kInvalidInput);
  EXPECT_EQ(r.tick.output().state, WbcState::kDoubleSupport);
}

TEST(WbcTick, WalkingPhasesSelectTheSubtaskAndTheSwingFootIsShiftedByTheDcmError) {
  EXPECT_EQ(WholeBodyTick<double>::select_state(WbcState::kDoubleSupport, wpg::SupportPhase::kLeftSingleSupport),
            WbcState::kLeftSingleSupport);
  EXPECT_EQ(WholeBodyTick<double>::select_state(WbcState::kHoldLeftSingleSupport, wpg::SupportPhase::kRightSingleSupport),
            WbcState::kHoldRightSingleSupport);
  EXPECT_EQ(WholeBodyTick<double>::select_state(WbcState::kHoldDoubleSupport, wpg::SupportPhase::kDoubleSupport),
            WbcState::kHoldDoubleSupport);
  EXPECT_EQ(WholeBodyTick<double>::select_state(WbcState::kSqueeze, wpg::SupportPhase::kLeftSingleSupport),
            WbcState::kSqueeze);
  // Step adjustment, stabilizer alone: shift = k_step smoothstep(phase) e_xi.
  StabilizerSettings<double> s;
  s.step_gain = 1.0;
  Stabilizer<double> st;
  ASSERT_EQ(st.configure(s), Status::kOk);
  StabilizerInput<double> in;
  in.com_ref = Vec3(0, 0, 0.8);
  in.com = Vec3(0.01, -0.02, 0.8);
  in.swing_active = true;
  in.swing_phase = 0.25;
  const double fade = 0.25 * 0.25 * (3 - 2 * 0.25);
  const auto& out = st.update(in);
  EXPECT_NEAR(out.swing_correction.x(), fade * 0.01, 1e-15);
  EXPECT_NEAR(out.swing_correction.y(), fade * -0.02, 1e-15);
  in.swing_phase = 1.0;
  in.com = Vec3(0.2, 0, 0.8);
  EXPECT_DOUBLE_EQ(st.update(in).swing_correction.x(), s.max_step_adjustment);
  in.swing_active = false;
  EXPECT_EQ(st.update(in).swing_correction, Eigen::Vector2d::Zero());
}

TEST(WbcTick, NoAllocationPerTickAcrossStates) {
  Rig& r = rig();
  ASSERT_EQ(r.init(), Status::kOk);
  const WbcState states[] = {WbcState::kDoubleSupport, WbcState::kPregrasp, WbcState::kSqueeze,
                             WbcState::kHoldLift, WbcState::kHoldDoubleSupport, WbcState::kDoubleSupport};
  r.step();
  std::uint64_t allocations = 0;
  int k = 0;
  for (WbcState s : states) {
    for (int i = 0; i < 10; ++i, ++k) {
      r.sway(0.005 * k, 0.01, 0.005, 3.0);
      cocarry::testing::AllocationCounter counter;
      r.step(s);
      allocations += counter.allocations();
    }
  }
  EXPECT_TRUE(cocarry::testing::interposer_active());
  EXPECT_EQ(allocations, 0u);
}

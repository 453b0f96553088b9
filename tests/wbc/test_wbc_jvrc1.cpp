// The firmware robot (JVRC-1): physics of the holding tick, and CoM tracking of a WPG leader
// trajectory at 0.1 m/s on the kinematic loop (the spec's Fig. 8 before physics), walking with and
// without the hold constraints.
#include <cmath>
#include <cstdio>
#include <memory>

#include <gtest/gtest.h>

#include "fw/wbc/robot_wbc.hpp"
#include "fw/wbc/whole_body_tick.hpp"
#include "toolchain/cli/wpg/walk_runner.hpp"
#include "tests/wbc/physics_check.hpp"

using namespace cocarry;
using namespace cocarry::wbc;
using Vec3 = Eigen::Vector3d;
using Controller = RobotController<double>;

namespace {

struct Jvrc {
  model::RobotModel<double> model;
  model::RobotData<double> data;
  Controller wbc;
  Controller::References ref;
  model::RobotModel<double>::ConfigVector q0;
  WbcSettings<double> settings;

  Status init() {
    if (!ok(model::build_robot_model(model))) return Status::kInvalidInput;
    if (!ok(robot_default_settings(settings))) return Status::kInvalidInput;
    if (!ok(robot_standing_configuration(model, data, q0))) return Status::kInvalidInput;
    const Status s = wbc.configure(model, settings, q0);
    ref.posture = q0.tail<Controller::kNj>();
    model::forward_kinematics(model, data, q0);
    model::update_frame_placements(model, data);
    ref.torso_R = data.oRf[settings.torso_frame];
    for (int i = 0; i < 2; ++i) {
      ref.grasp[i].R = data.oRf[settings.grasp_frame[i]];
      ref.grasp[i].p = data.opf[settings.grasp_frame[i]];
    }
    model::center_of_mass(model, data, q0);
    ref.com = data.com;
    return s;
  }
  Vec3 com(const model::RobotModel<double>::ConfigVector& q) {
    model::center_of_mass(model, data, q);
    return data.com;
  }
  Vec3 sole(int foot) {
    model::forward_kinematics(model, data, q0);
    model::update_frame_placements(model, data);
    return data.opf[settings.foot_frame[foot]];
  }
};

Jvrc& rig() {
  static auto* r = new Jvrc();  // ~2 MB: one instance for the whole executable
  return *r;
}

// The walking subtask for the WPG's support phase: the firmware tick's own selection.
WbcState walking_state(wpg::SupportPhase p, bool hold) {
  return WholeBodyTick<double>::select_state(hold ? WbcState::kHoldDoubleSupport : WbcState::kDoubleSupport, p);
}

}  // namespace

TEST(WbcJvrc1, HoldingTickSatisfiesContactsDynamicsAndHold) {
  Jvrc& r = rig();
  ASSERT_EQ(r.init(), Status::kOk);
  ASSERT_EQ(r.wbc.set_state(WbcState::kHoldDoubleSupport), Status::kOk);
  double worst_acc = 0, worst_dyn = 0;
  for (int k = 0; k < 100; ++k) {
    const auto q = r.wbc.output().q;
    const auto v = r.wbc.output().v;
    r.ref.com.x() += 0.1 * 0.005;
    r.ref.com_vel.x() = 0.1;
    const auto& out = r.wbc.update(r.ref);
    ASSERT_EQ(out.status, WbcStatus::kOk) << k << " " << qp::to_string(out.qp_status);
    const auto res = cocarry::wbc::testing::check_tick_physics(r.model, r.wbc, q, v, subtask(WbcState::kHoldDoubleSupport));
    worst_acc = std::max(worst_acc, res.foot_acc);
    worst_dyn = std::max(worst_dyn, res.dynamics);
    // Hold (Sect. 4.3.5): zero relative acceleration of the two grasp frames.
    static model::RobotData<double> d;
    model::forward_kinematics(r.model, d, q, v, out.qdd);
    const auto a0 = model::frame_bias_acceleration(r.model, d, r.settings.grasp_frame[0], model::ReferenceFrame::kWorldAligned);
    const auto a1 = model::frame_bias_acceleration(r.model, d, r.settings.grasp_frame[1], model::ReferenceFrame::kWorldAligned);
    EXPECT_LT((a0 - a1).cwiseAbs().maxCoeff(), 1e-9);
  }
  EXPECT_LT(worst_acc, 1e-9);
  EXPECT_LT(worst_dyn, 1e-8);
  std::printf("JVRC-1 hold DS: max foot acceleration %.2e, max dynamics residual %.2e\n", worst_acc, worst_dyn);
}

TEST(WbcJvrc1, TracksTheLeaderWpgCoMAtTenCentimetresPerSecond) {
  for (bool hold : {false, true}) {
    Jvrc& r = rig();
    ASSERT_EQ(r.init(), Status::kOk);
    // WPG leader at 0.1 m/s from the robot's own feet, mass and CoM height.
    wpg::tools::WalkScenario sc;
    sc.settings = wpg::Settings<double>::for_mode(wpg::Mode::kLeader);
    sc.settings.mass = r.model.total_mass;
    sc.settings.com_height = r.com(r.q0).z();
    const Vec3 left = r.sole(0), right = r.sole(1);
    sc.settings.foot_separation = left.y() - right.y();
    sc.left = wpg::FootPose<double>{left.x(), left.y(), 0.0};
    sc.right = wpg::FootPose<double>{right.x(), right.y(), 0.0};
    sc.duration_s = 8.0;
    sc.velocity = Eigen::Vector2d(0.1, 0.0);
    static wpg::Wpg<double> gen;
    const auto log = wpg::tools::run_walk(sc, gen);
    ASSERT_EQ(log.init_status, wpg::WpgStatus::kOk);
    ASSERT_GT(log.samples.size(), 1000u);
    // Settle the CoM onto the WPG's initial CoM in double support (2 s, cosine), then walk.
    const Vec3 c0 = r.com(r.q0), c1 = log.samples.front().ref.com_pos;
    ASSERT_EQ(r.wbc.set_state(walking_state(wpg::SupportPhase::kDoubleSupport, hold)), Status::kOk);
    const double T = 2.0, pi = 3.141592653589793;
    for (int k = 1; k <= 500; ++k) {
      const double t = std::min(k * 0.005, T), s = 0.5 - 0.5 * std::cos(pi * t / T);
      r.ref.com = c0 + s * (c1 - c0);
      r.ref.com_vel = (k * 0.005 < T ? 0.5 * pi / T * std::sin(pi * t / T) : 0.0) * (c1 - c0);
      r.ref.com_acc = (k * 0.005 < T ? 0.5 * (pi / T) * (pi / T) * std::cos(pi * t / T) : 0.0) * (c1 - c0);
      ASSERT_EQ(r.wbc.update(r.ref).status, WbcStatus::kOk);
    }
    double sum2 = 0.0, worst = 0.0, worst_dyn = 0.0, worst_acc = 0.0;
    int n = 0, failures = 0, steps = 0;
    wpg::SupportPhase last = wpg::SupportPhase::kDoubleSupport;
    for (const auto& sample : log.samples) {
      const auto& w = sample.ref;
      const WbcState st = walking_state(w.phase, hold);
      ASSERT_EQ(r.wbc.set_state(st), Status::kOk);
      steps += (w.phase != last && w.phase != wpg::SupportPhase::kDoubleSupport) ? 1 : 0;
      last = w.phase;
      r.ref.com = w.com_pos;
      r.ref.com_vel = w.com_vel;
      r.ref.com_acc = w.com_acc;
      if (w.swing.active) {
        r.ref.swing_pos = w.swing.pos;
        r.ref.swing_vel = w.swing.vel;
        r.ref.swing_acc = w.swing.acc;
        r.ref.swing_yaw = w.swing.yaw;
        r.ref.swing_yaw_rate = w.swing.yaw_rate;
      }
      const auto q = r.wbc.output().q;
      const auto v = r.wbc.output().v;
      const auto& out = r.wbc.update(r.ref);
      if (out.status != WbcStatus::kOk) {
        ++failures;
        continue;
      }
      if (n % 50 == 0) {
        const auto res = cocarry::wbc::testing::check_tick_physics(r.model, r.wbc, q, v, subtask(st));
        worst_dyn = std::max(worst_dyn, res.dynamics);
        worst_acc = std::max(worst_acc, res.foot_acc);
      }
      // Error of the achieved CoM (model state after this tick) against this tick's reference.
      const Vec3 e = r.com(out.q) - w.com_pos;
      const double e2 = e.head<2>().squaredNorm();
      sum2 += e2;
      worst = std::max(worst, std::sqrt(e2));
      ++n;
    }
    const double rms = std::sqrt(sum2 / n);
    const Vec3 travelled = r.com(r.wbc.output().q) - c1;
    std::printf("JVRC-1 walk%s: %d ticks, %d steps, CoM RMS %.3f mm, max %.3f mm, travelled %.3f m, "
                "dynamics residual %.1e, foot acc %.1e\n",
                hold ? " holding" : "", n, steps, rms * 1e3, worst * 1e3, travelled.x(), worst_dyn, worst_acc);
    EXPECT_EQ(failures, 0);
    EXPECT_GE(steps, 6);
    EXPECT_GT(travelled.x(), 0.5);  // it really walked (0.1 m/s over ~7 s of steps)
    EXPECT_LT(rms, 1e-3);
    EXPECT_LT(worst_dyn, 1e-8);
    EXPECT_LT(worst_acc, 1e-9);
  }
}

// The whole-body tick walking behind the WPG leader at 0.1 m/s (JVRC-1, on the kinematic loop of
// tick_rig.hpp: no plant, the ankle F/T read the QP's own contact forces; stabilizer off, then on
// with the measured-ZMP term and the swing step adjustment): the WPG phase drives DS/LSS/RSS
// through select_state, every tick solves, the CoM follows the WPG within 1 mm RMS. Meanwhile the
// wrists feel a known, time-varying pull applied at points on the hands, and the estimated wrench
// for the WPG (eq. 7's h_ext at the CoM) must equal that load summed at the CoM from the contact
// points while the hands and the CoM move.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "tests/wbc/tick_rig.hpp"
#include "toolchain/cli/wpg/walk_runner.hpp"

using namespace cocarry;
using namespace cocarry::wbc;
using Vec3 = Eigen::Vector3d;

namespace {

double walk(bool stabilizer) {
  static auto* rig = new cocarry::wbc::testing::TickRig<double>();
  auto& r = *rig;
  EXPECT_EQ(r.init([&](TickSettings<double>& s) {
    s.stabilizer.enabled = stabilizer;
    s.stabilizer.zmp_gain = 0.3;
    s.stabilizer.step_gain = 1.0;
  }),
            Status::kOk);
  wpg::tools::WalkScenario sc;
  sc.settings = wpg::Settings<double>::for_mode(wpg::Mode::kLeader);
  sc.settings.mass = r.model.total_mass;
  sc.settings.com_height = r.c0.z();
  sc.settings.foot_separation = r.ref.left_foot.y - r.ref.right_foot.y;
  sc.left = r.ref.left_foot;
  sc.right = r.ref.right_foot;
  sc.duration_s = 8.0;
  sc.velocity = Eigen::Vector2d(0.1, 0.0);
  static wpg::Wpg<double> gen;
  const auto log = wpg::tools::run_walk(sc, gen);
  EXPECT_EQ(log.init_status, wpg::WpgStatus::kOk);
  if (log.samples.empty()) return 1.0;
  // Settle onto the WPG's initial CoM in DS (2 s, cosine, LIPM-consistent ZMP).
  const Vec3 c0 = r.c0, c1 = log.samples.front().ref.com_pos;
  const double T = 2.0, pi = 3.141592653589793, omega2 = 9.81 / c0.z();
  for (int k = 1; k <= 500; ++k) {
    const double t = std::min(k * 0.005, T), s = 0.5 - 0.5 * std::cos(pi * t / T);
    r.ref.com_pos = c0 + s * (c1 - c0);
    r.ref.com_vel = (k * 0.005 < T ? 0.5 * pi / T * std::sin(pi * t / T) : 0.0) * (c1 - c0);
    r.ref.com_acc = (k * 0.005 < T ? 0.5 * (pi / T) * (pi / T) * std::cos(pi * t / T) : 0.0) * (c1 - c0);
    r.ref.zmp = (r.ref.com_pos - r.ref.com_acc / omega2).head<2>();
    EXPECT_EQ(r.step(WbcState::kDoubleSupport).wbc_status, WbcStatus::kOk) << k;
  }
  // The wrist loads: a partner pulling forward and down on both hands, at points 10 cm below the
  // wrist sensors, varying in time so that a held or stale estimate would not match.
  const Vec3 F_right(12.0, 4.0, -18.0), F_left(8.0, -6.0, -22.0);
  r.wrist_contact[0] = Vec3(0.0, 0.0, -0.10);
  r.wrist_contact[1] = Vec3(0.02, 0.0, -0.10);
  double sum2 = 0, worst = 0, worst_h = 0, worst_dcm = 0, min_moment = 1e9;
  double t = 0;
  int n = 0, faults = 0, sensor_faults = 0, steps = 0, single = 0, wrench_faults = 0;
  wpg::SupportPhase last = wpg::SupportPhase::kDoubleSupport;
  for (const auto& sample : log.samples) {
    r.ref = sample.ref;
    t += 0.005;
    const double scale = 1.0 + 0.5 * std::sin(2.0 * 3.141592653589793 * t / 3.0);
    r.wrist_force[0] = scale * F_right;
    r.wrist_force[1] = scale * F_left;
    steps += (r.ref.phase != last && r.ref.phase != wpg::SupportPhase::kDoubleSupport) ? 1 : 0;
    last = r.ref.phase;
    const auto& out = r.step(WbcState::kDoubleSupport);  // the walking family: the phase picks
    faults += out.status == TickStatus::kControllerFault;
    sensor_faults += out.status == TickStatus::kSensorFault;
    single += out.state != WbcState::kDoubleSupport;
    EXPECT_EQ(out.state, WholeBodyTick<double>::select_state(WbcState::kDoubleSupport, r.ref.phase));
    model::center_of_mass(r.model, r.data, r.tick.controller().output().q);
    const double e = (r.data.com - r.ref.com_pos).head<2>().norm();
    sum2 += e * e;
    worst = std::max(worst, e);
    wrench_faults += r.est().wrench_status != Status::kOk;
    worst_h = std::max(worst_h, (r.est().h_ext - r.h_applied).cwiseAbs().maxCoeff());
    min_moment = std::min(min_moment, r.h_applied.tail<3>().norm());
    worst_dcm = std::max(worst_dcm, out.dcm_error.norm());
    ++n;
  }
  model::center_of_mass(r.model, r.data, r.tick.controller().output().q);
  const double travelled = r.data.com.x() - c1.x(), rms = std::sqrt(sum2 / n);
  std::printf("tick walk, stabilizer %s: %d ticks (%d single support), %d steps, CoM RMS %.3f mm, max %.3f mm, travelled %.3f m, "
              "max |DCM error| %.3f mm, sensor faults %d, max |h_ext - applied| %.1e\n",
              stabilizer ? "on" : "off", n, single, steps, rms * 1e3, worst * 1e3, travelled, worst_dcm * 1e3, sensor_faults, worst_h);
  EXPECT_EQ(faults, 0);
  EXPECT_EQ(sensor_faults, 0);
  EXPECT_EQ(wrench_faults, 0);
  EXPECT_GE(steps, 6);
  EXPECT_GT(single, 600);
  EXPECT_GT(travelled, 0.5);
  // The check is not vacuous: the load has a moment about the CoM of several N m all along.
  EXPECT_GT(min_moment, 1.0);
  EXPECT_LT(worst_h, 1e-9);  // h_ext = the applied load at the CoM (double rounding only)
  return rms;
}

}  // namespace

TEST(WbcTickWalk, KinematicLoopWalksBehindTheLeaderWpgAndEstimatesTheAppliedWristLoad) {
  // Off: the bare controller's tracking (about 0.7 mm RMS). On: the stabilizer answers the
  // controller's own tracking lag (the only DCM error of a kinematic loop) by moving the CoM
  // target, so the CoM departs a little more from the WPG's; both stay within the 1 mm bound.
  EXPECT_LT(walk(false), 1e-3);
  EXPECT_LT(walk(true), 1e-3);
}

// Validation of the WPGs on whole walks (docs/wpg.md "Tests and benchmark"): each test checks physics or the spec's numbers.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "toolchain/cli/wpg/walk_runner.hpp"

namespace w = cocarry::wpg;
namespace wt = cocarry::wpg::tools;

namespace {

w::Wpg<double>& generator() {
  static w::Wpg<double> g;  // ~10 MB of static storage, reused by every test
  return g;
}

double mean_velocity(const wt::WalkLog& log, double t0, double t1) {
  const wt::SampleLog* a = nullptr;
  const wt::SampleLog* b = nullptr;
  for (const auto& s : log.samples) {
    const double t = static_cast<double>(s.ref.stamp_us) * 1e-6;
    if (a == nullptr && t >= t0) a = &s;
    if (t <= t1) b = &s;
  }
  return (b->ref.com_pos.x() - a->ref.com_pos.x()) / (static_cast<double>(b->ref.stamp_us - a->ref.stamp_us) * 1e-6);
}

// Minimum ZMP margin at the MPC samples (where eq. 13 is imposed) and at every 5 ms sample.
struct Margins {
  double at_mpc_samples = 1.0;
  double everywhere = 1.0;
};
Margins margins(const wt::WalkLog& log) {
  Margins m;
  for (const auto& s : log.samples) {
    m.everywhere = std::min(m.everywhere, s.zmp_margin);
    if (s.ref.stamp_us % w::kSamplePeriodUs == 0) m.at_mpc_samples = std::min(m.at_mpc_samples, s.zmp_margin);
  }
  return m;
}

// The robot, as physics sees it (not read back from the generator's settings): JVRC-1's mass from
// its URDF (62.4 kg, checked against the model in test_model_dynamics), standard gravity, and its
// 0.20 m long soles (the rsdf sole rectangle, checked in test_model_frontend).
constexpr double kRobotMass = 62.4;
constexpr double kGravity = 9.81;
constexpr double kSoleLength = 0.20;

// Eq. 13 holds at the MPC samples; in between, the constant-jerk interpolation may overshoot the
// box by a fraction of a millimetre (the margins are 10-20 mm).
constexpr double kBetweenSamplesTolerance = 2e-4;

}  // namespace

TEST(WpgWalk, StandardWalkKeepsZmpInsideAndTracksVelocity) {
  for (w::Mode mode : {w::Mode::kStandard, w::Mode::kLeader}) {
    wt::WalkScenario sc;
    sc.settings = w::Settings<double>::for_mode(mode);
    sc.duration_s = 20.0;
    sc.velocity = Eigen::Vector2d(0.1, 0.0);
    const wt::WalkLog log = wt::run_walk(sc, generator());
    ASSERT_EQ(log.init_status, w::WpgStatus::kOk);
    int failures = 0;
    for (const auto& p : log.plans) failures += p.status != w::WpgStatus::kOk;
    EXPECT_EQ(failures, 0) << w::to_string(mode);
    const Margins mg = margins(log);
    const double min_margin = mg.everywhere;
    EXPECT_GE(mg.at_mpc_samples, -1e-9) << w::to_string(mode);
    EXPECT_GE(mg.everywhere, -kBetweenSamplesTolerance) << w::to_string(mode);
    // Footsteps alternate and respect their bounds (eq. 15) in the preceding foot's frame.
    int steps = 0;
    bool last_left = false;
    for (std::size_t i = 1; i < log.samples.size(); ++i) {
      const auto& a = log.samples[i - 1].ref;
      const auto& b = log.samples[i].ref;
      const bool left_moved = a.left_foot.x != b.left_foot.x || a.left_foot.y != b.left_foot.y;
      const bool right_moved = a.right_foot.x != b.right_foot.x || a.right_foot.y != b.right_foot.y;
      EXPECT_FALSE(left_moved && right_moved);
      if (!left_moved && !right_moved) continue;
      ++steps;
      const w::FootPose<double>& moved = left_moved ? b.left_foot : b.right_foot;
      const w::FootPose<double>& ref_foot = left_moved ? b.right_foot : b.left_foot;
      const double c = std::cos(ref_foot.yaw), sn = std::sin(ref_foot.yaw);
      const double dx = moved.x - ref_foot.x, dy = moved.y - ref_foot.y;
      const double lx = c * dx + sn * dy, ly = -sn * dx + c * dy;
      const double side = left_moved ? 1.0 : -1.0;
      EXPECT_GE(lx, sc.settings.step_x_min - 1e-9);
      EXPECT_LE(lx, sc.settings.step_x_max + 1e-9);
      EXPECT_GE(side * ly, sc.settings.step_y_min - 1e-9);
      EXPECT_LE(side * ly, sc.settings.step_y_max + 1e-9);
      if (steps > 1) {
        EXPECT_NE(last_left, left_moved) << "feet must alternate";
      }
      last_left = left_moved;
    }
    EXPECT_EQ(steps, 24);  // (20 s - 0.8 s) / 0.8 s landings
    // Mean velocity over whole steps after the start-up (steps start at 0.8 s, period 0.8 s).
    const double v = mean_velocity(log, 4.0, 20.0);
    EXPECT_NEAR(v, 0.1, 0.005) << w::to_string(mode);
    std::printf("%s: min ZMP margin %.4f m, mean velocity %.4f m/s\n", w::to_string(mode), min_margin, v);
  }
}

TEST(WpgWalk, Fig6StaticCoMOffsetMatchesEq7) {
  // Standing (no steps), leader WPG with damping-only tracking, constant 150 N forward pull: at
  // rest eq. 7 with z = foot centre gives c_x = -c^z f_x / (m g - f_z), with the robot's mass and
  // the height at which the generator keeps the CoM. The generator runs on its defaults, so this
  // also fails if they do not describe the robot.
  double offset[2];
  const double fz_values[2] = {0.0, -500.0};
  for (int i = 0; i < 2; ++i) {
    wt::WalkScenario sc;
    sc.settings = w::Settings<double>::for_mode(w::Mode::kLeader);
    sc.settings.walk = false;
    sc.settings.lead_stiffness[0] = sc.settings.lead_stiffness[1] = 0.0;
    sc.duration_s = 12.0;
    sc.velocity.setZero();
    const double fz = fz_values[i];
    // The pull builds up over 4 s: a sudden 150 N pull cannot be resisted without a step (the CoM
    // must move back, which needs the ZMP ahead of c + beta f, outside the sole), so the MPC says
    // "infeasible" for a step input (tested in the bad-input tests).
    sc.wrench = [fz](double t, Eigen::Vector3d& f, Eigen::Vector3d&) {
      const double r = std::min(1.0, t / 4.0);
      f = Eigen::Vector3d(150.0 * r, 0.0, fz * r);
    };
    const wt::WalkLog log = wt::run_walk(sc, generator());
    ASSERT_EQ(log.init_status, w::WpgStatus::kOk);
    for (const auto& p : log.plans) ASSERT_EQ(p.status, w::WpgStatus::kOk);
    const auto& last = log.samples.back().ref;
    const double cz = last.com_pos.z();
    const double predicted = -cz * 150.0 / (kRobotMass * kGravity - fz);
    offset[i] = last.com_pos.x();
    EXPECT_NEAR(offset[i], predicted, 0.05 * std::abs(predicted)) << "f_z = " << fz;
    EXPECT_LT(std::abs(last.com_vel.x()), 1e-3);
    std::printf("f_z = %.0f N: CoM offset %.4f m (eq. 7: %.4f m)\n", fz, offset[i], predicted);
  }
  const double mg = kRobotMass * kGravity;
  const double ratio = offset[1] / offset[0], expected = mg / (mg + 500.0);
  EXPECT_NEAR(ratio, expected, 0.05 * expected);
  std::printf("ratio %.4f (eq. 7: %.4f)\n", ratio, expected);
}

TEST(WpgWalk, FollowerWalksAtForceOverDampingAndStops) {
  wt::WalkScenario sc;
  sc.settings = w::Settings<double>::for_mode(w::Mode::kFollower);
  sc.settings.imp_damping[0] = sc.settings.imp_damping[1] = 200.0;
  sc.duration_s = 26.0;
  sc.velocity.setZero();
  sc.wrench = [](double t, Eigen::Vector3d& f, Eigen::Vector3d&) { f = Eigen::Vector3d(t < 20.0 ? 20.0 : 0.0, 0, 0); };
  const wt::WalkLog log = wt::run_walk(sc, generator());
  ASSERT_EQ(log.init_status, w::WpgStatus::kOk);
  for (const auto& p : log.plans) ASSERT_EQ(p.status, w::WpgStatus::kOk);
  const double v = mean_velocity(log, 8.0, 20.0);
  EXPECT_NEAR(v, 20.0 / 200.0, 0.1 * 0.1);
  // After the force drops (t = 20 s) the forward CoM velocity falls below 0.01 m/s within 2 s.
  double t_stop = -1;
  for (const auto& s : log.samples) {
    const double t = static_cast<double>(s.ref.stamp_us) * 1e-6;
    if (t >= 20.0 && std::abs(s.ref.com_vel.x()) < 0.01) {
      t_stop = t;
      break;
    }
  }
  ASSERT_GT(t_stop, 0);
  EXPECT_LE(t_stop - 20.0, 2.0);
  double late = 0;
  for (const auto& s : log.samples) {
    if (static_cast<double>(s.ref.stamp_us) * 1e-6 >= 23.0) late = std::max(late, std::abs(s.ref.com_vel.x()));
  }
  EXPECT_LT(late, 0.01);
  const Margins mg = margins(log);
  const double min_margin = mg.everywhere;
  EXPECT_GE(mg.at_mpc_samples, -1e-9);
  EXPECT_GE(mg.everywhere, -kBetweenSamplesTolerance);
  std::printf("follower: v = %.4f m/s (f/B = 0.1), |v_x| < 0.01 after %.3f s, late max %.4f, margin %.4f\n", v,
              t_stop - 20.0, late, min_margin);
}

TEST(WpgWalk, LeaderWithWrenchUsesBoundedWrenchWhenZmpBinds) {
  // Standing, the leader reference runs 0.12 m forward (beyond the ZMP box): without help the ZMP
  // constraint binds and the CoM lags; with the wrench in x the pull is used, within its bounds.
  double reach[2];
  for (int variant = 0; variant < 2; ++variant) {
    wt::WalkScenario sc;
    sc.settings = w::Settings<double>::for_mode(variant == 0 ? w::Mode::kLeader : w::Mode::kLeaderWithWrench);
    sc.settings.walk = false;
    sc.settings.w_zmp = 1.0;  // weaker centring: the ZMP box (eq. 13) is what stops the CoM
    sc.settings.w_track = 3.0;
    sc.settings.wrench_force_max = 30.0;
    sc.settings.wrench_torque_max = 5.0;
    sc.duration_s = 6.0;
    sc.velocity_fn = [](double t) { return Eigen::Vector2d(t < 2.0 ? 0.06 : 0.0, 0.0); };
    const wt::WalkLog log = wt::run_walk(sc, generator());
    ASSERT_EQ(log.init_status, w::WpgStatus::kOk);
    for (const auto& p : log.plans) ASSERT_EQ(p.status, w::WpgStatus::kOk);
    const auto& last = log.samples.back().ref;
    reach[variant] = last.com_pos.x();
    const Margins mg = margins(log);
    EXPECT_GE(mg.at_mpc_samples, -1e-9);
    EXPECT_GE(mg.everywhere, -kBetweenSamplesTolerance);
    EXPECT_LT(mg.at_mpc_samples, 1e-4) << "the ZMP must reach the edge of its box";
    // The ZMP constraint (eq. 14) binds at the final optimum: some row multiplier is non-zero.
    double zmax = 0;
    for (int i = 0; i < w::kZmpRows; ++i) zmax = std::max(zmax, std::abs(generator().solution().z(i)));
    EXPECT_GT(zmax, 1e-6) << "no active ZMP row";
    if (variant == 1) {
      double fmax = 0, nmax = 0;
      const auto& x = generator().solution().x;
      for (int k = 0; k < w::kHorizon; ++k) {
        fmax = std::max({fmax, std::abs(x(w::VarLayout::wrench_var(k, 0))), std::abs(x(w::VarLayout::wrench_var(k, 1)))});
        nmax = std::max({nmax, std::abs(x(w::VarLayout::wrench_var(k, 2))), std::abs(x(w::VarLayout::wrench_var(k, 3)))});
      }
      EXPECT_LE(fmax, 30.0 + 1e-9);
      EXPECT_LE(nmax, 5.0 + 1e-9);
      // The ZMP bound binds at the end: the optimum presses the force against its bound (a
      // negative f_x moves the ZMP back under the forward CoM, eq. 7).
      double used = 0;
      for (const auto& p : log.plans) used = std::min(used, p.wrench0.x());
      EXPECT_LT(used, -0.5 * 30.0);
      std::printf("leader+wrench: strongest f_x %.2f N, |f| <= %.2f, |n| <= %.2f\n", used, fmax, nmax);
      // Static check of eq. 7 at the end (f_z = 0): z_x = c_x - c^z / g cdd_x + (n_y + c^z f_x) / (m g)
      // with the final reference and the wrench the last plan applies. The CoM itself stands beyond
      // the front of the standing ZMP box (both soles' common x range minus the security margin),
      // so without the wrench the ZMP would be outside; with it, it is on or inside the edge.
      const Eigen::Vector4d h = log.plans.back().wrench0;
      const double cz = last.com_pos.z();
      const double zx = last.com_pos.x() - cz / kGravity * last.com_acc.x() + (h(3) + cz * h(0)) / (kRobotMass * kGravity);
      const double front = std::min(last.left_foot.x, last.right_foot.x) + 0.5 * kSoleLength - sc.settings.margin_x;
      const double back = std::max(last.left_foot.x, last.right_foot.x) - 0.5 * kSoleLength + sc.settings.margin_x;
      std::printf("eq. 7 at the end: CoM %.4f m, ZMP %.4f m, box [%.4f, %.4f] m\n", last.com_pos.x(), zx, back, front);
      EXPECT_GT(last.com_pos.x(), front + 0.005);
      EXPECT_LE(zx, front + 5e-4);
      EXPECT_GE(zx, back - 5e-4);
    }
  }
  EXPECT_GT(reach[1], reach[0] + 0.01);
  std::printf("CoM reach without wrench %.4f m, with %.4f m\n", reach[0], reach[1]);
}

TEST(WpgWalk, UnconstrainedWrenchIsNotUsed) {
  // Standing still with the reference over the feet: nothing binds and the minimised wrench is ~0.
  wt::WalkScenario sc;
  sc.settings = w::Settings<double>::for_mode(w::Mode::kLeaderWithWrench);
  sc.settings.walk = false;
  sc.duration_s = 2.0;
  sc.velocity.setZero();
  const wt::WalkLog log = wt::run_walk(sc, generator());
  for (const auto& p : log.plans) {
    ASSERT_EQ(p.status, w::WpgStatus::kOk);
    EXPECT_LT(p.wrench0.norm(), 1e-6);
  }
}

TEST(WpgWalk, DefaultGaitHoldsNominalStanceAndSwingsSymmetrically) {
  // The MPC's ZMP and sway costs grow with the stance width, so the stance settles on the
  // step_y_min bound (docs/wpg.md); the default bound (0.185 m) keeps it within 5 mm of the
  // nominal 0.19 m. Symmetric stance => the CoM sways equally to both sides of the feet midpoint.
  for (w::Mode mode : {w::Mode::kStandard, w::Mode::kLeader, w::Mode::kFollower}) {
    wt::WalkScenario sc;
    sc.settings = w::Settings<double>::for_mode(mode);
    sc.duration_s = 16.0;
    sc.velocity = Eigen::Vector2d(mode == w::Mode::kFollower ? 0.0 : 0.1, 0.0);
    if (mode == w::Mode::kFollower) {
      sc.wrench = [](double, Eigen::Vector3d& f, Eigen::Vector3d&) { f = Eigen::Vector3d(20.0, 0, 0); };
    }
    const wt::WalkLog log = wt::run_walk(sc, generator());
    ASSERT_EQ(log.init_status, w::WpgStatus::kOk);
    for (const auto& p : log.plans) ASSERT_EQ(p.status, w::WpgStatus::kOk);
    double sep_min = 1, sep_max = 0, lo = 1, hi = -1;
    for (const auto& s : log.samples) {
      const auto& r = s.ref;
      if (r.stamp_us < 4000000) continue;  // after the first steps
      // Separation of the soles in the frame of the left foot (both on the ground in DS).
      if (r.phase == w::SupportPhase::kDoubleSupport) {
        const double c = std::cos(r.left_foot.yaw), sn = std::sin(r.left_foot.yaw);
        const double dy = -sn * (r.left_foot.x - r.right_foot.x) + c * (r.left_foot.y - r.right_foot.y);
        sep_min = std::min(sep_min, dy);
        sep_max = std::max(sep_max, dy);
      }
      const double mid = (r.left_foot.y + r.right_foot.y) / 2;
      lo = std::min(lo, r.com_pos.y() - mid);
      hi = std::max(hi, r.com_pos.y() - mid);
    }
    const double nominal = sc.settings.foot_separation;
    EXPECT_NEAR(sep_min, nominal, 5.5e-3) << w::to_string(mode);
    EXPECT_NEAR(sep_max, nominal, 5.5e-3) << w::to_string(mode);
    // Sway symmetric to 2 mm (it was +0.05 / -0.02 m with the 3 cm inward right foot).
    EXPECT_NEAR(hi, -lo, 2e-3) << w::to_string(mode);
    EXPECT_GT(hi, 0.01) << w::to_string(mode);  // and there is a sway to compare
    std::printf("%s: stance %.4f..%.4f m, CoM sway %+.4f / %+.4f m about the feet midpoint\n", w::to_string(mode),
                sep_min, sep_max, lo, hi);
  }
}

TEST(WpgWalk, FollowerWalksSidewaysUnderALateralPushUpToTheStepReach) {
  // Eq. 17 asks c_dot_y = f_y / B = 35 / 200 = 0.175 m/s. Sideways, a gait cycle (two 0.8 s steps)
  // moves each foot by at most step_y_max - step_y_min (eq. 15: the leading foot opens to
  // step_y_max, the other closes to step_y_min): 0.075 m per 1.6 s = 0.047 m/s, the most any
  // plan can do. The follower must reach that limit (it moved at 3 mm/s with the former 0.01
  // lateral weight), in both directions.
  for (const double fy : {35.0, -35.0}) {
    wt::WalkScenario sc;
    sc.settings = w::Settings<double>::for_mode(w::Mode::kFollower);
    sc.duration_s = 20.0;
    sc.velocity.setZero();
    sc.wrench = [fy](double, Eigen::Vector3d& f, Eigen::Vector3d&) { f = Eigen::Vector3d(0, fy, 0); };
    const wt::WalkLog log = wt::run_walk(sc, generator());
    ASSERT_EQ(log.init_status, w::WpgStatus::kOk);
    for (const auto& p : log.plans) ASSERT_EQ(p.status, w::WpgStatus::kOk);
    const double period = 1e-6 * static_cast<double>(sc.settings.single_support_us + sc.settings.double_support_us);
    const double reach = (sc.settings.step_y_max - sc.settings.step_y_min) / (2 * period);
    const double f_over_b = fy / sc.settings.imp_damping[1];
    ASSERT_GT(std::abs(f_over_b), reach);  // the push asks for more than the steps allow
    // Whole gait cycles after the start-up: 4.0 .. 19.99 s.
    const auto& a = log.samples[static_cast<std::size_t>(4.0 / 0.005)].ref;
    const auto& b = log.samples[static_cast<std::size_t>(20.0 / 0.005)].ref;
    const double vy = (b.com_pos.y() - a.com_pos.y()) / 16.0;
    EXPECT_NEAR(vy, std::copysign(reach, fy), 0.05 * reach);
    const double vx = (b.com_pos.x() - a.com_pos.x()) / 16.0;
    EXPECT_LT(std::abs(vx), 1e-3);
    std::printf("lateral push %.0f N: v_y %.4f m/s (f/B %.3f, step reach %.4f)\n", fy, vy, f_over_b, reach);
  }
}

TEST(WpgWalk, FollowerSidewaysWithinTheStepReachIsAKnownLimit) {
  // Measured limit (docs/wpg.md "Lateral following"): with B_y = 800 N s/m a 35 N push asks for
  // f/B = 0.044 m/s, inside the 0.047 m/s step reach, but the per-sample rows of eq. 18 also
  // penalise the gait's own lateral sway (B c_dot_y ~ 100 N at +-0.13 m/s), so the CoM drifts
  // at a few mm/s. The test pins the measured figure (direction right, well below f/B) so that a
  // fix shows up here; it is not the wanted behaviour.
  for (const double fy : {35.0, -35.0}) {
    wt::WalkScenario sc;
    sc.settings = w::Settings<double>::for_mode(w::Mode::kFollower);
    sc.settings.imp_damping[1] = 800.0;
    sc.duration_s = 20.0;
    sc.velocity.setZero();
    sc.wrench = [fy](double, Eigen::Vector3d& f, Eigen::Vector3d&) { f = Eigen::Vector3d(0, fy, 0); };
    const wt::WalkLog log = wt::run_walk(sc, generator());
    ASSERT_EQ(log.init_status, w::WpgStatus::kOk);
    for (const auto& p : log.plans) ASSERT_EQ(p.status, w::WpgStatus::kOk);
    const double f_over_b = fy / sc.settings.imp_damping[1];
    const double period = 1e-6 * static_cast<double>(sc.settings.single_support_us + sc.settings.double_support_us);
    const double reach = (sc.settings.step_y_max - sc.settings.step_y_min) / (2 * period);
    ASSERT_LT(std::abs(f_over_b), reach);
    const auto& a = log.samples[static_cast<std::size_t>(4.0 / 0.005)].ref;
    const auto& b = log.samples[static_cast<std::size_t>(20.0 / 0.005)].ref;
    const double vy = (b.com_pos.y() - a.com_pos.y()) / 16.0;
    std::printf("lateral push %.0f N, B_y 800: v_y %.4f m/s (f/B %.4f, step reach %.4f)\n", fy, vy, f_over_b, reach);
    EXPECT_GT(vy * fy, 0.0);                          // it moves the way it is pushed
    EXPECT_LT(std::abs(vy), 0.25 * std::abs(f_over_b));  // measured 0.003 m/s: the known limit
  }
}

TEST(WpgWalk, ZmpKeepsTheDefaultSafetyMarginInsideTheSoles) {
  // The security margins (Settings::margin_x / margin_y, 0.02 / 0.01 m by default) shrink every
  // support box of eq. 13: the ZMP, computed here with eq. 7 on the reference CoM and the wrench
  // actually applied, stays that far inside the physical soles (their convex hull in DS), up to
  // the constant-jerk interpolation between MPC samples.
  const w::Settings<double> d{};
  EXPECT_DOUBLE_EQ(d.margin_x, 0.02);
  EXPECT_DOUBLE_EQ(d.margin_y, 0.01);
  for (w::Mode mode : {w::Mode::kStandard, w::Mode::kLeader, w::Mode::kFollower}) {
    wt::WalkScenario sc;
    sc.settings = w::Settings<double>::for_mode(mode);
    sc.duration_s = 12.0;
    sc.velocity = Eigen::Vector2d(mode == w::Mode::kFollower ? 0.0 : 0.1, 0.0);
    if (mode != w::Mode::kStandard) {
      sc.wrench = [](double, Eigen::Vector3d& f, Eigen::Vector3d&) { f = Eigen::Vector3d(20.0, 5.0, -50.0); };
    }
    const wt::WalkLog log = wt::run_walk(sc, generator());
    ASSERT_EQ(log.init_status, w::WpgStatus::kOk);
    for (const auto& p : log.plans) ASSERT_EQ(p.status, w::WpgStatus::kOk);
    double sole_min = 1, at_samples = 1;
    for (const auto& s : log.samples) {
      if (mode == w::Mode::kStandard && s.force.norm() > 0) continue;
      sole_min = std::min(sole_min, s.sole_margin_applied);
      if (s.ref.stamp_us % w::kSamplePeriodUs == 0) at_samples = std::min(at_samples, s.zmp_margin_applied);
    }
    EXPECT_GE(at_samples, -1e-9) << w::to_string(mode);
    EXPECT_GE(sole_min, std::min(d.margin_x, d.margin_y) - kBetweenSamplesTolerance) << w::to_string(mode);
    std::printf("%s: ZMP (applied wrench) >= %.4f m inside the soles\n", w::to_string(mode), sole_min);
  }
}

TEST(WpgWalk, FollowerDampingAcrossTheHeadingLetsTheSwayFollowTheLipm) {
  // Settings::imp_damping_across (docs/wpg.md "Follower across its heading"): the row across the
  // heading uses it in place of imp_damping. Following a 20 N forward pull, with B = 200 across the
  // per-sample rows of eq. 18 hold the gait's lateral sway small and the ZMP near the inner sole
  // edges; with 10 across the CoM sways more and the ZMP sits farther inside the soles. The row
  // along the heading is the same: the forward speed does not change.
  struct Figures {
    double sway, margin, vx;
  };
  auto run = [](double across) {
    wt::WalkScenario sc;
    sc.settings = w::Settings<double>::for_mode(w::Mode::kFollower);
    sc.settings.imp_damping_across = across;
    sc.duration_s = 20.0;
    sc.velocity.setZero();
    sc.wrench = [](double, Eigen::Vector3d& f, Eigen::Vector3d&) { f = Eigen::Vector3d(20.0, 0, 0); };
    const wt::WalkLog log = wt::run_walk(sc, generator());
    EXPECT_EQ(log.init_status, w::WpgStatus::kOk);
    for (const auto& p : log.plans) EXPECT_EQ(p.status, w::WpgStatus::kOk);
    Figures fig{0.0, 0.0, 0.0};
    double lo = 1e9, hi = -1e9, sum = 0.0;
    int n = 0;
    for (std::size_t k = static_cast<std::size_t>(8.0 / 0.005); k < log.samples.size(); ++k) {
      const auto& s = log.samples[k];
      // Lateral sway about the CoM's mean path (world y: the heading is +x).
      lo = std::min(lo, s.ref.com_pos.y());
      hi = std::max(hi, s.ref.com_pos.y());
      if (s.ref.phase != w::SupportPhase::kDoubleSupport) {
        sum += s.sole_margin_applied;
        ++n;
      }
    }
    fig.sway = hi - lo;
    fig.margin = n > 0 ? sum / n : 0.0;
    const auto& a = log.samples[static_cast<std::size_t>(8.0 / 0.005)].ref;
    const auto& b = log.samples.back().ref;
    fig.vx = (b.com_pos.x() - a.com_pos.x()) / (1e-6 * static_cast<double>(b.stamp_us - a.stamp_us));
    return fig;
  };
  const Figures off = run(-1.0), on = run(10.0);
  std::printf("B across off: sway %.4f m, SS ZMP sole margin %.4f m, vx %.4f m/s; 10: %.4f, %.4f, %.4f\n", off.sway,
              off.margin, off.vx, on.sway, on.margin, on.vx);
  EXPECT_GT(on.sway, off.sway);
  EXPECT_GT(on.margin, 2.0 * off.margin);  // measured 11.5 -> 32.7 mm of the 40 mm half width
  EXPECT_NEAR(on.vx, off.vx, 0.1 * std::abs(off.vx));
}

TEST(WpgWalk, FollowerDampingAcrossIsValidatedAndRetuned) {
  w::Settings<double> s = w::Settings<double>::for_mode(w::Mode::kFollower);
  EXPECT_TRUE(s.validate());  // default: off (-1)
  for (double bad : {0.0, std::nan(""), 1e7}) {
    s.imp_damping_across = bad;
    EXPECT_FALSE(s.validate()) << bad;
  }
  s.imp_damping_across = 10.0;
  EXPECT_TRUE(s.validate());
  w::Settings<double> to = w::Settings<double>::for_mode(w::Mode::kFollower);
  w::copy_tunables(to, s);
  EXPECT_EQ(to.imp_damping_across, 10.0);
}

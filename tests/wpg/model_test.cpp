// Reduced model, condensing, step plan and swing foot against independent computations.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "fw/wpg/condensing.hpp"
#include "fw/wpg/lipm.hpp"
#include "fw/wpg/schedule.hpp"
#include "fw/wpg/step_plan.hpp"
#include "fw/wpg/swing_foot.hpp"

namespace w = cocarry::wpg;
using V2 = Eigen::Vector2d;
using V3 = Eigen::Vector3d;

namespace {

// Centre of pressure of the ground reaction from the Newton-Euler balance of the whole robot at
// constant CoM height and constant angular momentum: m c_ddot = f_c + f_ext + m g, and the moments
// about the CoM vanish: (p - c) x f_c + n_ext = 0 with p on the ground (z = 0).
V2 cop_newton_euler(const V3& c, const V3& c_ddot, const V3& f_ext, const V3& n_ext, double m, double g) {
  const V3 f_c = m * c_ddot - f_ext - m * V3(0, 0, -g);
  // Solve (p - c) x f_c = -n_ext for p = (px, py, 0): two linear equations (x and y components).
  // (p - c) = (dx, dy, -cz):  x: dy f_cz + cz f_cy = -n_x ; y: -cz f_cx - dx f_cz = -n_y
  const double dy = (-n_ext.x() - c.z() * f_c.y()) / f_c.z();
  const double dx = (n_ext.y() - c.z() * f_c.x()) / f_c.z();
  return V2(c.x() + dx, c.y() + dy);
}

}  // namespace

TEST(WpgLipm, Eq7MatchesNewtonEulerBalance) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  const double m = 62.4, g = 9.81;
  for (int i = 0; i < 200; ++i) {
    const V3 c(U(rng), U(rng), 0.8 + 0.1 * U(rng));
    const V3 acc(2 * U(rng), 2 * U(rng), 0);
    const V3 f(150 * U(rng), 150 * U(rng), -500 * std::abs(U(rng)));
    const V3 n(20 * U(rng), 20 * U(rng), 0);
    const V2 z = w::zmp_eq7<double>(c.head<2>(), acc.head<2>(), f, n, m, c.z(), g);
    const V2 ref = cop_newton_euler(c, acc, f, n, m, g);
    EXPECT_NEAR(z.x(), ref.x(), 1e-12);
    EXPECT_NEAR(z.y(), ref.y(), 1e-12);
  }
  // Without a wrench eq. 7 reduces to eq. 8.
  const V2 z8 = w::zmp_eq7<double>(V2(0.1, 0.2), V2(1.0, -0.5), V3::Zero(), V3::Zero(), m, 0.8, g);
  EXPECT_NEAR(z8.x(), 0.1 - 0.8 / g * 1.0, 1e-15);
  EXPECT_NEAR(z8.y(), 0.2 + 0.8 / g * 0.5, 1e-15);
}

TEST(WpgLipm, IntegratorComposesExactly) {
  // 20 steps of 5 ms with the same jerk equal one step of 100 ms (constant-jerk polynomial).
  w::AxisState<double> x(0.1, 0.2, -0.3), y = x;
  for (int i = 0; i < 20; ++i) y = w::integrate<double>(y, 1.7, 0.005);
  const w::AxisState<double> z = w::integrate<double>(x, 1.7, 0.1);
  const double T = 0.1;
  EXPECT_NEAR(z(0), 0.1 + 0.2 * T - 0.3 * T * T / 2 + 1.7 * T * T * T / 6, 1e-15);
  EXPECT_NEAR((y - z).norm(), 0.0, 1e-14);
}

TEST(WpgStepPlan, AlternatesAndCoversTime) {
  w::GaitTiming g;
  g.walk_start_us = 800000;
  EXPECT_EQ(w::phase_at(g, 0).kind, w::PhaseKind::kStand);
  EXPECT_EQ(w::phase_at(g, 800000).kind, w::PhaseKind::kStand);  // lift-off instant: still standing
  const w::PhaseAt p1 = w::phase_at(g, 805000);
  EXPECT_EQ(p1.kind, w::PhaseKind::kSingleSupport);
  EXPECT_EQ(p1.swing, w::Foot::kRight);
  EXPECT_EQ(w::support_phase(p1), w::SupportPhase::kLeftSingleSupport);
  EXPECT_EQ(w::phase_at(g, 1500000).kind, w::PhaseKind::kSingleSupport);  // landing instant
  EXPECT_EQ(w::phase_at(g, 1505000).kind, w::PhaseKind::kDoubleSupport);
  EXPECT_EQ(w::phase_at(g, 1600000).kind, w::PhaseKind::kDoubleSupport);
  const w::PhaseAt p2 = w::phase_at(g, 1605000);
  EXPECT_EQ(p2.kind, w::PhaseKind::kSingleSupport);
  EXPECT_EQ(p2.swing, w::Foot::kLeft);
  EXPECT_EQ(w::support_phase(p2), w::SupportPhase::kRightSingleSupport);
  EXPECT_EQ(w::landings_until(g, 1499999), 0);
  EXPECT_EQ(w::landings_until(g, 1500000), 1);
  EXPECT_EQ(w::landings_until(g, 2300000), 2);
  // Durations: single support 0.7 s, double support 0.1 s, every step.
  for (int s = 0; s < 10; ++s) {
    EXPECT_EQ(w::landing_us(g, s) - w::lift_off_us(g, s), 700000);
    EXPECT_EQ(w::lift_off_us(g, s + 1) - w::landing_us(g, s), 100000);
    EXPECT_NE(w::swing_foot_of_step(g, s), w::swing_foot_of_step(g, s + 1));
  }
}

TEST(WpgSwingFoot, BoundaryValuesAndApexExact) {
  const double t_swf = 0.7, r0 = 0.12, rf = 0.35, h = 0.07;
  const w::Pva<double> a = w::swing_xy_eq23(r0, rf, t_swf, 0.0);
  const w::Pva<double> b = w::swing_xy_eq23(r0, rf, t_swf, t_swf);
  EXPECT_DOUBLE_EQ(a.p, r0);
  EXPECT_DOUBLE_EQ(a.v, 0.0);
  EXPECT_NEAR(b.p, rf, 1e-15);
  EXPECT_NEAR(b.v, 0.0, 1e-15);
  const w::Pva<double> z0 = w::swing_z_eq24(h, t_swf, 0.0);
  const w::Pva<double> zm = w::swing_z_eq24(h, t_swf, t_swf / 2);
  const w::Pva<double> zf = w::swing_z_eq24(h, t_swf, t_swf);
  EXPECT_DOUBLE_EQ(z0.p, 0.0);
  EXPECT_DOUBLE_EQ(z0.v, 0.0);
  EXPECT_NEAR(zm.p, h, 1e-15);
  EXPECT_NEAR(zm.v, 0.0, 1e-15);
  EXPECT_NEAR(zf.p, 0.0, 1e-15);
  EXPECT_NEAR(zf.v, 0.0, 1e-15);
  // The two halves join continuously (both pieces evaluated at the junction).
  const double e = 1e-9;
  EXPECT_NEAR(w::swing_z_eq24(h, t_swf, t_swf / 2 - e).p, w::swing_z_eq24(h, t_swf, t_swf / 2 + e).p, 1e-9);
  // Velocities are the derivatives of the positions (central differences).
  for (double t = 0.05; t < t_swf; t += 0.1) {
    const double d = 1e-6;
    EXPECT_NEAR(w::swing_xy_eq23(r0, rf, t_swf, t).v,
                (w::swing_xy_eq23(r0, rf, t_swf, t + d).p - w::swing_xy_eq23(r0, rf, t_swf, t - d).p) / (2 * d), 1e-7);
    EXPECT_NEAR(w::swing_z_eq24(h, t_swf, t).v,
                (w::swing_z_eq24(h, t_swf, t + d).p - w::swing_z_eq24(h, t_swf, t - d).p) / (2 * d), 1e-7);
  }
  // The re-targetable cubic reproduces eq. 23 when the target does not move.
  const w::SwingCubic<double> c0 = w::SwingCubic<double>::from_rest(r0, rf, t_swf);
  const w::SwingCubic<double> c1 = c0.retarget(0.3, rf);
  for (double t = 0.3; t <= t_swf; t += 0.05) {
    EXPECT_NEAR(c1.eval(t).p, w::swing_xy_eq23(r0, rf, t_swf, t).p, 1e-14);
    EXPECT_NEAR(c1.eval(t).v, w::swing_xy_eq23(r0, rf, t_swf, t).v, 1e-13);
  }
  // A moved target is reached at rest, from the current point without a jump.
  const w::SwingCubic<double> c2 = c0.retarget(0.3, rf + 0.05);
  EXPECT_NEAR(c2.eval(0.3).p, c0.eval(0.3).p, 1e-15);
  EXPECT_NEAR(c2.eval(0.3).v, c0.eval(0.3).v, 1e-14);
  EXPECT_NEAR(c2.eval(t_swf).p, rf + 0.05, 1e-15);
  EXPECT_NEAR(c2.eval(t_swf - 1e-12).v, 0.0, 1e-9);
}

namespace {

struct Fixture {
  w::Settings<double> st;
  w::GaitTiming g;
  w::FootPose<double> left{0.02, 0.1, 0.1}, right{-0.01, -0.09, 0.05};
};

}  // namespace

TEST(WpgCondensing, MatchesForwardSimulationAndLocalZmp) {
  Fixture fx;
  fx.g.walk_start_us = 300000;  // the horizon holds standing samples, then steps
  const std::int64_t now = 200000;
  const w::Schedule<double> sc = w::build_schedule(fx.st, fx.g, now, fx.left, fx.right, 0.4);
  ASSERT_GE(sc.used_steps, 1);

  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1, 1);
  w::WrenchPrediction<double> pred;
  w::ZmpCoefficients<double> coef[w::kHorizon];
  for (int k = 0; k < w::kHorizon; ++k) {
    pred.force[k] = V3(40 * U(rng), 40 * U(rng), -200 + 50 * U(rng));
    pred.torque[k] = V3(5 * U(rng), 5 * U(rng), 0);
    coef[k] = w::zmp_coefficients(fx.st.mass, fx.st.com_height, fx.st.gravity, pred.force[k].z());
  }
  w::Condensing<double> cd;
  EXPECT_TRUE(cd.set_zmp_coefficients(coef));
  EXPECT_FALSE(cd.set_zmp_coefficients(coef));  // unchanged: nothing rebuilt

  for (int variant = 0; variant < 2; ++variant) {
    w::VarLayout lay;
    lay.wrench = variant == 1;
    const int n = lay.n();
    Eigen::VectorXd x(n);
    for (int i = 0; i < n; ++i) x(i) = U(rng);
    for (int j = 1; j <= w::kMaxFootsteps; ++j) {  // plausible footsteps
      x(w::VarLayout::step(j, 0)) = 0.1 * U(rng);
      x(w::VarLayout::step(j, 1)) = 0.2;
    }
    w::AxisState<double> x0[2] = {w::AxisState<double>(0.01, 0.05, 0.1), w::AxisState<double>(-0.02, 0.01, -0.2)};

    Eigen::MatrixXd Sm(6 * w::kHorizon, n), Sz(2 * w::kHorizon, n);
    Eigen::VectorXd s(6 * w::kHorizon), sz(2 * w::kHorizon);
    w::dense_condensed(cd, lay, x0, sc, pred, Sm, s, Sz, sz);
    const Eigen::VectorXd com = Sm * x + s;
    const Eigen::VectorXd zl = Sz * x + sz;

    // Independent forward simulation (explicit constant-jerk polynomials) and eq. 7 by Newton-Euler.
    const double T = 0.1;
    double st[2][3] = {{x0[0](0), x0[0](1), x0[0](2)}, {x0[1](0), x0[1](1), x0[1](2)}};
    // World footsteps by composing frames: r_j = r_{j-1} + R(yaw_{j-1}) x_j.
    V2 foot[w::kMaxFootsteps + 1];
    double yaw[w::kMaxFootsteps + 1];
    foot[0] = V2(sc.foot0_pose.x, sc.foot0_pose.y);
    yaw[0] = sc.foot0_pose.yaw;
    for (int j = 1; j <= w::kMaxFootsteps; ++j) {
      const double c = std::cos(yaw[j - 1]), sn = std::sin(yaw[j - 1]);
      const double lx = x(w::VarLayout::step(j, 0)), ly = x(w::VarLayout::step(j, 1));
      foot[j] = foot[j - 1] + V2(c * lx - sn * ly, sn * lx + c * ly);
      yaw[j] = sc.step[j].yaw;
    }
    for (int k = 0; k < w::kHorizon; ++k) {
      for (int a = 0; a < 2; ++a) {
        const double u = x(w::VarLayout::jerk(a, k));
        const double p = st[a][0], v = st[a][1], acc = st[a][2];
        st[a][0] = p + v * T + acc * T * T / 2 + u * T * T * T / 6;
        st[a][1] = v + acc * T + u * T * T / 2;
        st[a][2] = acc + u * T;
        for (int d = 0; d < 3; ++d) EXPECT_NEAR(com((a * 3 + d) * w::kHorizon + k), st[a][d], 1e-12);
      }
      V3 f = pred.force[k], n3 = pred.torque[k];
      if (lay.wrench) {
        f.x() = x(w::VarLayout::wrench_var(k, 0));
        f.y() = x(w::VarLayout::wrench_var(k, 1));
        n3.x() = x(w::VarLayout::wrench_var(k, 2));
        n3.y() = x(w::VarLayout::wrench_var(k, 3));
      }
      const V2 zw = cop_newton_euler(V3(st[0][0], st[1][0], fx.st.com_height), V3(st[0][2], st[1][2], 0), f, n3,
                                     fx.st.mass, fx.st.gravity);
      const w::SampleFrame<double>& fr = sc.sample[k];
      const V2 origin = fr.footstep < 0 ? sc.stand_origin : foot[fr.footstep];
      const double fyaw = fr.footstep < 0 ? fr.yaw : yaw[fr.footstep];
      const double c = std::cos(fyaw), sn = std::sin(fyaw);
      const V2 d = zw - origin;
      EXPECT_NEAR(zl(2 * k), c * d.x() + sn * d.y(), 1e-11) << "sample " << k;
      EXPECT_NEAR(zl(2 * k + 1), -sn * d.x() + c * d.y(), 1e-11) << "sample " << k;
    }
  }
}

TEST(WpgSchedule, FramesFollowTheStepPlan) {
  Fixture fx;
  fx.g.walk_start_us = 0;
  // At t = 0.3 s: right foot swinging (lands at 0.7 s), left lands at 1.5 s, right at 2.3 s.
  const w::Schedule<double> sc = w::build_schedule(fx.st, fx.g, 300000, fx.left, fx.right, 0.0);
  EXPECT_EQ(sc.foot0, w::Foot::kLeft);
  EXPECT_EQ(sc.step[1].foot, w::Foot::kRight);
  EXPECT_EQ(sc.step[2].foot, w::Foot::kLeft);
  EXPECT_EQ(sc.step[1].land_us, 700000);
  EXPECT_EQ(sc.used_steps, 2);  // samples up to 1.9 s: landings at 0.7 and 1.5 s
  for (int k = 0; k < w::kHorizon; ++k) {
    const std::int64_t t = 300000 + (k + 1) * 100000;
    const int expected = t <= 700000 ? 0 : (t <= 1500000 ? 1 : 2);
    EXPECT_EQ(sc.sample[k].footstep, expected) << t;
    EXPECT_NEAR(sc.sample[k].hi.x(), 0.08, 1e-15);
    EXPECT_NEAR(sc.sample[k].lo.y(), -0.03, 1e-15);
  }
  // Right-foot bounds are mirrored (eq. 15).
  EXPECT_NEAR(sc.step[1].hi.y(), -fx.st.step_y_min, 1e-15);
  EXPECT_NEAR(sc.step[2].lo.y(), fx.st.step_y_min, 1e-15);
  // Yaw turns towards the heading with at most max_turn_per_step per step.
  const w::Schedule<double> turn = w::build_schedule(fx.st, fx.g, 300000, fx.left, fx.right, 1.0);
  EXPECT_NEAR(turn.step[1].yaw, fx.left.yaw + 0.3, 1e-15);
  EXPECT_NEAR(turn.step[2].yaw, fx.left.yaw + 0.6, 1e-15);
}

TEST(WpgStepPlan, SegmentEndsWithItsLastLandingAndRestartsWithTheNextStep) {
  w::GaitTiming g;
  g.walk_start_us = 800000;
  g.last_step = 1;  // two steps: lift-offs 0.8 and 1.6 s, landings 1.5 and 2.3 s
  EXPECT_EQ(w::phase_at(g, 2300000).kind, w::PhaseKind::kSingleSupport);  // the landing instant
  EXPECT_EQ(w::phase_at(g, 2305000).kind, w::PhaseKind::kStand);
  EXPECT_EQ(w::phase_at(g, 9000000).kind, w::PhaseKind::kStand);
  EXPECT_EQ(w::landings_until(g, 9000000), 2);
  EXPECT_TRUE(w::GaitTiming(g).steps_after(1600000));  // the last lift-off instant
  EXPECT_FALSE(g.steps_after(1605000));
  // Cancelled before its first lift-off: stands, nothing lands.
  w::GaitTiming c = g;
  c.last_step = c.first_step - 1;
  EXPECT_EQ(w::phase_at(c, 1000000).kind, w::PhaseKind::kStand);
  EXPECT_EQ(w::landings_until(c, 5000000), 0);
  EXPECT_FALSE(c.steps_after(0));
  // Restart: global step 2 (the first swing foot's parity continues: step 2 = right again).
  w::GaitTiming r = g;
  r.first_step = 2;
  r.walk_start_us = 5000000;
  r.last_step = w::kNoLastStep;
  EXPECT_EQ(w::landings_until(r, 4000000), 2);
  EXPECT_EQ(w::landings_until(r, 5700000), 3);
  const w::PhaseAt p = w::phase_at(r, 5005000);
  EXPECT_EQ(p.step, 2);
  EXPECT_EQ(p.swing, w::Foot::kRight);
}

TEST(WpgSchedule, FixedLastLandingGivesKnownFramesAndTheFinalStance) {
  Fixture fx;
  fx.g.walk_start_us = 0;
  fx.g.last_step = 0;  // one step: right foot, lands at 0.7 s
  const w::FootPose<double> land{0.05, -0.08, 0.02};
  w::FixedLanding<double> fixed;
  fixed.step = 0;
  fixed.pose = land;
  const w::Schedule<double> sc = w::build_schedule(fx.st, fx.g, 300000, fx.left, fx.right, 0.0, fixed);
  EXPECT_EQ(sc.used_steps, 0);  // no free footstep: nothing for the MPC to place
  EXPECT_TRUE(sc.step[1].fixed);
  EXPECT_FALSE(sc.step[2].taken);
  for (int k = 0; k < w::kHorizon; ++k) {
    const std::int64_t t = 300000 + (k + 1) * 100000;
    const w::SampleFrame<double>& f = sc.sample[k];
    if (t <= 700000) {  // on the stance foot (footstep 0, the left one)
      EXPECT_EQ(f.footstep, 0) << t;
    } else {  // standing on both: origin at the midpoint of the left foot and the landing
      EXPECT_EQ(f.footstep, -1) << t;
      EXPECT_NEAR(f.origin.x(), (fx.left.x + land.x) / 2, 1e-15);
      EXPECT_NEAR(f.origin.y(), (fx.left.y + land.y) / 2, 1e-15);
      EXPECT_NEAR(f.yaw, (fx.left.yaw + land.yaw) / 2, 1e-15);
    }
  }
}

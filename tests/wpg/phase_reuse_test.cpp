// The gait-phase slots (config.hpp kPhaseWorkspaces): a tick that reuses the H, C and the
// factorisation of the same phase one step period earlier must solve the very QP a full
// assembly builds (bit for bit) and find the same optimum as a full refactorisation.
// Oracle: a twin generator with Settings::reuse_factorisations = false (assembles everything and
// refactorises every tick).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "fw/wpg/generator.hpp"

namespace w = cocarry::wpg;
using V3 = Eigen::Vector3d;

namespace {

w::Wpg<double>& fast() {
  static w::Wpg<double> g;
  return g;
}
w::Wpg<double>& full() {
  static w::Wpg<double> g;
  return g;
}

struct Drive {
  V3 force{V3::Zero()};
  double vx{0.1};
  double heading_rate{0.0};  ///< [rad/s]: turning changes the frames, so H and C
};

struct Outcome {
  int plans{0};
  int reused{0};
  double max_plan_diff{0};  ///< max |jerk| difference between the twins [m/s^3]
};

template <typename M>
bool same_bits(const M& a, const M& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  for (int c = 0; c < a.cols(); ++c) {
    for (int r = 0; r < a.rows(); ++r) {
      if (!(a(r, c) == b(r, c))) return false;
    }
  }
  return true;
}

Outcome run_twins(w::Mode mode, const Drive& d, double seconds) {
  w::Settings<double> st = w::Settings<double>::for_mode(mode);
  w::Settings<double> st_full = st;
  st_full.reuse_factorisations = false;
  const w::FootPose<double> left{0.0, 0.095, 0.0}, right{0.0, -0.095, 0.0};
  EXPECT_EQ(fast().init(st, left, right, 0), w::WpgStatus::kOk);
  EXPECT_EQ(full().init(st_full, left, right, 0), w::WpgStatus::kOk);
  Outcome o;
  for (std::int64_t t = 0; t <= static_cast<std::int64_t>(seconds * 1e6); t += w::kSamplePeriodUs) {
    w::WpgInput<double> in;
    in.now_us = t;
    in.force = d.force;
    in.velocity_ref = Eigen::Vector2d(d.vx, 0.0);
    in.heading_ref = d.heading_rate * static_cast<double>(t) * 1e-6;
    const double c = std::cos(in.heading_ref), s = std::sin(in.heading_ref);
    in.velocity_ref = Eigen::Vector2d(c * d.vx, s * d.vx);
    EXPECT_EQ(fast().plan(in), w::WpgStatus::kOk) << t;
    EXPECT_EQ(full().plan(in), w::WpgStatus::kOk) << t;
    EXPECT_FALSE(full().info().factorisation_reused);
    ++o.plans;
    o.reused += fast().info().factorisation_reused ? 1 : 0;
    // The matrices solved are the same bit for bit, whichever way they were obtained; g and the
    // row bounds depend on x0, which each twin takes from its own plan (equal to rounding).
    const auto& pa = fast().problem();
    const auto& pb = full().problem();
    EXPECT_TRUE(same_bits(pa.H, pb.H)) << t;
    EXPECT_TRUE(same_bits(pa.C, pb.C)) << t;
    EXPECT_LT((pa.g - pb.g).lpNorm<Eigen::Infinity>(), 1e-9 * (1.0 + pb.g.lpNorm<Eigen::Infinity>())) << t;
    EXPECT_LT((pa.l - pb.l).lpNorm<Eigen::Infinity>(), 1e-9) << t;
    EXPECT_TRUE(same_bits(pa.xl, pb.xl) && same_bits(pa.xu, pb.xu)) << t;
    const w::Plan<double>& a = fast().current_plan();
    const w::Plan<double>& b = full().current_plan();
    for (int ax = 0; ax < 2; ++ax) {
      for (int k = 0; k < w::kHorizon; ++k) o.max_plan_diff = std::max(o.max_plan_diff, std::abs(a.jerk[ax][k] - b.jerk[ax][k]));
    }
    // Same optimum: the twins stay together (their x0 come from their own plans).
    for (int j = 0; j < w::kMaxFootsteps; ++j) {
      EXPECT_NEAR(a.steps[j].step.pose.x, b.steps[j].step.pose.x, 1e-9) << t;
      EXPECT_NEAR(a.steps[j].step.pose.y, b.steps[j].step.pose.y, 1e-9) << t;
    }
  }
  return o;
}

}  // namespace

TEST(WpgPhaseReuse, StraightWalkReusesAlmostEveryFactorisationAndSolvesTheSameQp) {
  const w::Mode modes[] = {w::Mode::kStandard, w::Mode::kLeader, w::Mode::kLeaderWithWrench, w::Mode::kFollower};
  for (const w::Mode m : modes) {
    Drive d;
    if (m == w::Mode::kFollower) {
      d.force = V3(20.0, 0.0, -100.0);
      d.vx = 0.0;
    } else if (m != w::Mode::kStandard) {
      d.force = V3(0.0, 0.0, -100.0);
    }
    const Outcome o = run_twins(m, d, 12.0);
    std::printf("%s: %d of %d plans reused the phase slot, max jerk difference %.2e\n", w::to_string(m), o.reused,
                o.plans, o.max_plan_diff);
    // Standing 0.8 s, then a period of 8 samples: only the start (the horizon fills with steps)
    // and the first period of every slot refactorise.
    EXPECT_GE(o.reused, o.plans - 30) << w::to_string(m) << ": " << o.reused << " / " << o.plans;
    EXPECT_LT(o.max_plan_diff, 1e-6) << w::to_string(m);
  }
}

TEST(WpgPhaseReuse, VectorsOnlyAssemblyEqualsFullAssemblyBitForBit) {
  // Same MatrixInputs (schedule, coefficients), different x0, references and wrench: assembling
  // only g and the bounds into a problem that holds the old H and C gives exactly the full result.
  for (const w::Mode m : {w::Mode::kLeader, w::Mode::kLeaderWithWrench, w::Mode::kFollower}) {
    const w::Settings<double> st = w::Settings<double>::for_mode(m);
    w::GaitTiming g;
    g.walk_start_us = 800000;
    g.single_us = st.single_support_us;
    g.double_us = st.double_support_us;
    g.first_swing = st.first_swing_foot;
    g.walk = true;
    const w::FootPose<double> left{0.0, 0.095, 0.0}, right{0.0, -0.095, 0.0};
    const w::Schedule<double> sc = w::build_schedule(st, g, 2300000, left, right, 0.0);
    static w::Condensing<double> cd;
    w::ZmpCoefficients<double> coef[w::kHorizon];
    for (auto& c : coef) c = w::zmp_coefficients(st.mass, st.com_height, st.gravity, -80.0);
    cd.set_zmp_coefficients(coef);
    w::WrenchPrediction<double> p1, p2;
    for (int k = 0; k < w::kHorizon; ++k) {
      p1.force[k] = V3(5.0, -2.0, -80.0);
      p1.torque[k] = V3(0.5, 1.0, 0.0);
      p2.force[k] = V3(-12.0 + k, 3.0, -80.0);  // f_z (in the matrices) unchanged
      p2.torque[k] = V3(-1.0, 0.2 * k, 0.3);
    }
    w::AxisState<double> x1[2] = {w::AxisState<double>(0.01, 0.05, 0.1), w::AxisState<double>(-0.02, 0.1, -0.3)};
    w::AxisState<double> x2[2] = {w::AxisState<double>(0.11, 0.09, -0.2), w::AxisState<double>(0.03, -0.1, 0.4)};
    w::TrackingReference<double> r1, r2;
    r1.velocity = Eigen::Vector2d(0.1, 0.0);
    r2.velocity = Eigen::Vector2d(0.2, -0.05);
    r2.anchor = Eigen::Vector2d(0.3, 0.01);
    for (int k = 0; k < w::kHorizon; ++k) {
      r1.position[k] = Eigen::Vector2d(0.01 * k, 0.0);
      r2.position[k] = Eigen::Vector2d(0.2 + 0.02 * k, 0.01);
    }
    static w::MpcProblem<double> reused, fresh;
    w::assemble_mpc(st, cd, sc, p1, x1, r1, reused);
    w::assemble_mpc(st, cd, sc, p2, x2, r2, reused, w::Assembly::kVectorsOnly);
    w::assemble_mpc(st, cd, sc, p2, x2, r2, fresh);
    EXPECT_TRUE(same_bits(reused.H, fresh.H));
    EXPECT_TRUE(same_bits(reused.C, fresh.C));
    EXPECT_TRUE(same_bits(reused.g, fresh.g)) << w::to_string(m);
    EXPECT_TRUE(same_bits(reused.l, fresh.l) && same_bits(reused.u, fresh.u));
    EXPECT_TRUE(same_bits(reused.xl, fresh.xl) && same_bits(reused.xu, fresh.xu));
    EXPECT_EQ(reused.row_flags, fresh.row_flags);
    EXPECT_EQ(reused.bound_flags, fresh.bound_flags);
    // The g of the first assembly was really different (the test is not vacuous).
    static w::MpcProblem<double> first;
    w::assemble_mpc(st, cd, sc, p1, x1, r1, first);
    EXPECT_FALSE(same_bits(first.g, fresh.g));
  }
}

TEST(WpgPhaseReuse, TurningChangesTheMatricesAndFallsBackToFullSolves) {
  Drive d;
  d.heading_rate = 0.1;  // a steady turn: the planned yaws (and frames) differ every tick
  const Outcome o = run_twins(w::Mode::kStandard, d, 6.0);
  std::printf("turning: %d of %d plans reused\n", o.reused, o.plans);
  // The frames rotate: H and C differ from a period earlier, nothing may be reused.
  EXPECT_LT(o.reused, o.plans / 4) << o.reused << " / " << o.plans;
  EXPECT_LT(o.max_plan_diff, 1e-6);
}

TEST(WpgPhaseReuse, ChangingVerticalForceRefactorises) {
  // f_z enters zeta, beta, gamma (eq. 7): a ramp changes Z_u every tick.
  w::Settings<double> st = w::Settings<double>::for_mode(w::Mode::kLeader);
  ASSERT_EQ(fast().init(st, {0.0, 0.095, 0.0}, {0.0, -0.095, 0.0}, 0), w::WpgStatus::kOk);
  int reused = 0;
  for (int i = 0; i < 40; ++i) {
    w::WpgInput<double> in;
    in.now_us = i * w::kSamplePeriodUs;
    in.force = V3(0.0, 0.0, -5.0 * i);
    in.velocity_ref = Eigen::Vector2d(0.1, 0.0);
    ASSERT_EQ(fast().plan(in), w::WpgStatus::kOk);
    reused += fast().info().factorisation_reused ? 1 : 0;
    EXPECT_TRUE(fast().info().zmp_rows_rebuilt || i == 0);
  }
  EXPECT_EQ(reused, 0);
}

TEST(WpgCapacity, CompactGeneratorRefusesTheWrenchModeAndPlansLikeTheFullOne) {
  // Wpg<S, kVarsWithoutWrench>: the same generator without room for eq. 22's wrench variables.
  static w::Wpg<double, w::kVarsWithoutWrench> compact;
  const w::FootPose<double> left{0.0, 0.095, 0.0}, right{0.0, -0.095, 0.0};
  EXPECT_EQ(compact.init(w::Settings<double>::for_mode(w::Mode::kLeaderWithWrench), left, right, 0),
            w::WpgStatus::kInvalidSettings);
  EXPECT_LT(sizeof(compact) * 4, sizeof(fast()));
  for (const w::Mode m : {w::Mode::kStandard, w::Mode::kLeader, w::Mode::kFollower}) {
    const w::Settings<double> st = w::Settings<double>::for_mode(m);
    ASSERT_EQ(compact.init(st, left, right, 0), w::WpgStatus::kOk);
    ASSERT_EQ(fast().init(st, left, right, 0), w::WpgStatus::kOk);
    double max_diff = 0;
    for (std::int64_t t = 0; t <= 6000000; t += w::kSamplePeriodUs) {
      w::WpgInput<double> in;
      in.now_us = t;
      in.force = V3(m == w::Mode::kFollower ? 20.0 : 0.0, 0.0, -50.0);
      in.velocity_ref = Eigen::Vector2d(m == w::Mode::kFollower ? 0.0 : 0.1, 0.0);
      ASSERT_EQ(compact.plan(in), w::WpgStatus::kOk);
      ASSERT_EQ(fast().plan(in), w::WpgStatus::kOk);
      for (int a = 0; a < 2; ++a) {
        for (int k = 0; k <= w::kHorizon; ++k) {
          max_diff = std::max(max_diff, std::abs(compact.current_plan().state[a][k](0) - fast().current_plan().state[a][k](0)));
        }
      }
    }
    EXPECT_LT(max_diff, 1e-9) << w::to_string(m);
  }
  std::printf("sizeof Wpg<double>: %zu B, Wpg<double, kVarsWithoutWrench>: %zu B; float: %zu B, %zu B\n",
              sizeof(w::Wpg<double>), sizeof(compact), sizeof(w::Wpg<float>),
              sizeof(w::Wpg<float, w::kVarsWithoutWrench>));
}

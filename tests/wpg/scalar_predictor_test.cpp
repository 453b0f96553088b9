// Force predictors (Sect. 3.2.1) and the float instantiation of the generator.
#include <cmath>

#include <gtest/gtest.h>

#include "fw/wpg/force_predictor.hpp"
#include "fw/wpg/generator.hpp"

namespace w = cocarry::wpg;
using V3 = Eigen::Vector3d;

TEST(WpgPredictor, ConstantRepeatsTheMeasurement) {
  w::ConstantPredictor<double> p;
  w::WrenchPrediction<double> out;
  p.predict(V3(1, 2, -3), V3(0.1, 0.2, 0.3), out);
  for (int k = 0; k < w::kHorizon; ++k) {
    EXPECT_EQ(out.force[k], V3(1, 2, -3));
    EXPECT_EQ(out.torque[k], V3(0.1, 0.2, 0.3));
  }
}

TEST(WpgPredictor, LinearExtrapolatesTheLastSlopeOverKMaxSamples) {
  w::LinearPredictor<double> p(5, 100.0, 10.0);
  w::WrenchPrediction<double> out;
  p.predict(V3(10, 0, 0), V3::Zero(), out);  // no history: constant
  for (int k = 0; k < w::kHorizon; ++k) EXPECT_EQ(out.force[k].x(), 10.0);
  p.predict(V3(12, -1, 0), V3(0, 1, 0), out);  // slope +2, -1 per sample
  for (int k = 0; k < w::kHorizon; ++k) {
    const double steps = std::min(k + 1, 5);
    EXPECT_DOUBLE_EQ(out.force[k].x(), 12.0 + 2.0 * steps);
    EXPECT_DOUBLE_EQ(out.force[k].y(), -1.0 - steps);
    EXPECT_DOUBLE_EQ(out.torque[k].y(), std::min(1.0 + steps, 10.0));  // clamped at 10 N m
  }
  p.predict(V3(90, 0, 0), V3::Zero(), out);  // slope 78: clamped to the limit
  EXPECT_DOUBLE_EQ(out.force[w::kHorizon - 1].x(), 100.0);
  p.reset();
  p.predict(V3(5, 0, 0), V3::Zero(), out);
  EXPECT_EQ(out.force[3].x(), 5.0);
}

TEST(WpgPredictor, MeanCancelsAGaitPeriodicWrenchAndKeepsTheSteadyPart) {
  // A 20 N pull plus the robot's own gait at the hands: a +-30 N lateral sway over the 16-sample
  // cycle and a +-25 N vertical bob over the 8-sample step, each sampled every 100 ms. The
  // 16-sample mean returns the steady part exactly once the window is full.
  const double pi = std::acos(-1.0);
  w::MeanPredictor<double> p(16);
  EXPECT_EQ(p.window(), 16);
  w::WrenchPrediction<double> out;
  auto wrench = [pi](int i, V3& f, V3& n) {
    f = V3(20.0, 30.0 * std::sin(2 * pi * i / 16.0), -25.0 + 25.0 * std::sin(2 * pi * i / 8.0));
    n = V3(0, 3.0 * std::cos(2 * pi * i / 8.0), 0);
  };
  V3 f, n;
  for (int i = 0; i < 40; ++i) {
    wrench(i, f, n);
    p.predict(f, n, out);
    if (i == 0) {
      EXPECT_EQ(out.force[0], f);  // one sample: the sample itself
    }
    if (i < 15) continue;
    for (int k = 0; k < w::kHorizon; ++k) {
      EXPECT_NEAR(out.force[k].x(), 20.0, 1e-12);
      EXPECT_NEAR(out.force[k].y(), 0.0, 1e-12);
      EXPECT_NEAR(out.force[k].z(), -25.0, 1e-12);
      EXPECT_NEAR(out.torque[k].y(), 0.0, 1e-12);
    }
  }
  // A step of the steady pull is fully in the mean after one window, linearly in between.
  for (int i = 40; i < 48; ++i) {
    wrench(i, f, n);
    p.predict(f + V3(16.0, 0, 0), n, out);
  }
  EXPECT_NEAR(out.force[0].x(), 28.0, 1e-9);  // 8 of 16 samples carry the +16 N
  p.reset();
  p.predict(V3(5, 0, 0), V3::Zero(), out);
  EXPECT_EQ(out.force[3].x(), 5.0);
  w::MeanPredictor<double> clamped(100);
  EXPECT_EQ(clamped.window(), w::MeanPredictor<double>::kMaxWindow);
}

TEST(WpgPredictor, SettingsSelectTheMeanPredictorAndCheckItsWindow) {
  auto st = w::Settings<double>::for_mode(w::Mode::kFollower);
  st.predictor = w::Predictor::kMean;
  EXPECT_TRUE(st.validate());
  st.predictor_window = 0;
  EXPECT_FALSE(st.validate());
  st.predictor_window = 33;
  EXPECT_FALSE(st.validate());
}

namespace {

/// A custom predictor behind the interface: the push is expected to fade (5 % per sample).
class StopPredictor final : public w::ForcePredictor<double> {
 public:
  void reset() override {}
  void predict(const V3& f, const V3& n, w::WrenchPrediction<double>& out) override {
    for (int k = 0; k < w::kHorizon; ++k) {
      const double fade = std::pow(0.95, k + 1);
      out.force[k] = V3(f.x() * fade, f.y() * fade, f.z());
      out.torque[k] = n;
    }
  }
};

template <typename S>
w::Wpg<S>& generator() {
  static w::Wpg<S> g;
  return g;
}

/// Follower walk of 8 s with a 20 N push; returns the final CoM x.
template <typename S>
S follower_walk(w::ForcePredictor<S>* predictor, S* max_dev_vs = nullptr) {
  w::Wpg<S>& g = generator<S>();
  g.set_predictor(predictor);
  const w::Settings<S> st = w::Settings<S>::for_mode(w::Mode::kFollower);
  EXPECT_EQ(g.init(st, {S(0), S(0.095), S(0)}, {S(0), S(-0.095), S(0)}, 0), w::WpgStatus::kOk);
  w::WpgReference<S> ref;
  for (std::int64_t t = 0; t <= 8000000; t += w::kTickUs) {
    if (t % w::kSamplePeriodUs == 0) {
      w::WpgInput<S> in;
      in.now_us = t;
      in.force = w::Vec3<S>(S(20), S(0), S(0));
      EXPECT_EQ(g.plan(in), w::WpgStatus::kOk) << t;
    }
    g.sample(t, ref);
  }
  (void)max_dev_vs;
  g.set_predictor(nullptr);
  return ref.com_pos.x();
}

}  // namespace

TEST(WpgPredictor, CustomPredictorChangesThePlan) {
  const double x_const = follower_walk<double>(nullptr);
  StopPredictor stop;
  const double x_stop = follower_walk<double>(&stop);
  // Expecting the push to end, the follower walks less far (proactive behaviour).
  EXPECT_LT(x_stop, x_const - 0.02);
  EXPECT_GT(x_stop, 0.0);
}

TEST(WpgFloat, FloatGeneratorAgreesWithDouble) {
  const double xd = follower_walk<double>(nullptr);
  const float xf = follower_walk<float>(nullptr);
  EXPECT_NEAR(static_cast<double>(xf), xd, 5e-3);
}

TEST(WpgPredictor, SettingsSelectTheLinearPredictorInTheGenerator) {
  w::Wpg<double>& g = generator<double>();
  w::Settings<double> st = w::Settings<double>::for_mode(w::Mode::kFollower);
  st.predictor = w::Predictor::kLinear;
  ASSERT_EQ(g.init(st, {0.0, 0.095, 0.0}, {0.0, -0.095, 0.0}, 0), w::WpgStatus::kOk);
  // A push growing by 1 N per 100 ms: the plan's predicted wrench carries that slope for 5 samples.
  for (int i = 0; i <= 3; ++i) {
    w::WpgInput<double> in;
    in.now_us = i * w::kSamplePeriodUs;
    in.force = V3(10.0 + i, 0, -50.0);
    ASSERT_EQ(g.plan(in), w::WpgStatus::kOk);
  }
  const w::Plan<double>& p = g.current_plan();
  for (int k = 0; k < w::kHorizon; ++k) {
    EXPECT_DOUBLE_EQ(p.force[k].x(), 13.0 + std::min(k + 1, 5)) << k;
    EXPECT_DOUBLE_EQ(p.force[k].z(), -50.0);
  }
}

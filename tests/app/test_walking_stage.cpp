// fw/app's walking stage: the follower plans with the gait-cycle mean of the wrench (docs/wpg.md,
// "Follower in closed loop") whether it is the run's first mode or a switch at run time (the
// carrying FSM goes stand -> follow after the lift), and the plain constant prediction otherwise.
// Oracle: the arithmetic mean of the wrench samples fed since the switch.
#include <gtest/gtest.h>

#include "fw/app/walking_stage.hpp"

using namespace cocarry;
using namespace cocarry::app;

namespace {

WalkingStage<double> stage;  // the generator's storage (MBs): static

// One 100 ms major frame: one h_ext sample (x force), then the plan; the prediction it used.
double plan_with(double fx, std::int64_t& t_us) {
  WalkingStage<double>::Vec6 h = WalkingStage<double>::Vec6::Zero();
  h(0) = fx;
  stage.add_wrench(h);
  t_us += wpg::kSamplePeriodUs;
  EXPECT_EQ(stage.plan(t_us), wpg::WpgStatus::kOk);
  return stage.generator().current_plan().force[wpg::kHorizon - 1].x();
}

void start_standing(std::int64_t& t_us) {
  const wpg::Settings<double> base = wpg::Settings<double>::for_mode(wpg::Mode::kLeader);
  t_us = 0;
  ASSERT_EQ(stage.init(base, {0.0, 0.1, 0.0}, {0.0, -0.1, 0.0}, t_us, ModeCommand{}), wpg::WpgStatus::kOk);
  for (int i = 0; i < 3; ++i) plan_with(0.0, t_us);
}

}  // namespace

TEST(AppWalkingStage, AFollowerStartedAtRunTimePlansWithTheMeanOfTheWrench) {
  std::int64_t t = 0;
  start_standing(t);
  // Standing (leader): the constant prediction, the last sample.
  EXPECT_NEAR(plan_with(20.0, t), 20.0, 1e-12);
  EXPECT_NEAR(plan_with(-20.0, t), -20.0, 1e-12);
  ModeCommand follow;
  follow.behaviour = Behaviour::kFollow;
  follow.hold = true;
  ASSERT_EQ(stage.apply(follow), wpg::WpgStatus::kOk);
  // The generator switches at this plan (double support) and forgets the history.
  const double samples[] = {12.0, -4.0, 10.0, -6.0, 8.0};
  double sum = 0.0;
  for (int i = 0; i < 5; ++i) {
    sum += samples[i];
    EXPECT_NEAR(plan_with(samples[i], t), sum / (i + 1), 1e-9) << i;
  }
  EXPECT_EQ(stage.generator().settings().mode, wpg::Mode::kFollower);
  // Back to standing: the constant prediction again.
  ASSERT_EQ(stage.apply(ModeCommand{}), wpg::WpgStatus::kOk);
  EXPECT_NEAR(plan_with(15.0, t), 15.0, 1e-12);
  EXPECT_EQ(stage.generator().settings().mode, wpg::Mode::kLeader);
}

TEST(AppWalkingStage, AStoppedFollowerStandsStillCompliant) {
  // walk = false: the follower's generator, no steps.
  ModeCommand m;
  m.behaviour = Behaviour::kFollow;
  m.walk = false;
  const wpg::WpgCommand<double> c = WalkingStage<double>::command_for(m);
  EXPECT_EQ(c.mode, wpg::Mode::kFollower);
  EXPECT_FALSE(c.walk);
  m.walk = true;
  EXPECT_TRUE(WalkingStage<double>::command_for(m).walk);
  // walk only qualifies the follower: a leader walks, a stand does not.
  ModeCommand lead;
  lead.behaviour = Behaviour::kLead;
  lead.vx = 0.1;
  lead.walk = false;
  EXPECT_TRUE(WalkingStage<double>::command_for(lead).walk);
  EXPECT_FALSE(WalkingStage<double>::command_for(ModeCommand{}).walk);
}

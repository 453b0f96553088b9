// fw/app's carrying stage, its pure mappings: FSM output -> mode (a leader with nothing to track
// stands), the WPG reference -> stance, a perceived pose (stance frame) -> world, the settings'
// validation (body-grasp cases need model frames the firmware robot does not have).
#include <cmath>

#include <gtest/gtest.h>

#include "fw/app/carry_stage.hpp"

using namespace cocarry;
using namespace cocarry::app;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

TEST(AppCarryStage, FsmOutputMapsOntoTheModeAndAZeroLeaderStands) {
  fsm::FsmOutput o;
  o.behaviour = fsm::Behaviour::kLead;
  o.hold = false;
  o.vx = 0.08;
  o.vy = -0.02;
  o.yaw_rate = 0.1;
  ModeCommand m = CarryStage<double>::to_mode(o, false);
  EXPECT_EQ(m.behaviour, Behaviour::kLead);
  EXPECT_EQ(m.vx, 0.08);
  EXPECT_EQ(m.vy, -0.02);
  EXPECT_EQ(m.yaw_rate, 0.1);
  EXPECT_EQ(ModeLimits{}.check(m), Status::kOk);
  // The approach within tolerance (the FSM zeroes the velocity): stand, so the robot stops stepping.
  o.vx = o.vy = o.yaw_rate = 0.0;
  m = CarryStage<double>::to_mode(o, false);
  EXPECT_EQ(m.behaviour, Behaviour::kStand);
  // The mission stopped the leader's carry: stand, still holding.
  o.hold = true;
  o.vx = 0.1;
  m = CarryStage<double>::to_mode(o, true);
  EXPECT_EQ(m.behaviour, Behaviour::kStand);
  EXPECT_TRUE(m.hold);
  EXPECT_EQ(m.vx, 0.0);
  EXPECT_EQ(ModeLimits{}.check(m), Status::kOk);
  // A follower keeps following; its velocity is the WPG's own.
  o.behaviour = fsm::Behaviour::kFollow;
  m = CarryStage<double>::to_mode(o, true);
  EXPECT_EQ(m.behaviour, Behaviour::kFollow);
  EXPECT_EQ(m.vx, 0.0);
  EXPECT_EQ(ModeLimits{}.check(m), Status::kOk);
}

TEST(AppCarryStage, StanceIsTheSoleMidpointAndMeanYaw) {
  wpg::WpgReference<double> ref;
  ref.left_foot = {1.0, 0.2, kPi - 0.1};
  ref.right_foot = {1.2, -0.2, -kPi + 0.1};  // across +-pi: the mean is pi, not 0
  const fsm::Stance s = CarryStage<double>::stance_of(ref);
  EXPECT_NEAR(s.x, 1.1, 1e-12);
  EXPECT_NEAR(s.y, 0.0, 1e-12);
  EXPECT_NEAR(std::fabs(s.yaw), kPi, 1e-9);
}

TEST(AppCarryStage, PerceivedPoseGoesIntoTheWorldOfTheStance) {
  PerceivedObject p;
  p.valid = true;
  p.position = Eigen::Vector3d(1.0, 0.5, 0.4);  // 1 m ahead, 0.5 m to the left, 0.4 m up
  p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  const fsm::Stance s{2.0, 1.0, kPi / 2};  // facing +y
  const fsm::ObjectPose o = CarryStage<double>::to_world(p, s);
  EXPECT_NEAR(o.position.x(), 2.0 - 0.5, 1e-12);  // ahead = +y, left = -x
  EXPECT_NEAR(o.position.y(), 1.0 + 1.0, 1e-12);
  EXPECT_NEAR(o.position.z(), 0.4, 1e-12);
  EXPECT_NEAR(fsm::yaw_of(o.orientation), kPi / 2 + 0.3, 1e-12);
}

TEST(AppCarryStage, SettingsRefuseBodyGraspCasesAndBadMissions) {
  CarrySettings s;
  EXPECT_EQ(s.validate(), Status::kOk);  // disabled
  s.enabled = true;
  for (fsm::CaseId id : {fsm::CaseId::kTable, fsm::CaseId::kStretcher, fsm::CaseId::kBucket}) {
    s.task = fsm::default_task(id);
    EXPECT_EQ(s.validate(), Status::kOk) << fsm::to_string(id);
  }
  for (fsm::CaseId id : {fsm::CaseId::kPipeShoulder, fsm::CaseId::kPipeSide, fsm::CaseId::kPipeFront}) {
    s.task = fsm::default_task(id);
    EXPECT_EQ(s.validate(), Status::kInvalidInput) << fsm::to_string(id);
  }
  s.task = fsm::default_task(fsm::CaseId::kTable);
  s.carry_distance = -1.0;
  EXPECT_EQ(s.validate(), Status::kOutOfRange);
  s.carry_distance = 2.0;
  s.lead_vx = NAN;
  EXPECT_EQ(s.validate(), Status::kInvalidInput);
}

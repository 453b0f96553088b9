// fw/app's carrying stage, its pure mappings: FSM output -> mode (a leader with nothing to track
// stands), the WPG reference -> stance, a perceived pose (stance frame) -> world, the settings'
// validation, the grasp slots of the whole-body controller (the hands, the case's body frame).
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "fw/app/carry_stage.hpp"
#include "fw/app/walking_stage.hpp"
#include "fw/wbc/robot_wbc.hpp"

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
  // A follower follows (its velocity is the WPG's own) until the carry is to end; then it stops
  // stepping, still a follower, still holding (the place waits for a quasi-static robot).
  o.behaviour = fsm::Behaviour::kFollow;
  m = CarryStage<double>::to_mode(o, false);
  EXPECT_EQ(m.behaviour, Behaviour::kFollow);
  EXPECT_TRUE(m.walk);
  EXPECT_EQ(m.vx, 0.0);
  EXPECT_EQ(ModeLimits{}.check(m), Status::kOk);
  const ModeCommand stopped = CarryStage<double>::to_mode(o, true);
  EXPECT_EQ(stopped.behaviour, Behaviour::kFollow);
  EXPECT_FALSE(stopped.walk);
  EXPECT_TRUE(stopped.hold);
  EXPECT_FALSE(stopped == m);  // a new mode request
  EXPECT_EQ(ModeLimits{}.check(stopped), Status::kOk);
  EXPECT_FALSE(WalkingStage<double>::command_for(stopped).walk);
  EXPECT_EQ(WalkingStage<double>::command_for(stopped).mode, wpg::Mode::kFollower);
  EXPECT_TRUE(WalkingStage<double>::command_for(m).walk);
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

TEST(AppCarryStage, SettingsRefusePipeSideAndBadMissions) {
  CarrySettings s;
  EXPECT_EQ(s.validate(), Status::kOk);  // disabled
  s.enabled = true;
  for (fsm::CaseId id : {fsm::CaseId::kTable, fsm::CaseId::kStretcher, fsm::CaseId::kBucket}) {
    s.task = fsm::default_task(id);
    EXPECT_EQ(s.validate(), Status::kOk) << fsm::to_string(id);
  }
  // The front wrap (chest frame) is carried; the shoulder and upper-arm cases are refused, each
  // with a reason naming it.
  for (fsm::HandVariant v : {fsm::HandVariant::kTwoHanded, fsm::HandVariant::kOneHanded}) {
    s.task = fsm::default_task(fsm::CaseId::kPipeFront);
    s.task.variant = v;
    EXPECT_EQ(s.validate(), Status::kOk) << fsm::to_string(v);
    EXPECT_EQ(refusal(s.task), nullptr);
  }
  for (fsm::CaseId id : {fsm::CaseId::kPipeShoulder, fsm::CaseId::kPipeSide}) {
    s.task = fsm::default_task(id);
    EXPECT_EQ(s.validate(), Status::kInvalidInput);
    ASSERT_NE(refusal(s.task), nullptr);
    EXPECT_NE(std::string(refusal(s.task)).find(fsm::to_string(id)), std::string::npos);
  }
  // pipe_shoulder with a hand stays refused (the raised upper arm meets the beam); on the shoulder
  // alone it is carried.
  for (fsm::HandVariant v : {fsm::HandVariant::kTwoHanded, fsm::HandVariant::kOneHanded}) {
    s.task = fsm::default_task(fsm::CaseId::kPipeShoulder);
    s.task.variant = v;
    EXPECT_EQ(s.validate(), Status::kInvalidInput) << fsm::to_string(v);
  }
  s.task = fsm::default_task(fsm::CaseId::kPipeShoulder);
  s.task.variant = fsm::HandVariant::kNoHand;
  EXPECT_EQ(s.validate(), Status::kOk);
  EXPECT_EQ(refusal(s.task), nullptr);
  s.approach_crouch = 0.2;
  EXPECT_EQ(s.validate(), Status::kOutOfRange);
  s.approach_crouch = -0.01;
  EXPECT_EQ(s.validate(), Status::kOutOfRange);
  s.approach_crouch = 0.05;
  EXPECT_EQ(s.validate(), Status::kOk);
  s.task = fsm::default_task(fsm::CaseId::kTable);
  s.carry_distance = -1.0;
  EXPECT_EQ(s.validate(), Status::kOutOfRange);
  s.carry_distance = 2.0;
  s.lead_vx = NAN;
  EXPECT_EQ(s.validate(), Status::kInvalidInput);
}

TEST(AppCarryStage, TheWaistTakesUpThePelvisLeanSoTheChestKeepsItsOrientation) {
  // Oracle: the model's forward kinematics. A pelvis leaned by `lean` about its y axis with the
  // waist at w, then the pelvis righted with the waist at carried_waist_pitch(): the chest
  // (WAIST_R's body) has the same world orientation.
  static model::RobotModel<double> m;
  static model::RobotData<double> d;
  ASSERT_EQ(model::build_robot_model(m), Status::kOk);
  model::RobotModel<double>::ConfigVector q0;
  ASSERT_EQ(wbc::robot_standing_configuration(m, d, q0), Status::kOk);
  const int base = model::find_frame(model::robot::kTables, "base_link");
  const int chest = model::find_body(model::robot::kTables, "WAIST_R_S");
  const int wp = model::find_joint(model::robot::kTables, "WAIST_P");
  ASSERT_GE(base, 0);
  ASSERT_GE(chest, 0);
  ASSERT_GE(wp, 0);
  const double lower = m.lower[wp + 1], upper = m.upper[wp + 1];
  const Eigen::Quaterniond r0(q0(6), q0(3), q0(4), q0(5));  // q0's pelvis (feet heading 0)
  model::forward_kinematics(m, d, q0);
  model::update_frame_placement(m, d, base);
  const Eigen::Matrix3d torso_q0 = d.oRf[base];
  for (double lean : {-0.22, -0.05, 0.1}) {
    const Eigen::Quaterniond heading(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));  // the feet's yaw
    const Eigen::Quaterniond leaned = heading * r0 * Eigen::Quaterniond(Eigen::AngleAxisd(lean, Eigen::Vector3d::UnitY()));
    const Eigen::Quaterniond upright = heading * r0;
    model::RobotModel<double>::ConfigVector q = q0;
    q.segment<4>(3) << leaned.x(), leaned.y(), leaned.z(), leaned.w();
    q(7 + wp) = 0.73;
    model::forward_kinematics(m, d, q);
    model::update_frame_placement(m, d, base);
    const Eigen::Matrix3d pelvis = d.oRf[base];
    const Eigen::Matrix3d chest_before = d.oR[chest];
    const Eigen::Matrix3d target = Eigen::Matrix3d(heading) * torso_q0;
    const double w = CarryStage<double>::carried_waist_pitch(pelvis, target, 0.73, lower, upper);
    q.segment<4>(3) << upright.x(), upright.y(), upright.z(), upright.w();
    q(7 + wp) = w;
    model::forward_kinematics(m, d, q);
    EXPECT_LT((d.oR[chest] - chest_before).norm(), 1e-9) << lean;
    EXPECT_NEAR(w, 0.73 + lean, 1e-9) << lean;
  }
  // Saturated at the joint's range.
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d leaned_far(Eigen::AngleAxisd(-0.9, Eigen::Vector3d::UnitY()));
  EXPECT_EQ(CarryStage<double>::carried_waist_pitch(leaned_far, I, 0.0, lower, upper), lower);
  EXPECT_EQ(CarryStage<double>::carried_waist_pitch(leaned_far.transpose(), I, 0.5, lower, upper), upper);
}

// Each case's frames land in the whole-body controller's grasp points: the hands in 0 / 1, the
// body frame in 2, on the link the case names (the chest on the torso, the shoulder on the
// shoulder's pitch link); hand cases keep two points.
TEST(AppCarryStage, BodyFramesBecomeTheControllersThirdGraspPoint) {
  const model::RobotTables& t = model::robot::kTables;
  struct Expect {
    fsm::CaseId id;
    const char* frame;  ///< model frame in slot 2, nullptr: none
    const char* link;
  };
  const Expect cases[] = {{fsm::CaseId::kTable, nullptr, nullptr},
                          {fsm::CaseId::kStretcher, nullptr, nullptr},
                          {fsm::CaseId::kBucket, nullptr, nullptr},
                          {fsm::CaseId::kPipeFront, "Chest", "WAIST_R_S"}};
  for (const Expect& e : cases) {
    SCOPED_TRACE(fsm::to_string(e.id));
    wbc::WbcSettings<double> w;
    ASSERT_EQ(wbc::robot_default_settings(w), Status::kOk);
    ASSERT_EQ(assign_grasp_slots(fsm::default_task(e.id), w), Status::kOk);
    EXPECT_EQ(w.grasp_frame[0], model::find_frame(t, "RightGrasp"));
    EXPECT_EQ(w.grasp_frame[1], model::find_frame(t, "LeftGrasp"));
    EXPECT_EQ(w.object_anchor, 0);
    if (e.frame == nullptr) {
      EXPECT_EQ(w.n_grasp, 2);
      EXPECT_EQ(w.n_hold, -1);  // both hands held together (eq. 48-50)
      continue;
    }
    EXPECT_EQ(w.n_grasp, 3);
    EXPECT_EQ(w.n_hold, 2);  // the hands only: the body contact is not held to them
    ASSERT_EQ(w.grasp_frame[kBodySlot], model::find_frame(t, e.frame));
    EXPECT_EQ(t.frames[w.grasp_frame[kBodySlot]].body, model::find_body(t, e.link));
    EXPECT_EQ(w.validate(), Status::kOk);
  }
  wbc::WbcSettings<double> w;
  ASSERT_EQ(wbc::robot_default_settings(w), Status::kOk);
  EXPECT_EQ(assign_grasp_slots(fsm::default_task(fsm::CaseId::kPipeSide), w), Status::kInvalidInput);
  EXPECT_EQ(assign_grasp_slots(fsm::default_task(fsm::CaseId::kPipeShoulder), w), Status::kInvalidInput);
  // The shoulder alone: the body slot is the object anchor (the lift moves it) and nothing is
  // held together (no hand takes part).
  fsm::CarryTask shoulder = fsm::default_task(fsm::CaseId::kPipeShoulder);
  shoulder.variant = fsm::HandVariant::kNoHand;
  ASSERT_EQ(assign_grasp_slots(shoulder, w), Status::kOk);
  EXPECT_EQ(w.n_grasp, 3);
  EXPECT_EQ(w.object_anchor, kBodySlot);
  EXPECT_EQ(w.n_hold, 0);
  EXPECT_EQ(w.grasp_frame[kBodySlot], model::find_frame(model::robot::kTables, "RightShoulder"));
  EXPECT_EQ(w.validate(), Status::kOk);
}

// The front wrap through the stage: the object seen where the case's stance is the robot's own,
// started, the FSM reaches the pregrasp (robot standing still in q0). The chest's pregrasp target
// goes to the controller's third grasp point, in position only (the chest's own orientation), the
// FSM reads the chest's forward kinematics, and the hand slots carry their own targets.
TEST(AppCarryStage, PipeFrontPutsTheChestTargetInTheBodySlot) {
  static model::RobotModel<double> m;
  static model::RobotData<double> d;
  ASSERT_EQ(model::build_robot_model(m), Status::kOk);
  model::RobotModel<double>::ConfigVector q0;
  ASSERT_EQ(wbc::robot_standing_configuration(m, d, q0), Status::kOk);
  CarrySettings s;
  s.enabled = true;
  s.task = fsm::default_task(fsm::CaseId::kPipeFront);
  wbc::WbcSettings<double> w;
  ASSERT_EQ(wbc::robot_default_settings(w), Status::kOk);
  ASSERT_EQ(assign_grasp_slots(s.task, w), Status::kOk);
  const int hands[2] = {w.grasp_frame[0], w.grasp_frame[1]};
  static CarryStage<double> stage;
  EXPECT_EQ(stage.configure(s, m, d, q0, hands), Status::kInvalidInput);  // the case needs its body frame
  ASSERT_EQ(stage.configure(s, m, d, q0, hands, w.grasp_frame[kBodySlot]), Status::kOk);

  // Stance: the soles of q0 at x0, yaw 0. Object frame O so that the case's stance is that one:
  // O yawed +90 deg, the stance offset (-hx + 0.35, hy + 0.10) in O lands on the sole midpoint.
  const Eigen::Vector3d h = s.task.half_extents;
  wpg::WpgReference<double> ref;
  ref.left_foot = {0.07, 0.1, 0.0};
  ref.right_foot = {0.07, -0.1, 0.0};
  PerceivedObject p;
  p.valid = true;
  p.position = Eigen::Vector3d(h.y() + 0.10, h.x() - 0.35, 1.2);  // stance frame
  p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()));
  estim::RobotStateEstimate<double> est;
  est.wrench_status = est.attitude_status = Status::kOk;
  stage.perceive(p);
  stage.request(CarryRequest::kStart);
  std::uint64_t tick = 0;
  for (; tick < 2000 && stage.output().state != fsm::State::kPregrasp; ++tick) stage.step(tick, m, d, q0, ref, est, true);
  ASSERT_EQ(stage.output().state, fsm::State::kPregrasp);

  const int chest = model::find_frame(model::robot::kTables, "Chest");
  model::forward_kinematics(m, d, q0);
  model::update_frame_placement(m, d, chest);
  EXPECT_LT((stage.inputs().frame_position[static_cast<int>(fsm::BodyFrame::kChest)] - d.opf[chest]).norm(), 1e-12);
  wbc::ManipulationReference<double> manip;
  stage.manipulation(manip);
  const fsm::FsmOutput& o = stage.output();
  ASSERT_EQ(o.grasp_count, 3);
  int seen = 0;
  for (int k = 0; k < o.grasp_count; ++k) {
    const fsm::GraspTarget& g = o.grasp[k];
    const int slot = g.frame == fsm::BodyFrame::kChest ? kBodySlot : fsm::wrist_sensor_index(g.frame);
    ASSERT_GE(slot, 0);
    EXPECT_LT((manip.grasp[slot].p - g.position).norm(), 1e-12) << fsm::to_string(g.frame);
    ++seen;
  }
  EXPECT_EQ(seen, 3);
  EXPECT_LT((manip.grasp[kBodySlot].R - d.oRf[chest]).norm(), 1e-12);  // position only
  // The chest's pregrasp: 0.08 m back from the near face, at O's height, ahead of the soles.
  const fsm::GraspTarget& c = o.grasp[0];
  ASSERT_EQ(c.frame, fsm::BodyFrame::kChest);
  EXPECT_NEAR(c.position.x(), 0.07 + 0.10 - 0.08, 1e-9);
  EXPECT_NEAR(c.position.y(), 0.0, 1e-9);
  EXPECT_NEAR(c.position.z(), 1.2, 1e-9);
}

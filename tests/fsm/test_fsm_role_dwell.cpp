// Role changes (honoured only inside the carry, in double support), minimum dwell times, the
// double-support gate on WPG-changing transitions, the approach velocity, and settings checks.
#include <algorithm>

#include <gtest/gtest.h>

#include <cmath>

#include "fw/fsm/fsm.hpp"
#include "tests/fsm/fsm_plant.hpp"

namespace {

using namespace cocarry;
using namespace cocarry::fsm;
using cocarry::fsm::testing::Plant;
using cocarry::fsm::testing::PlantScript;
using cocarry::fsm::testing::resting_object;
using cocarry::fsm::testing::run_until;

struct Rig {
  Fsm fsm;
  Plant plant;
  explicit Rig(CaseId id, const PlantScript& script = {}) : plant(default_task(id), resting_object(id), script) {
    EXPECT_EQ(fsm.configure(FsmSettings{}, default_task(id)), Status::kOk);
  }
  template <typename F>
  const FsmOutput& tick(F&& inject) {
    plant.advance(fsm.output());
    inject(plant.inputs());
    return fsm.step(plant.inputs());
  }
};

void ask_leader(FsmInputs& in) {
  in.command.role_change = true;
  in.command.requested_role = Role::kLeader;
}

TEST(RoleChange, WaitsForDoubleSupportAndStaysInTheCarry) {
  PlantScript walk_long;
  walk_long.carry_duration = 10.0;
  Rig rig(CaseId::kStretcher, walk_long);  // follower by default
  ASSERT_EQ(rig.fsm.role(), Role::kFollower);
  // Into the carry, then on to a single-support tick of the walk.
  ASSERT_TRUE(run_until(rig.fsm, rig.plant, [](const FsmOutput& o) {
    return o.state == State::kCarry && o.problem == SubtaskProblem::kHoldLeftSingleSupport;
  }));
  // Requested in single support: pending, the follower WPG continues.
  int ss_ticks = 0;
  const FsmOutput* o = &rig.tick(ask_leader);
  while (rig.plant.inputs().support != wpg::SupportPhase::kDoubleSupport && ss_ticks < 400) {
    EXPECT_EQ(o->behaviour, Behaviour::kFollow) << "changed in single support";
    EXPECT_FALSE(o->role_changed);
    ++ss_ticks;
    o = &rig.tick(ask_leader);
  }
  ASSERT_LT(ss_ticks, 400);
  EXPECT_GT(ss_ticks, 0);
  // The first double-support tick: switched, still carrying, no state change.
  EXPECT_TRUE(o->role_changed);
  EXPECT_EQ(o->role, Role::kLeader);
  EXPECT_EQ(o->behaviour, Behaviour::kLead);
  EXPECT_EQ(o->state, State::kCarry);
  EXPECT_FALSE(o->state_changed);
  EXPECT_TRUE(o->hold);
  EXPECT_EQ(o->role_changes, 1u);
  // Holding the request does not switch again.
  for (int i = 0; i < 50; ++i) o = &rig.tick(ask_leader);
  EXPECT_EQ(o->role_changes, 1u);
  EXPECT_EQ(o->role_changes_rejected, 0u);
}

TEST(RoleChange, RejectedOutsideTheCarry) {
  Rig rig(CaseId::kStretcher);
  ASSERT_TRUE(run_until(rig.fsm, rig.plant, [](const FsmOutput& o) { return o.state == State::kPregrasp; }));
  const FsmOutput* o = nullptr;
  for (int i = 0; i < 20; ++i) o = &rig.tick(ask_leader);  // one request, held 20 ticks
  EXPECT_EQ(o->role, Role::kFollower);
  EXPECT_EQ(o->role_changes, 0u);
  EXPECT_EQ(o->role_changes_rejected, 1u) << "counted once per request";
  // ... and it is not remembered for the carry.
  rig.tick([](FsmInputs&) {});
  ASSERT_TRUE(run_until(rig.fsm, rig.plant, [](const FsmOutput& x) {
    return x.state == State::kCarry && x.tick > x.state_entry_tick + 50;
  }));
  EXPECT_EQ(rig.fsm.role(), Role::kFollower);
}

TEST(RoleChange, PendingRequestIsDroppedWhenTheCarryEnds) {
  Rig rig(CaseId::kStretcher);
  ASSERT_TRUE(run_until(rig.fsm, rig.plant, [](const FsmOutput& o) {
    return o.state == State::kCarry && o.problem == SubtaskProblem::kHoldRightSingleSupport;
  }));
  // A fault ends the carry in single support before the request could be honoured.
  rig.tick(ask_leader);
  const FsmOutput* o = nullptr;
  for (int i = 0; i < 3; ++i) o = &rig.tick([](FsmInputs& in) { in.qp_ok = false; });
  ASSERT_EQ(o->state, State::kSafeHold);
  EXPECT_EQ(o->role, Role::kFollower);
  EXPECT_EQ(o->role_changes_rejected, 1u);
  for (int i = 0; i < 200; ++i) o = &rig.tick([](FsmInputs&) {});
  EXPECT_EQ(o->role, Role::kFollower);
}

TEST(Dwell, ANominalGuardWaitsForTheStatesMinimumDwell) {
  // Pregrasp's guard can hold on its first tick when the hands already are at the pregrasp
  // poses: the exit still waits 0.3 s = 60 ticks of 5 ms.
  Rig rig(CaseId::kTable);
  ASSERT_TRUE(run_until(rig.fsm, rig.plant, [](const FsmOutput& o) { return o.state == State::kPregrasp; }));
  const std::uint64_t entry = rig.fsm.output().state_entry_tick;
  const FsmOutput* o = &rig.fsm.output();
  auto at_pregrasp = [&](FsmInputs& in) {
    for (int i = 0; i < o->grasp_count; ++i) in.frame_position[static_cast<int>(o->grasp[i].frame)] = o->grasp[i].position;
  };
  std::uint64_t left = 0;
  for (int i = 0; i < 100 && !left; ++i) {
    o = &rig.tick(at_pregrasp);
    if (o->state != State::kPregrasp) left = o->tick;
  }
  EXPECT_EQ(o->state, State::kSqueeze);
  EXPECT_EQ(left - entry, 60u);
}

TEST(Dwell, FaultsDoNotWaitForTheDwell) {
  Rig rig(CaseId::kTable);
  ASSERT_TRUE(run_until(rig.fsm, rig.plant, [](const FsmOutput& o) { return o.state == State::kSqueeze; }));
  const std::uint64_t entry = rig.fsm.output().state_entry_tick;
  const FsmOutput* o = nullptr;
  for (int i = 0; i < 3; ++i) o = &rig.tick([](FsmInputs& in) { in.qp_ok = false; });
  EXPECT_EQ(o->state, State::kSafeStop);
  EXPECT_EQ(o->tick - entry, 3u);
}

TEST(DoubleSupportGate, LiftToCarryWaitsForDoubleSupport) {
  // Lift -> carry switches the WPG (stand -> follower): a lifted object in single support waits.
  Rig rig(CaseId::kStretcher);
  ASSERT_TRUE(run_until(rig.fsm, rig.plant, [](const FsmOutput& o) { return o.state == State::kLift; }));
  const FsmOutput* o = nullptr;
  for (int i = 0; i < 600; ++i) {  // the 0.05 m lift takes 1 s at the plant's 0.05 m/s
    o = &rig.tick([](FsmInputs& in) { in.support = wpg::SupportPhase::kRightSingleSupport; });
  }
  EXPECT_EQ(o->state, State::kLift);
  EXPECT_NEAR(rig.plant.inputs().object.position.z(), o->object_target.position.z(), 1e-9) << "lifted";
  o = &rig.tick([](FsmInputs&) {});
  EXPECT_EQ(o->state, State::kCarry);
  EXPECT_EQ(o->last_guard, Guard::kLifted);
}

TEST(Approach, VelocityPointsToTheStanceTargetAndIsSaturated) {
  Rig rig(CaseId::kStretcher);
  ASSERT_TRUE(run_until(rig.fsm, rig.plant, [](const FsmOutput& o) { return o.state == State::kWalkToObject; }));
  const FsmInputs& in = rig.plant.inputs();
  const FsmOutput& o = rig.fsm.output();
  ASSERT_TRUE(o.stance_valid);
  // Robot at the origin facing +x; the target is ~2 m away: saturated at 0.1 m/s, towards it.
  const double speed = std::hypot(o.vx, o.vy);
  EXPECT_NEAR(speed, 0.1, 1e-9);
  const double dir = std::atan2(o.stance.y - in.stance.y, o.stance.x - in.stance.x);
  EXPECT_NEAR(std::atan2(o.vy, o.vx), dir - in.stance.yaw, 1e-9);
  // Far from the stance the robot faces its direction of travel: 0.5/s x the bearing, saturated.
  const FsmSettings st;
  EXPECT_NEAR(o.yaw_rate, std::clamp(st.approach_yaw_gain * (dir - in.stance.yaw), -st.approach_max_yaw_rate,
                                     st.approach_max_yaw_rate), 1e-9);
}

TEST(Approach, FacesTheTravelFarAndTheStanceHeadingNear) {
  FsmSettings st;
  Fsm fsm;
  const CarryTask task = default_task(CaseId::kBucket);
  ASSERT_EQ(fsm.configure(st, task), Status::kOk);
  FsmInputs in;
  in.object_valid = true;
  in.object.position = Eigen::Vector3d(0.6, 1.0, 0.175);
  in.command.start = true;
  in.support = wpg::SupportPhase::kDoubleSupport;
  const FsmOutput* o = nullptr;
  for (int i = 0; i < 400 && (o == nullptr || o->state != State::kWalkToObject); ++i) {
    in.tick = static_cast<std::uint64_t>(i);
    o = &fsm.step(in);
  }
  ASSERT_EQ(o->state, State::kWalkToObject);
  const fsm::Stance target = o->stance;
  // Far, the target behind-left: walk backwards, facing away from it (the smaller turn).
  in.stance = {target.x + 1.0, target.y - 0.2, 0.0};
  o = &fsm.step(in);
  const double away = std::atan2(-0.2, 1.0);  // the bearing from the target to the robot
  EXPECT_NEAR(o->yaw_rate, st.approach_yaw_gain * away, 1e-9);
  EXPECT_LT(o->vx, 0.0);
  // Near (within 3 position tolerances, outside one): the stance's heading.
  in.stance = {target.x - 0.1, target.y, target.yaw - 0.3};
  o = &fsm.step(in);
  EXPECT_NEAR(o->yaw_rate, st.approach_yaw_gain * 0.3, 1e-9);
  EXPECT_GT(std::hypot(o->vx, o->vy), 0.0);
}

TEST(Settings, DefaultsAreValidAndBadValuesRejected) {
  EXPECT_EQ(FsmSettings{}.validate(), Status::kOk);
  FsmSettings s;
  s.let_go_fraction = 1.0;
  EXPECT_EQ(s.validate(), Status::kInvalidInput);
  s = FsmSettings{};
  s.min_dwell_s[3] = -0.1;
  EXPECT_EQ(s.validate(), Status::kInvalidInput);
  s = FsmSettings{};
  s.force_max = 15.0;  // below the body squeeze threshold
  EXPECT_EQ(s.validate(), Status::kInvalidInput);
  s = FsmSettings{};
  s.contact_tolerance = std::nan("");
  EXPECT_EQ(s.validate(), Status::kInvalidInput);
  s = FsmSettings{};
  s.place_depth = s.place_tolerance;  // an object on its support would never pass the guard
  EXPECT_EQ(s.validate(), Status::kInvalidInput);
  s = FsmSettings{};
  s.qp_fail_confirm_ticks = 0;
  EXPECT_EQ(s.validate(), Status::kInvalidInput);
  EXPECT_EQ(FsmSettings{}.ticks(0.3), 60u);
  EXPECT_EQ(FsmSettings{}.ticks(0.0201), 5u);
  EXPECT_EQ(FsmSettings{}.ticks(0.0), 0u);
}

TEST(Configure, RejectsBadInputAndKeepsThePreviousTask) {
  Fsm fsm;
  FsmInputs in;
  EXPECT_FALSE(fsm.step(in).configured);
  ASSERT_EQ(fsm.configure(FsmSettings{}, default_task(CaseId::kPipeFront)), Status::kOk);
  CarryTask bad = default_task(CaseId::kBucket);
  bad.variant = HandVariant::kTwoHanded;
  EXPECT_EQ(fsm.configure(FsmSettings{}, bad), Status::kInvalidInput);
  EXPECT_EQ(fsm.task().case_id, CaseId::kPipeFront);
  const FsmOutput& o = fsm.step(in);
  EXPECT_TRUE(o.configured);
  EXPECT_EQ(o.state, State::kIdle);
  EXPECT_TRUE(o.state_changed);
  EXPECT_EQ(o.role, Role::kLeader);
}

}  // namespace

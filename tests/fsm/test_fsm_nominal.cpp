// A scripted nominal run through every state, in Fig. 3's order, for each of the six cases: the
// plant (fsm_plant.hpp) plays an ideal robot and partner. Expected modes per state are written
// out here from the spec (Sect. 2.2, 4.3), not read from fw/fsm's tables.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fw/fsm/fsm.hpp"
#include "tests/fsm/fsm_plant.hpp"

namespace {

using namespace cocarry;
using namespace cocarry::fsm;
using cocarry::fsm::testing::Plant;
using cocarry::fsm::testing::resting_object;
using cocarry::fsm::testing::run_until;

struct Seen {
  std::vector<State> order;                 // distinct states in visiting order
  bool problems[static_cast<int>(SubtaskProblem::kCount)] = {};
  int violations = 0;                       // ticks whose mode disagrees with the expectation
  std::string first_violation;
};

// The mode each state must publish: behaviour, hold and the problem family (Sect. 4.3).
void check_mode(const FsmOutput& o, Role role, Seen& seen) {
  auto bad = [&](const char* what) {
    if (seen.violations++ == 0) seen.first_violation = std::string(to_string(o.state)) + ": " + what;
  };
  const bool ds = o.problem == SubtaskProblem::kDoubleSupport;
  const bool walk_problem = ds || o.problem == SubtaskProblem::kLeftSingleSupport ||
                            o.problem == SubtaskProblem::kRightSingleSupport;
  const bool hold_walk_problem = o.problem == SubtaskProblem::kHoldDoubleSupport ||
                                 o.problem == SubtaskProblem::kHoldLeftSingleSupport ||
                                 o.problem == SubtaskProblem::kHoldRightSingleSupport;
  switch (o.state) {
    case State::kIdle:
      if (o.behaviour != Behaviour::kStand || o.hold || !ds) bad("stand, no hold, eq. 44");
      break;
    case State::kWalkToObject:
      if (o.behaviour != Behaviour::kLead || o.hold || !walk_problem) bad("lead, no hold, eq. 44/45");
      break;
    case State::kPregrasp:
      if (o.behaviour != Behaviour::kStand || o.hold || o.problem != SubtaskProblem::kPregrasp) bad("eq. 46");
      break;
    case State::kSqueeze:
      if (o.behaviour != Behaviour::kStand || o.hold || o.problem != SubtaskProblem::kSqueeze) bad("eq. 47");
      break;
    case State::kLift:
      if (o.behaviour != Behaviour::kStand || !o.hold || o.problem != SubtaskProblem::kHoldLift) bad("eq. 48 lift");
      break;
    case State::kCarry: {
      const Behaviour b = role == Role::kLeader ? Behaviour::kLead : Behaviour::kFollow;
      if (o.behaviour != b || !o.hold || !hold_walk_problem) bad("role's WPG, hold, eq. 49/50");
      break;
    }
    case State::kPlace:
      if (o.behaviour != Behaviour::kStand || !o.hold || o.problem != SubtaskProblem::kHoldPlace) bad("eq. 48 place");
      break;
    case State::kRelease:
      if (o.behaviour != Behaviour::kStand || o.hold || o.problem != SubtaskProblem::kRelease) bad("eq. 46 release");
      break;
    default:
      bad("unexpected state");
      break;
  }
  if (o.behaviour != Behaviour::kLead && (o.vx != 0.0 || o.vy != 0.0 || o.yaw_rate != 0.0)) bad("velocity without lead");
}

class NominalRun : public ::testing::TestWithParam<CaseId> {};

TEST_P(NominalRun, VisitsEveryStateInFigure3OrderWithTheStatesModes) {
  const CaseId id = GetParam();
  const CarryTask task = default_task(id);
  Fsm fsm;
  ASSERT_EQ(fsm.configure(FsmSettings{}, task), Status::kOk);
  const ObjectPose object0 = resting_object(id);
  Plant plant(task, object0);

  Seen seen;
  std::uint64_t entries_checked = 0;
  bool left_idle = false;
  const bool done = run_until(
      fsm, plant, [&](const FsmOutput& o) { return left_idle && o.state == State::kIdle; },
      [&](const FsmOutput& o) {
        if (seen.order.empty() || seen.order.back() != o.state) {
          seen.order.push_back(o.state);
          EXPECT_TRUE(o.state_changed);
          EXPECT_EQ(o.state_entry_tick, o.tick);
          ++entries_checked;
        } else {
          EXPECT_FALSE(o.state_changed) << to_string(o.state) << " at tick " << o.tick;
        }
        if (o.state != State::kIdle) left_idle = true;
        seen.problems[static_cast<int>(o.problem)] = true;
        check_mode(o, task.role, seen);
      });
  ASSERT_TRUE(done) << "stuck in " << to_string(fsm.state());

  const std::vector<State> expected = {State::kIdle,  State::kWalkToObject, State::kPregrasp,
                                       State::kSqueeze, State::kLift,       State::kCarry,
                                       State::kPlace, State::kRelease,      State::kIdle};
  ASSERT_EQ(seen.order.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(seen.order[i], expected[i]) << "step " << i << ": " << to_string(seen.order[i]);
  }
  EXPECT_EQ(seen.violations, 0) << seen.first_violation;
  EXPECT_EQ(fsm.faults().total(), 0u);
  EXPECT_EQ(entries_checked, expected.size());
  // The walks went through single support: the problem followed the WPG (eq. 45, eq. 50).
  EXPECT_TRUE(seen.problems[static_cast<int>(SubtaskProblem::kLeftSingleSupport)]);
  EXPECT_TRUE(seen.problems[static_cast<int>(SubtaskProblem::kRightSingleSupport)]);
  EXPECT_TRUE(seen.problems[static_cast<int>(SubtaskProblem::kHoldLeftSingleSupport)]);
  EXPECT_TRUE(seen.problems[static_cast<int>(SubtaskProblem::kHoldRightSingleSupport)]);
  // The object was carried the plant's 3 s at 0.1 m/s and put back down at its resting height.
  EXPECT_NEAR(plant.carried_distance(), 0.3, 0.02);
  EXPECT_NEAR(plant.inputs().object.position.z(), object0.position.z(), 0.02 + 1e-9);
}

INSTANTIATE_TEST_SUITE_P(SixCases, NominalRun,
                         ::testing::Values(CaseId::kTable, CaseId::kPipeShoulder, CaseId::kStretcher, CaseId::kBucket,
                                           CaseId::kPipeSide, CaseId::kPipeFront),
                         [](const ::testing::TestParamInfo<CaseId>& i) { return std::string(to_string(i.param)); });

// One-handed variants run the same sequence with one wrist (Fig. 7).
TEST(NominalRun, OneHandedVariantsCompleteWithOneHand) {
  for (CaseId id : {CaseId::kPipeShoulder, CaseId::kPipeFront}) {
    CarryTask task = default_task(id);
    task.variant = HandVariant::kOneHanded;
    Fsm fsm;
    ASSERT_EQ(fsm.configure(FsmSettings{}, task), Status::kOk);
    Plant plant(task, resting_object(id));
    int max_hands = 0;
    bool left_idle = false;
    const bool done = run_until(
        fsm, plant, [&](const FsmOutput& o) { return left_idle && o.state == State::kIdle; },
        [&](const FsmOutput& o) {
          if (o.state != State::kIdle) left_idle = true;
          int hands = 0;
          for (int i = 0; i < o.grasp_count; ++i) hands += wrist_sensor_index(o.grasp[i].frame) >= 0 ? 1 : 0;
          if (hands > max_hands) max_hands = hands;
        });
    EXPECT_TRUE(done) << to_string(id) << " stuck in " << to_string(fsm.state());
    EXPECT_EQ(max_hands, 1) << to_string(id);
    EXPECT_EQ(fsm.faults().total(), 0u);
  }
}

// The approach: stance targets follow the object; the robot ends at the case's stance.
// The shoulder alone (no hand): the same sequence with no wrist in the grasp; the squeeze closes
// on the shoulder's position (no force measures it), lift and place on the object height.
TEST(NominalRun, NoHandVariantCompletesOnTheShoulderAlone) {
  CarryTask task = default_task(CaseId::kPipeShoulder);
  task.variant = HandVariant::kNoHand;
  Fsm fsm;
  ASSERT_EQ(fsm.configure(FsmSettings{}, task), Status::kOk);
  Plant plant(task, resting_object(CaseId::kPipeShoulder));
  int max_hands = 0, max_points = 0;
  bool left_idle = false;
  std::vector<State> order;
  const bool done = run_until(
      fsm, plant, [&](const FsmOutput& o) { return left_idle && o.state == State::kIdle; },
      [&](const FsmOutput& o) {
        if (o.state != State::kIdle) left_idle = true;
        if (order.empty() || order.back() != o.state) order.push_back(o.state);
        int hands = 0;
        for (int i = 0; i < o.grasp_count; ++i) hands += wrist_sensor_index(o.grasp[i].frame) >= 0 ? 1 : 0;
        if (hands > max_hands) max_hands = hands;
        if (o.grasp_count > max_points) max_points = o.grasp_count;
      });
  EXPECT_TRUE(done) << "stuck in " << to_string(fsm.state());
  const std::vector<State> expected = {State::kIdle,  State::kWalkToObject, State::kPregrasp,
                                       State::kSqueeze, State::kLift,       State::kCarry,
                                       State::kPlace, State::kRelease,      State::kIdle};
  EXPECT_EQ(order, expected);
  EXPECT_EQ(max_hands, 0);
  EXPECT_EQ(max_points, 1);  // the shoulder
  EXPECT_EQ(fsm.faults().total(), 0u);
}

TEST(NominalRun, WalkToObjectEndsAtTheStanceTarget) {
  const CarryTask task = default_task(CaseId::kStretcher);
  Fsm fsm;
  ASSERT_EQ(fsm.configure(FsmSettings{}, task), Status::kOk);
  ObjectPose object;
  object.position = Eigen::Vector3d(2.0, 1.0, 0.8);
  object.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()));
  Plant plant(task, object);
  ASSERT_TRUE(run_until(fsm, plant, [](const FsmOutput& o) { return o.state == State::kPregrasp; }));
  // Stretcher: 0.25 m behind the rear handles (hx = 1.0), facing the partner: object x axis is
  // world +y, so the stance is at (2.0, 1.0 - 1.25) with heading +90 degrees.
  const FsmInputs& in = plant.inputs();
  EXPECT_NEAR(in.stance.x, 2.0, 0.05);
  EXPECT_NEAR(in.stance.y, -0.25, 0.05);
  EXPECT_NEAR(in.stance.yaw, kPi / 2, 0.1);
  EXPECT_EQ(in.support, wpg::SupportPhase::kDoubleSupport);
}

// The place (hand-borne case): its set point lies place_depth below the height the lift started
// from, so that the floor stops the object. Once the floor carries it (the wrists unloaded, the
// object at the floor) the set point stays where the object is; while the wrists still carry the
// load, it is the deep one.
TEST(NominalRun, PlaceSetPointStopsWhereTheSupportCarriesTheObject) {
  const FsmSettings settings{};
  for (bool floor_takes_load : {true, false}) {
    const CarryTask task = default_task(CaseId::kBucket);
    Fsm fsm;
    ASSERT_EQ(fsm.configure(settings, task), Status::kOk);
    const ObjectPose rest = resting_object(CaseId::kBucket);
    Plant plant(task, rest);
    const double floor = rest.position.z();
    bool on_floor = false, released = false;
    int floor_ticks = 0;
    double deepest = 1e9, last_target = 0.0;
    for (int k = 0; k < 40000 && !released; ++k) {
      const FsmOutput& out = fsm.step(plant.inputs());
      if (out.state == State::kRelease) released = true;
      if (out.state == State::kPlace && on_floor) {
        deepest = std::fmin(deepest, out.object_target.position.z());
        last_target = out.object_target.position.z();
      }
      if (out.state == State::kPlace && fsm.ticks_in_state(out.tick) > 4000) break;  // stuck: 20 s
      plant.advance(out);
      FsmInputs& in = plant.inputs();
      if (out.state == State::kPlace && in.object.position.z() <= floor) {
        in.object.position.z() = floor;  // the floor stops the object
        on_floor = true;
        // Hung up (!floor_takes_load): the wrists keep the plant script's share of the weight.
        if (floor_takes_load) {
          for (Eigen::Vector3d& f : in.wrist_force) f.setZero();
        }
        // The robot still moves for 0.5 s on the floor (not quasi-static): the place goes on.
        if (++floor_ticks <= 100) in.com_vel = Eigen::Vector3d(2.0 * settings.quasi_static_com_speed, 0.0, 0.0);
      }
    }
    ASSERT_TRUE(on_floor) << floor_takes_load;
    if (floor_takes_load) {
      EXPECT_TRUE(released);
      EXPECT_NEAR(deepest, floor, 1e-9);  // never driven below the floor once it carried the object
    } else {
      EXPECT_FALSE(released);  // the placed guard wants the wrists unloaded
      EXPECT_NEAR(last_target, floor - settings.place_depth, 1e-9);
    }
  }
}

}  // namespace

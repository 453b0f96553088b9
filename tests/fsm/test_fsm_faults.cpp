// Faults as ordinary transitions: each fault is injected in each state it applies to (reached by
// the nominal script), must lead to the expected safe state within its confirm time, and be
// counted and recorded (kind, state, tick). Faults that do not apply to a state must not fire.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "fw/fsm/fsm.hpp"
#include "tests/fsm/fsm_plant.hpp"

namespace {

using namespace cocarry;
using namespace cocarry::fsm;
using cocarry::fsm::testing::Plant;
using cocarry::fsm::testing::resting_object;
using cocarry::fsm::testing::run_until;

using Injection = std::function<void(FsmInputs&)>;

void qp_fails(FsmInputs& in) { in.qp_ok = false; }
void sensor_fails(FsmInputs& in) { in.sensors_ok = false; }
void force_spikes(FsmInputs& in) { in.wrist_force[1] = Eigen::Vector3d(0.0, 300.0, 0.0); }  // > 250 N
void load_vanishes(FsmInputs& in) {
  for (Eigen::Vector3d& f : in.wrist_force) f.setZero();
}

struct Rig {
  Fsm fsm;
  Plant plant;
  explicit Rig(CaseId id) : plant(default_task(id), resting_object(id)) {
    EXPECT_EQ(fsm.configure(FsmSettings{}, default_task(id)), Status::kOk);
  }
  // Nominal run until `s` has lasted `extra` ticks.
  bool reach(State s, int extra = 10) {
    return run_until(fsm, plant, [&](const FsmOutput& o) { return o.state == s && o.tick >= o.state_entry_tick + extra; });
  }
  // One tick with the injection applied on top of the plant's inputs.
  const FsmOutput& tick(const Injection& inject) {
    plant.advance(fsm.output());
    inject(plant.inputs());
    return fsm.step(plant.inputs());
  }
  // Ticks with the injection until the state changes; returns the ticks it took (-1: never).
  int until_change(const Injection& inject, int max_ticks) {
    const State s = fsm.state();
    for (int i = 1; i <= max_ticks; ++i) {
      if (tick(inject).state != s) return i;
    }
    return -1;
  }
};

struct FaultCase {
  State from;
  Fault fault;
  State to;
  int confirm_ticks;  // settings' defaults: QP 3 ticks, sensor 20 ms, force 20 ms, let-go 100 ms
};

Injection injection_of(Fault f) {
  switch (f) {
    case Fault::kQpFailed: return qp_fails;
    case Fault::kSensorFault: return sensor_fails;
    case Fault::kForceTooLarge: return force_spikes;
    default: return load_vanishes;
  }
}

class FaultFromState : public ::testing::TestWithParam<std::tuple<CaseId, FaultCase>> {};

TEST_P(FaultFromState, LeadsToTheSafeStateAfterItsConfirmTimeAndIsRecorded) {
  const auto [id, fc] = GetParam();
  Rig rig(id);
  ASSERT_TRUE(rig.reach(fc.from)) << "could not reach " << to_string(fc.from);
  const std::uint32_t before = rig.fsm.faults().count[static_cast<int>(fc.fault)];
  const int took = rig.until_change(injection_of(fc.fault), 200);
  const FsmOutput& o = rig.fsm.output();
  EXPECT_EQ(took, fc.confirm_ticks) << to_string(fc.fault) << " from " << to_string(fc.from);
  EXPECT_EQ(o.state, fc.to);
  EXPECT_TRUE(o.state_changed);
  EXPECT_EQ(o.previous_state, fc.from);
  EXPECT_EQ(o.last_guard, static_cast<Guard>(fc.fault));
  EXPECT_EQ(o.faults.count[static_cast<int>(fc.fault)], before + 1);
  EXPECT_EQ(o.faults.total(), before + 1);
  EXPECT_EQ(o.faults.last, fc.fault);
  EXPECT_EQ(o.faults.last_from, fc.from);
  EXPECT_EQ(o.faults.last_tick, o.tick);
  EXPECT_EQ(o.state_entry_tick, o.tick);
  // The safe state stops walking and keeps (or not) the object.
  EXPECT_EQ(o.behaviour, Behaviour::kStand);
  EXPECT_EQ(o.hold, fc.to == State::kSafeHold);
  EXPECT_EQ(o.vx, 0.0);
}

// Every (state, fault) pair the transition table declares, with the expected destination.
const FaultCase kFaultCases[] = {
    {State::kIdle, Fault::kQpFailed, State::kSafeStop, 3},
    {State::kIdle, Fault::kSensorFault, State::kSafeStop, 4},
    {State::kIdle, Fault::kForceTooLarge, State::kSafeStop, 4},
    {State::kWalkToObject, Fault::kQpFailed, State::kSafeStop, 3},
    {State::kWalkToObject, Fault::kSensorFault, State::kSafeStop, 4},
    {State::kWalkToObject, Fault::kForceTooLarge, State::kSafeStop, 4},
    {State::kPregrasp, Fault::kQpFailed, State::kSafeStop, 3},
    {State::kPregrasp, Fault::kSensorFault, State::kSafeStop, 4},
    {State::kPregrasp, Fault::kForceTooLarge, State::kSafeStop, 4},
    {State::kSqueeze, Fault::kQpFailed, State::kSafeStop, 3},
    {State::kSqueeze, Fault::kSensorFault, State::kSafeStop, 4},
    {State::kSqueeze, Fault::kForceTooLarge, State::kSafeStop, 4},
    {State::kLift, Fault::kQpFailed, State::kSafeHold, 3},
    {State::kLift, Fault::kSensorFault, State::kSafeHold, 4},
    {State::kLift, Fault::kForceTooLarge, State::kSafeHold, 4},
    {State::kLift, Fault::kPartnerLetGo, State::kSafeHold, 20},
    {State::kCarry, Fault::kQpFailed, State::kSafeHold, 3},
    {State::kCarry, Fault::kSensorFault, State::kSafeHold, 4},
    {State::kCarry, Fault::kForceTooLarge, State::kSafeHold, 4},
    {State::kCarry, Fault::kPartnerLetGo, State::kSafeHold, 20},
    {State::kPlace, Fault::kQpFailed, State::kSafeHold, 3},
    {State::kPlace, Fault::kSensorFault, State::kSafeHold, 4},
    {State::kPlace, Fault::kForceTooLarge, State::kSafeHold, 4},
    {State::kRelease, Fault::kQpFailed, State::kSafeStop, 3},
    {State::kRelease, Fault::kSensorFault, State::kSafeStop, 4},
    {State::kRelease, Fault::kForceTooLarge, State::kSafeStop, 4},
};

TEST(FaultCases, CoverEveryFaultRowOfTheTable) {
  int rows = 0;
  for (const Transition& t : kTransitions) {
    if (!is_fault(t.guard)) continue;
    ++rows;
    bool listed = false;
    for (const FaultCase& f : kFaultCases) listed = listed || (f.from == t.from && static_cast<Guard>(f.fault) == t.guard);
    EXPECT_TRUE(listed) << to_string(t.from) << " " << to_string(t.guard);
  }
  EXPECT_EQ(rows, static_cast<int>(sizeof(kFaultCases) / sizeof(kFaultCases[0])));
}

std::string name_of(const ::testing::TestParamInfo<std::tuple<CaseId, FaultCase>>& i) {
  const FaultCase& f = std::get<1>(i.param);
  return std::string(to_string(std::get<0>(i.param))) + "_" + to_string(f.from) + "_" + to_string(f.fault);
}

// A hand-borne case (stretcher: the let-go monitor watches the vertical load) and a body grasp
// (front-wrap: it watches the squeeze).
INSTANTIATE_TEST_SUITE_P(AllFaultRows, FaultFromState,
                         ::testing::Combine(::testing::Values(CaseId::kStretcher, CaseId::kPipeFront),
                                            ::testing::ValuesIn(kFaultCases)),
                         name_of);

TEST(Faults, ShorterThanTheConfirmTimeIsIgnored) {
  Rig rig(CaseId::kStretcher);
  ASSERT_TRUE(rig.reach(State::kCarry));
  for (int i = 0; i < 2; ++i) rig.tick(qp_fails);        // 2 < 3 failed QPs
  for (int i = 0; i < 3; ++i) rig.tick(force_spikes);    // 15 ms < 20 ms
  for (int i = 0; i < 19; ++i) rig.tick(load_vanishes);  // 95 ms < 100 ms
  for (int i = 0; i < 50; ++i) rig.tick([](FsmInputs&) {});
  EXPECT_EQ(rig.fsm.state(), State::kCarry);
  EXPECT_EQ(rig.fsm.faults().total(), 0u);
}

TEST(Faults, PartnerLetGoDoesNotApplyBeforeTheLift) {
  Rig rig(CaseId::kStretcher);
  ASSERT_TRUE(rig.reach(State::kSqueeze, 0));
  // No load during the squeeze is normal: the monitor is not watching yet.
  for (int i = 0; i < 40; ++i) rig.tick(load_vanishes);
  EXPECT_EQ(rig.fsm.faults().count[static_cast<int>(Fault::kPartnerLetGo)], 0u);
  EXPECT_NE(rig.fsm.state(), State::kSafeHold);
}

TEST(Faults, AStoppedPartnerIsNotALetGo) {
  // Fig. 12: the partner stops, the pull drops, the weight share stays: carry continues.
  Rig rig(CaseId::kStretcher);
  ASSERT_TRUE(rig.reach(State::kCarry));
  for (int i = 0; i < 100; ++i) {
    rig.tick([](FsmInputs& in) {
      in.wrist_force[0].x() = 0.0;
      in.wrist_force[1].x() = 0.0;
    });
  }
  EXPECT_EQ(rig.fsm.faults().total(), 0u);
}

TEST(Faults, GaitImpactsOnTheWristsAreNotALetGo) {
  // Walking with the object: a heel strike shows at the wrists as a single tick of several times
  // the steady share (SIL: 120 N against a 39 N share). The steady share is what the partner's
  // let-go would remove; 0.3 x a raw peak of 3.5 x the share exceeds the share itself.
  Rig rig(CaseId::kStretcher);
  ASSERT_TRUE(rig.reach(State::kCarry));
  double share = 0.0;
  for (int k = 0; k < 2; ++k) share -= rig.plant.inputs().wrist_force[k].z();
  ASSERT_GE(share, FsmSettings{}.let_go_min_peak);  // the monitor is armed
  // One impact per step (0.8 s = 160 ticks) for three steps (the scripted carry lasts 3 s).
  for (int i = 0; i < 3 * 160; ++i) {
    rig.tick([i](FsmInputs& in) {
      if (i % 160 == 0)
        for (Eigen::Vector3d& f : in.wrist_force) f.z() *= 3.5;
    });
  }
  EXPECT_EQ(rig.fsm.state(), State::kCarry);
  EXPECT_EQ(rig.fsm.faults().total(), 0u);
  // The reference stays the share: 3.5 x for one tick adds 2.5 x 5 ms / 100 ms of it (plus what
  // is left of the previous impact after 160 ticks of decay, 0.95^160 < 1e-3 of it).
  EXPECT_LE(rig.fsm.let_go_peak(), share * (1.0 + 2.5 * 0.05) * 1.001);
  EXPECT_GE(rig.fsm.let_go_peak(), share * (1.0 - 1e-9));
  // A real let-go after the impacts is still caught within the confirm time.
  EXPECT_EQ(rig.until_change(load_vanishes, 200), 20);
  EXPECT_EQ(rig.fsm.faults().last, Fault::kPartnerLetGo);
}

TEST(Place, AimsBelowTheSupportAndEndsWhenTheSupportCarriesTheObject) {
  // The support stops the object at its rest height; the wrists carry its share until it rests.
  Rig rig(CaseId::kStretcher);
  const double rest_z = resting_object(CaseId::kStretcher).position.z();
  ASSERT_TRUE(rig.reach(State::kPlace, 0));
  const FsmSettings st{};
  EXPECT_NEAR(rig.fsm.output().object_target.position.z(), rest_z - st.place_depth, 1e-9);
  const double share = -(rig.plant.inputs().wrist_force[0].z() + rig.plant.inputs().wrist_force[1].z());
  ASSERT_GT(share, st.placed_max_load);
  // Held 1.5 cm above the support (within the tolerance of a set point at the rest height, the
  // old target): the wrists still carry the share, no release.
  auto hanging = [&](FsmInputs& in) {
    in.object.position.z() = rest_z + 0.015;
    in.wrist_force[0] = Eigen::Vector3d(0.0, 0.0, -share / 2);
    in.wrist_force[1] = in.wrist_force[0];
  };
  for (int i = 0; i < 400; ++i) rig.tick(hanging);
  EXPECT_EQ(rig.fsm.state(), State::kPlace);
  // Resting on the support (the set point is below it): the support takes the load, release.
  auto resting = [&](FsmInputs& in) {
    in.object.position.z() = std::fmax(in.object.position.z(), rest_z);
    if (in.object.position.z() <= rest_z + 1e-12) {
      in.wrist_force[0].setZero();
      in.wrist_force[1].setZero();
    }
  };
  EXPECT_GT(rig.until_change(resting, 400), 0);
  EXPECT_EQ(rig.fsm.state(), State::kRelease);
}

TEST(Faults, SimultaneousFaultsRecordTheHighestPriority) {
  Rig rig(CaseId::kStretcher);
  ASSERT_TRUE(rig.reach(State::kCarry));
  // The force spike and the failed QPs start together; both are confirmed on the 4th tick (force:
  // 20 ms, QP: 3 ticks already on the 3rd) -> QP first.
  const int took = rig.until_change(
      [](FsmInputs& in) {
        qp_fails(in);
        force_spikes(in);
        sensor_fails(in);
      },
      50);
  EXPECT_EQ(took, 3);
  EXPECT_EQ(rig.fsm.faults().last, Fault::kQpFailed);
  EXPECT_EQ(rig.fsm.faults().total(), 1u);
  // Active faults are exposed: all three conditions hold a tick later.
  rig.tick([](FsmInputs& in) {
    qp_fails(in);
    force_spikes(in);
    sensor_fails(in);
  });
  const std::uint8_t all = fault_bit(Fault::kQpFailed) | fault_bit(Fault::kSensorFault) | fault_bit(Fault::kForceTooLarge);
  EXPECT_EQ(rig.fsm.faults().active_mask, all);
  EXPECT_EQ(rig.fsm.faults().total(), 1u) << "no transition out of a safe state on a fault";
}

TEST(Faults, LostObjectPoseIsASensorFaultWhereTheTargetsNeedIt) {
  Rig rig(CaseId::kStretcher);
  ASSERT_TRUE(rig.reach(State::kPregrasp));
  const int took = rig.until_change([](FsmInputs& in) { in.object_valid = false; }, 50);
  EXPECT_EQ(took, 4);
  EXPECT_EQ(rig.fsm.faults().last, Fault::kSensorFault);
  // Idle does not need the object: no fault there.
  Rig idle(CaseId::kStretcher);
  idle.fsm.step(idle.plant.inputs());
  for (int i = 0; i < 50; ++i) idle.tick([](FsmInputs& in) { in.object_valid = false; });
  EXPECT_EQ(idle.fsm.state(), State::kIdle);
  EXPECT_EQ(idle.fsm.faults().total(), 0u);
}

TEST(Faults, NonFiniteInputIsASensorFault) {
  Rig rig(CaseId::kBucket);
  ASSERT_TRUE(rig.reach(State::kWalkToObject));
  const int took = rig.until_change([](FsmInputs& in) { in.com_vel.x() = std::nan(""); }, 50);
  EXPECT_EQ(took, 4);
  EXPECT_EQ(rig.fsm.faults().last, Fault::kSensorFault);
  EXPECT_EQ(rig.fsm.faults().count[static_cast<int>(Fault::kForceTooLarge)], 0u);
}

TEST(Faults, ResetLeavesTheSafeStatesOnlyWhenTheFaultIsGoneInDoubleSupport) {
  Rig rig(CaseId::kStretcher);
  ASSERT_TRUE(rig.reach(State::kCarry));
  ASSERT_GT(rig.until_change(qp_fails, 10), 0);
  ASSERT_EQ(rig.fsm.state(), State::kSafeHold);
  auto reset_with = [](const Injection& extra) {
    return [extra](FsmInputs& in) {
      in.command.reset = true;
      extra(in);
    };
  };
  // Still failing, or in single support: no way out.
  for (int i = 0; i < 400; ++i) rig.tick(reset_with(qp_fails));
  EXPECT_EQ(rig.fsm.state(), State::kSafeHold);
  for (int i = 0; i < 400; ++i) {
    rig.tick(reset_with([](FsmInputs& in) { in.support = wpg::SupportPhase::kLeftSingleSupport; }));
  }
  EXPECT_EQ(rig.fsm.state(), State::kSafeHold);
  // Fault gone, DS, quasi-static: the held object goes to the place state.
  EXPECT_GT(rig.until_change(reset_with([](FsmInputs&) {}), 10), 0);
  EXPECT_EQ(rig.fsm.state(), State::kPlace);
  EXPECT_EQ(rig.fsm.output().last_guard, Guard::kResetRequested);

  // Empty-handed: SafeStop -> Idle after the dwell.
  Rig stop(CaseId::kStretcher);
  ASSERT_TRUE(stop.reach(State::kPregrasp));
  ASSERT_GT(stop.until_change(force_spikes, 10), 0);
  ASSERT_EQ(stop.fsm.state(), State::kSafeStop);
  const int took = stop.until_change(reset_with([](FsmInputs&) {}), 400);
  EXPECT_EQ(took, 200) << "1 s minimum dwell in the safe state (200 ticks from entry)";
  EXPECT_EQ(stop.fsm.state(), State::kIdle);
  EXPECT_EQ(stop.fsm.faults().count[static_cast<int>(Fault::kForceTooLarge)], 1u);
}

}  // namespace

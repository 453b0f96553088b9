#pragma once
// The FSM's transitions as data (spec Fig. 3; CONVENTIONS: "transitions as a data table").
// Fsm::step scans the rows of the current state in table order once per tick and takes the first
// whose guard holds: the order is the priority. Each state lists its faults first (QP, sensor,
// force, let-go), then its one nominal exit. Faults lead to a safe state: kSafeHold when the
// object is held (keep the grasp, stop walking), kSafeStop otherwise.
//
// requires_double_support: the transition changes the walking pattern generator (or its
// contact set), so it waits for a double-support tick of the WPG reference (Sect. 2.2: the robot is
// quasi-static at transitions; mode.hpp: the WPG mode never changes mid-step). Fault rows never
// wait: the safe states keep the support phase and stop at the next double support.
#include "fw/fsm/guards.hpp"
#include "fw/fsm/states.hpp"

namespace cocarry::fsm {

struct Transition {
  State from;
  Guard guard;
  State to;
  bool requires_double_support;
};

// clang-format off
inline constexpr Transition kTransitions[] = {
    {State::kIdle,         Guard::kQpFailed,        State::kSafeStop,     false},
    {State::kIdle,         Guard::kSensorFault,     State::kSafeStop,     false},
    {State::kIdle,         Guard::kForceTooLarge,   State::kSafeStop,     false},
    {State::kIdle,         Guard::kStartRequested,  State::kWalkToObject, true},

    {State::kWalkToObject, Guard::kQpFailed,        State::kSafeStop,     false},
    {State::kWalkToObject, Guard::kSensorFault,     State::kSafeStop,     false},
    {State::kWalkToObject, Guard::kForceTooLarge,   State::kSafeStop,     false},
    {State::kWalkToObject, Guard::kAtStance,        State::kPregrasp,     true},

    {State::kPregrasp,     Guard::kQpFailed,        State::kSafeStop,     false},
    {State::kPregrasp,     Guard::kSensorFault,     State::kSafeStop,     false},
    {State::kPregrasp,     Guard::kForceTooLarge,   State::kSafeStop,     false},
    {State::kPregrasp,     Guard::kAtPregrasp,      State::kSqueeze,      false},

    {State::kSqueeze,      Guard::kQpFailed,        State::kSafeStop,     false},
    {State::kSqueeze,      Guard::kSensorFault,     State::kSafeStop,     false},
    {State::kSqueeze,      Guard::kForceTooLarge,   State::kSafeStop,     false},
    {State::kSqueeze,      Guard::kGraspClosed,     State::kLift,         false},

    {State::kLift,         Guard::kQpFailed,        State::kSafeHold,     false},
    {State::kLift,         Guard::kSensorFault,     State::kSafeHold,     false},
    {State::kLift,         Guard::kForceTooLarge,   State::kSafeHold,     false},
    {State::kLift,         Guard::kPartnerLetGo,    State::kSafeHold,     false},
    {State::kLift,         Guard::kLifted,          State::kCarry,        true},

    {State::kCarry,        Guard::kQpFailed,        State::kSafeHold,     false},
    {State::kCarry,        Guard::kSensorFault,     State::kSafeHold,     false},
    {State::kCarry,        Guard::kForceTooLarge,   State::kSafeHold,     false},
    {State::kCarry,        Guard::kPartnerLetGo,    State::kSafeHold,     false},
    {State::kCarry,        Guard::kPlaceRequested,  State::kPlace,        true},

    {State::kPlace,        Guard::kQpFailed,        State::kSafeHold,     false},
    {State::kPlace,        Guard::kSensorFault,     State::kSafeHold,     false},
    {State::kPlace,        Guard::kForceTooLarge,   State::kSafeHold,     false},
    {State::kPlace,        Guard::kPlaced,          State::kRelease,      false},

    {State::kRelease,      Guard::kQpFailed,        State::kSafeStop,     false},
    {State::kRelease,      Guard::kSensorFault,     State::kSafeStop,     false},
    {State::kRelease,      Guard::kForceTooLarge,   State::kSafeStop,     false},
    {State::kRelease,      Guard::kReleased,        State::kIdle,         false},

    {State::kSafeStop,     Guard::kResetRequested,  State::kIdle,         true},
    {State::kSafeHold,     Guard::kResetRequested,  State::kPlace,        true},
};
// clang-format on
inline constexpr int kTransitionCount = static_cast<int>(sizeof(kTransitions) / sizeof(kTransitions[0]));

}  // namespace cocarry::fsm

#pragma once
// The states of the carrying FSM (spec Fig. 2 / Fig. 3) and what each selects, as data: the
// whole-body problem (eq. 44-50), the walking pattern generator, whether the object is held and
// which targets the FSM computes from the object pose. Walking states resolve their problem by the
// WPG's support phase (DS / LSS / RSS of Fig. 3).
#include <cstdint>

#include "fw/fsm/subtask.hpp"

namespace cocarry::fsm {

enum class State : std::uint8_t {
  kIdle = 0,      ///< standing, no task (initial state)
  kWalkToObject,  ///< walk to the stance target (Fig. 3: DS/LSS/RSS), leader WPG on the approach
  kPregrasp,      ///< grasp frames to the pregrasp poses (eq. 46), standing
  kSqueeze,       ///< grasp frames to the contacts, guarded on the grasp wrench (eq. 47)
  kLift,          ///< hold while lifting (eq. 48)
  kCarry,         ///< hold while walking with the partner (eq. 49-50), leader or follower WPG
  kPlace,         ///< hold while placing (eq. 48)
  kRelease,       ///< inverse of the squeeze, back to the pregrasp poses (eq. 46)
  kSafeStop,      ///< fault, object not held: stop walking, stand
  kSafeHold,      ///< fault, object held: stop walking, keep the grasp
  kCount
};
inline constexpr int kStateCount = static_cast<int>(State::kCount);

/// Which WPG a state runs.
enum class WpgSelection : std::uint8_t {
  kStand = 0,   ///< no walking
  kLead = 1,    ///< leader (the approach walk: the robot tracks its own stance target)
  kByRole = 2,  ///< leader or follower by the current role (carrying)
};

/// Which targets a state publishes (FsmOutput), computed from the object pose and the case.
enum class TargetKind : std::uint8_t {
  kNone = 0,  ///< no target
  kStance,    ///< stance target only
  kPregrasp,  ///< stance + grasp frames at the pregrasp poses
  kSqueeze,   ///< stance + grasp frames at the contacts
  kLift,      ///< object set point = grasped pose raised by the lift height; frames on it
  kCarry,     ///< frames on the current object pose (the hold keeps the grasp form)
  kPlace,     ///< object set point = current pose at the grasp height; frames on it
  kRelease,   ///< frames back to the pregrasp poses around the placed object
  kFrozen,    ///< the targets of the tick before entry, unchanged (safe states)
};

struct StateSpec {
  State state;
  SubtaskProblem problem;  ///< the problem in double support (resolve_support() for walking states)
  bool walking;            ///< the problem follows the WPG's support phase
  WpgSelection wpg;
  bool holds_object;       ///< the object is held: hold constraints active (Sect. 4.3.5)
  bool needs_object_pose;  ///< targets come from a live object pose: a missing pose is a sensor fault
  bool safe;               ///< a safe state (fault sink, left only on an operator reset)
  TargetKind targets;
};

// clang-format off
inline constexpr StateSpec kStates[kStateCount] = {
    //  state                problem (in DS)                   walking wpg                    holds  obj    safe   targets
    {State::kIdle,         SubtaskProblem::kDoubleSupport,     false, WpgSelection::kStand,  false, false, false, TargetKind::kNone},
    {State::kWalkToObject, SubtaskProblem::kDoubleSupport,     true,  WpgSelection::kLead,   false, true,  false, TargetKind::kStance},
    {State::kPregrasp,     SubtaskProblem::kPregrasp,          false, WpgSelection::kStand,  false, true,  false, TargetKind::kPregrasp},
    {State::kSqueeze,      SubtaskProblem::kSqueeze,           false, WpgSelection::kStand,  false, true,  false, TargetKind::kSqueeze},
    {State::kLift,         SubtaskProblem::kHoldLift,          false, WpgSelection::kStand,  true,  true,  false, TargetKind::kLift},
    {State::kCarry,        SubtaskProblem::kHoldDoubleSupport, true,  WpgSelection::kByRole, true,  true,  false, TargetKind::kCarry},
    {State::kPlace,        SubtaskProblem::kHoldPlace,         false, WpgSelection::kStand,  true,  true,  false, TargetKind::kPlace},
    {State::kRelease,      SubtaskProblem::kRelease,           false, WpgSelection::kStand,  false, true,  false, TargetKind::kRelease},
    {State::kSafeStop,     SubtaskProblem::kDoubleSupport,     true,  WpgSelection::kStand,  false, false, true,  TargetKind::kFrozen},
    {State::kSafeHold,     SubtaskProblem::kHoldDoubleSupport, true,  WpgSelection::kStand,  true,  false, true,  TargetKind::kFrozen},
};
// clang-format on

constexpr const StateSpec& state_spec(State s) { return kStates[static_cast<int>(s)]; }

constexpr const char* to_string(State s) {
  switch (s) {
    case State::kIdle: return "idle";
    case State::kWalkToObject: return "walk_to_object";
    case State::kPregrasp: return "pregrasp";
    case State::kSqueeze: return "squeeze";
    case State::kLift: return "lift";
    case State::kCarry: return "carry";
    case State::kPlace: return "place";
    case State::kRelease: return "release";
    case State::kSafeStop: return "safe_stop";
    case State::kSafeHold: return "safe_hold";
    case State::kCount: break;
  }
  return "?";
}

}  // namespace cocarry::fsm

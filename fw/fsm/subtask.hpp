#pragma once
// What an FSM state asks of the rest of the controller: the whole-body subtask problem (spec
// Sect. 4.3, eq. 44-50), the walking behaviour (which WPG, Sect. 3.2) and the support phase that
// resolves a walking problem into its DS / LSS / RSS instance (Fig. 3).
#include <cstdint>

#include "fw/wpg/types.hpp"

namespace cocarry::fsm {

/// The whole-body problem of a tick, one per instance of eq. 44-50. Same members (and order) as
/// wbc::WbcState; fw/fsm/wbc_mapping.hpp converts by name.
enum class SubtaskProblem : std::uint8_t {
  kDoubleSupport = 0,       ///< eq. 44 (also standing still)
  kLeftSingleSupport,       ///< eq. 45, left foot on the ground
  kRightSingleSupport,      ///< eq. 45, right foot on the ground
  kPregrasp,                ///< eq. 46
  kRelease,                 ///< eq. 46, reached from the placed object
  kSqueeze,                 ///< eq. 47, guarded move on the grasp wrench
  kHoldLift,                ///< eq. 48, object set point raised
  kHoldPlace,               ///< eq. 48, object set point lowered
  kHoldDoubleSupport,       ///< eq. 49
  kHoldLeftSingleSupport,   ///< eq. 50, left support
  kHoldRightSingleSupport,  ///< eq. 50, right support
  kCount
};

/// The walking pattern generator a state runs (Sect. 3.2); same values as app::Behaviour.
enum class Behaviour : std::uint8_t {
  kStand = 0,   ///< stand in double support (a step in progress is finished first)
  kLead = 1,    ///< leader WPG (eq. 20-22)
  kFollow = 2,  ///< follower WPG (eq. 17-19)
};

/// The DS instance of a walking problem resolved by the WPG's support phase (eq. 44 -> 45,
/// eq. 49 -> 50). Non-walking problems are returned unchanged (they are all double support).
constexpr SubtaskProblem resolve_support(SubtaskProblem ds_problem, wpg::SupportPhase phase) {
  const bool left = phase == wpg::SupportPhase::kLeftSingleSupport;
  const bool right = phase == wpg::SupportPhase::kRightSingleSupport;
  if (ds_problem == SubtaskProblem::kDoubleSupport) {
    return left ? SubtaskProblem::kLeftSingleSupport : (right ? SubtaskProblem::kRightSingleSupport : ds_problem);
  }
  if (ds_problem == SubtaskProblem::kHoldDoubleSupport) {
    return left ? SubtaskProblem::kHoldLeftSingleSupport
                : (right ? SubtaskProblem::kHoldRightSingleSupport : ds_problem);
  }
  return ds_problem;
}

constexpr const char* to_string(SubtaskProblem p) {
  switch (p) {
    case SubtaskProblem::kDoubleSupport: return "DS";
    case SubtaskProblem::kLeftSingleSupport: return "LSS";
    case SubtaskProblem::kRightSingleSupport: return "RSS";
    case SubtaskProblem::kPregrasp: return "pregrasp";
    case SubtaskProblem::kRelease: return "release";
    case SubtaskProblem::kSqueeze: return "squeeze";
    case SubtaskProblem::kHoldLift: return "hold_lift";
    case SubtaskProblem::kHoldPlace: return "hold_place";
    case SubtaskProblem::kHoldDoubleSupport: return "hold_DS";
    case SubtaskProblem::kHoldLeftSingleSupport: return "hold_LSS";
    case SubtaskProblem::kHoldRightSingleSupport: return "hold_RSS";
    case SubtaskProblem::kCount: break;
  }
  return "?";
}

constexpr const char* to_string(Behaviour b) {
  switch (b) {
    case Behaviour::kStand: return "stand";
    case Behaviour::kLead: return "lead";
    case Behaviour::kFollow: return "follow";
  }
  return "?";
}

}  // namespace cocarry::fsm

#pragma once
// SubtaskProblem -> wbc::WbcState, by name (the whole-body controller's subtask table,
// fw/wbc/config.hpp). Header-only: the FSM library itself does not depend on fw/wbc.
#include "fw/fsm/carry_cases.hpp"
#include "fw/fsm/subtask.hpp"
#include "fw/wbc/config.hpp"

namespace cocarry::fsm {

static_assert(kMaxGraspPoints <= wbc::kMaxGraspPoints, "a case has more grasp frames than the WBC can servo");

constexpr wbc::WbcState to_wbc_state(SubtaskProblem p) {
  switch (p) {
    case SubtaskProblem::kDoubleSupport: return wbc::WbcState::kDoubleSupport;
    case SubtaskProblem::kLeftSingleSupport: return wbc::WbcState::kLeftSingleSupport;
    case SubtaskProblem::kRightSingleSupport: return wbc::WbcState::kRightSingleSupport;
    case SubtaskProblem::kPregrasp: return wbc::WbcState::kPregrasp;
    case SubtaskProblem::kRelease: return wbc::WbcState::kRelease;
    case SubtaskProblem::kSqueeze: return wbc::WbcState::kSqueeze;
    case SubtaskProblem::kHoldLift: return wbc::WbcState::kHoldLift;
    case SubtaskProblem::kHoldPlace: return wbc::WbcState::kHoldPlace;
    case SubtaskProblem::kHoldDoubleSupport: return wbc::WbcState::kHoldDoubleSupport;
    case SubtaskProblem::kHoldLeftSingleSupport: return wbc::WbcState::kHoldLeftSingleSupport;
    case SubtaskProblem::kHoldRightSingleSupport: return wbc::WbcState::kHoldRightSingleSupport;
    case SubtaskProblem::kCount: break;
  }
  return wbc::WbcState::kDoubleSupport;
}

}  // namespace cocarry::fsm

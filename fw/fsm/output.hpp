#pragma once
// FsmOutput: what the FSM tells the controller each tick. It maps onto app::ModeCommand
// (behaviour, hold, vx, vy, yaw_rate) and wbc::WbcState (problem, wbc_mapping.hpp), and carries
// the world-frame targets and the fault record a log shows.
#include <cstdint>

#include "fw/fsm/guards.hpp"
#include "fw/fsm/states.hpp"
#include "fw/fsm/targets.hpp"

namespace cocarry::fsm {

/// Fault record: every fault transition taken is counted and the last one is kept.
struct FaultLog {
  std::uint32_t count[kFaultCount] = {0, 0, 0, 0};  ///< fault transitions taken, per Fault
  Fault last = Fault::kNone;        ///< the last fault taken
  State last_from = State::kIdle;   ///< the state it was taken from
  std::uint64_t last_tick = 0;      ///< tick of the fault transition
  std::uint8_t active_mask = 0;     ///< bit i: Fault i's condition holds this tick (debounced)
  std::uint32_t total() const {
    std::uint32_t n = 0;
    for (std::uint32_t c : count) n += c;
    return n;
  }
};

struct FsmOutput {
  std::uint64_t tick = 0;
  bool configured = false;

  State state = State::kIdle;
  State previous_state = State::kIdle;
  bool state_changed = false;          ///< this tick entered `state`
  std::uint64_t state_entry_tick = 0;  ///< tick `state` was entered
  Guard last_guard = Guard::kCount;    ///< guard of the last transition taken (kCount: none yet)

  // Mode (app::ModeCommand).
  Behaviour behaviour = Behaviour::kStand;
  bool hold = false;            ///< object held: hold constraints (Sect. 4.3.5)
  double vx = 0.0;              ///< [m/s] leader velocity reference, heading frame (0 unless kLead)
  double vy = 0.0;              ///< [m/s]
  double yaw_rate = 0.0;        ///< [rad/s]
  Role role = Role::kFollower;  ///< carrying role (Behaviour in kCarry)
  bool role_changed = false;    ///< the role switched this tick
  std::uint32_t role_changes = 0;          ///< role changes honoured
  std::uint32_t role_changes_rejected = 0; ///< requests made outside carry, or dropped on leaving it

  // Whole-body problem (eq. 44-50), resolved by the support phase.
  SubtaskProblem problem = SubtaskProblem::kDoubleSupport;

  // Targets, world frame.
  bool stance_valid = false;
  Stance stance{};                         ///< stance target (walk to the object)
  int grasp_count = 0;                     ///< valid entries of grasp
  GraspTarget grasp[kMaxGraspPoints]{};    ///< set points p_grdes,i (eq. 46-47), on the object while held
  bool object_target_valid = false;
  ObjectPose object_target{};              ///< o_des of eq. 48 (lift, place) / the current object while carrying

  FaultLog faults{};
};

}  // namespace cocarry::fsm

#pragma once
// The carrying FSM (spec Fig. 2 / Fig. 3): one step() per 5 ms tick, after the estimator and
// before the WPG and the whole-body controller (DESIGN "one tick", step 4). States (states.hpp)
// and transitions (transitions.hpp) are data; step() scans the current state's rows in priority
// order, takes the first whose guard holds, latches what the new state needs (the grasped object
// pose, the place set point) and publishes the state's mode, whole-body problem and targets.
//
// Allocation-free, no exceptions, bounded loops (the table's rows, the grasp points). All storage
// is in the object: an Fsm can live in .bss.
#include <cstdint>

#include "fw/core/status.hpp"
#include "fw/fsm/carry_task.hpp"
#include "fw/fsm/fault_monitor.hpp"
#include "fw/fsm/guard_eval.hpp"
#include "fw/fsm/inputs.hpp"
#include "fw/fsm/output.hpp"
#include "fw/fsm/settings.hpp"
#include "fw/fsm/transitions.hpp"

namespace cocarry::fsm {

class Fsm {
 public:
  /// Validates both, then restarts in kIdle with cleared counters. On an error the FSM keeps its
  /// previous configuration (or stays unconfigured: step() then only stamps the output).
  [[nodiscard]] Status configure(const FsmSettings& settings, const CarryTask& task) noexcept;

  /// One tick. Returns the output of this tick (also output()).
  const FsmOutput& step(const FsmInputs& in) noexcept;

  const FsmOutput& output() const noexcept { return out_; }
  State state() const noexcept { return state_; }
  Role role() const noexcept { return role_; }
  const FaultLog& faults() const noexcept { return out_.faults; }
  const CarryTask& task() const noexcept { return task_; }
  const FsmSettings& settings() const noexcept { return settings_; }
  bool configured() const noexcept { return configured_; }
  /// Ticks since the current state was entered.
  /// [N] the let-go monitor's reference: the peak of the low-passed grasp load since the lift.
  double let_go_peak() const noexcept { return monitor_.let_go_peak(); }
  std::uint64_t ticks_in_state(std::uint64_t now) const noexcept { return now > entry_tick_ ? now - entry_tick_ : 0; }

 private:
  void compute_targets(const FsmInputs& in) noexcept;
  void stop_place_on_support(const FsmInputs& in, const CarryCase& c) noexcept;
  void enter(State to, Guard guard, const FsmInputs& in) noexcept;
  void handle_role_request(const FsmInputs& in) noexcept;
  void publish(const FsmInputs& in) noexcept;

  FsmSettings settings_{};
  CarryTask task_{};
  bool configured_ = false;
  bool started_ = false;  ///< the first step() after configure() has run

  State state_ = State::kIdle;
  std::uint64_t entry_tick_ = 0;
  Role role_ = Role::kFollower;
  bool role_pending_ = false;
  Role pending_role_ = Role::kFollower;
  bool role_request_last_ = false;  ///< the role-change command of the previous tick (edge detection)

  ObjectPose grasped_object_{};   ///< object pose at the start of the lift
  ObjectPose place_target_{};     ///< o_des of the place (latched on entry)
  bool place_set_down_ = false;   ///< the support carries the object: the place's set point stays
  ObjectPose released_object_{};  ///< object pose at the start of the release
  TickTargets targets_{};
  FaultMonitor monitor_{};
  FsmOutput out_{};
};

}  // namespace cocarry::fsm

#pragma once
// Evaluation of the nominal guards (guards.hpp) on one tick's inputs and targets. Pure.
#include <cstdint>

#include "fw/fsm/carry_cases.hpp"
#include "fw/fsm/guards.hpp"
#include "fw/fsm/inputs.hpp"
#include "fw/fsm/settings.hpp"
#include "fw/fsm/states.hpp"
#include "fw/fsm/targets.hpp"

namespace cocarry::fsm {

/// The targets of one tick (what FsmOutput publishes).
struct TickTargets {
  bool stance_valid = false;
  Stance stance{};
  int grasp_count = 0;
  GraspTarget grasp[kMaxGraspPoints]{};
  bool object_target_valid = false;
  ObjectPose object_target{};
};

struct GuardContext {
  const FsmInputs& in;
  const FsmSettings& settings;
  const CarryCase& carry;
  const StateSpec& state;
  const TickTargets& targets;
};

/// The robot is quasi-static: |c_dot| below the threshold (Sect. 2.2).
bool quasi_static(const FsmInputs& in, const FsmSettings& s) noexcept;

/// No fault condition holds this tick (raw, undebounced): QP and sensors fine, inputs finite,
/// wrist forces within the limit, and the object pose known where the state holds the object.
bool fault_free(const GuardContext& g) noexcept;

/// The value of a nominal guard (false for a fault guard: faults are FaultMonitor's).
bool nominal_guard(Guard guard, const GuardContext& g) noexcept;

}  // namespace cocarry::fsm

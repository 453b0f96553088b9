#pragma once
// Sensed quantities the guards threshold, computed from FsmInputs (pure functions).
#include <cstdint>

#include "fw/fsm/inputs.hpp"
#include "fw/fsm/targets.hpp"

namespace cocarry::fsm {

/// Bit i set: wrist sensor i ([right, left]) belongs to a frame of the grasp.
std::uint8_t wrist_mask(const GraspTarget* targets, int count) noexcept;

/// Sum over the sensed grasp frames of the normal contact force N_i = -f_i . a_i (a_i: approach
/// direction; the object pushes back against the approach), the guarded move's signal (eq. 47).
double normal_force(const FsmInputs& in, const GraspTarget* targets, int count) noexcept;

/// Vertical load carried by the selected wrists: -(sum f_z) [N] (the weight pushes the hands down).
double vertical_load(const FsmInputs& in, std::uint8_t wrists) noexcept;

/// Largest |f| over all wrists [N] (force limit).
double max_wrist_force(const FsmInputs& in) noexcept;

/// Largest distance of a grasp frame to its target [m]; +inf when a frame position is not finite.
double max_frame_error(const FsmInputs& in, const GraspTarget* targets, int count) noexcept;

/// Distance of the stance to the target [m] and |heading error| [rad].
double stance_distance(const Stance& current, const Stance& target) noexcept;
double stance_yaw_error(const Stance& current, const Stance& target) noexcept;

/// Every number of the inputs is finite (a NaN from a sensor is a sensor fault).
bool inputs_finite(const FsmInputs& in) noexcept;

}  // namespace cocarry::fsm

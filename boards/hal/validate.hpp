#pragma once
// Checks of a CommandFrame before it reaches a bus: a board refuses a bad frame as a whole
// (nothing sent, previous targets kept) and says why.
#include <cstdint>

#include "boards/hal/frames.hpp"
#include "fw/core/status.hpp"

namespace cocarry::hal {

/// Limits a board applies to every command (per-joint angle limits are the board's tables).
struct CommandLimits {
  double max_kp = 6000.0;     ///< [Nm/rad]
  double max_kd = 600.0;      ///< [Nm s/rad]
  double max_abs_tau = 300.0; ///< [Nm]
  double max_abs_qdot = 30.0; ///< [rad/s]
};

/// kInvalidInput: a NaN/Inf or a mode value outside the enum; kCapacityExceeded: n_joints !=
/// expected_joints or above kMaxJoints; kOutOfRange: a gain < 0 or above the limits, |tau_ff|
/// or |qdot_ref| above the limits. kOk otherwise. On failure *bad_joint (if given) is set.
Status validate_command(const CommandFrame& cmd, std::uint16_t expected_joints,
                        const CommandLimits& limits, std::uint16_t* bad_joint = nullptr);

}  // namespace cocarry::hal

#pragma once
// Checks of a CommandFrame before it reaches a bus: a board refuses a bad frame as a whole
// (nothing sent, previous targets kept) and says why. Header-only: cocarry_hal is an INTERFACE
// library, its code is compiled (with the firmware flags) where a board includes it.
#include <cmath>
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
inline Status validate_command(const CommandFrame& cmd, std::uint16_t expected_joints,
                               const CommandLimits& limits, std::uint16_t* bad_joint = nullptr);

namespace validate_detail {

inline bool finite(double x) { return std::isfinite(x); }

inline bool known_mode(ControlMode m) {
  return m == ControlMode::kFree || m == ControlMode::kPosition || m == ControlMode::kTorque;
}

inline Status check_joint(const JointCommand& j, const CommandLimits& lim) {
  if (!finite(j.q_ref) || !finite(j.qdot_ref) || !finite(j.tau_ff) || !finite(j.kp) ||
      !finite(j.kd) || !known_mode(j.mode)) {
    return Status::kInvalidInput;
  }
  if (j.kp < 0.0 || j.kp > lim.max_kp || j.kd < 0.0 || j.kd > lim.max_kd ||
      std::fabs(j.tau_ff) > lim.max_abs_tau || std::fabs(j.qdot_ref) > lim.max_abs_qdot) {
    return Status::kOutOfRange;
  }
  return Status::kOk;
}

}  // namespace validate_detail

inline Status validate_command(const CommandFrame& cmd, std::uint16_t expected_joints,
                               const CommandLimits& limits, std::uint16_t* bad_joint) {
  if (cmd.n_joints != expected_joints || cmd.n_joints > kMaxJoints) {
    return Status::kCapacityExceeded;
  }
  for (std::uint16_t i = 0; i < cmd.n_joints; ++i) {
    const Status s = validate_detail::check_joint(cmd.joints[i], limits);
    if (s != Status::kOk) {
      if (bad_joint != nullptr) *bad_joint = i;
      return s;
    }
  }
  return Status::kOk;
}


}  // namespace cocarry::hal

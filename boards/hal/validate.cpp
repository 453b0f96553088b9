#include "boards/hal/validate.hpp"

#include <cmath>

namespace cocarry::hal {
namespace {

bool finite(double x) { return std::isfinite(x); }

bool known_mode(ControlMode m) {
  return m == ControlMode::kFree || m == ControlMode::kPosition || m == ControlMode::kTorque;
}

Status check_joint(const JointCommand& j, const CommandLimits& lim) {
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

}  // namespace

Status validate_command(const CommandFrame& cmd, std::uint16_t expected_joints,
                        const CommandLimits& limits, std::uint16_t* bad_joint) {
  if (cmd.n_joints != expected_joints || cmd.n_joints > kMaxJoints) {
    return Status::kCapacityExceeded;
  }
  for (std::uint16_t i = 0; i < cmd.n_joints; ++i) {
    const Status s = check_joint(cmd.joints[i], limits);
    if (s != Status::kOk) {
      if (bad_joint != nullptr) *bad_joint = i;
      return s;
    }
  }
  return Status::kOk;
}

}  // namespace cocarry::hal

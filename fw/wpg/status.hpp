#pragma once
// Why the walking pattern generator did (or did not) publish a new plan.
#include <cstdint>

#include "fw/core/status.hpp"

namespace cocarry::wpg {

enum class WpgStatus : std::uint8_t {
  kOk = 0,               ///< a new plan was solved and published
  kNotReady,             ///< no plan yet (init() not called or failed)
  kInvalidSettings,      ///< Settings::validate() refused the settings (init keeps the old ones)
  kInvalidWrench,        ///< NaN/Inf or a component beyond Settings::max_force/max_torque: previous plan kept
  kNoNormalForce,        ///< m g - f_z <= Settings::min_normal_force (eq. 7 singular): previous plan kept
  kInvalidReference,     ///< NaN/Inf or out-of-range velocity/heading reference: previous plan kept
  kInfeasible,           ///< the MPC QP has no solution: previous plan kept
  kSolverFailure,        ///< the QP solver hit its iteration cap or broke down: previous plan kept
  kPlanExhausted,        ///< the kept plan's horizon is used up: the reference holds its last state
  kInvalidCommand,       ///< request(): NaN/Inf, out of range or unsupported mode: previous command kept
  kRecoveryStop,         ///< the MPC failed; a stop plan was published: finish the step in progress, then
                         ///< stand in double support, CoM to rest with the ZMP inside the support
  kRecoveryRelaxed,      ///< as kRecoveryStop, but no stop keeps the ZMP inside the support under this
                         ///< wrench (the state is outside the capture region): ZMP bounds relaxed
};

constexpr const char* to_string(WpgStatus s) {
  switch (s) {
    case WpgStatus::kOk: return "ok";
    case WpgStatus::kNotReady: return "not_ready";
    case WpgStatus::kInvalidSettings: return "invalid_settings";
    case WpgStatus::kInvalidWrench: return "invalid_wrench";
    case WpgStatus::kNoNormalForce: return "no_normal_force";
    case WpgStatus::kInvalidReference: return "invalid_reference";
    case WpgStatus::kInfeasible: return "infeasible";
    case WpgStatus::kSolverFailure: return "solver_failure";
    case WpgStatus::kPlanExhausted: return "plan_exhausted";
    case WpgStatus::kInvalidCommand: return "invalid_command";
    case WpgStatus::kRecoveryStop: return "recovery_stop";
    case WpgStatus::kRecoveryRelaxed: return "recovery_relaxed";
  }
  return "unknown";
}

/// Coarse mapping onto the project-wide status.
constexpr Status to_status(WpgStatus s) {
  switch (s) {
    case WpgStatus::kOk: return Status::kOk;
    case WpgStatus::kNotReady: return Status::kNotReady;
    case WpgStatus::kInvalidSettings:
    case WpgStatus::kInvalidWrench:
    case WpgStatus::kInvalidReference:
    case WpgStatus::kInvalidCommand: return Status::kInvalidInput;
    case WpgStatus::kNoNormalForce: return Status::kOutOfRange;
    case WpgStatus::kInfeasible:
    case WpgStatus::kRecoveryStop:
    case WpgStatus::kRecoveryRelaxed: return Status::kInfeasible;
    case WpgStatus::kSolverFailure: return Status::kNumericalFailure;
    case WpgStatus::kPlanExhausted: return Status::kStale;
  }
  return Status::kFault;
}

}  // namespace cocarry::wpg

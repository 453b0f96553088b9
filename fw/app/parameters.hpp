#pragma once
// The run-time tunables an operator may change with a kParam command (fw/app/command.hpp): a
// fixed, documented set, each with its unit, its admissible range and where it acts. The bridge
// refuses an unknown id, a non-finite value or one outside the range before the command reaches
// the ring; the controller checks again (it trusts no producer) and applies the value at a
// defined point (Controller::set_parameter()). Plain data: firmware.
#include <cmath>
#include <cstdint>
#include <cstring>

#include "fw/core/status.hpp"

namespace cocarry::app {

/// The wire value (fw/comm's Command.param) is this enum's value; new ids are appended.
enum class ParamId : std::uint8_t {
  kFollowDampingX = 0,  ///< follower impedance B, x (eq. 17) [N s/m]
  kFollowDampingY,      ///< follower impedance B, y [N s/m]
  kFollowStiffnessX,    ///< follower impedance K, x (eq. 17) [N/m]
  kFollowStiffnessY,    ///< follower impedance K, y [N/m]
  kZmpMarginX,          ///< security margin of the ZMP support box, each side, x (eq. 13) [m]
  kZmpMarginY,          ///< the same, y [m]
  kMaxSpeed,            ///< leader: largest accepted |vx|, |vy| of a mode request [m/s]
  kMaxYawRate,          ///< leader: largest accepted |yaw rate| of a mode request [rad/s]
  kDcmGain,             ///< stabilizer k_xi: DCM error convergence rate [1/s]
  kZmpGain,             ///< stabilizer k_z: measured-ZMP error feedback [-]
  kWbcMaxIterations,    ///< whole-body QP: cap on active-set changes per tick (integer)
  kWpgMaxIterations,    ///< WPG MPC QP: cap on active-set changes per plan (integer)
  kCount
};

inline constexpr int kParamCount = static_cast<int>(ParamId::kCount);

/// Where a parameter acts, which decides when a new value may take effect.
enum class ParamScope : std::uint8_t {
  kWalking,     ///< the WPG's MPC (eq. 13, 17): at the first double-support tick (as a mode change)
  kStabilizer,  ///< the stabilizer's gains: at the first double-support tick
  kLimits,      ///< request validation only: at once (refused while the mode in force exceeds it)
  kWholeBody,   ///< the whole-body QP's iteration cap: at the first double-support tick
};

struct ParamSpec {
  const char* name;  ///< cocarry-ctl's name, the reason texts
  const char* unit;
  double min;
  double max;
  ParamScope scope;
  bool integer = false;  ///< only whole numbers (an iteration count)
};

/// Ranges: what the firmware can apply safely. B below 50 N s/m lets a 20 N pull ask for more
/// than the leader's 0.3 m/s; a margin above 0.06 / 0.03 m leaves less than 8 / 2 cm of the
/// 0.20 x 0.08 m sole; the speed limits can only be lowered (the defaults of ModeLimits are the
/// ceiling); the stabilizer gains within a few times their defaults (3 1/s, 0). The iteration
/// caps (1 up to their defaults, 1000 and 300) bound the solvers' time on a slower board
/// (docs/timing.md); a low cap stops solves short, and the failure paths take over (the
/// whole-body failure policy, the WPG's degraded plan; docs/faults.md "Solver faults").
inline constexpr ParamSpec kParamSpecs[kParamCount] = {
    {"follow_damping_x", "N s/m", 50.0, 2000.0, ParamScope::kWalking},
    {"follow_damping_y", "N s/m", 50.0, 2000.0, ParamScope::kWalking},
    {"follow_stiffness_x", "N/m", 0.0, 2000.0, ParamScope::kWalking},
    {"follow_stiffness_y", "N/m", 0.0, 2000.0, ParamScope::kWalking},
    {"zmp_margin_x", "m", 0.0, 0.06, ParamScope::kWalking},
    {"zmp_margin_y", "m", 0.0, 0.03, ParamScope::kWalking},
    {"max_speed", "m/s", 0.0, 0.3, ParamScope::kLimits},
    {"max_yaw_rate", "rad/s", 0.0, 0.3, ParamScope::kLimits},
    {"dcm_gain", "1/s", 0.0, 10.0, ParamScope::kStabilizer},
    {"zmp_gain", "-", 0.0, 1.0, ParamScope::kStabilizer},
    {"wbc_max_iterations", "-", 1.0, 1000.0, ParamScope::kWholeBody, true},
    {"wpg_max_iterations", "-", 1.0, 300.0, ParamScope::kWalking, true},
};

constexpr bool valid_param(std::uint8_t id) { return id < static_cast<std::uint8_t>(ParamId::kCount); }
constexpr const ParamSpec& param_spec(ParamId id) { return kParamSpecs[static_cast<int>(id)]; }

/// kInvalidInput: unknown id, a non-finite value or a fraction for a whole-number parameter;
/// kOutOfRange: outside [min, max].
inline Status check_param(ParamId id, double value) {
  if (!valid_param(static_cast<std::uint8_t>(id))) return Status::kInvalidInput;
  if (!std::isfinite(value)) return Status::kInvalidInput;
  const ParamSpec& s = param_spec(id);
  if (s.integer && std::floor(value) != value) return Status::kInvalidInput;
  if (value < s.min || value > s.max) return Status::kOutOfRange;
  return Status::kOk;
}

/// By name (cocarry-ctl); false when no parameter has it.
inline bool param_from_name(const char* name, ParamId& out) {
  if (name == nullptr) return false;
  for (int i = 0; i < kParamCount; ++i) {
    if (std::strcmp(kParamSpecs[i].name, name) == 0) {
      out = static_cast<ParamId>(i);
      return true;
    }
  }
  return false;
}

}  // namespace cocarry::app

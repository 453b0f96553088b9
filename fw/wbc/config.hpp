#pragma once
// Capacities and the subtask table of the whole-body controller (Sect. 4.3, eq. 44-50).
// Every state is a configuration of the same QP storage: the table below is data, not code.
#include <cstdint>

#include "boards/hal/sensors.hpp"

namespace cocarry::wbc {

/// Every per-foot array is [left, right]: the firmware's one side order (hal::Side).
inline constexpr int kFeet = hal::kNumSides;
inline constexpr int kLeft = hal::side_index(hal::Side::kLeft);    ///< index of the left foot
inline constexpr int kRight = hal::side_index(hal::Side::kRight);  ///< index of the right foot
inline constexpr int kFootCorners = 4;        ///< contact points per sole (eq. 26: corners)
inline constexpr int kMaxContactPoints = kFeet * kFootCorners;
inline constexpr int kMaxGenerators = 8;      ///< friction-cone generators per point (capacity)
inline constexpr int kMaxGraspPoints = 4;     ///< p_gr,i, i = 1..n (n - 1 hold pairs)

enum class WbcState : std::uint8_t {
  kDoubleSupport = 0,      ///< eq. 44
  kLeftSingleSupport,      ///< eq. 45, left foot on the ground (LSS), right foot swings
  kRightSingleSupport,     ///< eq. 45, right foot on the ground (RSS)
  kPregrasp,               ///< eq. 46
  kRelease,                ///< eq. 46 (same problem, other predecessor)
  kSqueeze,                ///< eq. 47 with a guarded move
  kHoldLift,               ///< eq. 48
  kHoldPlace,              ///< eq. 48
  kHoldDoubleSupport,      ///< eq. 49
  kHoldLeftSingleSupport,  ///< eq. 50, left support
  kHoldRightSingleSupport, ///< eq. 50, right support
  kCount
};

constexpr const char* to_string(WbcState s) {
  switch (s) {
    case WbcState::kDoubleSupport: return "DS";
    case WbcState::kLeftSingleSupport: return "LSS";
    case WbcState::kRightSingleSupport: return "RSS";
    case WbcState::kPregrasp: return "pregrasp";
    case WbcState::kRelease: return "release";
    case WbcState::kSqueeze: return "squeeze";
    case WbcState::kHoldLift: return "hold_lift";
    case WbcState::kHoldPlace: return "hold_place";
    case WbcState::kHoldDoubleSupport: return "hold_DS";
    case WbcState::kHoldLeftSingleSupport: return "hold_LSS";
    case WbcState::kHoldRightSingleSupport: return "hold_RSS";
    case WbcState::kCount: break;
  }
  return "?";
}

/// The objectives and constraints of one subtask on top of the base formulation (eq. 27).
struct SubtaskConfig {
  bool contact[kFeet];   ///< contact constraints (eq. 43) on [left, right] sole (kLeft, kRight)
  bool com_tracking;     ///< f_tr on the WPG's c_des(t) (walking) instead of f_sp to the feet middle
  bool torso;            ///< f_sp on the torso orientation (walking states)
  bool swing;            ///< f_tr on the swing sole (the foot without contact)
  bool grasp_setpoints;  ///< f_sp on each p_gr,i (pregrasp, release, squeeze)
  bool guarded;          ///< squeeze: a grasp point stops when its measured force exceeds a threshold
  bool hold;             ///< p_gr,i'' - p_gr,i+1'' = 0, i = 1..n-1 (Sect. 4.3.5)
  bool object;           ///< f_sp on the object frame o (lift, place)
  /// f_sp on the height of the object frame o alone, when the reference asks for it
  /// (References::object_height): the walking holds (eq. 49-50) while carrying, see docs/wbc.md
  bool object_height;
};

//                                contact        com_tr torso  swing  grasp  guard  hold   object height
inline constexpr SubtaskConfig kSubtasks[static_cast<int>(WbcState::kCount)] = {
    /* DS        (44) */ {{true, true},   true,  true,  false, false, false, false, false, false},
    /* LSS       (45) */ {{true, false},  true,  true,  true,  false, false, false, false, false},
    /* RSS       (45) */ {{false, true},  true,  true,  true,  false, false, false, false, false},
    /* pregrasp  (46) */ {{true, true},   false, false, false, true,  false, false, false, false},
    /* release   (46) */ {{true, true},   false, false, false, true,  false, false, false, false},
    /* squeeze   (47) */ {{true, true},   false, false, false, true,  true,  false, false, false},
    /* hold_lift (48) */ {{true, true},   false, false, false, false, false, true,  true,  false},
    /* hold_place(48) */ {{true, true},   false, false, false, false, false, true,  true,  false},
    /* hold_DS   (49) */ {{true, true},   true,  true,  false, false, false, true,  false, true},
    /* hold_LSS  (50) */ {{true, false},  true,  true,  true,  false, false, true,  false, true},
    /* hold_RSS  (50) */ {{false, true},  true,  true,  true,  false, false, true,  false, true},
};

constexpr const SubtaskConfig& subtask(WbcState s) { return kSubtasks[static_cast<int>(s)]; }

/// Outcome of one controller tick (richer than cocarry::Status; to_status() maps it).
enum class [[nodiscard]] WbcStatus : std::uint8_t {
  kOk = 0,
  kNotConfigured,     ///< configure() not called or failed: no command
  kInvalidReference,  ///< NaN/Inf in the references: failure policy applied
  kInvalidState,      ///< the model state went non-finite: last command held, velocities zeroed
  kQpFailed,          ///< the QP returned no solution: failure policy applied (see qp_status)
};

constexpr const char* to_string(WbcStatus s) {
  switch (s) {
    case WbcStatus::kOk: return "ok";
    case WbcStatus::kNotConfigured: return "not_configured";
    case WbcStatus::kInvalidReference: return "invalid_reference";
    case WbcStatus::kInvalidState: return "invalid_state";
    case WbcStatus::kQpFailed: return "qp_failed";
  }
  return "?";
}

}  // namespace cocarry::wbc

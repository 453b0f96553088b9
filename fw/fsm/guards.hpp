#pragma once
// Guards of the FSM's transitions: named conditions on sensed thresholds (spec Sect. 2.2: "the
// conditions for transitioning between states are determined by thresholds on relevant sensed
// variables"). The first four are the faults; fw/fsm/guard_eval.hpp evaluates them all once per tick.
#include <cstdint>

namespace cocarry::fsm {

enum class Guard : std::uint8_t {
  // Faults, in priority order (the first that holds is the one recorded).
  kQpFailed = 0,     ///< the whole-body QP failed for qp_fail_confirm consecutive ticks
  kSensorFault,      ///< estimator / sensor fault, or the object pose is lost while needed
  kForceTooLarge,    ///< a wrist force above force_max
  kPartnerLetGo,     ///< the grasp load dropped below let_go_fraction of its peak while holding
  // Nominal progress (Fig. 3 order).
  kStartRequested,   ///< operator start, object pose known
  kAtStance,         ///< stance within tolerance of its target, quasi-static
  kAtPregrasp,       ///< every grasp frame within tolerance of its pregrasp pose, quasi-static
  kGraspClosed,      ///< every grasp frame at its contact and the normal force above threshold
  kLifted,           ///< object at the lift height (and, where sensed, carrying load), quasi-static
  kPlaceRequested,   ///< operator / mission "place", quasi-static
  kPlaced,           ///< object back at the grasp height, wrist load taken by the support
  kReleased,         ///< grasp frames back at the pregrasp poses, wrists unloaded
  kResetRequested,   ///< operator reset of a safe state, no fault condition left, quasi-static
  kCount
};
inline constexpr int kGuardCount = static_cast<int>(Guard::kCount);

/// The faults (the guards before kStartRequested), counted per kind.
enum class Fault : std::uint8_t {
  kQpFailed = 0,
  kSensorFault,
  kForceTooLarge,
  kPartnerLetGo,
  kCount,
  kNone = 0xff,  ///< no fault recorded yet
};
inline constexpr int kFaultCount = static_cast<int>(Fault::kCount);

constexpr bool is_fault(Guard g) { return static_cast<int>(g) < kFaultCount; }
constexpr Fault fault_of(Guard g) { return is_fault(g) ? static_cast<Fault>(g) : Fault::kNone; }

constexpr const char* to_string(Guard g) {
  switch (g) {
    case Guard::kQpFailed: return "qp_failed";
    case Guard::kSensorFault: return "sensor_fault";
    case Guard::kForceTooLarge: return "force_too_large";
    case Guard::kPartnerLetGo: return "partner_let_go";
    case Guard::kStartRequested: return "start_requested";
    case Guard::kAtStance: return "at_stance";
    case Guard::kAtPregrasp: return "at_pregrasp";
    case Guard::kGraspClosed: return "grasp_closed";
    case Guard::kLifted: return "lifted";
    case Guard::kPlaceRequested: return "place_requested";
    case Guard::kPlaced: return "placed";
    case Guard::kReleased: return "released";
    case Guard::kResetRequested: return "reset_requested";
    case Guard::kCount: break;
  }
  return "?";
}

constexpr const char* to_string(Fault f) {
  return static_cast<int>(f) < kFaultCount ? to_string(static_cast<Guard>(f)) : "none";
}

}  // namespace cocarry::fsm

#pragma once
// FsmSettings: the thresholds of the FSM's guards and fault monitors, read at configuration
// (CONVENTIONS: parameter structs, validate()). Defaults for a JVRC-1-sized robot carrying a
// 5-10 kg object with a partner who holds about half of it; docs/fsm.md explains each choice.
#include <cstdint>

#include "fw/core/status.hpp"
#include "fw/core/time.hpp"
#include "fw/fsm/states.hpp"

namespace cocarry::fsm {

struct FsmSettings {
  double tick_period_s = core::kControlPeriod.seconds();  ///< [s] one step() per 5 ms tick

  /// [s] minimum dwell per state before a nominal exit may fire (faults never wait). Long enough
  /// for the whole-body QP to settle on the new problem (Sect. 2.2: quasi-static transitions).
  //                                idle  walk  pregr squeeze lift  carry place release sstop shold
  double min_dwell_s[kStateCount] = {0.5, 0.5,  0.3,  0.3,    0.5,  1.0,  0.5,  0.3,    1.0,  1.0};

  double quasi_static_com_speed = 0.02;  ///< [m/s] |c_dot| below which the robot is quasi-static

  double stance_position_tolerance = 0.05;  ///< [m] sole midpoint to the stance target (walk -> pregrasp)
  double stance_yaw_tolerance = 0.10;       ///< [rad] heading to the stance target
  double pregrasp_tolerance = 0.03;         ///< [m] each grasp frame to its pregrasp (and release) pose
  double contact_tolerance = 0.03;          ///< [m] each grasp frame to its contact pose (squeeze)
  /// [m] the same for a grasp without a sensed frame (a body frame alone): no force shows the
  /// contact, so the frame must be at the contact face (SIL, pipe_shoulder: with 0.03 m the squeeze
  /// closed 2.6-3.0 cm under the beam and the lift spent its height reaching it).
  double contact_tolerance_unsensed = 0.01;
  /// [N] sum over the sensed hands of the normal force along the approach: the guarded move of
  /// eq. 47 stops. A hand grasp only touches its handle; a body grasp squeezes.
  double squeeze_force_hand = 5.0;
  double squeeze_force_body = 20.0;

  double lift_tolerance = 0.02;    ///< [m] object height to the lift set point
  double lift_min_load = 10.0;     ///< [N] wrist vertical load that proves the object is carried (hand-borne cases)
  double place_tolerance = 0.02;   ///< [m] object height to the place set point
  /// [m] the place's set point is this far below the height the object was lifted from (0 <
  /// depth < place_tolerance): the support, not the set point, stops the object, and an object
  /// resting on it is within the tolerance. The held pose is the grasp's, which shifts by
  /// millimetres over a carry (SIL, stretcher: the robot's end hung 1 cm above its bench with the
  /// hands at the set point, the wrists still carrying its share).
  double place_depth = 0.015;
  double placed_max_load = 5.0;    ///< [N] wrist vertical load left once the support carries the object
  double released_max_force = 5.0; ///< [N] each wrist |f| once the grasp is open

  double force_max = 250.0;          ///< [N] any wrist |f| above this is "force too large"
  double force_confirm_s = 0.02;     ///< [s] it must last this long (a 4-tick spike filter)
  double let_go_fraction = 0.3;      ///< grasp load below this fraction of its peak while holding = let go
  double let_go_min_peak = 10.0;     ///< [N] the let-go monitor is armed once the peak reached this
  double let_go_confirm_s = 0.10;    ///< [s] the drop must last this long
  std::uint32_t qp_fail_confirm_ticks = 3;  ///< consecutive failed QPs (the WBC holds its last command meanwhile)
  double sensor_fault_confirm_s = 0.02;     ///< [s] estimator fault / lost object pose must last this long

  double approach_gain = 0.5;          ///< [1/s] walk-to-object velocity = gain x stance error
  double approach_max_speed = 0.10;    ///< [m/s] the spec's walking speed (Sect. 5)
  double approach_yaw_gain = 0.5;      ///< [1/s]
  double approach_max_yaw_rate = 0.2;  ///< [rad/s]

  /// Ticks of a duration, rounded up (0 s -> 0 ticks).
  constexpr std::uint32_t ticks(double seconds) const {
    const double n = seconds / tick_period_s;
    if (!(n > 0.0)) return 0u;
    const auto whole = static_cast<std::uint32_t>(n);
    return static_cast<double>(whole) < n - 1e-9 ? whole + 1u : whole;
  }
  std::uint32_t dwell_ticks(State s) const { return ticks(min_dwell_s[static_cast<int>(s)]); }

  /// kOk, or kInvalidInput when a value is non-finite, non-positive where it must be positive, a
  /// fraction outside (0, 1), or a duration above 60 s.
  [[nodiscard]] Status validate() const noexcept;
};

}  // namespace cocarry::fsm

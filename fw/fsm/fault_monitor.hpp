#pragma once
// Debounced fault conditions (the fault guards of transitions.hpp). A raw condition becomes a
// fault once it has held for its confirm time; each monitor restarts when the condition clears.
// The let-go monitor follows the peak of the grasp load since the start of the lift and fires
// when the load falls below let_go_fraction of it. The peak is that of the load low-passed with
// the confirm time as time constant: the reference is the share of the object the robot holds,
// which changes on the time scale of a hand-off, not the wrist's impact and gait transients (in
// SIL single 5 ms ticks of 3 x the share at heel strikes, which made 0.3 x the raw peak exceed
// the steady share while walking and the monitor fire on a partner who had let go of nothing). The grasp load is what the wrists can sense of
// the grasp (Sect. 5.2: force sensing only in the wrists): the vertical load for hand-borne cases,
// the squeeze (normal force) for body grasps. A partner who stops lowers the horizontal pull
// (Fig. 12) but leaves the load; an object that drops out of the grasp removes it.
#include <cstdint>

#include "fw/fsm/guards.hpp"
#include "fw/fsm/settings.hpp"

namespace cocarry::fsm {

/// This tick's raw (undebounced) conditions.
struct FaultConditions {
  bool qp_failed = false;
  bool sensor_fault = false;
  double max_wrist_force = 0.0;    ///< [N]
  bool let_go_applies = false;     ///< the state watches the grasp wrench
  double grasp_load = 0.0;         ///< [N] vertical load or squeeze over the grasp's wrists
};

class FaultMonitor {
 public:
  /// Restart every monitor (configure, and the let-go peak at the start of each lift).
  void reset() noexcept { *this = FaultMonitor{}; }
  void reset_let_go() noexcept {
    let_go_peak_ = 0.0;
    let_go_level_ = 0.0;
    let_go_level_valid_ = false;
    let_go_ticks_ = 0;
  }

  /// Advance one tick; returns the confirmed faults as a mask (bit i: Fault i).
  std::uint8_t update(const FaultConditions& c, const FsmSettings& s) noexcept;

  double let_go_peak() const { return let_go_peak_; }
  double let_go_level() const { return let_go_level_; }  ///< [N] the low-passed grasp load

 private:
  std::uint32_t qp_ticks_ = 0;
  std::uint32_t sensor_ticks_ = 0;
  std::uint32_t force_ticks_ = 0;
  std::uint32_t let_go_ticks_ = 0;
  double let_go_peak_ = 0.0;
  double let_go_level_ = 0.0;
  bool let_go_level_valid_ = false;
};

constexpr std::uint8_t fault_bit(Fault f) { return static_cast<std::uint8_t>(1u << static_cast<unsigned>(f)); }

}  // namespace cocarry::fsm

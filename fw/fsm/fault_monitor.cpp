#include "fw/fsm/fault_monitor.hpp"

#include <cmath>

namespace cocarry::fsm {
namespace {

// Count consecutive ticks of a condition (saturating); true once it reached `confirm` ticks (a
// confirm of 0 or 1 tick fires on the first tick).
bool confirm(bool condition, std::uint32_t& ticks, std::uint32_t needed) {
  if (!condition) {
    ticks = 0;
    return false;
  }
  if (ticks < 0xffffffffu) ++ticks;
  return ticks >= (needed > 0 ? needed : 1u);
}

}  // namespace

std::uint8_t FaultMonitor::update(const FaultConditions& c, const FsmSettings& s) noexcept {
  std::uint8_t mask = 0;
  if (confirm(c.qp_failed, qp_ticks_, s.qp_fail_confirm_ticks)) mask |= fault_bit(Fault::kQpFailed);
  if (confirm(c.sensor_fault, sensor_ticks_, s.ticks(s.sensor_fault_confirm_s))) {
    mask |= fault_bit(Fault::kSensorFault);
  }
  // A non-finite force is a sensor fault, not a force limit: !(f <= max) would count it twice.
  const bool over = std::isfinite(c.max_wrist_force) && c.max_wrist_force > s.force_max;
  if (confirm(over, force_ticks_, s.ticks(s.force_confirm_s))) mask |= fault_bit(Fault::kForceTooLarge);

  bool dropped = false;
  if (c.let_go_applies && std::isfinite(c.grasp_load)) {
    // First-order low-pass, time constant let_go_confirm_s (none when that is below a tick),
    // seeded by the first sample.
    const double a = s.let_go_confirm_s > s.tick_period_s ? s.tick_period_s / s.let_go_confirm_s : 1.0;
    let_go_level_ = let_go_level_valid_ ? let_go_level_ + a * (c.grasp_load - let_go_level_) : c.grasp_load;
    let_go_level_valid_ = true;
    if (let_go_level_ > let_go_peak_) let_go_peak_ = let_go_level_;
    dropped = let_go_peak_ >= s.let_go_min_peak && c.grasp_load < s.let_go_fraction * let_go_peak_;
  }
  if (confirm(dropped, let_go_ticks_, s.ticks(s.let_go_confirm_s))) mask |= fault_bit(Fault::kPartnerLetGo);
  return mask;
}

}  // namespace cocarry::fsm

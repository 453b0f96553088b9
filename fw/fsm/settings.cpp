#include "fw/fsm/settings.hpp"

#include <cmath>

namespace cocarry::fsm {
namespace {

constexpr double kMaxDuration = 60.0;  // [s]

bool positive(double v) { return std::isfinite(v) && v > 0.0; }
bool duration(double v) { return std::isfinite(v) && v >= 0.0 && v <= kMaxDuration; }

}  // namespace

Status FsmSettings::validate() const noexcept {
  if (!positive(tick_period_s) || tick_period_s > 1.0) return Status::kInvalidInput;
  for (double d : min_dwell_s) {
    if (!duration(d)) return Status::kInvalidInput;
  }
  const double positives[] = {quasi_static_com_speed, stance_position_tolerance, stance_yaw_tolerance,
                              pregrasp_tolerance,     contact_tolerance,         squeeze_force_hand,
                              squeeze_force_body,     lift_tolerance,            lift_min_load,
                              place_tolerance,        placed_max_load,           released_max_force,
                              force_max,              let_go_min_peak,           approach_gain,
                              approach_max_speed,     approach_yaw_gain,         approach_max_yaw_rate};
  for (double v : positives) {
    if (!positive(v)) return Status::kInvalidInput;
  }
  if (!duration(force_confirm_s) || !duration(let_go_confirm_s) || !duration(sensor_fault_confirm_s)) {
    return Status::kInvalidInput;
  }
  if (!(let_go_fraction > 0.0 && let_go_fraction < 1.0)) return Status::kInvalidInput;
  if (!(place_depth > 0.0 && place_depth < place_tolerance)) return Status::kInvalidInput;
  if (!(contact_tolerance_unsensed > 0.0 && contact_tolerance_unsensed <= contact_tolerance)) return Status::kInvalidInput;
  if (qp_fail_confirm_ticks < 1 || qp_fail_confirm_ticks > ticks(kMaxDuration)) return Status::kInvalidInput;
  // The thresholds must be ordered: a lifted load must exceed the placed residue, and the force
  // limit must exceed every force a nominal guard waits for.
  if (lift_min_load <= placed_max_load) return Status::kInvalidInput;
  if (force_max <= squeeze_force_body || force_max <= squeeze_force_hand || force_max <= lift_min_load) {
    return Status::kInvalidInput;
  }
  return Status::kOk;
}

}  // namespace cocarry::fsm

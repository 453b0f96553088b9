#pragma once
// Step timing plan: stand, then alternate single support (t_swf) and double support. Times are
// integer microseconds on the 5 ms grid, so the plan is exact and repeatable. Phase intervals are
// left-open, (start, end]: the instant of a landing still belongs to the single support, the
// instant of a lift-off to the phase before it.
//
// A walk is a segment of steps first_step..last_step (global step indices, so the feet keep
// alternating across stops and restarts); before its first lift-off and after its last landing
// the robot stands in double support.
#include <cstdint>

#include "fw/wpg/config.hpp"
#include "fw/wpg/types.hpp"

namespace cocarry::wpg {

enum class PhaseKind : std::uint8_t { kStand, kSingleSupport, kDoubleSupport };

inline constexpr std::int64_t kNoLastStep = INT64_MAX;  ///< the segment walks for ever

struct GaitTiming {
  std::int64_t walk_start_us{0};   ///< lift-off of step first_step
  std::int64_t single_us{700000};
  std::int64_t double_us{100000};
  Foot first_swing{Foot::kRight};  ///< swing foot of the even global steps
  bool walk{true};                 ///< false: no step at all (stand for ever)
  std::int64_t first_step{0};      ///< global index of the segment's first step
  std::int64_t last_step{kNoLastStep};  ///< the segment ends with this step's landing

  std::int64_t period_us() const { return single_us + double_us; }
  /// True when the segment has a step that has not lifted off by t (walking on, or about to).
  bool steps_after(std::int64_t t) const;
};

struct PhaseAt {
  PhaseKind kind{PhaseKind::kStand};
  std::int64_t step{-1};          ///< index of the step this phase belongs to (-1: standing)
  Foot swing{Foot::kRight};       ///< swing foot of that step (single support) / foot that landed (DS)
  std::int64_t start_us{0};       ///< start of the phase
  std::int64_t end_us{0};         ///< end of the phase (INT64_MAX when standing for ever)
};

inline Foot swing_foot_of_step(const GaitTiming& g, std::int64_t step) {
  return (step % 2 == 0) ? g.first_swing : other(g.first_swing);
}
inline std::int64_t lift_off_us(const GaitTiming& g, std::int64_t step) {
  return g.walk_start_us + (step - g.first_step) * g.period_us();
}
inline std::int64_t landing_us(const GaitTiming& g, std::int64_t step) {
  return lift_off_us(g, step) + g.single_us;
}
/// Number of steps in the segment (0 when !walk or the segment was cancelled).
inline std::int64_t segment_steps(const GaitTiming& g) {
  if (!g.walk || g.last_step < g.first_step) return 0;
  return g.last_step == kNoLastStep ? kNoLastStep : g.last_step - g.first_step + 1;
}

inline PhaseAt phase_at(const GaitTiming& g, std::int64_t t) {
  PhaseAt p;
  const std::int64_t n = segment_steps(g);
  if (n == 0 || t <= g.walk_start_us) {
    p.kind = PhaseKind::kStand;
    p.start_us = INT64_MIN;
    p.end_us = n > 0 ? g.walk_start_us : INT64_MAX;
    p.swing = swing_foot_of_step(g, g.first_step);
    return p;
  }
  const std::int64_t tau = t - g.walk_start_us;  // > 0
  const std::int64_t local = (tau - 1) / g.period_us();
  if (n != kNoLastStep && local >= n) {  // after the last landing: stand
    p.kind = PhaseKind::kStand;
    p.start_us = landing_us(g, g.last_step);
    p.end_us = INT64_MAX;
    p.swing = swing_foot_of_step(g, g.last_step + 1);
    return p;
  }
  const std::int64_t step = g.first_step + local;
  const std::int64_t within = tau - local * g.period_us();  // (0, period]
  p.step = step;
  p.swing = swing_foot_of_step(g, step);
  if (within <= g.single_us) {
    p.kind = PhaseKind::kSingleSupport;
    p.start_us = lift_off_us(g, step);
    p.end_us = landing_us(g, step);
  } else if (step == g.last_step) {  // the last landing starts the final stand
    p.kind = PhaseKind::kStand;
    p.step = -1;
    p.start_us = landing_us(g, step);
    p.end_us = INT64_MAX;
    p.swing = swing_foot_of_step(g, step + 1);
  } else {
    p.kind = PhaseKind::kDoubleSupport;
    p.start_us = landing_us(g, step);
    p.end_us = lift_off_us(g, step + 1);
  }
  return p;
}

/// Global number of landings at times <= t (the steps before the segment all landed).
inline std::int64_t landings_until(const GaitTiming& g, std::int64_t t) {
  const std::int64_t n = segment_steps(g);
  if (n == 0) return g.first_step;
  const std::int64_t first = landing_us(g, g.first_step);
  if (t < first) return g.first_step;
  std::int64_t k = (t - first) / g.period_us() + 1;
  if (n != kNoLastStep && k > n) k = n;
  return g.first_step + k;
}

inline bool GaitTiming::steps_after(std::int64_t t) const {
  const std::int64_t n = segment_steps(*this);
  if (n == 0) return false;
  if (n == kNoLastStep) return true;
  return t <= lift_off_us(*this, last_step);  // a lift-off instant belongs to the phase before
}

inline SupportPhase support_phase(const PhaseAt& p) {
  if (p.kind != PhaseKind::kSingleSupport) return SupportPhase::kDoubleSupport;
  return p.swing == Foot::kRight ? SupportPhase::kLeftSingleSupport : SupportPhase::kRightSingleSupport;
}

}  // namespace cocarry::wpg

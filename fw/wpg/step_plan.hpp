#pragma once
// Step timing plan: stand, then alternate single support (t_swf) and double support. Times are
// integer microseconds on the 5 ms grid, so the plan is exact and repeatable. Phase intervals are
// left-open, (start, end]: the instant of a landing still belongs to the single support, the
// instant of a lift-off to the phase before it.
#include <cstdint>

#include "fw/wpg/config.hpp"
#include "fw/wpg/types.hpp"

namespace cocarry::wpg {

enum class PhaseKind : std::uint8_t { kStand, kSingleSupport, kDoubleSupport };

struct GaitTiming {
  std::int64_t walk_start_us{0};   ///< first lift-off
  std::int64_t single_us{700000};
  std::int64_t double_us{100000};
  Foot first_swing{Foot::kRight};
  bool walk{true};

  std::int64_t period_us() const { return single_us + double_us; }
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
  return g.walk_start_us + step * g.period_us();
}
inline std::int64_t landing_us(const GaitTiming& g, std::int64_t step) {
  return lift_off_us(g, step) + g.single_us;
}

inline PhaseAt phase_at(const GaitTiming& g, std::int64_t t) {
  PhaseAt p;
  if (!g.walk || t <= g.walk_start_us) {
    p.kind = PhaseKind::kStand;
    p.start_us = INT64_MIN;
    p.end_us = g.walk ? g.walk_start_us : INT64_MAX;
    p.swing = g.first_swing;
    return p;
  }
  const std::int64_t tau = t - g.walk_start_us;  // > 0
  const std::int64_t step = (tau - 1) / g.period_us();
  const std::int64_t within = tau - step * g.period_us();  // (0, period]
  p.step = step;
  p.swing = swing_foot_of_step(g, step);
  if (within <= g.single_us) {
    p.kind = PhaseKind::kSingleSupport;
    p.start_us = lift_off_us(g, step);
    p.end_us = landing_us(g, step);
  } else {
    p.kind = PhaseKind::kDoubleSupport;
    p.start_us = landing_us(g, step);
    p.end_us = lift_off_us(g, step + 1);
  }
  return p;
}

/// Number of landings at times <= t.
inline std::int64_t landings_until(const GaitTiming& g, std::int64_t t) {
  if (!g.walk) return 0;
  const std::int64_t first = landing_us(g, 0);
  if (t < first) return 0;
  return (t - first) / g.period_us() + 1;
}

inline SupportPhase support_phase(const PhaseAt& p) {
  if (p.kind != PhaseKind::kSingleSupport) return SupportPhase::kDoubleSupport;
  return p.swing == Foot::kRight ? SupportPhase::kLeftSingleSupport : SupportPhase::kRightSingleSupport;
}

}  // namespace cocarry::wpg

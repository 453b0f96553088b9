#pragma once
// Compile-time sizes of the walking pattern generator (one header, checked where they meet).
// Every gait phase uses the same storage: footsteps that are not free in the current horizon
// are fixed by their bounds, never removed (no resizing at state changes: bounded time).
#include <cstdint>

#include "fw/core/time.hpp"

namespace cocarry::wpg {

inline constexpr int kHorizon = 16;                   ///< MPC samples N
/// Periods in the WPG's integer microseconds, from the one definition (fw/core/time.hpp).
inline constexpr std::int64_t kTickUs = core::to_micros(core::kControlPeriod);  ///< controller period [us]
inline constexpr std::int64_t kTicksPerSample = std::int64_t{core::kMinorPerMajor};  ///< ticks per MPC sample
inline constexpr std::int64_t kSamplePeriodUs = kTickUs * kTicksPerSample;      ///< MPC period T [us]
static_assert(core::Nanoseconds::from_micros(kSamplePeriodUs) == core::kMajorPeriod,
              "the MPC period is the executive's major frame");

/// Footstep decision variables kept in the vector x of eq. 9 (free or fixed by bounds).
inline constexpr int kMaxFootsteps = 3;
/// Wrench components in the decision vector of the leader-with-wrench variant: f^x, f^y, n^x, n^y.
inline constexpr int kWrenchVars = 4;

inline constexpr int kJerkVars = 2 * kHorizon;            ///< u~: CoM jerk x then y
inline constexpr int kFootstepVars = 2 * kMaxFootsteps;    ///< r~: (x, y) of each footstep
inline constexpr int kMaxVars = kJerkVars + kFootstepVars + kWrenchVars * kHorizon;
/// Variables of the modes without the wrench in x (standard, leader, follower): a generator built
/// with this capacity (Wpg<S, kVarsWithoutWrench>) needs a fraction of the memory.
inline constexpr int kVarsWithoutWrench = kJerkVars + kFootstepVars;
inline constexpr int kZmpRows = 2 * kHorizon;             ///< eq. 13-14, local x and y per sample

/// Solver workspaces kept per gait-phase offset. H and C of the MPC repeat with the step period
/// (their footstep pattern depends only on the time since the last landing, not on the foot), so
/// the tick at offset i of the period reuses the factorisation of the tick one period earlier
/// (a g / bounds-only warm start). 8 = the default 0.8 s step on the 100 ms grid; a step period
/// of P samples uses P slots when P <= kPhaseWorkspaces, else one slot (refactorise on change).
/// Memory: one qp::Workspace plus one H and C copy per slot (see docs/wpg.md). A board with less
/// RAM sets COCARRY_WPG_PHASE_WORKSPACES for the whole build (docs/board.md: 1 on a 2 MiB board).
#ifndef COCARRY_WPG_PHASE_WORKSPACES
#define COCARRY_WPG_PHASE_WORKSPACES 16
#endif
inline constexpr int kPhaseWorkspaces = COCARRY_WPG_PHASE_WORKSPACES;
static_assert(kPhaseWorkspaces >= 1, "at least one solver workspace");

}  // namespace cocarry::wpg

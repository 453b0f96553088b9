#pragma once
// Compile-time sizes of the walking pattern generator (one header, checked where they meet).
// Every gait phase uses the same storage: footsteps that are not free in the current horizon
// are fixed by their bounds, never removed (CONVENTIONS.md: no resizing at state changes).
#include <cstdint>

namespace cocarry::wpg {

inline constexpr int kHorizon = 16;                   ///< MPC samples N
inline constexpr std::int64_t kSamplePeriodUs = 100000;  ///< MPC period T [us]
inline constexpr std::int64_t kTickUs = 5000;         ///< whole-body controller period [us]
inline constexpr std::int64_t kTicksPerSample = kSamplePeriodUs / kTickUs;
static_assert(kSamplePeriodUs % kTickUs == 0, "the MPC period must be a whole number of 5 ms ticks");

/// Footstep decision variables kept in the vector x of eq. 9 (free or fixed by bounds).
inline constexpr int kMaxFootsteps = 3;
/// Wrench components in the decision vector of the leader-with-wrench variant: f^x, f^y, n^x, n^y.
inline constexpr int kWrenchVars = 4;

inline constexpr int kJerkVars = 2 * kHorizon;            ///< u~: CoM jerk x then y
inline constexpr int kFootstepVars = 2 * kMaxFootsteps;    ///< r~: (x, y) of each footstep
inline constexpr int kMaxVars = kJerkVars + kFootstepVars + kWrenchVars * kHorizon;
inline constexpr int kZmpRows = 2 * kHorizon;             ///< eq. 13-14, local x and y per sample

}  // namespace cocarry::wpg

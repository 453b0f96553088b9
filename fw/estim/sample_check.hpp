#pragma once
// Input validation shared by the estimators: every sample is classified before it is used.
// Outcome on any failure: the estimator keeps its last valid output and reports the status.
#include <cmath>
#include <cstdint>

#include <Eigen/Core>

#include "fw/core/status.hpp"

namespace cocarry::estim {

/// True when every coefficient is finite (no NaN, no Inf).
template <typename Derived>
bool all_finite(const Eigen::MatrixBase<Derived>& m) {
  for (Eigen::Index i = 0; i < m.size(); ++i) {
    if (!std::isfinite(m.coeff(i))) return false;
  }
  return true;
}

/// True when some coefficient reaches the sensor's range (|x| >= limit): a saturated channel
/// carries no information about the true value beyond the range.
template <typename Derived, typename S>
bool any_saturated(const Eigen::MatrixBase<Derived>& m, S limit) {
  for (Eigen::Index i = 0; i < m.size(); ++i) {
    if (std::abs(m.coeff(i)) >= limit) return true;
  }
  return false;
}

/// Stale: older than the timeout at `now_us`, or stamped in the future (clock fault).
inline bool is_stale(std::uint64_t stamp_us, std::uint64_t now_us, std::uint64_t timeout_us) {
  if (stamp_us > now_us) return true;
  return now_us - stamp_us > timeout_us;
}

/// Classifies a reading: kInvalidInput (NaN/Inf), kOutOfRange (saturated), kStale, or kOk.
template <typename DerivedA, typename DerivedB, typename S>
[[nodiscard]] Status check_sample(const Eigen::MatrixBase<DerivedA>& a, S limit_a, const Eigen::MatrixBase<DerivedB>& b,
                    S limit_b, std::uint64_t stamp_us, std::uint64_t now_us, std::uint64_t timeout_us) {
  if (!all_finite(a) || !all_finite(b)) return Status::kInvalidInput;
  if (any_saturated(a, limit_a) || any_saturated(b, limit_b)) return Status::kOutOfRange;
  if (is_stale(stamp_us, now_us, timeout_us)) return Status::kStale;
  return Status::kOk;
}

}  // namespace cocarry::estim

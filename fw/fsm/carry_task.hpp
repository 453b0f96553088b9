#pragma once
// CarryTask: which case of the taxonomy the FSM runs, with which variant, role and object size.
#include <cmath>

#include <Eigen/Core>

#include "fw/core/status.hpp"
#include "fw/fsm/carry_cases.hpp"

namespace cocarry::fsm {

struct CarryTask {
  CaseId case_id = CaseId::kStretcher;
  HandVariant variant = HandVariant::kTwoHanded;
  Role role = Role::kFollower;  ///< role at the start of the carry (a role change may follow)
  Eigen::Vector3d half_extents = Eigen::Vector3d(1.0, 0.3, 0.03);  ///< [m] of the object frame O

  static constexpr double kMaxHalfExtent = 5.0;  ///< [m]

  /// kInvalidInput: unknown case, a variant the case does not support, or a half-extent that is
  /// not finite in (0, kMaxHalfExtent].
  [[nodiscard]] Status validate() const noexcept {
    if (static_cast<int>(case_id) >= kCaseCount) return Status::kInvalidInput;
    if (!supports(carry_case(case_id), variant)) return Status::kInvalidInput;
    if (role != Role::kLeader && role != Role::kFollower) return Status::kInvalidInput;
    for (int i = 0; i < 3; ++i) {
      const double h = half_extents[i];
      if (!std::isfinite(h) || h <= 0.0 || h > kMaxHalfExtent) return Status::kInvalidInput;
    }
    return Status::kOk;
  }
};

/// A case with its default variant and role and a typical object of the case.
inline CarryTask default_task(CaseId id) {
  const CarryCase& c = carry_case(id);
  CarryTask t;
  t.case_id = id;
  t.variant = c.default_variant;
  t.role = c.default_role;
  t.half_extents = Eigen::Vector3d(c.typical_half_extents[0], c.typical_half_extents[1], c.typical_half_extents[2]);
  return t;
}

}  // namespace cocarry::fsm

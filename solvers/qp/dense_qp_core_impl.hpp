#pragma once
// Stub (the implementation lands next): every solve reports kNumericalFailure.
#include "solvers/qp/dense_qp_core.hpp"

namespace cocarry::qp::detail {
template <typename S>
QpStatus solve_dense(const ProblemView<S>&, WorkspaceView<S>&, const Settings&, std::uint8_t, SolutionView<S>&,
                     Info& info) {
  info = Info{};
  info.status = QpStatus::kNumericalFailure;
  return info.status;
}
}  // namespace cocarry::qp::detail

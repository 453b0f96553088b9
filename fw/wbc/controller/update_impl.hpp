#pragma once
// WholeBodyController::update: one control tick, the stages in order.
#include "fw/wbc/controller/constraints_impl.hpp"
#include "fw/wbc/controller/integration_impl.hpp"
#include "fw/wbc/controller/kinematics_impl.hpp"
#include "fw/wbc/controller/objective_impl.hpp"
#include "fw/wbc/controller/setup_impl.hpp"
#include "fw/wbc/whole_body_controller.hpp"

namespace cocarry::wbc {

template <typename S, int NB, int NF>
const typename WholeBodyController<S, NB, NF>::Output& WholeBodyController<S, NB, NF>::update(const References& ref) {
  if (!configured_) {
    out_.status = WbcStatus::kNotConfigured;
    return out_;
  }
  ++out_.tick;
  out_.state = state_;
  if (!references_finite(ref)) {
    apply_failure(WbcStatus::kInvalidReference);
    return out_;
  }
  const SubtaskConfig& cfg = subtask(state_);
  compute_kinematics(cfg);
  if (settings_.external_forces) add_external_forces(ref);
  update_guard(ref, cfg);
  build_contact_map(cfg);

  int neq = 6;
  for (int foot = 0; foot < kFeet; ++foot) {
    if (!cfg.contact[foot]) continue;
    for (int k = 0; k < 6; ++k) neq += static_cast<int>((settings_.contact_mask[foot] >> k) & 1u);
  }
  const int held = settings_.n_hold < 0 ? settings_.n_grasp : settings_.n_hold;
  if (cfg.hold && held > 1) neq += 6 * (held - 1);
  const int nineq = settings_.torque_limits ? nj_ : 0;
  qp_.resize(nv_ + n_lambda_, neq, nineq);  // within the fixed capacity: never allocates
  build_objective(ref, cfg);
  build_constraints(cfg);

  const qp::QpStatus st = qp::solve(qp_, settings_.qp, ws_, sol_, out_.qp_info);
  out_.qp_status = st;
  if (st != qp::QpStatus::kOptimal) {
    apply_failure(WbcStatus::kQpFailed);
    return out_;
  }
  extract_solution(cfg);
  out_.consecutive_failures = 0;
  out_.status = WbcStatus::kOk;
  integrate_and_publish();
  return out_;
}

}  // namespace cocarry::wbc

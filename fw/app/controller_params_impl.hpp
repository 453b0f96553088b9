#pragma once
// Controller<Board, S>: the run-time parameters (parameters.hpp). The values in force live in the
// controller's own AppSettings (one copy): the WPG and the stabilizer are retuned from them. A
// change is prepared on a copy of the three settings it touches (Tunables, not the whole
// AppSettings: the tick's stack stays small) and written back once accepted.

namespace cocarry::app {

template <class Board, typename S>
void Controller<Board, S>::write_parameter(Tunables& s, ParamId id, double value) {
  const S v = static_cast<S>(value);
  switch (id) {
    case ParamId::kFollowDampingX: s.wpg.imp_damping[0] = v; break;
    case ParamId::kFollowDampingY: s.wpg.imp_damping[1] = v; break;
    case ParamId::kFollowStiffnessX: s.wpg.imp_stiffness[0] = v; break;
    case ParamId::kFollowStiffnessY: s.wpg.imp_stiffness[1] = v; break;
    case ParamId::kZmpMarginX: s.wpg.margin_x = v; break;
    case ParamId::kZmpMarginY: s.wpg.margin_y = v; break;
    case ParamId::kMaxSpeed: s.limits.max_speed = value; break;
    case ParamId::kMaxYawRate: s.limits.max_yaw_rate = value; break;
    case ParamId::kDcmGain: s.stabilizer.dcm_gain = v; break;
    case ParamId::kZmpGain: s.stabilizer.zmp_gain = v; break;
    case ParamId::kWbcMaxIterations: s.wbc_max_iterations = static_cast<int>(value); break;
    case ParamId::kWpgMaxIterations: s.wpg.qp_max_iterations = static_cast<int>(value); break;
    case ParamId::kCount: break;
  }
}

template <class Board, typename S>
double Controller<Board, S>::parameter(ParamId id) const {
  const AppSettings<S>& s = settings_;
  switch (id) {
    case ParamId::kFollowDampingX: return static_cast<double>(s.wpg.imp_damping[0]);
    case ParamId::kFollowDampingY: return static_cast<double>(s.wpg.imp_damping[1]);
    case ParamId::kFollowStiffnessX: return static_cast<double>(s.wpg.imp_stiffness[0]);
    case ParamId::kFollowStiffnessY: return static_cast<double>(s.wpg.imp_stiffness[1]);
    case ParamId::kZmpMarginX: return static_cast<double>(s.wpg.margin_x);
    case ParamId::kZmpMarginY: return static_cast<double>(s.wpg.margin_y);
    case ParamId::kMaxSpeed: return s.mode_limits.max_speed;
    case ParamId::kMaxYawRate: return s.mode_limits.max_yaw_rate;
    case ParamId::kDcmGain: return static_cast<double>(s.tick.stabilizer.dcm_gain);
    case ParamId::kZmpGain: return static_cast<double>(s.tick.stabilizer.zmp_gain);
    case ParamId::kWbcMaxIterations: return static_cast<double>(s.tick.wbc.qp.max_iterations);
    case ParamId::kWpgMaxIterations: return static_cast<double>(s.wpg.qp_max_iterations);
    case ParamId::kCount: break;
  }
  return 0.0;
}

template <class Board, typename S>
Status Controller<Board, S>::set_parameter(ParamId id, double value) {
  const Status c = check_param(id, value);
  if (!ok(c)) return c;
  if (phase_ == Phase::kSafeStop) return Status::kNotReady;
  const int i = static_cast<int>(id);
  const ParamSpec& spec = param_spec(id);
  if (spec.scope == ParamScope::kLimits) {
    // A lower limit must not make the motion in force (or about to be) one it would refuse.
    Tunables next = tunables();
    write_parameter(next, id, value);
    const ModeLimits& l = next.limits;
    if (!ok(l.check(walking_.mode())) || (has_pending_ && !ok(l.check(pending_)))) return Status::kNotReady;
    const CarrySettings& cs = settings_.carry;
    if (carry_.enabled() && !ok(l.check(ModeCommand{Behaviour::kLead, false, cs.lead_vx, cs.lead_vy, cs.lead_yaw_rate}))) {
      return Status::kNotReady;
    }
    settings_.mode_limits = l;
    ++param_revision_;
    return Status::kOk;
  }
  param_value_[i] = value;
  param_pending_[i] = true;
  params_pending_ = true;
  if (phase_ != Phase::kActive) apply_pending_parameters();  // nothing runs yet: at once
  return Status::kOk;
}

template <class Board, typename S>
void Controller<Board, S>::apply_pending_parameters() {
  params_pending_ = false;
  bool walking = false, stabilizer = false, whole_body = false;
  Tunables next = tunables();
  std::uint32_t n = 0;
  for (int i = 0; i < kParamCount; ++i) {
    if (!param_pending_[i]) continue;
    param_pending_[i] = false;
    write_parameter(next, static_cast<ParamId>(i), param_value_[i]);
    walking = walking || kParamSpecs[i].scope == ParamScope::kWalking;
    stabilizer = stabilizer || kParamSpecs[i].scope == ParamScope::kStabilizer;
    whole_body = whole_body || kParamSpecs[i].scope == ParamScope::kWholeBody;
    ++n;
  }
  if (n == 0) return;
  // Before activation the WPG is initialised from settings_ (activate()); afterwards it is retuned.
  // The ranges of parameters.hpp keep both calls valid; a refusal keeps every value in force.
  if (walking && phase_ == Phase::kActive && walking_.retune(next.wpg) != wpg::WpgStatus::kOk) return;
  if (stabilizer && !ok(tick_.stabilizer().retune(next.stabilizer))) return;
  if (whole_body && !ok(tick_.controller().retune_iterations(next.wbc_max_iterations))) return;
  settings_.wpg = next.wpg;
  settings_.tick.stabilizer = next.stabilizer;
  settings_.tick.wbc.qp.max_iterations = next.wbc_max_iterations;
  param_revision_ += n;
}

}  // namespace cocarry::app

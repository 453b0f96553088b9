#include "fw/wpg/generator.hpp"

#include <cmath>
#include <cstring>

namespace cocarry::wpg {

namespace {

template <typename S>
S seconds(std::int64_t us) {
  return static_cast<S>(us) / S(1000000);
}

template <typename S>
bool finite3(const Vec3<S>& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

template <typename S>
FootPose<S> compose(const FootPose<S>& parent, S lx, S ly, S yaw) {
  const Vec2<S> p = Vec2<S>(parent.x, parent.y) + core::rotation_2d(parent.yaw) * Vec2<S>(lx, ly);
  return {p.x(), p.y(), yaw};
}

}  // namespace

template <typename S, int kMaxN>
ForcePredictor<S>& Wpg<S, kMaxN>::predictor() {
  if (custom_predictor_ != nullptr) return *custom_predictor_;
  if (st_.predictor == Predictor::kLinear) return linear_;
  if (st_.predictor == Predictor::kMean) return mean_;
  return constant_;
}

template <typename S, int kMaxN>
WpgStatus Wpg<S, kMaxN>::init(const Settings<S>& settings, const FootPose<S>& left, const FootPose<S>& right,
                              std::int64_t now_us) {
  InitialCom<S> com;
  com.pos = Vec2<S>((left.x + right.x) / S(2), (left.y + right.y) / S(2));
  return init(settings, left, right, now_us, com);
}

template <typename S, int kMaxN>
WpgStatus Wpg<S, kMaxN>::init(const Settings<S>& settings, const FootPose<S>& left, const FootPose<S>& right,
                              std::int64_t now_us, const InitialCom<S>& com) {
  if (!settings.validate()) return WpgStatus::kInvalidSettings;
  VarLayout lay;
  lay.wrench = settings.mode == Mode::kLeaderWithWrench;
  if (lay.n() > kMaxN) return WpgStatus::kInvalidSettings;  // this generator's capacity is too small
  const bool feet_ok = std::isfinite(left.x) && std::isfinite(left.y) && std::isfinite(left.yaw) &&
                       std::isfinite(right.x) && std::isfinite(right.y) && std::isfinite(right.yaw);
  if (!feet_ok) return WpgStatus::kInvalidSettings;
  if (!com.pos.allFinite() || !com.vel.allFinite() || !com.acc.allFinite()) return WpgStatus::kInvalidSettings;
  st_ = settings;
  timing_ = GaitTiming{};
  timing_.walk_start_us = now_us + st_.initial_double_support_us;
  timing_.single_us = st_.single_support_us;
  timing_.double_us = st_.double_support_us;
  timing_.first_swing = st_.first_swing_foot;
  timing_.walk = st_.walk;
  t_init_us_ = now_us;
  last_plan_us_ = now_us;
  left_ = left;
  right_ = right;
  landings_done_ = 0;
  fixed_ = FixedLanding<S>{};
  degraded_ = false;
  commanded_ = false;
  heading_ = S(0);
  target_ = WpgCommand<S>{};
  target_.mode = st_.mode;
  target_.walk = st_.walk;
  for (int m = 0; m < 4; ++m) weights_[m] = Settings<S>::mode_weights(static_cast<Mode>(m));
  weights_[static_cast<int>(st_.mode)] = st_.weights();
  lead_ref_ = com.pos;
  lead_ref_t_us_ = now_us;
  anchor_ = com.pos;
  linear_.set_limits(5, st_.max_force, st_.max_torque);
  mean_.set_window(st_.predictor_window);
  constant_.reset();
  linear_.reset();
  if (custom_predictor_ != nullptr) custom_predictor_->reset();
  const std::int64_t step_us = st_.single_support_us + st_.double_support_us;
  // H and C repeat every step, the active set (a ZMP row bound on its left or right side)
  // every second step: a whole gait cycle of slots when it fits, else one step, else one slot.
  // Sized for walking even when standing: request() may start a walk later.
  period_samples_ = 1;
  if (step_us % kSamplePeriodUs == 0) {
    const std::int64_t step_samples = step_us / kSamplePeriodUs;
    if (2 * step_samples <= kPhaseWorkspaces) {
      period_samples_ = static_cast<int>(2 * step_samples);
    } else if (step_samples <= kPhaseWorkspaces) {
      period_samples_ = static_cast<int>(step_samples);
    }
  }
  reset_slots();
  swing_step_ = -1;
  qp_settings_ = qp::Settings{};
  qp_settings_.warm_start = true;
  qp_settings_.max_iterations = st_.qp_max_iterations;

  // A plan at the given CoM state (constant jerk 0) until the first solve.
  Plan<S>& p = plans_.back();
  p.valid = true;
  p.t0_us = now_us;
  p.sequence = ++sequence_;
  p.timing = timing_;
  const S T = seconds<S>(kSamplePeriodUs);
  for (int a = 0; a < 2; ++a) {
    p.state[a][0] = AxisState<S>(com.pos(a), com.vel(a), com.acc(a));
    for (int k = 0; k < kHorizon; ++k) {
      p.jerk[a][k] = S(0);
      p.state[a][k + 1] = integrate(p.state[a][k], S(0), T);
    }
  }
  for (int k = 0; k < kHorizon; ++k) {
    p.force[k].setZero();
    p.torque[k].setZero();
  }
  p.force_t0.setZero();
  p.torque_t0.setZero();
  for (int j = 0; j < kMaxFootsteps; ++j) p.steps[j] = PlannedStep<S>{};
  for (int j = 0; j < kMaxFootsteps; ++j) p.steps[j].step.land_time_us = INT64_MAX;
  p.left = left_;
  p.right = right_;
  plans_.publish();
  ready_ = true;
  last_status_ = WpgStatus::kOk;
  info_ = PlanInfo{};
  info_.status = WpgStatus::kOk;
  return WpgStatus::kOk;
}

template <typename S, int kMaxN>
WpgStatus Wpg<S, kMaxN>::request(const WpgCommand<S>& cmd) {
  if (!ready_) return WpgStatus::kNotReady;
  const int m = static_cast<int>(cmd.mode);
  if (m < 0 || m > 3) return WpgStatus::kInvalidCommand;
  VarLayout lay;
  lay.wrench = cmd.mode == Mode::kLeaderWithWrench;
  if (lay.n() > kMaxN) return WpgStatus::kInvalidCommand;
  if (!cmd.velocity.allFinite() || !std::isfinite(cmd.yaw_rate)) return WpgStatus::kInvalidCommand;
  if (std::abs(cmd.velocity.x()) > st_.max_velocity || std::abs(cmd.velocity.y()) > st_.max_velocity) {
    return WpgStatus::kInvalidCommand;
  }
  if (std::abs(cmd.yaw_rate) * seconds<S>(timing_.period_us()) > st_.max_turn_per_step) {
    return WpgStatus::kInvalidCommand;
  }
  target_ = cmd;
  commanded_ = true;
  return WpgStatus::kOk;
}

template <typename S, int kMaxN>
WpgStatus Wpg<S, kMaxN>::set_mode_weights(Mode mode, const ModeWeights<S>& w) {
  const int m = static_cast<int>(mode);
  if (m < 0 || m > 3) return WpgStatus::kInvalidSettings;
  auto pos = [](S v) { return std::isfinite(v) && v > S(0); };
  if (!pos(w.w_track) || !pos(w.w_zmp) || !std::isfinite(w.w_track_lateral) || w.w_track_lateral < S(0)) {
    return WpgStatus::kInvalidSettings;
  }
  weights_[m] = w;
  return WpgStatus::kOk;
}

template <typename S, int kMaxN>
WpgStatus Wpg<S, kMaxN>::retune(const Settings<S>& from) {
  Settings<S> s = st_;
  copy_tunables(s, from);
  if (!s.validate()) return WpgStatus::kInvalidSettings;
  st_ = s;
  qp_settings_.max_iterations = st_.qp_max_iterations;
  invalidate_slots();
  return WpgStatus::kOk;
}

template <typename S, int kMaxN>
void Wpg<S, kMaxN>::reset_slots() {
  for (PhaseSlot& sl : slots_) {
    // Write every byte once here (init is not real-time): on a host with virtual memory the
    // first touch of a page faults, and doing that during the first step period of the walk
    // would add tens of us to those ticks. Zero bytes are a valid empty problem / workspace.
    std::memset(static_cast<void*>(&sl.ws), 0, sizeof(sl.ws));
    sl.ws.reset();
    sl.qp.resize(kMaxN, 0, kZmpRows);
    sl.valid = false;
  }
}

template <typename S, int kMaxN>
int Wpg<S, kMaxN>::phase_slot_for(std::int64_t now_us) const {
  // The offset in the gait cycle of this sample (walk_start is on the 100 ms grid); an odd first
  // step shifts it by one step so that each slot keeps seeing the same swing foot.
  if (period_samples_ <= 1) return 0;
  if (!timing_.steps_after(now_us) && phase_at(timing_, now_us).kind == PhaseKind::kStand) return 0;
  std::int64_t i = (now_us - timing_.walk_start_us) / kSamplePeriodUs;
  if (timing_.first_step % 2 != 0) i += timing_.period_us() / kSamplePeriodUs;
  const std::int64_t p = period_samples_;
  return static_cast<int>(((i % p) + p) % p);
}

template <typename S, int kMaxN>
void Wpg<S, kMaxN>::invalidate_slots() {
  for (PhaseSlot& sl : slots_) {
    sl.valid = false;
    sl.ws.reset();  // a few words: the next solve of each slot is cold
  }
}

template <typename S, int kMaxN>
WpgStatus Wpg<S, kMaxN>::check_input(const WpgInput<S>& in) const {
  if (!finite3(in.force) || !finite3(in.torque)) return WpgStatus::kInvalidWrench;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(in.force(i)) > st_.max_force || std::abs(in.torque(i)) > st_.max_torque) {
      return WpgStatus::kInvalidWrench;
    }
  }
  if (st_.mass * st_.gravity - in.force.z() <= st_.min_normal_force) return WpgStatus::kNoNormalForce;
  if (!std::isfinite(in.velocity_ref.x()) || !std::isfinite(in.velocity_ref.y()) || !std::isfinite(in.heading_ref)) {
    return WpgStatus::kInvalidReference;
  }
  if (std::abs(in.velocity_ref.x()) > st_.max_velocity || std::abs(in.velocity_ref.y()) > st_.max_velocity) {
    return WpgStatus::kInvalidReference;
  }
  if (in.now_us < plans_.front().t0_us) return WpgStatus::kInvalidReference;  // time must not go back
  return WpgStatus::kOk;
}

template <typename S, int kMaxN>
void Wpg<S, kMaxN>::planned_state_at(const Plan<S>& p, std::int64_t t_us, AxisState<S> (&x)[2]) const {
  const std::int64_t dt = t_us - p.t0_us;
  const std::int64_t k = dt / kSamplePeriodUs;
  for (int a = 0; a < 2; ++a) {
    if (dt < 0) {
      x[a] = p.state[a][0];
    } else if (k >= kHorizon) {
      x[a] = AxisState<S>(p.state[a][kHorizon](0), S(0), S(0));  // exhausted: hold the position at rest
    } else {
      const int ki = static_cast<int>(k);
      x[a] = integrate(p.state[a][ki], p.jerk[a][ki], seconds<S>(dt - k * kSamplePeriodUs));
    }
  }
}

template <typename S, int kMaxN>
void Wpg<S, kMaxN>::wrench_at(const Plan<S>& p, std::int64_t t_us, Vec3<S>& f, Vec3<S>& n) const {
  std::int64_t dt = t_us - p.t0_us;
  if (dt < 0) dt = 0;
  const std::int64_t k = dt / kSamplePeriodUs;
  if (k >= kHorizon) {
    f = p.force[kHorizon - 1];
    n = p.torque[kHorizon - 1];
    return;
  }
  const int ki = static_cast<int>(k);
  const S a = seconds<S>(dt - k * kSamplePeriodUs) / seconds<S>(kSamplePeriodUs);
  const Vec3<S>& f0 = ki == 0 ? p.force_t0 : p.force[ki - 1];
  const Vec3<S>& n0 = ki == 0 ? p.torque_t0 : p.torque[ki - 1];
  f = (S(1) - a) * f0 + a * p.force[ki];
  n = (S(1) - a) * n0 + a * p.torque[ki];
}

template <typename S, int kMaxN>
void Wpg<S, kMaxN>::update_landed_feet(std::int64_t now_us) {
  const Plan<S>& p = plans_.front();
  for (int j = 0; j < kMaxFootsteps; ++j) {
    const PlannedStep<S>& s = p.steps[j];
    if (s.step.land_time_us <= now_us && s.step_index >= landings_done_ && s.step.land_time_us != INT64_MAX) {
      (s.step.foot == Foot::kLeft ? left_ : right_) = s.step.pose;
      landings_done_ = s.step_index + 1;
    }
  }
}

template <typename S, int kMaxN>
void Wpg<S, kMaxN>::switch_mode(Mode m, const AxisState<S> (&x0)[2]) {
  st_.mode = m;
  st_.set_weights(weights_[static_cast<int>(m)]);
  constant_.reset();
  linear_.reset();
  mean_.reset();
  if (custom_predictor_ != nullptr) custom_predictor_->reset();
  // The new mode starts from where the CoM is: leader reference and follower rest position.
  lead_ref_ = Vec2<S>(x0[0](0), x0[1](0));
  anchor_ = lead_ref_;
  invalidate_slots();  // H depends on the mode and its weights
  info_.mode_switched = true;
}

template <typename S, int kMaxN>
void Wpg<S, kMaxN>::apply_command_at_double_support(std::int64_t now_us, const AxisState<S> (&x0)[2]) {
  if (phase_at(timing_, now_us).kind == PhaseKind::kSingleSupport) return;
  if (target_.mode != st_.mode) switch_mode(target_.mode, x0);
  const bool walking = timing_.steps_after(now_us);
  if (target_.walk && !walking && !degraded_) {
    // Start (also after a recovery stop, once a regular standing plan succeeded again):
    // stand initial_double_support_us, then step.
    timing_.first_step = landings_until(timing_, now_us);
    timing_.walk_start_us = now_us + st_.initial_double_support_us;
    timing_.last_step = kNoLastStep;
    timing_.walk = true;
    fixed_ = FixedLanding<S>{};
    lead_ref_ = Vec2<S>(x0[0](0), x0[1](0));
    info_.walk_started = true;
  } else if (!target_.walk && walking && commanded_) {
    info_.stop_started = true;
    if (now_us <= timing_.walk_start_us) {  // no step lifted off yet: cancel the walk
      timing_.last_step = timing_.first_step - 1;
      fixed_ = FixedLanding<S>{};
      lead_ref_ = Vec2<S>((left_.x + right_.x) / S(2), (left_.y + right_.y) / S(2));
      return;
    }
    // A closing step: the next foot lands beside the stance foot (nominal width, same yaw),
    // then the robot stands with the CoM coming to rest between the feet.
    const std::int64_t s = landings_until(timing_, now_us);
    const Foot swing = swing_foot_of_step(timing_, s);
    const FootPose<S>& stance = swing == Foot::kLeft ? right_ : left_;
    const S side = swing == Foot::kLeft ? S(1) : S(-1);
    const Vec2<S> beside =
        Vec2<S>(stance.x, stance.y) + core::rotation_2d(stance.yaw) * Vec2<S>(S(0), side * st_.foot_separation);
    fixed_.step = s;
    fixed_.pose = FootPose<S>{beside.x(), beside.y(), stance.yaw};
    timing_.last_step = s;
    lead_ref_ = Vec2<S>((stance.x + fixed_.pose.x) / S(2), (stance.y + fixed_.pose.y) / S(2));
  }
}

template <typename S, int kMaxN>
bool Wpg<S, kMaxN>::solve_into(PhaseSlot& ps, const Schedule<S>& sc, const AxisState<S> (&x0)[2],
                               const TrackingReference<S>& ref, bool allow_reuse) {
  const MatrixInputs<S> inputs = MatrixInputs<S>::of(cd_, sc, ref.track_yaw);
  const bool reuse = allow_reuse && st_.reuse_factorisations && ps.valid && ps.inputs == inputs;
  // Cannot fail: init() and request() checked the mode's n against the capacity.
  (void)assemble_mpc(st_, cd_, sc, pred_, x0, ref, ps.qp, reuse ? Assembly::kVectorsOnly : Assembly::kAll);
  ps.inputs = inputs;
  ps.valid = true;
  info_.n = ps.qp.n;
  info_.free_footsteps = sc.used_steps;
  info_.hessian_changed = info_.constraints_changed = !reuse;
  const std::uint8_t change = reuse ? qp::kVectorsOnly : qp::kAllChanged;
  const qp::QpStatus qs = qp::solve(ps.qp, qp_settings_, ps.ws, sol_, qp_info_, change);
  info_.factorisation_reused = qp_info_.factorisation_reused;
  info_.qp_status = qs;
  info_.qp_iterations += qp_info_.iterations;
  if (qs == qp::QpStatus::kOptimal) return true;
  // The stored factorisation may describe a failed problem: this slot's next solve is cold.
  ps.ws.reset();
  ps.valid = false;
  return false;
}

template <typename S, int kMaxN>
WpgStatus Wpg<S, kMaxN>::recover(const WpgInput<S>& in, const AxisState<S> (&x0)[2], S heading, PhaseSlot& ps) {
  // Freeze the gait: the step in progress lands where the last plan put it; no further lift-off.
  GaitTiming g = timing_;
  FixedLanding<S> fixed;
  const PhaseAt ph = phase_at(timing_, in.now_us);
  if (ph.kind == PhaseKind::kSingleSupport) {
    g.last_step = ph.step;
    fixed.step = ph.step;
    const Plan<S>& prev = plans_.front();
    const FootPose<S>& lift = ph.swing == Foot::kLeft ? left_ : right_;
    fixed.pose = lift;  // no planned landing known (cannot happen): put the foot back
    if (fixed_.step == ph.step) fixed.pose = fixed_.pose;
    for (int j = 0; j < kMaxFootsteps; ++j) {
      if (prev.steps[j].step_index == ph.step && prev.steps[j].step.land_time_us != INT64_MAX) {
        fixed.pose = prev.steps[j].step.pose;
      }
    }
  } else {
    g.last_step = landings_until(timing_, in.now_us) - 1;
  }
  const Schedule<S> sc = build_schedule(st_, g, in.now_us, left_, right_, heading, fixed);
  TrackingReference<S> ref;
  ref.stop = true;
  ref.anchor = anchor_;
  for (int k = 0; k < kHorizon; ++k) ref.position[k] = Vec2<S>(x0[0](0), x0[1](0));
  ps.ws.reset();
  WpgStatus status = WpgStatus::kRecoveryStop;
  bool ok = solve_into(ps, sc, x0, ref, false);
  if (!ok) {
    ref.zmp_free = true;
    status = WpgStatus::kRecoveryRelaxed;
    ok = solve_into(ps, sc, x0, ref, false);
  }
  // The slot now holds the recovery problem: its next regular solve assembles everything.
  ps.valid = false;
  ps.ws.reset();
  if (!ok) return info_.mpc_status;  // nothing solvable: the previous plan stays
  timing_ = g;
  fixed_ = fixed;
  degraded_ = true;
  lead_ref_ = Vec2<S>(x0[0](0), x0[1](0));
  fill_plan(in, sc, timing_, plans_.back());
  plans_.publish();
  return status;
}

template <typename S, int kMaxN>
WpgStatus Wpg<S, kMaxN>::plan(const WpgInput<S>& in) {
  if (!ready_) return WpgStatus::kNotReady;
  info_ = PlanInfo{};
  WpgStatus status = check_input(in);
  if (status != WpgStatus::kOk) {
    last_status_ = info_.status = info_.mpc_status = status;
    return status;
  }
  AxisState<S> x0[2];
  planned_state_at(plans_.front(), in.now_us, x0);
  update_landed_feet(in.now_us);
  apply_command_at_double_support(in.now_us, x0);
  const bool walking = timing_.steps_after(in.now_us);

  // References: per-plan inputs, or the command (velocity in the heading frame).
  const S dt = seconds<S>(in.now_us - last_plan_us_);
  last_plan_us_ = in.now_us;
  Vec2<S> velocity = in.velocity_ref;
  S heading = in.heading_ref;
  if (commanded_) {
    if (walking) heading_ = core::wrap_angle(heading_ + target_.yaw_rate * dt);
    heading = heading_;
    velocity = walking ? Vec2<S>(core::rotation_2d(heading_) * target_.velocity) : Vec2<S>::Zero();
  }
  // Leader reference: integrate the reference velocity (eq. 20's c_ref).
  lead_ref_ += velocity * seconds<S>(in.now_us - lead_ref_t_us_);
  lead_ref_t_us_ = in.now_us;

  predictor().predict(in.force, in.torque, pred_);
  ZmpCoefficients<S> coef[kHorizon];
  for (int k = 0; k < kHorizon; ++k) {
    const S fz = st_.mode == Mode::kStandard ? S(0) : pred_.force[k].z();
    if (st_.mass * st_.gravity - fz <= st_.min_normal_force) {
      last_status_ = info_.status = info_.mpc_status = WpgStatus::kNoNormalForce;
      return info_.status;
    }
    coef[k] = zmp_coefficients(st_.mass, st_.com_height, st_.gravity, fz);
  }
  info_.zmp_rows_rebuilt = cd_.set_zmp_coefficients(coef);

  const Schedule<S> sc = build_schedule(st_, timing_, in.now_us, left_, right_, heading, fixed_);
  TrackingReference<S> ref;
  ref.velocity = velocity;
  ref.anchor = anchor_;
  ref.track_yaw = commanded_ ? heading_ : S(0);  // WpgInput's velocity is world-frame: world axes
  const S T = seconds<S>(kSamplePeriodUs);
  for (int k = 0; k < kHorizon; ++k) ref.position[k] = lead_ref_ + velocity * (T * static_cast<S>(k + 1));

  // H and C change whenever the footstep pattern of the horizon shifts, but repeat with the
  // step period: the slot of this phase offset holds H, C and their factorisation from one
  // period earlier. When their inputs are equal (walking straight with a constant f_z, or
  // standing) only g and the bounds are assembled and the solve reuses the factorisation.
  const int slot = phase_slot_for(in.now_us);
  PhaseSlot& ps = slots_[slot];
  last_slot_ = slot;
  info_.phase_slot = slot;
  if (solve_into(ps, sc, x0, ref, true)) {
    fill_plan(in, sc, timing_, plans_.back());
    plans_.publish();
    degraded_ = false;
    last_status_ = info_.status = info_.mpc_status = WpgStatus::kOk;
    return WpgStatus::kOk;
  }
  info_.mpc_status =
      info_.qp_status == qp::QpStatus::kInfeasible ? WpgStatus::kInfeasible : WpgStatus::kSolverFailure;
  status = recover(in, x0, heading, ps);
  last_status_ = info_.status = status;
  return status;
}

template <typename S, int kMaxN>
void Wpg<S, kMaxN>::fill_plan(const WpgInput<S>& in, const Schedule<S>& sc, const GaitTiming& g, Plan<S>& p) {
  const S T = seconds<S>(kSamplePeriodUs);
  AxisState<S> x0[2];
  planned_state_at(plans_.front(), in.now_us, x0);
  wrench_at(plans_.front(), in.now_us, p.force_t0, p.torque_t0);
  p.valid = true;
  p.t0_us = in.now_us;
  p.sequence = ++sequence_;
  p.timing = g;
  for (int a = 0; a < 2; ++a) {
    p.state[a][0] = x0[a];
    for (int k = 0; k < kHorizon; ++k) {
      p.jerk[a][k] = sol_.x(VarLayout::jerk(a, k));
      p.state[a][k + 1] = integrate(p.state[a][k], p.jerk[a][k], T);
    }
  }
  for (int k = 0; k < kHorizon; ++k) {
    if (st_.mode == Mode::kStandard) {
      p.force[k].setZero();
      p.torque[k].setZero();
    } else if (st_.mode == Mode::kLeaderWithWrench) {
      p.force[k] = Vec3<S>(sol_.x(VarLayout::wrench_var(k, 0)), sol_.x(VarLayout::wrench_var(k, 1)),
                           pred_.force[k].z());
      p.torque[k] = Vec3<S>(sol_.x(VarLayout::wrench_var(k, 2)), sol_.x(VarLayout::wrench_var(k, 3)),
                            pred_.torque[k].z());
    } else {
      p.force[k] = pred_.force[k];
      p.torque[k] = pred_.torque[k];
    }
  }
  const std::int64_t first = landings_until(g, in.now_us);
  FootPose<S> prev = sc.foot0_pose;
  for (int j = 1; j <= kMaxFootsteps; ++j) {
    PlannedStep<S>& s = p.steps[j - 1];
    const PlannedFootstep<S>& f = sc.step[j];
    s.step_index = first + j - 1;
    s.free = f.free;
    s.step.foot = f.foot;
    s.step.land_time_us = f.taken ? f.land_us : INT64_MAX;
    s.step.pose = f.fixed ? f.pose : compose(prev, sol_.x(VarLayout::step(j, 0)), sol_.x(VarLayout::step(j, 1)), f.yaw);
    prev = s.step.pose;
  }
  p.left = left_;
  p.right = right_;
}

template <typename S, int kMaxN>
WpgStatus Wpg<S, kMaxN>::sample(std::int64_t t_us, WpgReference<S>& out) {
  out = WpgReference<S>{};
  out.stamp_us = t_us;
  const Plan<S>& p = plans_.front();
  if (!ready_ || !p.valid) {
    out.plan_status = WpgStatus::kNotReady;
    return out.plan_status;
  }
  AxisState<S> x[2];
  planned_state_at(p, t_us, x);
  const bool exhausted = t_us - p.t0_us >= kHorizon * kSamplePeriodUs;
  out.com_pos = Vec3<S>(x[0](0), x[1](0), st_.com_height);
  out.com_vel = Vec3<S>(x[0](1), x[1](1), S(0));
  out.com_acc = Vec3<S>(x[0](2), x[1](2), S(0));
  Vec3<S> f, n;
  wrench_at(p, t_us, f, n);
  out.zmp = zmp_eq7<S>(Vec2<S>(x[0](0), x[1](0)), Vec2<S>(x[0](2), x[1](2)), f, n, st_.mass, st_.com_height,
                       st_.gravity);

  // The phase of the plan in use; an exhausted plan stands in double support.
  PhaseAt ph = phase_at(p.timing, t_us);
  if (exhausted) ph.kind = PhaseKind::kStand;
  out.phase = support_phase(ph);
  out.left_foot = p.left;
  out.right_foot = p.right;
  const PlannedStep<S>* target = nullptr;
  for (int j = 0; j < kMaxFootsteps; ++j) {
    const PlannedStep<S>& s = p.steps[j];
    if (s.step.land_time_us == INT64_MAX) continue;
    if (s.step.land_time_us <= t_us) {
      (s.step.foot == Foot::kLeft ? out.left_foot : out.right_foot) = s.step.pose;
    } else {
      out.next_steps[out.next_step_count++] = s.step;
    }
    if (ph.kind == PhaseKind::kSingleSupport && s.step_index == ph.step) target = &s;
  }

  if (ph.kind == PhaseKind::kSingleSupport && target != nullptr) {
    const FootPose<S>& lift = ph.swing == Foot::kLeft ? out.left_foot : out.right_foot;
    const S t_swf = seconds<S>(p.timing.single_us);
    const S tau = seconds<S>(t_us - ph.start_us);
    const FootPose<S>& goal = target->step.pose;
    const S goal_yaw = lift.yaw + core::wrap_angle(goal.yaw - lift.yaw);
    if (swing_step_ != ph.step) {
      swing_step_ = ph.step;
      swing_x_ = SwingCubic<S>::from_rest(lift.x, goal.x, t_swf);
      swing_y_ = SwingCubic<S>::from_rest(lift.y, goal.y, t_swf);
      swing_yaw_ = SwingCubic<S>::from_rest(lift.yaw, goal_yaw, t_swf);
    }
    if (swing_x_.p_f != goal.x) swing_x_ = swing_x_.retarget(tau, goal.x);
    if (swing_y_.p_f != goal.y) swing_y_ = swing_y_.retarget(tau, goal.y);
    if (swing_yaw_.p_f != goal_yaw) swing_yaw_ = swing_yaw_.retarget(tau, goal_yaw);
    const Pva<S> sx = swing_x_.eval(tau), sy = swing_y_.eval(tau), sz = swing_z_eq24(st_.step_height, t_swf, tau);
    const Pva<S> syaw = swing_yaw_.eval(tau);
    out.swing.active = true;
    out.swing.foot = ph.swing;
    out.swing.pos = Vec3<S>(sx.p, sy.p, sz.p);
    out.swing.vel = Vec3<S>(sx.v, sy.v, sz.v);
    out.swing.acc = Vec3<S>(sx.a, sy.a, sz.a);
    out.swing.yaw = syaw.p;
    out.swing.yaw_rate = syaw.v;
    out.swing.phase = tau / t_swf;
  }
  out.plan_status = exhausted ? WpgStatus::kPlanExhausted : last_status_;
  out.plan_sequence = p.sequence;
  out.plan_stamp_us = p.t0_us;
  return out.plan_status;
}

template class Wpg<double, kMaxVars>;
template class Wpg<float, kMaxVars>;
template class Wpg<double, kVarsWithoutWrench>;
template class Wpg<float, kVarsWithoutWrench>;

}  // namespace cocarry::wpg

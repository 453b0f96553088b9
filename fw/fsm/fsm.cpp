#include "fw/fsm/fsm.hpp"

#include <cmath>

#include "fw/core/spatial/yaw.hpp"
#include "fw/fsm/measurements.hpp"

namespace cocarry::fsm {
namespace {

// The place's deep set point: place_depth below the height the object was lifted from, so that
// the support, not the set point, stops it.
double deep_place_z(const ObjectPose& grasped, const FsmSettings& s) noexcept { return grasped.position.z() - s.place_depth; }

// The approach turns to the stance's heading for its last steps: within this many position
// tolerances of the stance (0.15 m with the default 0.05 m).
constexpr double kApproachTurnFactor = 3.0;

double clamp_abs(double v, double limit) { return std::fmax(-limit, std::fmin(limit, v)); }

bool uses_live_object(TargetKind k) {
  return k == TargetKind::kStance || k == TargetKind::kPregrasp || k == TargetKind::kSqueeze ||
         k == TargetKind::kCarry;
}

}  // namespace

Status Fsm::configure(const FsmSettings& settings, const CarryTask& task) noexcept {
  const Status s = settings.validate();
  if (!ok(s)) return s;
  const Status t = task.validate();
  if (!ok(t)) return t;
  settings_ = settings;
  task_ = task;
  configured_ = true;
  started_ = false;
  state_ = State::kIdle;
  entry_tick_ = 0;
  role_ = task.role;
  role_pending_ = false;
  role_request_last_ = false;
  grasped_object_ = ObjectPose{};
  place_target_ = ObjectPose{};
  place_set_down_ = false;
  released_object_ = ObjectPose{};
  targets_ = TickTargets{};
  monitor_.reset();
  out_ = FsmOutput{};
  out_.configured = true;
  out_.role = role_;
  return Status::kOk;
}

void Fsm::compute_targets(const FsmInputs& in) noexcept {
  const StateSpec& spec = state_spec(state_);
  const CarryCase& c = carry_case(task_.case_id);
  const Eigen::Vector3d& h = task_.half_extents;
  if (spec.targets == TargetKind::kFrozen) return;
  if (uses_live_object(spec.targets) && !in.object_valid) return;  // keep the last (sensor fault follows)

  if (spec.targets == TargetKind::kPlace) stop_place_on_support(in, c);

  TickTargets t;
  switch (spec.targets) {
    case TargetKind::kNone:
    case TargetKind::kFrozen:
      break;
    case TargetKind::kStance:
    case TargetKind::kPregrasp:
    case TargetKind::kSqueeze:
      t.stance_valid = true;
      t.stance = stance_target(c.robot_stance, h, in.object);
      if (spec.targets != TargetKind::kStance) {
        const GraspPose which = spec.targets == TargetKind::kPregrasp ? GraspPose::kPregrasp : GraspPose::kContact;
        t.grasp_count = grasp_targets(c, task_.variant, h, in.object, which, t.grasp);
      }
      break;
    case TargetKind::kLift:
    case TargetKind::kCarry:
    case TargetKind::kPlace:
      t.object_target_valid = true;
      t.object_target = spec.targets == TargetKind::kLift    ? shifted_up(grasped_object_, c.lift_height)
                        : spec.targets == TargetKind::kPlace ? place_target_
                                                             : in.object;
      t.grasp_count = grasp_targets(c, task_.variant, h, t.object_target, GraspPose::kContact, t.grasp);
      break;
    case TargetKind::kRelease:
      t.grasp_count = grasp_targets(c, task_.variant, h, released_object_, GraspPose::kPregrasp, t.grasp);
      break;
  }
  targets_ = t;
}

void Fsm::stop_place_on_support(const FsmInputs& in, const CarryCase& c) noexcept {
  // The place's set point lies place_depth below the lift's start so that the support, not the
  // set point, stops the object. While the support carries it (the wrists' load at most the
  // placed guard's, the object within the place tolerance of that height) the set point stays
  // where the object is; while the wrists still carry more, it is the deep one again. A hand
  // driven on into a held object that rests on the floor pressed it with the servos' stiffness
  // (SIL, bucket: a straight arm over it, 1.5 cm -> 250 N at the wrist, force_too_large).
  if (!c.weight_on_wrists || !in.object_valid) return;
  const double load = vertical_load(in, wrist_mask(targets_.grasp, targets_.grasp_count));
  const double above = in.object.position.z() - grasped_object_.position.z();
  const bool supported = load <= settings_.placed_max_load && above <= settings_.place_tolerance;
  if (supported && !place_set_down_) place_target_.position.z() = in.object.position.z();
  if (!supported) place_target_.position.z() = deep_place_z(grasped_object_, settings_);
  place_set_down_ = supported;
}

void Fsm::enter(State to, Guard guard, const FsmInputs& in) noexcept {
  const State from = state_;
  if (is_fault(guard)) {
    FaultLog& log = out_.faults;
    const Fault f = fault_of(guard);
    ++log.count[static_cast<int>(f)];
    log.last = f;
    log.last_from = from;
    log.last_tick = in.tick;
  }
  if (from == State::kCarry && role_pending_) {
    role_pending_ = false;  // a role change is honoured only inside the carry
    ++out_.role_changes_rejected;
  }
  switch (to) {
    case State::kLift:
      grasped_object_ = in.object;
      monitor_.reset_let_go();
      break;
    case State::kPlace:
      // Where the object is now, just below the height it was lifted from (the support stops it).
      place_target_ = in.object;
      place_target_.position.z() = deep_place_z(grasped_object_, settings_);
      place_set_down_ = false;
      break;
    case State::kRelease:
      released_object_ = in.object;
      break;
    default:
      break;
  }
  state_ = to;
  entry_tick_ = in.tick;
  out_.previous_state = from;
  out_.state_changed = true;
  out_.last_guard = guard;
  compute_targets(in);  // the new state's targets from this tick's inputs (frozen: kept)
}

void Fsm::handle_role_request(const FsmInputs& in) noexcept {
  // A request is its rising edge: made inside the carry it waits for double support, made
  // anywhere else it is rejected (holding the command into the carry does not renew it).
  const bool edge = in.command.role_change && !role_request_last_;
  role_request_last_ = in.command.role_change;
  if (edge && in.command.requested_role != role_) {
    if (state_ == State::kCarry) {
      role_pending_ = true;
      pending_role_ = in.command.requested_role;
    } else {
      ++out_.role_changes_rejected;
    }
  }
  // Between two walking phases: only in double support, without leaving the carry (Sect. 2.2).
  if (role_pending_ && state_ == State::kCarry && in.support == wpg::SupportPhase::kDoubleSupport) {
    role_pending_ = false;
    if (pending_role_ != role_) {
      role_ = pending_role_;
      out_.role_changed = true;
      ++out_.role_changes;
    }
  }
}

const FsmOutput& Fsm::step(const FsmInputs& in) noexcept {
  out_.tick = in.tick;
  out_.state_changed = false;
  out_.role_changed = false;
  if (!configured_) return out_;
  if (!started_) {
    started_ = true;
    entry_tick_ = in.tick;
    out_.state_changed = true;  // entered kIdle
  }

  compute_targets(in);
  const StateSpec& spec = state_spec(state_);
  const CarryCase& c = carry_case(task_.case_id);
  const GuardContext ctx{in, settings_, c, spec, targets_};

  FaultConditions fc;
  fc.qp_failed = !in.qp_ok;
  fc.sensor_fault = !in.sensors_ok || !inputs_finite(in) || (spec.needs_object_pose && !in.object_valid);
  fc.max_wrist_force = max_wrist_force(in);
  fc.let_go_applies = state_ == State::kLift || state_ == State::kCarry;
  fc.grasp_load = c.weight_on_wrists ? vertical_load(in, wrist_mask(targets_.grasp, targets_.grasp_count))
                                     : normal_force(in, targets_.grasp, targets_.grasp_count);
  const std::uint8_t faults = monitor_.update(fc, settings_);
  out_.faults.active_mask = faults;

  const std::uint64_t dwell = ticks_in_state(in.tick);
  const bool ds = in.support == wpg::SupportPhase::kDoubleSupport;
  for (const Transition& row : kTransitions) {
    if (row.from != state_) continue;
    bool fire = false;
    if (is_fault(row.guard)) {
      fire = (faults & fault_bit(fault_of(row.guard))) != 0;
    } else {
      fire = dwell >= settings_.dwell_ticks(state_) && (!row.requires_double_support || ds) &&
             nominal_guard(row.guard, ctx);
    }
    if (fire) {
      enter(row.to, row.guard, in);
      break;
    }
  }

  handle_role_request(in);
  publish(in);
  return out_;
}

void Fsm::publish(const FsmInputs& in) noexcept {
  const StateSpec& spec = state_spec(state_);
  out_.state = state_;
  out_.state_entry_tick = entry_tick_;
  out_.role = role_;
  out_.hold = spec.holds_object;
  out_.problem = spec.walking ? resolve_support(spec.problem, in.support) : spec.problem;
  switch (spec.wpg) {
    case WpgSelection::kStand: out_.behaviour = Behaviour::kStand; break;
    case WpgSelection::kLead: out_.behaviour = Behaviour::kLead; break;
    case WpgSelection::kByRole:
      out_.behaviour = role_ == Role::kLeader ? Behaviour::kLead : Behaviour::kFollow;
      break;
  }

  out_.vx = out_.vy = out_.yaw_rate = 0.0;
  if (state_ == State::kWalkToObject && targets_.stance_valid) {
    // Approach: proportional to the stance error in the robot's heading frame, saturated.
    const double dx = targets_.stance.x - in.stance.x, dy = targets_.stance.y - in.stance.y;
    const Eigen::Vector2d local = core::rotation_2d(in.stance.yaw).transpose() * Eigen::Vector2d(dx, dy);
    double vx = settings_.approach_gain * local.x();
    double vy = settings_.approach_gain * local.y();
    const double speed = std::hypot(vx, vy);
    if (speed > settings_.approach_max_speed) {
      vx *= settings_.approach_max_speed / speed;
      vy *= settings_.approach_max_speed / speed;
    }
    if (stance_distance(in.stance, targets_.stance) > settings_.stance_position_tolerance) {
      out_.vx = vx;
      out_.vy = vy;
    }
    // Heading: the direction of travel (forward or backward, whichever turns less) while farther
    // from the stance than kApproachTurnFactor position tolerances, then the stance's. The
    // leader WPG realises forward steps and turns, side steps only weakly (its lateral tracking
    // weighs 0.1 of the forward one, docs/wpg.md): an approach that turned to the stance's
    // heading at once left the error at its side, and the robot hovered 5-11 cm from the stance
    // (SIL, bucket).
    double yaw_ref = targets_.stance.yaw;
    if (stance_distance(in.stance, targets_.stance) > kApproachTurnFactor * settings_.stance_position_tolerance) {
      const double travel = std::atan2(dy, dx);
      const double ahead = wrap_angle(travel - in.stance.yaw);
      yaw_ref = std::fabs(ahead) <= 0.5 * kPi ? travel : wrap_angle(travel + kPi);
    }
    const double yaw_error = wrap_angle(yaw_ref - in.stance.yaw);
    if (std::fabs(yaw_error) > settings_.stance_yaw_tolerance) {
      out_.yaw_rate = clamp_abs(settings_.approach_yaw_gain * yaw_error, settings_.approach_max_yaw_rate);
    }
  } else if (state_ == State::kCarry && out_.behaviour == Behaviour::kLead) {
    out_.vx = in.command.lead_vx;
    out_.vy = in.command.lead_vy;
    out_.yaw_rate = in.command.lead_yaw_rate;
  }

  out_.stance_valid = targets_.stance_valid;
  out_.stance = targets_.stance;
  out_.grasp_count = targets_.grasp_count;
  for (int i = 0; i < kMaxGraspPoints; ++i) out_.grasp[i] = targets_.grasp[i];
  out_.object_target_valid = targets_.object_target_valid;
  out_.object_target = targets_.object_target;
}

}  // namespace cocarry::fsm

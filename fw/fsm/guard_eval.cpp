#include "fw/fsm/guard_eval.hpp"

#include <cmath>

#include "fw/fsm/measurements.hpp"

namespace cocarry::fsm {
namespace {

bool double_support(const FsmInputs& in) { return in.support == wpg::SupportPhase::kDoubleSupport; }

double squeeze_threshold(const CarryCase& c, const FsmSettings& s) {
  return c.grasp == GraspType::kHand ? s.squeeze_force_hand : s.squeeze_force_body;
}

// Height of the object to its set point (lift, place) within tol.
bool object_height_at(const GuardContext& g, double tol) {
  return g.in.object_valid && g.targets.object_target_valid &&
         std::fabs(g.in.object.position.z() - g.targets.object_target.position.z()) <= tol;
}

}  // namespace

bool quasi_static(const FsmInputs& in, const FsmSettings& s) noexcept {
  return in.com_vel.norm() <= s.quasi_static_com_speed;
}

bool fault_free(const GuardContext& g) noexcept {
  if (!g.in.qp_ok || !g.in.sensors_ok || !inputs_finite(g.in)) return false;
  if (!(max_wrist_force(g.in) <= g.settings.force_max)) return false;
  if (g.state.holds_object && !g.in.object_valid) return false;
  return true;
}

bool nominal_guard(Guard guard, const GuardContext& g) noexcept {
  const FsmInputs& in = g.in;
  const FsmSettings& s = g.settings;
  const TickTargets& t = g.targets;
  const std::uint8_t wrists = wrist_mask(t.grasp, t.grasp_count);
  switch (guard) {
    case Guard::kStartRequested:
      return in.command.start && in.object_valid;
    case Guard::kAtStance:
      return t.stance_valid && double_support(in) && quasi_static(in, s) &&
             stance_distance(in.stance, t.stance) <= s.stance_position_tolerance &&
             stance_yaw_error(in.stance, t.stance) <= s.stance_yaw_tolerance;
    case Guard::kAtPregrasp:
      return t.grasp_count > 0 && quasi_static(in, s) &&
             max_frame_error(in, t.grasp, t.grasp_count) <= s.pregrasp_tolerance;
    case Guard::kGraspClosed:
      // A grasp without a sensed frame (a body frame alone, HandVariant::kNoHand) has no force to
      // judge (Sect. 5.2: only the wrists measure): its contact is judged on position alone, at
      // the contact face.
      if (wrists == 0)
        return t.grasp_count > 0 && max_frame_error(in, t.grasp, t.grasp_count) <= s.contact_tolerance_unsensed;
      return t.grasp_count > 0 && max_frame_error(in, t.grasp, t.grasp_count) <= s.contact_tolerance &&
             normal_force(in, t.grasp, t.grasp_count) >= squeeze_threshold(g.carry, s);
    case Guard::kLifted:
      return quasi_static(in, s) && object_height_at(g, s.lift_tolerance) &&
             (!g.carry.weight_on_wrists || vertical_load(in, wrists) >= s.lift_min_load);
    case Guard::kPlaceRequested:
      return in.command.place && quasi_static(in, s);
    case Guard::kPlaced:
      return quasi_static(in, s) && object_height_at(g, s.place_tolerance) &&
             (!g.carry.weight_on_wrists || vertical_load(in, wrists) <= s.placed_max_load);
    case Guard::kReleased:
      return t.grasp_count > 0 && quasi_static(in, s) &&
             max_frame_error(in, t.grasp, t.grasp_count) <= s.pregrasp_tolerance &&
             max_wrist_force(in) <= s.released_max_force;
    case Guard::kResetRequested:
      return in.command.reset && double_support(in) && quasi_static(in, s) && fault_free(g);
    case Guard::kQpFailed:
    case Guard::kSensorFault:
    case Guard::kForceTooLarge:
    case Guard::kPartnerLetGo:
    case Guard::kCount:
      break;
  }
  return false;
}

}  // namespace cocarry::fsm

#pragma once
// What the horizon looks like at one MPC sample: for each of the N samples, the frame its ZMP is
// expressed in (eq. 9-10: the local frame of the support foot) and the ZMP box (eq. 13); for each
// footstep in x, the foot, its planned yaw and timing. Footstep j lives in the frame of footstep
// j - 1; footstep 0 is known (the last foot that landed, or the stance foot of the first step).
// A footstep can be fixed (a known landing pose: the closing step of a stop, the step in progress
// when a plan failed); samples supported by it, and the stand after the walk's last landing, use
// known frames.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include <Eigen/Core>

#include "fw/core/spatial/yaw.hpp"
#include "fw/wpg/config.hpp"
#include "fw/wpg/settings.hpp"
#include "fw/wpg/step_plan.hpp"
#include "fw/wpg/types.hpp"

namespace cocarry::wpg {

template <typename S>
struct SampleFrame {
  std::int8_t footstep{-1};  ///< -1: a known frame at `origin` (standing, or a fixed footstep); else footstep index
  S yaw{0};                  ///< frame yaw
  Vec2<S> origin{Vec2<S>::Zero()};  ///< world origin of a known frame
  Vec2<S> lo{Vec2<S>::Zero()};  ///< ZMP box in the frame, security margins applied
  Vec2<S> hi{Vec2<S>::Zero()};
};

template <typename S>
struct PlannedFootstep {
  Foot foot{Foot::kLeft};
  S yaw{0};
  std::int64_t lift_off_us{0};
  std::int64_t land_us{0};
  bool free{false};   ///< referenced by at least one sample of this horizon
  bool taken{true};   ///< part of the walk (false: beyond the segment's last step)
  bool fixed{false};  ///< landing pose known: `pose`
  FootPose<S> pose{};
  Vec2<S> lo{Vec2<S>::Zero()};  ///< bounds in the preceding foot's frame (eq. 15)
  Vec2<S> hi{Vec2<S>::Zero()};
  Vec2<S> nominal{Vec2<S>::Zero()};
};

/// A landing decided outside the MPC (global step index and world pose); step < 0: none.
template <typename S>
struct FixedLanding {
  std::int64_t step{-1};
  FootPose<S> pose{};
};

template <typename S>
struct Schedule {
  std::int64_t now_us{0};
  SampleFrame<S> sample[kHorizon];
  Foot foot0{Foot::kLeft};
  FootPose<S> foot0_pose{};
  Vec2<S> stand_origin{Vec2<S>::Zero()};  ///< midpoint of both soles now (standing frame origin)
  PlannedFootstep<S> step[kMaxFootsteps + 1];  ///< index 1..kMaxFootsteps used
  int used_steps{0};
};

/// Standing frame of two soles on the ground: origin at their midpoint, mean yaw, and the
/// rectangle that spans both soles in their common x range (inside the hull), margins applied.
template <typename S>
SampleFrame<S> standing_frame(const Settings<S>& st, const FootPose<S>& left, const FootPose<S>& right) {
  SampleFrame<S> f;
  const S hx = st.sole_length / S(2), hy = st.sole_width / S(2);
  f.footstep = -1;
  f.yaw = core::mean_yaw(left.yaw, right.yaw);
  f.origin = Vec2<S>((left.x + right.x) / S(2), (left.y + right.y) / S(2));
  const Eigen::Matrix<S, 2, 2> Rs = core::rotation_2d(f.yaw);
  const Vec2<S> pl = Rs.transpose() * (Vec2<S>(left.x, left.y) - f.origin);
  const Vec2<S> pr = Rs.transpose() * (Vec2<S>(right.x, right.y) - f.origin);
  f.lo = Vec2<S>(std::max(pl.x(), pr.x()) - hx + st.margin_x, std::min(pl.y(), pr.y()) - hy + st.margin_y);
  f.hi = Vec2<S>(std::min(pl.x(), pr.x()) + hx - st.margin_x, std::max(pl.y(), pr.y()) + hy - st.margin_y);
  if (f.lo.x() > f.hi.x()) f.lo.x() = f.hi.x() = (f.lo.x() + f.hi.x()) / S(2);
  return f;
}

/// Builds the schedule of the horizon that starts at now_us. left/right: current sole poses (a
/// swinging foot: its lift-off pose). heading: desired walking direction [rad]. fixed: a landing
/// whose pose is known (it must be the segment's last step for the final stand to be known).
template <typename S>
Schedule<S> build_schedule(const Settings<S>& st, const GaitTiming& g, std::int64_t now_us, const FootPose<S>& left,
                           const FootPose<S>& right, S heading, const FixedLanding<S>& fixed = FixedLanding<S>{}) {
  Schedule<S> sc;
  sc.now_us = now_us;
  const std::int64_t landed = landings_until(g, now_us);
  // Footstep 0: the foot that landed last, or the stance foot of the next step.
  sc.foot0 = landed > 0 ? swing_foot_of_step(g, landed - 1) : other(swing_foot_of_step(g, landed));
  sc.foot0_pose = sc.foot0 == Foot::kLeft ? left : right;

  const S hx = st.sole_length / S(2), hy = st.sole_width / S(2);
  const Vec2<S> foot_lo(-hx + st.margin_x, -hy + st.margin_y);
  const Vec2<S> foot_hi(hx - st.margin_x, hy - st.margin_y);

  const SampleFrame<S> stand_now = standing_frame(st, left, right);
  sc.stand_origin = stand_now.origin;

  // Footsteps 1..kMaxFootsteps: the next landings, yaw turned towards the heading.
  S yaw_prev = sc.foot0_pose.yaw;
  FootPose<S> final_left = left, final_right = right;  // feet after the fixed landing
  bool final_known = true;
  for (int j = 1; j <= kMaxFootsteps; ++j) {
    PlannedFootstep<S>& f = sc.step[j];
    const std::int64_t step = landed + j - 1;
    f.foot = swing_foot_of_step(g, step);
    f.taken = segment_steps(g) > 0 && step <= g.last_step;
    f.fixed = f.taken && step == fixed.step;
    const S turn = core::wrap_angle(heading - yaw_prev);
    f.yaw = yaw_prev + std::max(-st.max_turn_per_step, std::min(st.max_turn_per_step, turn));
    if (f.fixed) {
      f.pose = fixed.pose;
      f.yaw = fixed.pose.yaw;
      (f.foot == Foot::kLeft ? final_left : final_right) = fixed.pose;
    } else if (f.taken) {
      final_known = false;
    }
    f.lift_off_us = lift_off_us(g, step);
    f.land_us = landing_us(g, step);
    const S side = f.foot == Foot::kLeft ? S(1) : S(-1);
    f.lo = Vec2<S>(st.step_x_min, side > S(0) ? st.step_y_min : -st.step_y_max);
    f.hi = Vec2<S>(st.step_x_max, side > S(0) ? st.step_y_max : -st.step_y_min);
    f.nominal = Vec2<S>(S(0), side * st.foot_separation);
    f.free = false;
    yaw_prev = f.yaw;
  }

  for (int k = 0; k < kHorizon; ++k) {
    const std::int64_t t = now_us + (k + 1) * kSamplePeriodUs;
    SampleFrame<S>& s = sc.sample[k];
    // A sample on a phase boundary takes the tighter support of both sides: at a lift-off the
    // ZMP must already be in the stance foot (the single support starts right after it).
    const PhaseAt p = phase_at(g, t);
    const PhaseAt p_next = phase_at(g, t + 1);
    // The landing instant still belongs to the outgoing stance foot (intervals are (start, end]).
    int j = static_cast<int>(landings_until(g, t - 1) - landed);
    if (j > kMaxFootsteps) j = kMaxFootsteps;  // cannot happen with validated settings
    if (p.kind == PhaseKind::kStand && p_next.kind == PhaseKind::kStand) {
      if (landings_until(g, t) == landed) {
        s = stand_now;
        continue;
      }
      if (final_known) {  // the stand after the walk's last (fixed) landing
        s = standing_frame(st, final_left, final_right);
        continue;
      }
      // Unknown final feet (a free last step): the ZMP stays in the last foot (conservative).
    }
    if (j >= 1 && sc.step[j].fixed) {
      s.footstep = -1;
      s.yaw = sc.step[j].pose.yaw;
      s.origin = Vec2<S>(sc.step[j].pose.x, sc.step[j].pose.y);
    } else {
      s.footstep = static_cast<std::int8_t>(j);
      s.yaw = j == 0 ? sc.foot0_pose.yaw : sc.step[j].yaw;
      if (j > sc.used_steps) sc.used_steps = j;
    }
    s.lo = foot_lo;
    s.hi = foot_hi;
  }
  for (int j = 1; j <= sc.used_steps; ++j) sc.step[j].free = true;
  return sc;
}

}  // namespace cocarry::wpg

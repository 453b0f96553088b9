#pragma once
// The walking pattern generator's output to the whole-body controller, one per 5 ms tick.
// Every position is in the world frame (x forward, y left, z up, ground at z = 0); feet are the
// centres of the sole contact rectangles (JVRC-1: 0.20 x 0.08 m, centred at (0.0303, -0.0012,
// -0.1077) in the ankle frame; the whole-body controller applies that offset).
#include <cstdint>

#include "fw/wpg/config.hpp"
#include "fw/wpg/status.hpp"
#include "fw/wpg/types.hpp"

namespace cocarry::wpg {

/// A future (or the current) foot placement.
template <typename S>
struct Footstep {
  Foot foot{Foot::kLeft};
  FootPose<S> pose{};          ///< landing pose (sole centre, world)
  std::int64_t land_time_us{0};  ///< when the foot touches down (start of the following DS)
};

/// Swing foot reference (eq. 23-24), valid when `active` (single support only).
template <typename S>
struct SwingFootReference {
  bool active{false};
  Foot foot{Foot::kRight};
  Vec3<S> pos{Vec3<S>::Zero()};  ///< [m] world, sole centre, z = height above ground
  Vec3<S> vel{Vec3<S>::Zero()};  ///< [m/s]
  Vec3<S> acc{Vec3<S>::Zero()};  ///< [m/s^2]
  S yaw{0};                      ///< [rad]
  S yaw_rate{0};                 ///< [rad/s]
  S phase{0};                    ///< [0, 1] elapsed fraction of t_swf
};

/// One sample of the walking reference, produced by Wpg::sample() every 5 ms.
template <typename S>
struct WpgReference {
  std::int64_t stamp_us{0};            ///< time of this sample [us]
  Vec3<S> com_pos{Vec3<S>::Zero()};    ///< [m] world; z = the constant CoM height c^z
  Vec3<S> com_vel{Vec3<S>::Zero()};    ///< [m/s]
  Vec3<S> com_acc{Vec3<S>::Zero()};    ///< [m/s^2]
  Vec2<S> zmp{Vec2<S>::Zero()};        ///< [m] world, eq. 7 on the planned state and predicted wrench
  SupportPhase phase{SupportPhase::kDoubleSupport};
  FootPose<S> left_foot{};             ///< current left sole pose (the swing foot: its lift-off pose)
  FootPose<S> right_foot{};            ///< current right sole pose (idem)
  Footstep<S> next_steps[kMaxFootsteps]{};  ///< planned landings in time order
  std::uint8_t next_step_count{0};     ///< valid entries of next_steps (0 when standing)
  SwingFootReference<S> swing{};
  WpgStatus plan_status{WpgStatus::kNotReady};  ///< status of the latest plan() call
  std::uint32_t plan_sequence{0};      ///< increments on every published plan
  std::int64_t plan_stamp_us{0};       ///< time the plan in use was solved for
};

}  // namespace cocarry::wpg

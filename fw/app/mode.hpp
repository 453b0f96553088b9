#pragma once
// The controller's mode input until the carrying FSM exists: what the robot does (stand, walk as
// leader, walk as follower) and whether it holds an object while doing it. A request is validated
// when it is made and takes effect at a defined point: the next tick whose WPG reference is in
// double support (the contact set and the WPG mode never change mid-step).
#include <cmath>
#include <cstdint>

#include "fw/core/status.hpp"

namespace cocarry::app {

enum class Behaviour : std::uint8_t {
  kStand = 0,   ///< stand in double support; the CoM leans against a sustained wrench (eq. 7, Fig. 6)
  kLead = 1,    ///< walk as leader: track a velocity (and yaw rate) reference (eq. 20-21)
  kFollow = 2,  ///< walk as follower: impedance on the measured wrench (eq. 17-19)
  kCount
};

constexpr const char* to_string(Behaviour b) {
  switch (b) {
    case Behaviour::kStand: return "stand";
    case Behaviour::kLead: return "lead";
    case Behaviour::kFollow: return "follow";
    case Behaviour::kCount: break;
  }
  return "?";
}

struct ModeCommand {
  Behaviour behaviour = Behaviour::kStand;
  bool hold = false;      ///< an object is held in the hands (holding subtasks, eq. 49-50)
  double vx = 0.0;        ///< [m/s] leader: forward velocity reference, robot heading frame
  double vy = 0.0;        ///< [m/s] leader: lateral velocity reference
  double yaw_rate = 0.0;  ///< [rad/s] leader: turning rate of the heading reference
  /// kFollow only: false = the follower stops stepping and stands, its CoM still compliant to the
  /// measured wrench (eq. 17-19 with the feet fixed).
  bool walk = true;
  friend bool operator==(const ModeCommand& a, const ModeCommand& b) {
    return a.behaviour == b.behaviour && a.hold == b.hold && a.vx == b.vx && a.vy == b.vy && a.yaw_rate == b.yaw_rate &&
           a.walk == b.walk;
  }
};

/// Limits a mode request is validated against (ModeLimits::check()).
struct ModeLimits {
  double max_speed = 0.3;     ///< [m/s] per component (the WPG's own limit is larger)
  double max_yaw_rate = 0.3;  ///< [rad/s]
  Status check(const ModeCommand& c) const {
    if (static_cast<int>(c.behaviour) >= static_cast<int>(Behaviour::kCount)) return Status::kInvalidInput;
    if (!std::isfinite(c.vx) || !std::isfinite(c.vy) || !std::isfinite(c.yaw_rate)) return Status::kInvalidInput;
    if (std::abs(c.vx) > max_speed || std::abs(c.vy) > max_speed || std::abs(c.yaw_rate) > max_yaw_rate) {
      return Status::kOutOfRange;
    }
    if (c.behaviour != Behaviour::kLead && (c.vx != 0.0 || c.vy != 0.0 || c.yaw_rate != 0.0)) {
      return Status::kInvalidInput;  // only the leader tracks a velocity
    }
    return Status::kOk;
  }
};

}  // namespace cocarry::app

#pragma once
// What the controller application asks the walking pattern generator to do (Wpg::request()).
// Mode and walk/stand changes take effect at the next plan() that starts in double support;
// the velocity and the yaw rate at the next plan().
#include "fw/wpg/settings.hpp"
#include "fw/wpg/types.hpp"

namespace cocarry::wpg {

template <typename S>
struct WpgCommand {
  Mode mode{Mode::kStandard};
  bool walk{false};                       ///< true: walk (start from standing); false: stop and stand
  Vec2<S> velocity{Vec2<S>::Zero()};      ///< standard / leader reference [m/s], heading frame (x forward)
  S yaw_rate{0};                          ///< heading rate while walking [rad/s]
};

/// Initial CoM state for Wpg::init() (default: over the middle of the feet, at rest).
template <typename S>
struct InitialCom {
  Vec2<S> pos{Vec2<S>::Zero()};  ///< [m] world
  Vec2<S> vel{Vec2<S>::Zero()};  ///< [m/s]
  Vec2<S> acc{Vec2<S>::Zero()};  ///< [m/s^2]
};

}  // namespace cocarry::wpg

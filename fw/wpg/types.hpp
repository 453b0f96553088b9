#pragma once
// Small value types shared by the walking pattern generator and its consumers.
#include <cstdint>

#include <Eigen/Core>

namespace cocarry::wpg {

enum class Foot : std::uint8_t { kLeft = 0, kRight = 1 };

constexpr Foot other(Foot f) { return f == Foot::kLeft ? Foot::kRight : Foot::kLeft; }
constexpr const char* to_string(Foot f) { return f == Foot::kLeft ? "left" : "right"; }

/// What touches the ground (the whole-body controller picks its contact set from it).
enum class SupportPhase : std::uint8_t {
  kDoubleSupport = 0,       ///< DS: both feet on the ground (standing or between two steps)
  kLeftSingleSupport = 1,   ///< LSS: left foot on the ground, right foot swinging
  kRightSingleSupport = 2,  ///< RSS: right foot on the ground, left foot swinging
};

constexpr const char* to_string(SupportPhase p) {
  switch (p) {
    case SupportPhase::kDoubleSupport: return "DS";
    case SupportPhase::kLeftSingleSupport: return "LSS";
    case SupportPhase::kRightSingleSupport: return "RSS";
  }
  return "?";
}

template <typename S>
using Vec2 = Eigen::Matrix<S, 2, 1>;
template <typename S>
using Vec3 = Eigen::Matrix<S, 3, 1>;

/// Pose of a sole on flat ground: centre of the sole's contact rectangle, world frame.
template <typename S>
struct FootPose {
  S x{0};    ///< [m] world
  S y{0};    ///< [m] world
  S yaw{0};  ///< [rad] about world z
};

}  // namespace cocarry::wpg

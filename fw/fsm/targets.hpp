#pragma once
// Targets in the world frame from the object pose and a carrying case (spec Sect. 2.2: the
// relative pose gives the stance target, the grasp type the posture / gripper poses). Pure
// functions, allocation-free.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "fw/core/spatial/yaw.hpp"
#include "fw/fsm/carry_cases.hpp"

namespace cocarry::fsm {

/// Pose of the object frame O (carry_cases.hpp) in the world. The object is assumed level when it
/// rests (stance targets use its yaw only).
struct ObjectPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               ///< [m] world
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< O -> world
};

/// A stance on flat ground: sole midpoint and heading, world frame.
struct Stance {
  double x = 0.0;    ///< [m]
  double y = 0.0;    ///< [m]
  double yaw = 0.0;  ///< [rad] in (-pi, pi]
};

/// A set point for one operational frame p_gr,i (eq. 46-47), world frame.
struct GraspTarget {
  BodyFrame frame = BodyFrame::kRightHand;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               ///< [m]
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< grasp frame -> world
  Eigen::Vector3d approach = Eigen::Vector3d::UnitZ();  ///< unit, pregrasp -> contact direction (world)
};

/// Which pose of a grasp point.
enum class GraspPose : std::uint8_t {
  kContact = 0,   ///< the squeeze target (eq. 47)
  kPregrasp = 1,  ///< the waypoint (eq. 46), also the release target
};

// Yaw of a rotation (the object's x axis projected on the ground) and angle wrapping to
// (-pi, pi]: the firmware's one definition (fw/core/spatial/yaw.hpp).
using core::wrap_angle;
using core::yaw_of;

/// p = scale (.) h + offset (carry_cases.hpp), object frame.
Eigen::Vector3d scaled_point(const ScaledPoint& p, const Eigen::Vector3d& half_extents) noexcept;

/// A case's stance (robot or partner) in the world for an object pose.
Stance stance_target(const StanceSpec& spec, const Eigen::Vector3d& half_extents, const ObjectPose& object) noexcept;

/// The grasp frames of a case variant in the world, in the case's point order; returns the count
/// written (at most kMaxGraspPoints). Orientations are relative to the robot's stance heading.
int grasp_targets(const CarryCase& c, HandVariant variant, const Eigen::Vector3d& half_extents,
                  const ObjectPose& object, GraspPose which, GraspTarget (&out)[kMaxGraspPoints]) noexcept;

/// The same pose raised (or lowered) by dz along the world z axis.
ObjectPose shifted_up(const ObjectPose& object, double dz) noexcept;

}  // namespace cocarry::fsm

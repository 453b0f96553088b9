#pragma once
// Carried objects (docs/sim.md "Carried objects, grasps"): box, stretcher, bucket, pipe, table. Each is a free rigid body
// (a zero-link btMultiBody, so grasp welds are multibody-multibody constraints) with named handle
// frames for the robot's hands and the human partner. Object frame = centre of mass.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sim/plant/ft_sensors.hpp"
#include "sim/plant/multibody_builder.hpp"

namespace cocarry::sim {

enum class ObjectKind { kBox, kStretcher, kBucket, kPipe, kTable };
const char* to_string(ObjectKind k);
bool parse_object_kind(const std::string& s, ObjectKind& out);

struct ObjectSpec {
  ObjectKind kind = ObjectKind::kBox;
  double mass = 5.0;                        ///< [kg]
  Eigen::Vector3d size{0.4, 0.3, 0.3};      ///< [m] box/stretcher/table top: x y z; bucket: diameter, -, height; pipe: length, diameter, -
  double table_height = 0.75;               ///< [m] table only: floor to top
  double friction = 0.8;
  /// Pipe only: square section (a beam / long box for the pipe-on-the-shoulder case) instead of round;
  /// a beam lies still on a flat shoulder where a cylinder would roll off.
  bool square_section = false;
  /// Handle frames in the object frame: "robot_right", "robot_left", "human" (others allowed).
  std::map<std::string, Eigen::Isometry3d> handles;
};

/// Default spec of each kind (mass, dimensions, handles; table in docs/sim.md).
ObjectSpec default_object(ObjectKind kind);

/// The object's bounding box in its body frame (the carrying FSM's object frame O sits at its
/// centre, fw/fsm/carry_cases.hpp): centre and half-extents [m]. A table's box includes its legs.
Eigen::Vector3d bounding_center(const ObjectSpec& spec);
Eigen::Vector3d bounding_half_extents(const ObjectSpec& spec);

class CarriedObject {
 public:
  /// `collide_with`: collision mask (kGroupGround, kGroupBodyContact for body grasps).
  CarriedObject(btMultiBodyDynamicsWorld& world, const ObjectSpec& spec, const Eigen::Isometry3d& pose,
                int collide_with);
  ~CarriedObject();
  CarriedObject(const CarriedObject&) = delete;
  CarriedObject& operator=(const CarriedObject&) = delete;

  btMultiBody* body() { return body_.get(); }
  const ObjectSpec& spec() const { return spec_; }
  Eigen::Isometry3d pose() const;
  Eigen::Vector3d velocity() const;          ///< [m/s] of the centre of mass, world
  Eigen::Vector3d angular_velocity() const;  ///< [rad/s] world
  Eigen::Isometry3d handle_pose(const std::string& handle) const;
  Eigen::Vector3d point_velocity(const Eigen::Vector3d& p_world) const;
  /// Applies a world wrench (moment about p_world) for the next step.
  void apply(const Wrench& w, const Eigen::Vector3d& p_world);
  Eigen::Vector3d inertia_diagonal() const { return inertia_; }

 private:
  btMultiBodyDynamicsWorld& world_;
  ObjectSpec spec_;
  Eigen::Vector3d inertia_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::unique_ptr<btMultiBody> body_;
  std::unique_ptr<btMultiBodyLinkCollider> collider_;
};

}  // namespace cocarry::sim

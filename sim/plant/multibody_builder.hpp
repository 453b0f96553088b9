#pragma once
// Builds a Bullet btMultiBody (Featherstone, floating or fixed base) from a RobotDescription:
// one link per kept revolute joint, link frames at the body's centre of mass on its principal
// axes, joint limits as btMultiBodyJointLimitConstraint, a collider on every link (Bullet
// 3.24 silently leaves a multibody constraint unsolved unless both links have colliders). Reusable without
// collision geometry (dummy colliders that touch nothing) for dynamics-only oracles.
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "sim/plant/robot_description.hpp"

namespace cocarry::sim {

/// Collision filter groups of the plant (btBroadphaseProxy uses bits 0..5).
enum CollisionGroup : int {
  kGroupGround = btBroadphaseProxy::StaticFilter,
  kGroupRobot = 1 << 6,
  kGroupObject = 1 << 7,
  kGroupBodyContact = 1 << 8,  ///< robot links that may touch a carried object (arms, torso)
  kGroupFixture = 1 << 9,      ///< static stands a carried object rests on (they touch the object only)
};

/// A box replacing a body's mesh collision (the feet: the rsdf contact surface).
struct FootBox {
  std::string body;             ///< URDF link name of the body
  Eigen::Vector3d sole_center;  ///< centre of the sole rectangle in the body's URDF frame [m]
  Eigen::Vector2d size;         ///< sole length x width [m]
  double thickness = 0.03;      ///< box height above the sole [m]
};

struct BuildOptions {
  bool fixed_base = false;
  bool collision_geometry = true;     ///< false: only dummy colliders (no contacts at all)
  bool hull_shapes = false;           ///< convex hulls (true) or hull bounding boxes (false, faster)
  std::string convex_dir;             ///< folder of "<mesh>-ch.txt" point clouds; "" = none
  double margin = 0.001;              ///< collision margin [m] (Bullet's default 0.04 makes the feet bounce and slide)
  double friction = 1.0;
  std::vector<FootBox> feet;
  std::vector<std::string> body_contact_links;  ///< links also in kGroupBodyContact (name substrings)
  double max_joint_velocity = 100.0;  ///< Bullet's coordinate velocity cap [rad/s]
  /// Only the feet collide with the ground (default): the static plane's infinite AABB otherwise
  /// makes every link a narrow-phase pair each step (~10 % of a step). A fallen robot then sinks
  /// its other links through the floor, which only matters after `fell`.
  bool only_feet_touch_ground = true;
};

/// JVRC-1 defaults: box feet from rsdf/jvrc1/*_ANKLE_P_S.rsdf, hulls from convex/jvrc1.
BuildOptions jvrc1_build_options();

/// The built robot. Owns the multibody, its shapes, colliders and limit constraints.
struct MultibodyModel {
  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;  ///< [0] base, [i] body i
  std::vector<int> collider_mask;
  std::vector<int> collider_group;
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits;
  std::vector<Eigen::Isometry3d> com_frame;  ///< Bullet link frame in each body's URDF frame
  btMultiBodyDynamicsWorld* world = nullptr;

  MultibodyModel() = default;
  MultibodyModel(const MultibodyModel&) = delete;
  MultibodyModel& operator=(const MultibodyModel&) = delete;
  ~MultibodyModel();

  void add_to(btMultiBodyDynamicsWorld& w);
  void remove_from_world();

  int num_joints() const { return body->getNumLinks(); }
  btMultiBodyLinkCollider* collider(int body_index) const {
    return colliders[static_cast<std::size_t>(body_index)].get();
  }
  /// World pose of a body's URDF frame (from the colliders' transforms, valid after a step or set_state).
  Eigen::Isometry3d body_pose(int body_index) const;
  /// q = [base pos (3), base quat xyzw (4), joints], the base pose is the URDF root frame.
  void set_state(const Eigen::VectorXd& q, const Eigen::VectorXd* v = nullptr);
  /// Current q (same layout) and v = [base lin vel, base ang vel (base frame), joint vel].
  void get_state(Eigen::VectorXd& q, Eigen::VectorXd& v) const;
  /// Recomputes link transforms and collider poses from the multibody's coordinates.
  void update_transforms();
};

bool build_multibody(const RobotDescription& desc, const BuildOptions& options, MultibodyModel& out,
                     std::string& error);

// Eigen <-> Bullet conversions used across the plant.
inline btVector3 to_bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d to_eigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }
btMatrix3x3 to_bt(const Eigen::Matrix3d& m);
Eigen::Matrix3d to_eigen(const btMatrix3x3& m);
btTransform to_bt(const Eigen::Isometry3d& t);
Eigen::Isometry3d to_eigen(const btTransform& t);

}  // namespace cocarry::sim

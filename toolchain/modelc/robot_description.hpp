// The model compiler's front end: URDF (urdfdom) + rsdf contact surfaces + a YAML robot
// description -> one validated, reduced tree with fixed joints merged into their parents.
// Host-only library (target cocarry_urdf). Used by the generator (cocarry-modelc), by the run-time
// CLI (cocarry-model) and by the Bullet plant (sim/), so all of them see the same robot.
//
// Conventions (docs/model.md):
//  - body 0 is the floating base (the URDF root link, with everything fixed to it merged in);
//    body i >= 1 is moved by controlled joint i-1, in the YAML joint order; parent[i] < i.
//  - a body's frame is its URDF link frame (= the frame of the joint that moves it).
//  - q = [base position (3, world); base quaternion x y z w (4); joints], v = [base linear (3);
//    base angular (3), both in the base frame; joints] (Pinocchio's convention).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace cocarry::modelc {

/// A rigid placement: x_parent = R * x_child + p.
struct Placement {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
};

/// Rigid-body inertia expressed in the body frame.
struct BodyInertia {
  double mass = 0.0;                                        ///< [kg]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();            ///< [m] centre of mass, body frame
  Eigen::Matrix3d inertia_com = Eigen::Matrix3d::Zero();    ///< [kg m^2] about the com, body axes
};

enum class JointKind { kFreeFlyer, kRevolute, kPrismatic };

/// A mesh collision geometry of a URDF link, carried to the body it is merged into (the Bullet
/// plant builds its colliders from these; the generated firmware model ignores them).
struct CollisionMesh {
  std::string link;          ///< URDF link it belongs to
  std::string mesh;          ///< mesh file stem, e.g. "R_ANKLE_P_S" (no folder, no extension)
  Placement placement;       ///< mesh frame in the body frame
};

struct Body {
  std::string link;          ///< URDF link whose frame is this body's frame
  std::string joint;         ///< URDF joint that moves it ("" for the floating base)
  int parent = -1;           ///< index into RobotDescription::bodies, -1 for the base
  JointKind kind = JointKind::kRevolute;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit joint axis in the body frame
  Placement placement;       ///< joint frame in the parent body frame at q = 0
  BodyInertia inertia;       ///< merged inertia (this link + every link fixed to it)
  double lower = 0.0, upper = 0.0;  ///< [rad | m] position limits (+-inf for continuous)
  double velocity = 0.0;     ///< [rad/s | m/s]
  double effort = 0.0;       ///< [N m | N]
  std::vector<CollisionMesh> collisions;  ///< mesh collisions of this link and the links merged into it
};

enum class FrameKind { kLink, kForceSensor, kImu, kFoot, kHand, kGrasp, kOther };

/// A named frame rigidly attached to a body.
struct Frame {
  std::string name;
  FrameKind kind = FrameKind::kLink;
  int body = 0;              ///< index into bodies
  Placement placement;       ///< frame in the body frame
  int surface = -1;          ///< index into surfaces when the frame is a contact surface
};

/// A contact surface (rsdf planar_surface or gripper_surface).
struct ContactSurface {
  std::string name;
  std::string link;          ///< URDF link it is attached to in the rsdf
  bool gripper = false;
  int body = 0;
  Placement placement;       ///< surface frame in the body frame
  std::vector<Eigen::Vector3d> corners;  ///< corner points in the surface frame [m]
};

struct RobotDescription {
  std::string name;                      ///< YAML name (C++ identifier)
  std::string urdf_file;                 ///< resolved path
  std::vector<Body> bodies;              ///< [0] = floating base, then joints in model order
  std::vector<Frame> frames;             ///< every URDF link, then the YAML named frames
  std::vector<ContactSurface> surfaces;
  std::vector<std::string> locked_joints;  ///< moving URDF joints not in the model (held at their lock value)
  std::vector<std::string> repairs;        ///< human-readable list of repairs applied (empty by default)
  std::vector<std::string> input_files;    ///< YAML, URDF and rsdf files read (build dependencies)

  int njoints() const { return static_cast<int>(bodies.size()) - 1; }
  int nq() const { return 7 + njoints(); }
  int nv() const { return 6 + njoints(); }
  double total_mass() const;
  int find_frame(const std::string& name) const;  ///< -1 when absent
  int find_body(const std::string& link) const;   ///< -1 when absent
};

struct LoadOptions {
  /// HRP-4C-style invalid inertia data (zero/negative mass, non-positive-definite inertia or
  /// triangle-inequality violation) is refused unless this is set; then it is repaired (mass
  /// floored at kRepairMinMass, principal moments raised to satisfy the triangle inequality)
  /// and every repair is listed in RobotDescription::repairs. Off by default.
  bool repair_inertia = false;
  /// Without a YAML joint list (load_urdf), moving joints whose name contains one of these
  /// substrings are locked at 0 instead of controlled (e.g. {"THUMB", "INDEX", "LITTLE"} for hands).
  std::vector<std::string> locked_joint_patterns;
};
inline constexpr double kRepairMinMass = 1e-3;        ///< [kg]
inline constexpr double kRepairMinMoment = 1e-6;      ///< [kg m^2]

/// Outcome of loading. `ok == false` comes with one message naming file, link/joint and rule,
/// e.g. "bad.urdf: link 'arm': rule inertia-positive-definite: ...".
struct LoadResult {
  bool ok = false;
  std::string error;
  std::string rule;  ///< machine-readable rule id (see docs/model.md), "" when ok
};

/// Load from a YAML robot description (paths inside it are relative to the YAML file).
LoadResult load_robot(const std::string& yaml_file, RobotDescription& out, const LoadOptions& options = {});

/// Load a URDF without YAML: every moving joint is controlled, in URDF order (made topological),
/// frames are the links. `yaml_file` may be empty.
LoadResult load_urdf(const std::string& urdf_file, const std::string& yaml_file, RobotDescription& out,
                     const LoadOptions& options = {});

}  // namespace cocarry::modelc

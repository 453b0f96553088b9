#pragma once
// Robot description for the SIL plant: the robot read by the model compiler's front end
// (cocarry_urdf, toolchain/modelc: fixed and locked joints merged into their parent body, bodies in
// model order = URDF order of the kept joints, made topological, inertias validated), converted to
// the plant's types with the mesh collisions the front end carries for the plant.
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace cocarry::sim {

/// One collision geometry of a body: a mesh (by name, e.g. "R_ANKLE_P_S") placed in the body frame.
struct CollisionDesc {
  std::string mesh;                                     ///< mesh file stem, "" if not a mesh
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< mesh frame in the body's URDF frame
};

/// A rigid body of the plant: one URDF link plus every link merged into it by fixed/locked joints.
struct BodyDesc {
  std::string name;        ///< URDF name of the body's root link
  int parent = -1;         ///< parent body index, -1 for the floating base
  std::string joint;       ///< revolute joint from the parent ("" for the base)
  Eigen::Isometry3d joint_origin = Eigen::Isometry3d::Identity();  ///< this frame in parent frame at q = 0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();                 ///< joint axis in this frame
  double lower = 0, upper = 0;   ///< position limits [rad]
  double velocity = 0;           ///< velocity limit [rad/s]
  double effort = 0;             ///< effort limit from the URDF [N m] (placeholder on JVRC-1)
  double mass = 0;               ///< [kg], including merged links
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      ///< [m] in this frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< [kg m^2] about com, axes of this frame
  std::vector<CollisionDesc> collisions;
  std::vector<std::string> merged_links;  ///< URDF links merged into this body (including itself)
};

/// A named frame (every URDF link, including sensor frames) attached to a body.
struct FrameDesc {
  std::string name;
  int body = 0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< in the body's URDF frame
};

struct RobotDescription {
  std::string name;
  std::vector<BodyDesc> bodies;  ///< [0] = floating base, then one per kept joint in model order
  std::vector<FrameDesc> frames;
  double total_mass = 0;

  int num_joints() const { return static_cast<int>(bodies.size()) - 1; }
  /// Body index of the joint called `joint`, or -1.
  int body_of_joint(const std::string& joint) const;
  /// Frame by URDF link name, or nullptr.
  const FrameDesc* frame(const std::string& name) const;
};

struct LoadOptions {
  /// Revolute joints whose name contains one of these substrings are locked (merged, rigid).
  std::vector<std::string> locked_joint_patterns{"THUMB", "INDEX", "LITTLE"};
};

/// Reads a URDF (every moving joint controlled except the locked patterns) or a robot YAML of the
/// model compiler (toolchain/robots/*.yaml: its joint list and locks) through cocarry_urdf.
/// Returns false and fills `error` on a missing file ("cannot open"), a malformed file
/// ("malformed"), an unsupported joint type, a body with no mass or an invalid inertia (the
/// front end's message naming the file, link or joint and the rule).
bool load_robot_description(const std::string& urdf_path, const LoadOptions& options,
                            RobotDescription& out, std::string& error);

/// The default model's URDF (JVRC-1).
std::string default_urdf_path();
std::string default_model_dir();

}  // namespace cocarry::sim

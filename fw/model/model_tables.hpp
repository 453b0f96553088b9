// Plain constexpr tables that describe a robot: what the model compiler generates
// (${PROJECT_BINARY_DIR}/generated/cocarry/model/<robot>_model.hpp) and what the run-time
// path (cocarry-model) fills from a URDF loaded at run time. Doubles, row-major, SI units.
#pragma once

#include <cstdint>

namespace cocarry::model {

enum class JointType : std::uint8_t { kFreeFlyer = 0, kRevolute = 1, kPrismatic = 2 };
enum class FrameKind : std::uint8_t { kLink = 0, kForceSensor, kImu, kFoot, kHand, kGrasp, kOther };

/// One body = one joint (body 0 = floating base). Its frame is the joint frame at q.
struct BodyRecord {
  const char* link;        ///< URDF link name
  const char* joint;       ///< URDF joint name ("" for the base)
  int parent;              ///< parent body index (< own index), -1 for the base
  JointType type;
  double axis[3];          ///< unit axis in the body frame
  double R[9];             ///< joint placement in the parent frame at q = 0, row-major
  double p[3];             ///< [m]
  double mass;             ///< [kg] merged mass (fixed children included)
  double com[3];           ///< [m] centre of mass in the body frame
  double inertia[6];       ///< [kg m^2] about the com, body axes: xx yy zz xy xz yz
  double lower, upper;     ///< position limits [rad | m]
  double velocity;         ///< [rad/s | m/s]
  double effort;           ///< [N m | N]
};

/// A named frame attached to a body.
struct FrameRecord {
  const char* name;
  FrameKind kind;
  int body;
  double R[9];             ///< frame in the body frame, row-major
  double p[3];             ///< [m]
  int surface;             ///< contact surface index or -1
};

/// A contact surface; its frame is `frame`, its corners are in that frame.
struct SurfaceRecord {
  const char* name;
  int frame;
  bool gripper;
  int first_corner;        ///< index into RobotTables::corners
  int ncorners;
};

struct CornerRecord {
  double p[3];             ///< [m] in the surface frame
};

struct RobotTables {
  const char* name;
  int nbodies;
  const BodyRecord* bodies;
  int nframes;
  const FrameRecord* frames;
  int nsurfaces;
  const SurfaceRecord* surfaces;
  int ncorners;
  const CornerRecord* corners;
};

constexpr bool names_equal(const char* a, const char* b) {
  while (*a != '\0' && *a == *b) {
    ++a;
    ++b;
  }
  return *a == *b;
}

/// Frame index by name, -1 when absent. constexpr: `constexpr int k = find_frame(tables, "RightFoot");`
constexpr int find_frame(const RobotTables& t, const char* name) {
  for (int i = 0; i < t.nframes; ++i) {
    if (names_equal(t.frames[i].name, name)) return i;
  }
  return -1;
}

/// Joint index (0-based, model order: v index 6 + j, q index 7 + j) by URDF joint name, -1 when absent.
constexpr int find_joint(const RobotTables& t, const char* name) {
  for (int b = 1; b < t.nbodies; ++b) {
    if (names_equal(t.bodies[b].joint, name)) return b - 1;
  }
  return -1;
}

/// Body index by URDF link name, -1 when absent.
constexpr int find_body(const RobotTables& t, const char* link) {
  for (int b = 0; b < t.nbodies; ++b) {
    if (names_equal(t.bodies[b].link, link)) return b;
  }
  return -1;
}

}  // namespace cocarry::model

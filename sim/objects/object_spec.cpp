// Object kinds and their default specs (docs/sim.md "Carried objects, grasps"): no Bullet code, so the scenario loader
// and its fuzzer (tests/fuzz) link this file without the plant.
#include "sim/objects/carried_object.hpp"

namespace cocarry::sim {
namespace {
Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  return t;
}
}  // namespace

const char* to_string(ObjectKind k) {
  switch (k) {
    case ObjectKind::kBox: return "box";
    case ObjectKind::kStretcher: return "stretcher";
    case ObjectKind::kBucket: return "bucket";
    case ObjectKind::kPipe: return "pipe";
    case ObjectKind::kTable: return "table";
  }
  return "?";
}

bool parse_object_kind(const std::string& s, ObjectKind& out) {
  for (ObjectKind k : {ObjectKind::kBox, ObjectKind::kStretcher, ObjectKind::kBucket, ObjectKind::kPipe, ObjectKind::kTable})
    if (s == to_string(k)) {
      out = k;
      return true;
    }
  return false;
}

ObjectSpec default_object(ObjectKind kind) {
  ObjectSpec s;
  s.kind = kind;
  switch (kind) {
    case ObjectKind::kBox:  // front-wrap / two-handed box, robot hands on its sides
      s.mass = 5.0;
      s.size = {0.3, 0.4, 0.3};
      s.handles = {{"robot_right", at(0, -0.2, 0)}, {"robot_left", at(0, 0.2, 0)}, {"human", at(0.15, 0, 0)}};
      break;
    case ObjectKind::kStretcher:  // 2.0 x 0.6 m, robot at the -x end, partner at +x
      s.mass = 8.0;
      s.size = {2.0, 0.6, 0.05};
      s.handles = {{"robot_right", at(-1.0, -0.3, 0)}, {"robot_left", at(-1.0, 0.3, 0)}, {"human", at(1.0, 0, 0)}};
      break;
    case ObjectKind::kBucket:  // 0.3 m diameter, one shared handle on top
      s.mass = 6.0;
      s.size = {0.3, 0.3, 0.35};
      s.handles = {{"robot_right", at(0, -0.04, 0.25)}, {"human", at(0, 0.04, 0.25)}};
      break;
    case ObjectKind::kPipe:  // 2.5 x 0.12 x 0.12 m beam on the shoulder, partner behind
      s.mass = 8.0;
      s.size = {2.5, 0.12, 0.12};
      s.handles = {{"robot_right", at(0.4, 0, 0)}, {"human", at(-1.2, 0, 0)}};
      break;
    case ObjectKind::kTable:  // 1.2 x 0.7 m top, 0.75 m high; robot hands on one short side
      s.mass = 10.0;
      s.size = {1.2, 0.7, 0.04};
      s.table_height = 0.75;
      s.handles = {{"robot_right", at(-0.6, -0.25, 0)}, {"robot_left", at(-0.6, 0.25, 0)}, {"human", at(0.6, 0, 0)}};
      break;
  }
  return s;
}

}  // namespace cocarry::sim

#include "sim/plant/robot_description.hpp"

#include <cmath>
#include <fstream>

#include "toolchain/modelc/robot_description.hpp"

namespace cocarry::sim {
namespace {

Eigen::Isometry3d to_iso(const modelc::Placement& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = p.R;
  t.translation() = p.p;
  return t;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

int RobotDescription::body_of_joint(const std::string& joint) const {
  for (std::size_t i = 1; i < bodies.size(); ++i)
    if (bodies[i].joint == joint) return static_cast<int>(i);
  return -1;
}

const FrameDesc* RobotDescription::frame(const std::string& n) const {
  for (const auto& f : frames)
    if (f.name == n) return &f;
  return nullptr;
}

std::string default_model_dir() { return COCARRY_JVRC1_DIR; }
std::string default_urdf_path() { return default_model_dir() + "/urdf/jvrc1.urdf"; }

bool load_robot_description(const std::string& path, const LoadOptions& options, RobotDescription& out,
                            std::string& error) {
  if (!std::ifstream(path)) {
    error = "cannot open robot file '" + path + "'";
    return false;
  }
  // The model compiler's front end (cocarry_urdf): the plant and the generated firmware model read
  // the robot through the same code (merging, model order, limits, inertia checks).
  modelc::RobotDescription m;
  modelc::LoadOptions mo;
  mo.locked_joint_patterns = options.locked_joint_patterns;
  const bool yaml = ends_with(path, ".yaml") || ends_with(path, ".yml");
  const modelc::LoadResult r = yaml ? modelc::load_robot(path, m, mo) : modelc::load_urdf(path, "", m, mo);
  if (!r.ok) {
    error = (r.rule == "urdf-parse" ? "malformed robot file: " : "invalid robot: ") + r.error;
    return false;
  }
  out = RobotDescription{};
  out.name = m.name;
  for (const modelc::Body& mb : m.bodies) {
    if (mb.kind == modelc::JointKind::kPrismatic) {
      error = "joint '" + mb.joint + "': the plant supports revolute and continuous joints only";
      return false;
    }
    BodyDesc b;
    b.name = mb.link;
    b.parent = mb.parent;
    b.joint = mb.joint;
    b.joint_origin = to_iso(mb.placement);
    b.axis = mb.axis;
    // Continuous joints (+-inf) become the plant's "no limit" range (no limit constraint).
    b.lower = std::isfinite(mb.lower) ? mb.lower : -1e9;
    b.upper = std::isfinite(mb.upper) ? mb.upper : 1e9;
    if (mb.parent >= 0 && b.upper <= b.lower) {
      b.lower = -1e9;
      b.upper = 1e9;
    }
    b.velocity = mb.velocity;
    b.effort = mb.effort;
    b.mass = mb.inertia.mass;
    b.com = mb.inertia.com;
    b.inertia = mb.inertia.inertia_com;
    for (const modelc::CollisionMesh& c : mb.collisions) b.collisions.push_back(CollisionDesc{c.mesh, to_iso(c.placement)});
    out.total_mass += b.mass;
    out.bodies.push_back(b);
  }
  for (const modelc::Frame& f : m.frames) {
    out.frames.push_back(FrameDesc{f.name, f.body, to_iso(f.placement)});
    if (f.kind == modelc::FrameKind::kLink) out.bodies[static_cast<std::size_t>(f.body)].merged_links.push_back(f.name);
  }
  return true;
}

}  // namespace cocarry::sim

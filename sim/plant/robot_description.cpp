#include "sim/plant/robot_description.hpp"

#include <urdf_parser/urdf_parser.h>

#include <fstream>
#include <map>
#include <regex>
#include <sstream>

namespace cocarry::sim {
namespace {

Eigen::Isometry3d to_iso(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

// urdfdom keeps joints in a name-sorted map: the model order is the file's document order.
std::vector<std::string> joint_document_order(const std::string& text) {
  std::vector<std::string> names;
  static const std::regex re("<joint[^>]*\\bname\\s*=\\s*[\"']([^\"']+)[\"']");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
    names.push_back((*it)[1].str());
  return names;
}

std::string mesh_stem(const std::string& filename) {
  auto slash = filename.find_last_of('/');
  std::string base = slash == std::string::npos ? filename : filename.substr(slash + 1);
  auto dot = base.find_last_of('.');
  return dot == std::string::npos ? base : base.substr(0, dot);
}

// Adds a link's inertia (given in the link frame at pose T in the body frame) to the body:
// parallel-axis theorem about the combined centre of mass.
void add_inertia(BodyDesc& b, double m, const Eigen::Vector3d& c_link, const Eigen::Matrix3d& I_link,
                 const Eigen::Isometry3d& T) {
  if (m <= 0) return;
  const Eigen::Vector3d c = T * c_link;
  const Eigen::Matrix3d I = T.linear() * I_link * T.linear().transpose();
  const double M = b.mass + m;
  const Eigen::Vector3d c_new = (b.mass * b.com + m * c) / M;
  auto shift = [](double mass, const Eigen::Vector3d& d) {
    return Eigen::Matrix3d(mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  b.inertia = b.inertia + shift(b.mass, b.com - c_new) + I + shift(m, c - c_new);
  b.com = c_new;
  b.mass = M;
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

bool load_robot_description(const std::string& urdf_path, const LoadOptions& options,
                            RobotDescription& out, std::string& error) {
  std::ifstream in(urdf_path);
  if (!in) {
    error = "cannot open URDF '" + urdf_path + "'";
    return false;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text);
  if (!model) {
    error = "malformed URDF '" + urdf_path + "'";
    return false;
  }
  out = RobotDescription{};
  out.name = model->getName();

  auto locked = [&](const std::string& name) {
    for (const auto& p : options.locked_joint_patterns)
      if (name.find(p) != std::string::npos) return true;
    return false;
  };

  // Which body owns each link, and the link's pose in that body's frame.
  std::map<std::string, std::pair<int, Eigen::Isometry3d>> owner;
  const auto root = model->getRoot();
  BodyDesc base;
  base.name = root->name;
  out.bodies.push_back(base);
  owner[root->name] = {0, Eigen::Isometry3d::Identity()};

  // Walk the joints in document order; a joint whose parent is not placed yet is retried
  // (topological order, stable with respect to the document).
  std::vector<std::string> pending = joint_document_order(text);
  bool progress = true;
  while (!pending.empty() && progress) {
    progress = false;
    std::vector<std::string> next;
    for (const auto& jn : pending) {
      auto jit = model->joints_.find(jn);
      if (jit == model->joints_.end()) continue;  // a <joint> inside e.g. a <transmission>
      const auto& j = jit->second;
      auto pit = owner.find(j->parent_link_name);
      if (pit == owner.end()) {
        next.push_back(jn);
        continue;
      }
      progress = true;
      const Eigen::Isometry3d origin = to_iso(j->parent_to_joint_origin_transform);
      const bool rigid = j->type == urdf::Joint::FIXED || locked(j->name);
      if (rigid) {
        owner[j->child_link_name] = {pit->second.first, pit->second.second * origin};
        continue;
      }
      if (j->type != urdf::Joint::REVOLUTE && j->type != urdf::Joint::CONTINUOUS) {
        error = "joint '" + j->name + "': only revolute, continuous and fixed joints are supported";
        return false;
      }
      BodyDesc b;
      b.name = j->child_link_name;
      b.parent = pit->second.first;
      b.joint = j->name;
      b.joint_origin = pit->second.second * origin;
      b.axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z).normalized();
      if (j->limits) {
        b.lower = j->limits->lower;
        b.upper = j->limits->upper;
        b.velocity = j->limits->velocity;
        b.effort = j->limits->effort;
      }
      if (j->type == urdf::Joint::CONTINUOUS || b.upper <= b.lower) {
        b.lower = -1e9;
        b.upper = 1e9;
      }
      owner[j->child_link_name] = {static_cast<int>(out.bodies.size()), Eigen::Isometry3d::Identity()};
      out.bodies.push_back(b);
    }
    pending.swap(next);
  }
  for (const auto& [jn, j] : model->joints_)
    if (!owner.count(j->child_link_name)) pending.push_back(jn);
  if (!pending.empty()) {
    error = "joint '" + pending.front() + "' is not connected to the root link '" + root->name + "'";
    return false;
  }

  // Inertias, collisions and frames of every link, in its owner's frame.
  for (const auto& [lname, link] : model->links_) {
    auto oit = owner.find(lname);
    if (oit == owner.end()) continue;
    const int bi = oit->second.first;
    const Eigen::Isometry3d& T = oit->second.second;
    BodyDesc& b = out.bodies[static_cast<std::size_t>(bi)];
    b.merged_links.push_back(lname);
    out.frames.push_back(FrameDesc{lname, bi, T});
    if (link->inertial) {
      const auto& in_ = *link->inertial;
      Eigen::Matrix3d I;
      I << in_.ixx, in_.ixy, in_.ixz, in_.ixy, in_.iyy, in_.iyz, in_.ixz, in_.iyz, in_.izz;
      const Eigen::Isometry3d Ti = to_iso(in_.origin);
      if (!(in_.mass >= 0)) {
        error = "link '" + lname + "': negative mass";
        return false;
      }
      add_inertia(b, in_.mass, Ti.translation(), Ti.linear() * I * Ti.linear().transpose(), T);
    }
    for (const auto& c : link->collision_array) {
      if (!c || !c->geometry || c->geometry->type != urdf::Geometry::MESH) continue;
      const auto* mesh = static_cast<const urdf::Mesh*>(c->geometry.get());
      b.collisions.push_back(CollisionDesc{mesh_stem(mesh->filename), T * to_iso(c->origin)});
    }
  }

  for (const auto& b : out.bodies) {
    out.total_mass += b.mass;
    if (!(b.mass > 0)) {
      error = "body '" + b.name + "' has no mass";
      return false;
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(b.inertia);
    const Eigen::Vector3d e = es.eigenvalues();
    if (e.minCoeff() <= 0 || e(0) + e(1) < e(2) * (1 - 1e-9)) {
      error = "body '" + b.name + "': inertia is not positive definite or violates the triangle inequality";
      return false;
    }
  }
  return true;
}

}  // namespace cocarry::sim

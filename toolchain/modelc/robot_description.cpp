// URDF + rsdf + YAML -> validated, reduced RobotDescription (see robot_description.hpp).
// Pipeline: XML pre-scan (structure, joint types, non-finite numbers, loops: rules urdfdom would
// not name) -> urdfdom parse -> per-link inertia rules -> YAML joint selection and locking ->
// fixed-joint merge -> frames and contact surfaces.
#include "toolchain/modelc/robot_description.hpp"

#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cctype>
#include <functional>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "toolchain/common/host_io.hpp"
#include "toolchain/modelc/urdf_prescan.hpp"

namespace cocarry::modelc {
namespace {

namespace fs = std::filesystem;

LoadResult fail(const std::string& file, const std::string& what, const std::string& rule, const std::string& detail) {
  LoadResult r;
  r.ok = false;
  r.rule = rule;
  r.error = file + ": " + what + ": rule " + rule + ": " + detail;
  return r;
}

Eigen::Matrix3d rpy_matrix(double r, double p, double y) {
  return (Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Placement placement_of(const urdf::Pose& pose) {
  Placement x;
  x.R = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z).normalized().toRotationMatrix();
  x.p = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return x;
}

Placement compose(const Placement& a, const Placement& b) {
  Placement c;
  c.R = a.R * b.R;
  c.p = a.p + a.R * b.p;
  return c;
}

bool is_moving(const urdf::Joint& j) {
  return j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS || j.type == urdf::Joint::PRISMATIC;
}

/// Joint transform parent_X_child at position qj.
Placement joint_placement(const urdf::Joint& j, double qj) {
  Placement x = placement_of(j.parent_to_joint_origin_transform);
  const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
  Placement motion;
  if (j.type == urdf::Joint::PRISMATIC) {
    motion.p = axis.normalized() * qj;
  } else if (j.type != urdf::Joint::FIXED) {
    motion.R = Eigen::AngleAxisd(qj, axis.normalized()).toRotationMatrix();
  }
  return compose(x, motion);
}

/// Inertia rules on one link's <inertial> (optionally repaired). Returns ok or the failure.
LoadResult check_link_inertia(const std::string& file, const std::string& link, BodyInertia& in, bool repair,
                              std::vector<std::string>& repairs) {
  const std::string what = "link '" + link + "'";
  if (!(in.mass > 0.0)) {
    if (!repair)
      return fail(file, what, "mass-positive", "mass " + std::to_string(in.mass) + " kg is not positive (use --repair-inertia to floor it)");
    repairs.push_back(what + ": mass " + std::to_string(in.mass) + " -> " + std::to_string(kRepairMinMass) + " kg");
    in.mass = kRepairMinMass;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(in.inertia_com);
  Eigen::Vector3d l = es.eigenvalues();  // ascending
  const Eigen::Matrix3d Q = es.eigenvectors();
  bool changed = false;
  if (!(l[0] > 0.0)) {
    if (!repair) {
      std::ostringstream s;
      s << "inertia is not positive definite (principal moments " << l.transpose() << " kg m^2; use --repair-inertia)";
      return fail(file, what, "inertia-positive-definite", s.str());
    }
    for (int i = 0; i < 3; ++i) l[i] = std::max(l[i], kRepairMinMoment);
    changed = true;
  }
  const double slack = 1e-12 * std::max(1.0, l[2]);
  if (l[0] + l[1] < l[2] - slack) {
    if (!repair) {
      std::ostringstream s;
      s << "principal moments " << l.transpose() << " kg m^2 violate the triangle inequality (" << l[0] << " + " << l[1]
        << " < " << l[2] << "; use --repair-inertia)";
      return fail(file, what, "inertia-triangle-inequality", s.str());
    }
    const double gap = 0.5 * (l[2] - l[0] - l[1]) * (1.0 + 1e-9);
    l[0] += gap;
    l[1] += gap;
    changed = true;
  }
  if (changed) {
    std::ostringstream s;
    s << what << ": principal moments " << es.eigenvalues().transpose() << " -> " << l.transpose() << " kg m^2";
    repairs.push_back(s.str());
    in.inertia_com = Q * l.asDiagonal() * Q.transpose();
  }
  return LoadResult{true, "", ""};
}

/// Adds `b` (placed by x in the body frame) into `a`.
void merge_inertia(BodyInertia& a, const BodyInertia& b, const Placement& x) {
  const double m = a.mass + b.mass;
  if (m <= 0.0) return;
  const Eigen::Vector3d cb = x.R * b.com + x.p;
  const Eigen::Vector3d c = (a.mass * a.com + b.mass * cb) / m;
  auto shift = [](double mass, const Eigen::Vector3d& d) {
    return Eigen::Matrix3d(mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  const Eigen::Matrix3d I = a.inertia_com + shift(a.mass, a.com - c) + x.R * b.inertia_com * x.R.transpose() + shift(b.mass, cb - c);
  a.mass = m;
  a.com = c;
  a.inertia_com = I;
}

FrameKind frame_kind(const std::string& s, bool& ok) {
  ok = true;
  if (s == "link") return FrameKind::kLink;
  if (s == "force_sensor") return FrameKind::kForceSensor;
  if (s == "imu") return FrameKind::kImu;
  if (s == "foot") return FrameKind::kFoot;
  if (s == "hand") return FrameKind::kHand;
  if (s == "grasp") return FrameKind::kGrasp;
  if (s == "other") return FrameKind::kOther;
  ok = false;
  return FrameKind::kOther;
}

bool parse_triple(const char* text, Eigen::Vector3d& out) {
  if (text == nullptr) return false;
  std::istringstream s(text);
  s >> out.x() >> out.y() >> out.z();
  return !s.fail() && out.allFinite();
}

bool parse_pair(const char* text, Eigen::Vector3d& out) {
  if (text == nullptr) return false;
  std::istringstream s(text);
  s >> out.x() >> out.y();
  out.z() = 0.0;
  return !s.fail() && out.allFinite();
}

bool parse_origin(const TiXmlElement* e, Placement& x) {
  x = Placement{};
  if (e == nullptr) return true;
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
  if (e->Attribute("xyz") != nullptr && !parse_triple(e->Attribute("xyz"), xyz)) return false;
  if (e->Attribute("rpy") != nullptr && !parse_triple(e->Attribute("rpy"), rpy)) return false;
  x.R = rpy_matrix(rpy.x(), rpy.y(), rpy.z());
  x.p = xyz;
  return true;
}

/// rsdf: <planar_surface|gripper_surface name link><origin/><points>...</points></...>.
LoadResult load_rsdf(const std::string& file, std::vector<ContactSurface>& out) {
  std::string text;
  const LoadResult rd = read_xml_file(file, text, "rsdf-parse");
  if (!rd.ok) return rd;
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  if (doc.Error()) return fail(file, "file", "rsdf-parse", std::string("cannot parse: ") + doc.ErrorDesc());
  const TiXmlElement* root = doc.RootElement();
  if (root == nullptr) return fail(file, "file", "rsdf-parse", "no root element");
  for (const TiXmlElement* e = root->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    const std::string tag = e->Value();
    if (tag != "planar_surface" && tag != "gripper_surface") continue;
    ContactSurface s;
    s.name = e->Attribute("name") ? e->Attribute("name") : "";
    s.link = e->Attribute("link") ? e->Attribute("link") : "";
    s.gripper = tag == "gripper_surface";
    const std::string what = "surface '" + s.name + "'";
    if (s.name.empty() || s.link.empty()) return fail(file, what, "rsdf-parse", "needs name and link attributes");
    if (!parse_origin(e->FirstChildElement("origin"), s.placement)) return fail(file, what, "non-finite", "bad origin");
    const TiXmlElement* pts = e->FirstChildElement("points");
    if (pts == nullptr) return fail(file, what, "rsdf-parse", "no <points>");
    for (const TiXmlElement* p = pts->FirstChildElement(); p != nullptr; p = p->NextSiblingElement()) {
      Eigen::Vector3d c;
      const std::string pt = p->Value();
      if (pt == "point") {
        if (!parse_pair(p->Attribute("xy"), c)) return fail(file, what, "non-finite", "bad point xy");
      } else if (pt == "origin") {
        Placement o;
        if (!parse_origin(p, o)) return fail(file, what, "non-finite", "bad point origin");
        c = o.p;
      } else {
        continue;
      }
      s.corners.push_back(c);
    }
    if (s.corners.empty()) return fail(file, what, "rsdf-parse", "no corner points");
    out.push_back(s);
  }
  return LoadResult{true, "", ""};
}

struct YamlFrame {
  std::string name, kind, link, surface;
  Placement offset;
};

struct YamlRobot {
  std::string name;
  std::string urdf;
  std::vector<std::string> rsdf;
  bool has_joints = false;
  std::vector<std::string> joints;
  std::map<std::string, double> locked;
  std::vector<YamlFrame> frames;
};

LoadResult parse_yaml(const std::string& file, YamlRobot& y) {
  YAML::Node root;
  std::string text, error;
  if (!hostio::read_text_file(file, text, error, kMaxUrdfBytes)) {
    if (error.rfind(file + ": ", 0) == 0) error.erase(0, file.size() + 2);  // the message names the file once
    return fail(file, "file", "yaml-parse", error);
  }
  try {
    root = YAML::Load(text);
  } catch (const std::exception& e) {
    return fail(file, "file", "yaml-parse", e.what());
  }
  if (!root.IsMap()) return fail(file, "file", "yaml-parse", "a robot description is a mapping (name, urdf, rsdf, joints, ...)");
  // Resolve symlinks first: "../" in the YAML is relative to where the file really is.
  std::error_code ec;
  const fs::path dir = fs::weakly_canonical(fs::path(file), ec).parent_path();
  auto resolve = [&](const std::string& p) {
    if (fs::path(p).is_absolute()) return p;
    std::error_code ec2;
    const fs::path r = fs::weakly_canonical(dir / p, ec2);
    return ec2 ? (dir / p).lexically_normal().string() : r.string();
  };
  try {
    y.name = root["name"] ? root["name"].as<std::string>() : fs::path(file).stem().string();
    if (root["urdf"]) y.urdf = resolve(root["urdf"].as<std::string>());
    if (root["rsdf"])
      for (const auto& n : root["rsdf"]) y.rsdf.push_back(resolve(n.as<std::string>()));
    if (root["joints"]) {
      y.has_joints = true;
      for (const auto& n : root["joints"]) y.joints.push_back(n.as<std::string>());
    }
    if (root["locked"])
      for (const auto& kv : root["locked"]) y.locked[kv.first.as<std::string>()] = kv.second.as<double>();
    if (root["frames"]) {
      for (const auto& n : root["frames"]) {
        YamlFrame f;
        f.name = n["name"].as<std::string>();
        f.kind = n["kind"] ? n["kind"].as<std::string>() : "other";
        if (n["link"]) f.link = n["link"].as<std::string>();
        if (n["surface"]) f.surface = n["surface"].as<std::string>();
        if (n["xyz"]) {
          auto v = n["xyz"].as<std::vector<double>>();
          if (v.size() != 3) return fail(file, "frame '" + f.name + "'", "yaml-parse", "xyz needs 3 numbers");
          f.offset.p = Eigen::Vector3d(v[0], v[1], v[2]);
        }
        if (n["rpy"]) {
          auto v = n["rpy"].as<std::vector<double>>();
          if (v.size() != 3) return fail(file, "frame '" + f.name + "'", "yaml-parse", "rpy needs 3 numbers");
          f.offset.R = rpy_matrix(v[0], v[1], v[2]);
        }
        if (!f.offset.p.allFinite() || !f.offset.R.allFinite())
          return fail(file, "frame '" + f.name + "'", "non-finite", "offset is not finite");
        y.frames.push_back(f);
      }
    }
  } catch (const std::exception& e) {
    return fail(file, "file", "yaml-parse", e.what());
  }
  return LoadResult{true, "", ""};
}

bool is_identifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

LoadResult build(const std::string& urdf_file, const std::string& yaml_file, const YamlRobot& y, RobotDescription& out,
                 const LoadOptions& options) {
  PrescanResult pre;
  std::string urdf_text;
  LoadResult r = read_xml_file(urdf_file, urdf_text);
  if (!r.ok) return r;
  r = prescan_urdf_text(urdf_file, urdf_text, pre);
  if (!r.ok) return r;
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(urdf_text);  // the same bytes the pre-scan checked
  } catch (const std::exception& e) {
    return fail(urdf_file, "file", "urdf-parse", std::string("urdfdom: ") + e.what());
  }
  if (!model) return fail(urdf_file, "file", "urdf-parse", "urdfdom refused the file");

  RobotDescription d;
  d.name = y.name;
  d.urdf_file = urdf_file;
  if (!yaml_file.empty()) d.input_files.push_back(yaml_file);
  d.input_files.push_back(urdf_file);
  for (const std::string& rf : y.rsdf) d.input_files.push_back(rf);
  if (!is_identifier(d.name)) return fail(yaml_file.empty() ? urdf_file : yaml_file, "name '" + d.name + "'", "yaml-parse", "robot name must be a C++ identifier");

  // Per-link inertia (every link that has an <inertial>).
  std::map<std::string, BodyInertia> link_inertia;
  for (const std::string& ln : pre.link_order) {
    const urdf::LinkConstSharedPtr link = model->getLink(ln);
    if (!link || !link->inertial) continue;
    const urdf::Inertial& in = *link->inertial;
    BodyInertia bi;
    bi.mass = in.mass;
    const Placement o = placement_of(in.origin);
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    bi.com = o.p;
    bi.inertia_com = o.R * I * o.R.transpose();
    r = check_link_inertia(urdf_file, ln, bi, options.repair_inertia, d.repairs);
    if (!r.ok) return r;
    link_inertia[ln] = bi;
  }

  // Controlled joints.
  const std::string& cfg = yaml_file.empty() ? urdf_file : yaml_file;
  std::vector<std::string> controlled;
  if (y.has_joints) {
    std::set<std::string> seen;
    for (const std::string& jn : y.joints) {
      const urdf::JointConstSharedPtr j = model->getJoint(jn);
      if (!j) return fail(cfg, "joint '" + jn + "'", "unknown-joint", "not in " + urdf_file);
      if (!is_moving(*j)) return fail(cfg, "joint '" + jn + "'", "unknown-joint", "is not a moving joint");
      if (!seen.insert(jn).second) return fail(cfg, "joint '" + jn + "'", "unknown-joint", "listed twice");
      controlled.push_back(jn);
    }
  } else {
    for (const std::string& jn : pre.topological_moving_joints) {
      bool lock = false;
      for (const std::string& pat : options.locked_joint_patterns) lock = lock || jn.find(pat) != std::string::npos;
      if (!lock) controlled.push_back(jn);
    }
  }
  for (const auto& kv : y.locked) {
    const urdf::JointConstSharedPtr j = model->getJoint(kv.first);
    if (!j || !is_moving(*j)) return fail(cfg, "joint '" + kv.first + "'", "unknown-joint", "locked joint is not a moving joint of the URDF");
    if (!std::isfinite(kv.second)) return fail(cfg, "joint '" + kv.first + "'", "non-finite", "lock value");
  }
  std::map<std::string, int> body_of_link;  // body links only, for now
  const std::string root_link = model->getRoot()->name;
  Body base;
  base.link = root_link;
  base.kind = JointKind::kFreeFlyer;
  base.parent = -1;
  d.bodies.push_back(base);
  body_of_link[root_link] = 0;
  for (const std::string& jn : controlled) {
    Body b;
    const urdf::JointConstSharedPtr j = model->getJoint(jn);
    b.link = j->child_link_name;
    b.joint = jn;
    body_of_link[b.link] = static_cast<int>(d.bodies.size());
    d.bodies.push_back(b);
  }

  // Every link: its body and its placement in the body frame (walk up through fixed and locked joints).
  std::map<std::string, std::pair<int, Placement>> where;
  std::function<std::pair<int, Placement>(const std::string&)> locate = [&](const std::string& ln) -> std::pair<int, Placement> {
    auto it = where.find(ln);
    if (it != where.end()) return it->second;
    std::pair<int, Placement> res;
    auto b = body_of_link.find(ln);
    if (b != body_of_link.end()) {
      res = {b->second, Placement{}};
    } else {
      const urdf::LinkConstSharedPtr link = model->getLink(ln);
      const urdf::JointSharedPtr pj = link->parent_joint;
      double qlock = 0.0;
      auto lk = y.locked.find(pj->name);
      if (lk != y.locked.end()) qlock = lk->second;
      const auto up = locate(pj->parent_link_name);
      res = {up.first, compose(up.second, joint_placement(*pj, qlock))};
    }
    where[ln] = res;
    return res;
  };
  for (const std::string& ln : pre.link_order) locate(ln);

  // Joints: parent body, placement, axis, limits; order must be topological.
  for (size_t i = 1; i < d.bodies.size(); ++i) {
    Body& b = d.bodies[i];
    const urdf::JointConstSharedPtr j = model->getJoint(b.joint);
    const auto up = where[j->parent_link_name];
    if (up.first >= static_cast<int>(i))
      return fail(cfg, "joint '" + b.joint + "'", "joint-order",
                  "listed before the joint that moves its parent ('" + d.bodies[static_cast<size_t>(up.first)].joint + "'): list parents first");
    b.parent = up.first;
    b.placement = compose(up.second, placement_of(j->parent_to_joint_origin_transform));
    b.kind = j->type == urdf::Joint::PRISMATIC ? JointKind::kPrismatic : JointKind::kRevolute;
    const Eigen::Vector3d axis(j->axis.x, j->axis.y, j->axis.z);
    if (!(axis.norm() > 1e-9) || !axis.allFinite()) return fail(urdf_file, "joint '" + b.joint + "'", "joint-axis", "axis is zero");
    b.axis = axis.normalized();
    const double inf = std::numeric_limits<double>::infinity();
    if (j->type == urdf::Joint::CONTINUOUS) {
      b.lower = -inf;
      b.upper = inf;
    } else if (j->limits) {
      b.lower = j->limits->lower;
      b.upper = j->limits->upper;
    }
    if (j->limits) {
      b.velocity = j->limits->velocity;
      b.effort = j->limits->effort;
    }
  }

  // Merge inertias.
  for (const std::string& ln : pre.link_order) {
    auto li = link_inertia.find(ln);
    if (li == link_inertia.end()) continue;
    const auto& w = where[ln];
    merge_inertia(d.bodies[static_cast<size_t>(w.first)].inertia, li->second, w.second);
  }
  for (const Body& b : d.bodies) {
    if (!(b.inertia.mass > 0.0))
      return fail(urdf_file, "link '" + b.link + "'", "moving-link-inertia",
                  "moving link has no inertia (neither it nor any link fixed to it has an <inertial>)");
  }

  // Mesh collisions, carried to the body each link is merged into.
  for (const std::string& ln : pre.link_order) {
    const urdf::LinkConstSharedPtr link = model->getLink(ln);
    if (!link) continue;
    const auto& w = where[ln];
    for (const auto& col : link->collision_array) {
      if (!col || !col->geometry || col->geometry->type != urdf::Geometry::MESH) continue;
      const std::string file = static_cast<const urdf::Mesh*>(col->geometry.get())->filename;
      CollisionMesh cm;
      cm.link = ln;
      cm.mesh = fs::path(file).stem().string();
      cm.placement = compose(w.second, placement_of(col->origin));
      d.bodies[static_cast<size_t>(w.first)].collisions.push_back(cm);
    }
  }

  // Frames: every link, then the YAML frames.
  for (const std::string& ln : pre.link_order) {
    Frame f;
    f.name = ln;
    f.kind = FrameKind::kLink;
    f.body = where[ln].first;
    f.placement = where[ln].second;
    d.frames.push_back(f);
  }
  for (const std::string& rf : y.rsdf) {
    std::vector<ContactSurface> ss;
    r = load_rsdf(rf, ss);
    if (!r.ok) return r;
    for (ContactSurface& s : ss) {
      auto w = where.find(s.link);
      if (w == where.end()) return fail(rf, "surface '" + s.name + "'", "unknown-frame", "link '" + s.link + "' is not in the URDF");
      s.body = w->second.first;
      s.placement = compose(w->second.second, s.placement);
      d.surfaces.push_back(s);
    }
  }
  std::set<std::string> names(pre.link_order.begin(), pre.link_order.end());
  for (const YamlFrame& yf : y.frames) {
    const std::string what = "frame '" + yf.name + "'";
    bool kind_ok = false;
    Frame f;
    f.name = yf.name;
    f.kind = frame_kind(yf.kind, kind_ok);
    if (!kind_ok) return fail(cfg, what, "unknown-frame", "unknown kind '" + yf.kind + "'");
    if (!is_identifier(yf.name)) return fail(cfg, what, "unknown-frame", "frame names must be C++ identifiers");
    if (!names.insert(yf.name).second) return fail(cfg, what, "duplicate-frame", "name already used by a link or frame");
    if (!yf.surface.empty()) {
      int si = -1;
      for (size_t i = 0; i < d.surfaces.size(); ++i)
        if (d.surfaces[i].name == yf.surface) si = static_cast<int>(i);
      if (si < 0) return fail(cfg, what, "unknown-frame", "surface '" + yf.surface + "' is in no rsdf file");
      f.body = d.surfaces[static_cast<size_t>(si)].body;
      f.placement = compose(d.surfaces[static_cast<size_t>(si)].placement, yf.offset);
      f.surface = si;
    } else {
      auto w = where.find(yf.link);
      if (yf.link.empty() || w == where.end()) return fail(cfg, what, "unknown-frame", "link '" + yf.link + "' is not in the URDF");
      f.body = w->second.first;
      f.placement = compose(w->second.second, yf.offset);
    }
    d.frames.push_back(f);
  }
  for (const std::string& jn : pre.joint_order) {
    const urdf::JointConstSharedPtr j = model->getJoint(jn);
    if (j && is_moving(*j) && std::find(controlled.begin(), controlled.end(), jn) == controlled.end())
      d.locked_joints.push_back(jn);
  }
  out = std::move(d);
  return LoadResult{true, "", ""};
}

}  // namespace

double RobotDescription::total_mass() const {
  double m = 0.0;
  for (const Body& b : bodies) m += b.inertia.mass;
  return m;
}

int RobotDescription::find_frame(const std::string& n) const {
  for (size_t i = 0; i < frames.size(); ++i)
    if (frames[i].name == n) return static_cast<int>(i);
  return -1;
}

int RobotDescription::find_body(const std::string& link) const {
  for (size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].link == link) return static_cast<int>(i);
  return -1;
}

LoadResult load_robot(const std::string& yaml_file, RobotDescription& out, const LoadOptions& options) {
  YamlRobot y;
  LoadResult r = parse_yaml(yaml_file, y);
  if (!r.ok) return r;
  if (y.urdf.empty()) return fail(yaml_file, "file", "yaml-parse", "no 'urdf' key");
  return build(y.urdf, yaml_file, y, out, options);
}

LoadResult load_urdf(const std::string& urdf_file, const std::string& yaml_file, RobotDescription& out,
                     const LoadOptions& options) {
  YamlRobot y;
  if (!yaml_file.empty()) {
    LoadResult r = parse_yaml(yaml_file, y);
    if (!r.ok) return r;
  } else {
    y.name = fs::path(urdf_file).stem().string();
    for (char& c : y.name)
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return build(urdf_file, yaml_file, y, out, options);
}

}  // namespace cocarry::modelc

#include "toolchain/modelc/runtime_tables.hpp"

namespace cocarry::modelc {
namespace {

void put_matrix(const Eigen::Matrix3d& R, double (&out)[9]) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out[3 * i + j] = R(i, j);
}
void put_vector(const Eigen::Vector3d& p, double (&out)[3]) {
  for (int i = 0; i < 3; ++i) out[i] = p[i];
}

}  // namespace

model::FrameKind to_model_kind(FrameKind k) {
  switch (k) {
    case FrameKind::kLink: return model::FrameKind::kLink;
    case FrameKind::kForceSensor: return model::FrameKind::kForceSensor;
    case FrameKind::kImu: return model::FrameKind::kImu;
    case FrameKind::kFoot: return model::FrameKind::kFoot;
    case FrameKind::kHand: return model::FrameKind::kHand;
    case FrameKind::kGrasp: return model::FrameKind::kGrasp;
    case FrameKind::kOther: return model::FrameKind::kOther;
  }
  return model::FrameKind::kOther;
}

void make_tables(const RobotDescription& d, RuntimeTables& out) {
  out.bodies.clear();
  out.frames.clear();
  out.surfaces.clear();
  out.corners.clear();
  for (const Body& b : d.bodies) {
    model::BodyRecord r{};
    r.link = b.link.c_str();
    r.joint = b.joint.c_str();
    r.parent = b.parent;
    r.type = b.kind == JointKind::kFreeFlyer ? model::JointType::kFreeFlyer
             : b.kind == JointKind::kPrismatic ? model::JointType::kPrismatic
                                               : model::JointType::kRevolute;
    put_vector(b.axis, r.axis);
    put_matrix(b.placement.R, r.R);
    put_vector(b.placement.p, r.p);
    r.mass = b.inertia.mass;
    put_vector(b.inertia.com, r.com);
    const Eigen::Matrix3d& I = b.inertia.inertia_com;
    r.inertia[0] = I(0, 0);
    r.inertia[1] = I(1, 1);
    r.inertia[2] = I(2, 2);
    r.inertia[3] = 0.5 * (I(0, 1) + I(1, 0));
    r.inertia[4] = 0.5 * (I(0, 2) + I(2, 0));
    r.inertia[5] = 0.5 * (I(1, 2) + I(2, 1));
    r.lower = b.lower;
    r.upper = b.upper;
    r.velocity = b.velocity;
    r.effort = b.effort;
    out.bodies.push_back(r);
  }
  // Surface frames: the YAML frame that names the surface, else none (corners still listed).
  std::vector<int> surface_frame(d.surfaces.size(), -1);
  for (size_t i = 0; i < d.frames.size(); ++i) {
    const Frame& f = d.frames[i];
    model::FrameRecord r{};
    r.name = f.name.c_str();
    r.kind = to_model_kind(f.kind);
    r.body = f.body;
    put_matrix(f.placement.R, r.R);
    put_vector(f.placement.p, r.p);
    r.surface = f.surface;
    if (f.surface >= 0 && surface_frame[static_cast<size_t>(f.surface)] < 0)
      surface_frame[static_cast<size_t>(f.surface)] = static_cast<int>(i);
    out.frames.push_back(r);
  }
  for (size_t s = 0; s < d.surfaces.size(); ++s) {
    model::SurfaceRecord r{};
    r.name = d.surfaces[s].name.c_str();
    r.frame = surface_frame[s];
    r.gripper = d.surfaces[s].gripper;
    r.first_corner = static_cast<int>(out.corners.size());
    r.ncorners = static_cast<int>(d.surfaces[s].corners.size());
    for (const Eigen::Vector3d& c : d.surfaces[s].corners) {
      model::CornerRecord cr{};
      put_vector(c, cr.p);
      out.corners.push_back(cr);
    }
    out.surfaces.push_back(r);
  }
  out.tables.name = d.name.c_str();
  out.tables.nbodies = static_cast<int>(out.bodies.size());
  out.tables.bodies = out.bodies.data();
  out.tables.nframes = static_cast<int>(out.frames.size());
  out.tables.frames = out.frames.data();
  out.tables.nsurfaces = static_cast<int>(out.surfaces.size());
  out.tables.surfaces = out.surfaces.data();
  out.tables.ncorners = static_cast<int>(out.corners.size());
  out.tables.corners = out.corners.data();
}

}  // namespace cocarry::modelc

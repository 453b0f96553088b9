#include "sim/plant/multibody_builder.hpp"

#include <fstream>
#include <map>

namespace cocarry::sim {

btMatrix3x3 to_bt(const Eigen::Matrix3d& m) {
  return btMatrix3x3(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2));
}
Eigen::Matrix3d to_eigen(const btMatrix3x3& m) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m[i][j];
  return r;
}
btTransform to_bt(const Eigen::Isometry3d& t) { return btTransform(to_bt(Eigen::Matrix3d(t.linear())), to_bt(Eigen::Vector3d(t.translation()))); }
Eigen::Isometry3d to_eigen(const btTransform& t) {
  Eigen::Isometry3d r = Eigen::Isometry3d::Identity();
  r.linear() = to_eigen(t.getBasis());
  r.translation() = to_eigen(t.getOrigin());
  return r;
}

BuildOptions jvrc1_build_options() {
  BuildOptions o;
  o.convex_dir = default_model_dir() + "/convex/jvrc1";
  // rsdf/jvrc1/R_ANKLE_P_S.rsdf (L is the same): 0.20 x 0.08 m, centred below the ankle.
  const Eigen::Vector3d sole(0.030310330912470818, -0.001216750591993332, -0.10773589462041855);
  o.feet.push_back(FootBox{"R_ANKLE_P_S", sole, Eigen::Vector2d(0.20, 0.08), 0.03});
  o.feet.push_back(FootBox{"L_ANKLE_P_S", Eigen::Vector3d(sole.x(), -sole.y(), sole.z()), Eigen::Vector2d(0.20, 0.08), 0.03});
  o.body_contact_links = {"SHOULDER", "ELBOW", "WRIST", "WAIST_R", "PELVIS"};
  return o;
}

namespace {

bool read_hull_points(const std::string& path, std::vector<Eigen::Vector3d>& pts) {
  std::ifstream in(path);
  if (!in) return false;
  int dim = 0, n = 0, f = 0, e = 0;
  if (!(in >> dim >> n >> f >> e) || dim != 3 || n <= 0) return false;
  pts.resize(static_cast<std::size_t>(n));
  for (auto& p : pts)
    if (!(in >> p.x() >> p.y() >> p.z())) return false;
  return true;
}

// Principal frame at the centre of mass: identity rotation when the inertia is already diagonal.
Eigen::Isometry3d principal_frame(const BodyDesc& b, Eigen::Vector3d& diag) {
  Eigen::Isometry3d c = Eigen::Isometry3d::Identity();
  c.translation() = b.com;
  const Eigen::Matrix3d& I = b.inertia;
  const double off = std::abs(I(0, 1)) + std::abs(I(0, 2)) + std::abs(I(1, 2));
  if (off <= 1e-12 * I.trace()) {
    diag = I.diagonal();
    return c;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I);
  Eigen::Matrix3d R = es.eigenvectors();
  if (R.determinant() < 0) R.col(2) = -R.col(2);
  c.linear() = R;
  diag = es.eigenvalues();
  return c;
}

}  // namespace

MultibodyModel::~MultibodyModel() { remove_from_world(); }

void MultibodyModel::add_to(btMultiBodyDynamicsWorld& w) {
  world = &w;
  w.addMultiBody(body.get(), kGroupRobot, kGroupGround | kGroupObject);
  for (std::size_t i = 0; i < colliders.size(); ++i)
    w.addCollisionObject(colliders[i].get(), collider_group[i], collider_mask[i]);
  for (auto& l : limits) w.addMultiBodyConstraint(l.get());
}

void MultibodyModel::remove_from_world() {
  if (!world) return;
  for (auto& l : limits) world->removeMultiBodyConstraint(l.get());
  for (auto& c : colliders) world->removeCollisionObject(c.get());
  world->removeMultiBody(body.get());
  world = nullptr;
}

Eigen::Isometry3d MultibodyModel::body_pose(int b) const {
  return to_eigen(colliders[static_cast<std::size_t>(b)]->getWorldTransform()) *
         com_frame[static_cast<std::size_t>(b)].inverse();
}

void MultibodyModel::update_transforms() {
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  body->forwardKinematics(world_to_local, local_origin);
  body->updateCollisionObjectWorldTransforms(world_to_local, local_origin);
}

void MultibodyModel::set_state(const Eigen::VectorXd& q, const Eigen::VectorXd* v) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = q.head<3>();
  T.linear() = Eigen::Quaterniond(q(6), q(3), q(4), q(5)).normalized().toRotationMatrix();
  body->setBaseWorldTransform(to_bt(T * com_frame[0]));
  const int n = num_joints();
  for (int i = 0; i < n; ++i) body->setJointPos(i, q(7 + i));
  if (v) {
    const Eigen::Vector3d w = T.linear() * v->segment<3>(3);
    const Eigen::Vector3d vc = T.linear() * v->head<3>() + w.cross(T.linear() * com_frame[0].translation());
    body->setBaseVel(to_bt(vc));
    body->setBaseOmega(to_bt(w));
    for (int i = 0; i < n; ++i) body->setJointVel(i, (*v)(6 + i));
  } else {
    body->setBaseVel(btVector3(0, 0, 0));
    body->setBaseOmega(btVector3(0, 0, 0));
    for (int i = 0; i < n; ++i) body->setJointVel(i, 0);
  }
  update_transforms();
}

void MultibodyModel::get_state(Eigen::VectorXd& q, Eigen::VectorXd& v) const {
  const int n = num_joints();
  q.resize(7 + n);
  v.resize(6 + n);
  const Eigen::Isometry3d Tc = to_eigen(body->getBaseWorldTransform());
  const Eigen::Isometry3d T = Tc * com_frame[0].inverse();
  q.head<3>() = T.translation();
  const Eigen::Quaterniond qt(T.linear());
  q.segment<4>(3) << qt.x(), qt.y(), qt.z(), qt.w();
  const Eigen::Vector3d w = to_eigen(body->getBaseOmega());
  const Eigen::Vector3d vo = to_eigen(body->getBaseVel()) - w.cross(T.linear() * com_frame[0].translation());
  v.head<3>() = T.linear().transpose() * vo;
  v.segment<3>(3) = T.linear().transpose() * w;
  for (int i = 0; i < n; ++i) {
    q(7 + i) = body->getJointPos(i);
    v(6 + i) = body->getJointVel(i);
  }
}

bool build_multibody(const RobotDescription& desc, const BuildOptions& options, MultibodyModel& out,
                     std::string& error) {
  const int n = desc.num_joints();
  out.com_frame.resize(desc.bodies.size());
  std::vector<Eigen::Vector3d> diag(desc.bodies.size());
  for (std::size_t b = 0; b < desc.bodies.size(); ++b) out.com_frame[b] = principal_frame(desc.bodies[b], diag[b]);

  out.body = std::make_unique<btMultiBody>(n, desc.bodies[0].mass, to_bt(diag[0]), options.fixed_base, false);
  btMultiBody& mb = *out.body;
  for (int i = 0; i < n; ++i) {
    const std::size_t b = static_cast<std::size_t>(i + 1);
    const BodyDesc& d = desc.bodies[b];
    const std::size_t p = static_cast<std::size_t>(d.parent);
    const Eigen::Isometry3d& Cp = out.com_frame[p];
    const Eigen::Isometry3d& Cb = out.com_frame[b];
    // Orientation of this principal frame in the parent's at q = 0; Bullet wants parent -> this.
    const Eigen::Matrix3d R_pb = Cp.linear().transpose() * d.joint_origin.linear() * Cb.linear();
    const Eigen::Quaterniond rot_parent_to_this(R_pb.transpose());
    const Eigen::Vector3d pivot_in_parent = Cp.inverse() * d.joint_origin.translation();
    const Eigen::Vector3d com_from_pivot = Cb.linear().transpose() * Cb.translation();
    const Eigen::Vector3d axis = Cb.linear().transpose() * d.axis;
    mb.setupRevolute(i, d.mass, to_bt(diag[b]), d.parent - 1,
                     btQuaternion(rot_parent_to_this.x(), rot_parent_to_this.y(), rot_parent_to_this.z(), rot_parent_to_this.w()),
                     to_bt(axis), to_bt(pivot_in_parent), to_bt(com_from_pivot), true);
  }
  mb.finalizeMultiDof();
  mb.setLinearDamping(0);
  mb.setAngularDamping(0);
  mb.setHasSelfCollision(false);
  mb.setUseGyroTerm(true);
  mb.setCanSleep(false);
  mb.setMaxCoordinateVelocity(options.max_joint_velocity);

  std::map<std::string, std::vector<Eigen::Vector3d>> hulls;
  for (std::size_t b = 0; b < desc.bodies.size(); ++b) {
    const BodyDesc& d = desc.bodies[b];
    const Eigen::Isometry3d to_com = out.com_frame[b].inverse();
    auto compound = std::make_unique<btCompoundShape>(false, 1);
    bool has_geometry = false;
    bool body_contact = false;
    for (const auto& s : options.body_contact_links)
      if (d.name.find(s) != std::string::npos) body_contact = true;
    const FootBox* foot = nullptr;
    for (const auto& f : options.feet)
      if (f.body == d.name) foot = &f;
    if (options.collision_geometry && foot) {
      auto box = std::make_unique<btBoxShape>(btVector3(foot->size.x() / 2, foot->size.y() / 2, foot->thickness / 2));
      box->setMargin(options.margin);
      Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
      at.translation() = foot->sole_center + Eigen::Vector3d(0, 0, foot->thickness / 2);
      compound->addChildShape(to_bt(to_com * at), box.get());
      out.shapes.push_back(std::move(box));
      has_geometry = true;
    } else if (options.collision_geometry && !options.convex_dir.empty()) {
      for (const auto& c : d.collisions) {
        auto it = hulls.find(c.mesh);
        if (it == hulls.end()) {
          std::vector<Eigen::Vector3d> pts;
          if (!read_hull_points(options.convex_dir + "/" + c.mesh + "-ch.txt", pts)) {
            error = "cannot read convex hull '" + options.convex_dir + "/" + c.mesh + "-ch.txt'";
            return false;
          }
          it = hulls.emplace(c.mesh, std::move(pts)).first;
        }
        const Eigen::Isometry3d T = to_com * c.pose;  // mesh frame -> Bullet link frame
        if (options.hull_shapes) {
          auto hull = std::make_unique<btConvexHullShape>();
          for (const auto& p : it->second) hull->addPoint(to_bt(Eigen::Vector3d(T * p)), false);
          hull->recalcLocalAabb();
          hull->optimizeConvexHull();
          hull->setMargin(options.margin);
          compound->addChildShape(btTransform::getIdentity(), hull.get());
          out.shapes.push_back(std::move(hull));
        } else {
          Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
          for (const auto& p : it->second) {
            const Eigen::Vector3d x = T * p;
            lo = lo.cwiseMin(x);
            hi = hi.cwiseMax(x);
          }
          auto box = std::make_unique<btBoxShape>(to_bt(Eigen::Vector3d((hi - lo) / 2)));
          box->setMargin(options.margin);
          Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
          at.translation() = (hi + lo) / 2;
          compound->addChildShape(to_bt(at), box.get());
          out.shapes.push_back(std::move(box));
        }
        has_geometry = true;
      }
    }
    btCollisionShape* shape = compound.get();
    if (!has_geometry) {
      // A dummy collider: it never collides but puts the link in the solver's island.
      auto sphere = std::make_unique<btSphereShape>(0.005);
      shape = sphere.get();
      out.shapes.push_back(std::move(sphere));
    } else {
      out.shapes.push_back(std::move(compound));
    }
    auto col = std::make_unique<btMultiBodyLinkCollider>(&mb, static_cast<int>(b) - 1);
    col->setCollisionShape(shape);
    col->setFriction(options.friction);
    if (b == 0)
      mb.setBaseCollider(col.get());
    else
      mb.getLink(static_cast<int>(b) - 1).m_collider = col.get();
    out.colliders.push_back(std::move(col));
    int group = kGroupRobot | (body_contact ? kGroupBodyContact : 0);
    const bool touches_ground = foot != nullptr || !options.only_feet_touch_ground;
    int mask = has_geometry ? ((touches_ground ? kGroupGround : 0) | kGroupObject) : 0;
    out.collider_group.push_back(group);
    out.collider_mask.push_back(mask);
  }

  for (int i = 0; i < n; ++i) {
    const BodyDesc& d = desc.bodies[static_cast<std::size_t>(i + 1)];
    if (d.upper - d.lower < 1e8)
      out.limits.push_back(std::make_unique<btMultiBodyJointLimitConstraint>(&mb, i, d.lower, d.upper));
  }
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7 + n);
  q(6) = 1;
  out.set_state(q);
  return true;
}

}  // namespace cocarry::sim

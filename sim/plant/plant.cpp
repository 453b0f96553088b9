#include "sim/plant/plant.hpp"

namespace cocarry::sim {

const char* ft_site_name(int site) {
  switch (site) {
    case kFtRightFoot: return "rfoot";
    case kFtLeftFoot: return "lfoot";
    case kFtRightHand: return "rhand";
    case kFtLeftHand: return "lhand";
    default: return "?";
  }
}

std::unique_ptr<Plant> Plant::create(const RobotDescription& desc, const PlantSettings& settings,
                                     std::string& error) {
  std::unique_ptr<Plant> p(new Plant());
  p->desc_ = desc;
  p->settings_ = settings;
  p->config_ = std::make_unique<btDefaultCollisionConfiguration>();
  if (settings.plane_multipoint_iterations > 0)
    p->config_->setPlaneConvexMultipointIterations(settings.plane_multipoint_iterations, 3);
  p->dispatcher_ = std::make_unique<btCollisionDispatcher>(p->config_.get());
  p->broadphase_ = std::make_unique<btDbvtBroadphase>();
  p->solver_ = std::make_unique<btMultiBodyConstraintSolver>();
  p->world_ = std::make_unique<btMultiBodyDynamicsWorld>(p->dispatcher_.get(), p->broadphase_.get(),
                                                         p->solver_.get(), p->config_.get());
  btMultiBodyDynamicsWorld& w = *p->world_;
  w.setGravity(btVector3(0, 0, -settings.gravity));
  btContactSolverInfo& si = w.getSolverInfo();
  si.m_numIterations = settings.solver_iterations;
  si.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;
  if (settings.articulated_warmstart) si.m_solverMode |= SOLVER_USE_ARTICULATED_WARMSTARTING;
  si.m_erp = settings.contact_erp;
  si.m_erp2 = settings.contact_erp;
  si.m_leastSquaresResidualThreshold = settings.residual_threshold;
  si.m_timeStep = settings.dt;

  p->ground_shape_ = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0);
  btRigidBody::btRigidBodyConstructionInfo gi(0, nullptr, p->ground_shape_.get());
  p->ground_ = std::make_unique<btRigidBody>(gi);
  p->ground_->setFriction(settings.ground_friction);
  w.addRigidBody(p->ground_.get(), kGroupGround, btBroadphaseProxy::AllFilter);

  if (!build_multibody(desc, settings.build, p->robot_, error)) return nullptr;
  p->robot_.add_to(w);
  p->limit_active_.assign(p->robot_.limits.size(), true);
  if (settings.limit_activation_margin >= 0) p->update_limits();

  std::vector<double> vmax;
  for (int i = 1; i <= desc.num_joints(); ++i) {
    p->joint_names_.push_back(desc.bodies[static_cast<std::size_t>(i)].joint);
    vmax.push_back(desc.bodies[static_cast<std::size_t>(i)].velocity > 0 ? desc.bodies[static_cast<std::size_t>(i)].velocity : 10.0);
  }
  p->servos_ = std::make_unique<ServoBank>(p->joint_names_, vmax, settings.servo);

  for (int s = 0; s < kNumFt; ++s) {
    const FrameDesc* f = desc.frame(settings.ft_frames[static_cast<std::size_t>(s)]);
    if (!f) {
      error = "F/T sensor frame '" + settings.ft_frames[static_cast<std::size_t>(s)] + "' not in the URDF";
      return nullptr;
    }
    p->ft_body_[static_cast<std::size_t>(s)] = f->body;
    p->ft_pose_[static_cast<std::size_t>(s)] = f->pose;
  }
  const FrameDesc* imu = desc.frame(settings.imu_frame);
  if (!imu || imu->body != 0) {
    error = "IMU frame '" + settings.imu_frame + "' must be on the floating base";
    return nullptr;
  }
  p->imu_pose_ = imu->pose;
  p->rng_.seed(settings.noise.seed);
  // Constant biases, drawn once from the seed (sign per axis).
  std::uniform_int_distribution<int> sign(0, 1);
  for (auto& b : p->ft_bias_)
    for (int i = 0; i < 3; ++i) {
      b.f(i) = settings.noise.ft_force_bias * (sign(p->rng_) ? 1.0 : -1.0);
      b.n(i) = settings.noise.ft_torque_bias * (sign(p->rng_) ? 1.0 : -1.0);
    }
  const int n = desc.num_joints();
  p->q_.assign(static_cast<std::size_t>(n), 0.0);
  p->qd_ = p->q_;
  p->sensors_.q = p->q_;
  p->sensors_.qd = p->q_;
  p->sensors_.tau = p->q_;
  return p;
}

Plant::~Plant() {
  for (auto& a : attachments_)
    if (a.any()) world_->removeMultiBodyConstraint(a.any());
  for (std::size_t i = 0; i < robot_.limits.size(); ++i)
    if (!limit_active_[i]) world_->addMultiBodyConstraint(robot_.limits[i].get());  // remove_from_world removes all
  robot_.remove_from_world();
  if (world_ && ground_) world_->removeRigidBody(ground_.get());
}

void Plant::set_state(const Eigen::VectorXd& q) {
  robot_.set_state(q);
  std::vector<double> j(q.data() + 7, q.data() + q.size());
  servos_->set_reference(j);
  imu_has_prev_ = false;
  update_sensors();
}

void Plant::stand(const std::vector<double>& joints, double x, double y, double yaw) {
  const int n = num_joints();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7 + n);
  const Eigen::Quaterniond r(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  q.segment<4>(3) << r.x(), r.y(), r.z(), r.w();
  for (int i = 0; i < n && i < static_cast<int>(joints.size()); ++i) q(7 + i) = joints[static_cast<std::size_t>(i)];
  robot_.set_state(q);
  // Lowest sole over the configured foot boxes.
  double zmin = 1e9;
  for (const auto& f : settings_.build.feet) {
    for (std::size_t b = 0; b < desc_.bodies.size(); ++b)
      if (desc_.bodies[b].name == f.body) {
        const Eigen::Isometry3d T = robot_.body_pose(static_cast<int>(b));
        for (int cx = -1; cx <= 1; cx += 2)
          for (int cy = -1; cy <= 1; cy += 2) {
            const Eigen::Vector3d c = f.sole_center + Eigen::Vector3d(cx * f.size.x() / 2, cy * f.size.y() / 2, 0);
            zmin = std::min(zmin, (T * c).z());
          }
      }
  }
  if (zmin > 1e8) zmin = 0;
  q(0) = x;
  q(1) = y;
  q(2) = -zmin;
  set_state(q);
}

Eigen::Isometry3d Plant::frame_pose(const std::string& name) const {
  const FrameDesc* f = desc_.frame(name);
  if (!f) return Eigen::Isometry3d::Identity();
  return robot_.body_pose(f->body) * f->pose;
}

Eigen::Vector3d Plant::com() const {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (std::size_t b = 0; b < desc_.bodies.size(); ++b)
    c += desc_.bodies[b].mass * to_eigen(robot_.colliders[b]->getWorldTransform().getOrigin());
  return c / desc_.total_mass;
}

int Plant::attach(int body, btMultiBody* other, int other_link, const Eigen::Isometry3d& at_world, bool weld) {
  Attachment a;
  a.body = body;
  const Eigen::Isometry3d Ta = to_eigen(robot_.collider(body)->getWorldTransform());
  const Eigen::Isometry3d Tb = to_eigen(other_link < 0 ? other->getBaseWorldTransform()
                                                       : other->getLink(other_link).m_collider->getWorldTransform());
  a.frame_in_com = Ta.inverse() * at_world;
  const Eigen::Isometry3d in_b = Tb.inverse() * at_world;
  if (!weld) {
    a.point = std::make_unique<btMultiBodyPoint2Point>(robot_.body.get(), body - 1, other, other_link,
                                                       to_bt(Eigen::Vector3d(a.frame_in_com.translation())),
                                                       to_bt(Eigen::Vector3d(in_b.translation())));
    a.point->setMaxAppliedImpulse(1e4);
    world_->addMultiBodyConstraint(a.point.get());
    attachments_.push_back(std::move(a));
    return static_cast<int>(attachments_.size()) - 1;
  }
  a.c = std::make_unique<btMultiBodyFixedConstraint>(
      robot_.body.get(), body - 1, other, other_link, to_bt(Eigen::Vector3d(a.frame_in_com.translation())),
      to_bt(Eigen::Vector3d(in_b.translation())), to_bt(Eigen::Matrix3d(a.frame_in_com.linear())),
      to_bt(Eigen::Matrix3d(in_b.linear())));
  a.c->setMaxAppliedImpulse(1e4);
  world_->addMultiBodyConstraint(a.c.get());
  attachments_.push_back(std::move(a));
  return static_cast<int>(attachments_.size()) - 1;
}

void Plant::detach(int id) {
  if (id < 0 || id >= static_cast<int>(attachments_.size())) return;
  auto& a = attachments_[static_cast<std::size_t>(id)];
  if (!a.any()) return;
  world_->removeMultiBodyConstraint(a.any());
  a.c.reset();
  a.point.reset();
}

bool Plant::attached(int id) const {
  return id >= 0 && id < static_cast<int>(attachments_.size()) && attachments_[static_cast<std::size_t>(id)].any() != nullptr;
}

Eigen::Vector3d Plant::attachment_point(int id) const {
  if (!attached(id)) return Eigen::Vector3d::Zero();
  const Attachment& a = attachments_[static_cast<std::size_t>(id)];
  return (to_eigen(robot_.collider(a.body)->getWorldTransform()) * a.frame_in_com).translation();
}

void Plant::update_limits() {
  const double m = settings_.limit_activation_margin;
  for (std::size_t i = 0; i < robot_.limits.size(); ++i) {
    btMultiBodyJointLimitConstraint* c = robot_.limits[i].get();
    const int link = c->getLinkA();
    const BodyDesc& d = desc_.bodies[static_cast<std::size_t>(link + 1)];
    const double q = robot_.body->getJointPos(link);
    const bool near = q < d.lower + m || q > d.upper - m;
    if (near && !limit_active_[i]) world_->addMultiBodyConstraint(c);
    if (!near && limit_active_[i]) world_->removeMultiBodyConstraint(c);
    limit_active_[i] = near;
  }
}

void Plant::step() {
  if (settings_.limit_activation_margin >= 0) update_limits();
  btMultiBody& mb = *robot_.body;
  const int n = num_joints();
  for (int i = 0; i < n; ++i) {
    q_[static_cast<std::size_t>(i)] = mb.getJointPos(i);
    qd_[static_cast<std::size_t>(i)] = mb.getJointVel(i);
  }
  servos_->compute(q_, qd_, settings_.dt, tau_);
  for (int i = 0; i < n; ++i) mb.addJointTorque(i, tau_[static_cast<std::size_t>(i)]);
  for (auto& h : hooks_) h(*this);
  world_->stepSimulation(settings_.dt, 0, settings_.dt);
  t_ += settings_.dt;
  update_sensors();
}

void Plant::update_sensors() {
  const double dt = settings_.dt;
  btMultiBody& mb = *robot_.body;
  const int n = num_joints();
  SensorState& s = sensors_;
  s.t = t_;
  for (int i = 0; i < n; ++i) {
    s.q[static_cast<std::size_t>(i)] = servos_->encoder(mb.getJointPos(i));
    s.qd[static_cast<std::size_t>(i)] = mb.getJointVel(i);
    s.tau[static_cast<std::size_t>(i)] = tau_.empty() ? 0.0 : tau_[static_cast<std::size_t>(i)];
  }
  const NoiseSettings& ns = settings_.noise;
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (int k = 0; k < kNumFt; ++k) {
    const std::size_t kk = static_cast<std::size_t>(k);
    const int body = ft_body_[kk];
    const Eigen::Isometry3d S = robot_.body_pose(body) * ft_pose_[kk];
    Wrench w = contact_wrench_on(*world_, robot_.collider(body), S.translation(), dt);
    for (const auto& a : attachments_) {
      if (!a.any() || a.body != body) continue;
      const Eigen::Isometry3d F = to_eigen(robot_.collider(body)->getWorldTransform()) * a.frame_in_com;
      const Wrench c = a.c ? fixed_constraint_wrench_on_a(*a.c, F.translation(), F.linear(), S.translation(), dt)
                           : point_constraint_wrench_on_a(*a.point, F.translation(), S.translation(), dt);
      w.f += c.f;
      w.n += c.n;
    }
    ft_world_[kk] = w;
    Wrench m = to_sensor_frame(w, S);
    if (ns.ft_force_std > 0 || ns.ft_torque_std > 0 || ns.ft_force_bias > 0 || ns.ft_torque_bias > 0) {
      for (int i = 0; i < 3; ++i) {
        m.f(i) += ft_bias_[kk].f(i) + ns.ft_force_std * gauss(rng_);
        m.n(i) += ft_bias_[kk].n(i) + ns.ft_torque_std * gauss(rng_);
      }
    }
    s.ft[kk] = m;
  }
  // IMU at the pelvis: gyro = body rate, accelerometer = specific force (finite difference of the
  // sensor origin's velocity between steps), both in the IMU frame.
  const Eigen::Isometry3d T = robot_.body_pose(0) * imu_pose_;
  const Eigen::Vector3d w = to_eigen(mb.getBaseOmega());
  const Eigen::Vector3d p_com = to_eigen(mb.getBaseWorldTransform().getOrigin());
  const Eigen::Vector3d v = to_eigen(mb.getBaseVel()) + w.cross(T.translation() - p_com);
  const Eigen::Vector3d a = imu_has_prev_ ? Eigen::Vector3d((v - imu_prev_vel_) / dt) : Eigen::Vector3d::Zero();
  imu_prev_vel_ = v;
  imu_has_prev_ = true;
  s.gyro = T.linear().transpose() * w;
  s.accel = T.linear().transpose() * (a + Eigen::Vector3d(0, 0, settings_.gravity));
  if (ns.gyro_std > 0 || ns.accel_std > 0 || ns.gyro_bias > 0 || ns.accel_bias > 0)
    for (int i = 0; i < 3; ++i) {
      s.gyro(i) += ns.gyro_bias + ns.gyro_std * gauss(rng_);
      s.accel(i) += ns.accel_bias + ns.accel_std * gauss(rng_);
    }
}

}  // namespace cocarry::sim

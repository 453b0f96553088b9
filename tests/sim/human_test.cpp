// The simulated partner alone, against a rigid stand-in for the robot: a slider (one prismatic
// joint along x) carrying the object's mass, with a known damper b. Bullet integrates the
// slider; the checks are Newton's law along the rail and the behaviours' steady states.
#include <gtest/gtest.h>

#include <memory>

#include "sim/human/human_partner.hpp"
#include "sim/plant/multibody_builder.hpp"

using namespace cocarry::sim;

namespace {

class Slider {
 public:
  explicit Slider(double mass) : m_(mass) {
    config_ = std::make_unique<btDefaultCollisionConfiguration>();
    dispatcher_ = std::make_unique<btCollisionDispatcher>(config_.get());
    broadphase_ = std::make_unique<btDbvtBroadphase>();
    solver_ = std::make_unique<btMultiBodyConstraintSolver>();
    world_ = std::make_unique<btMultiBodyDynamicsWorld>(dispatcher_.get(), broadphase_.get(), solver_.get(), config_.get());
    world_->setGravity(btVector3(0, 0, -9.81));
    body_ = std::make_unique<btMultiBody>(1, 1.0, btVector3(1, 1, 1), true, false);
    body_->setupPrismatic(0, mass, btVector3(0.1, 0.1, 0.1), -1, btQuaternion::getIdentity(), btVector3(1, 0, 0),
                          btVector3(0, 0, 1.0), btVector3(0, 0, 0), true);
    body_->finalizeMultiDof();
    body_->setLinearDamping(0);
    body_->setAngularDamping(0);
    world_->addMultiBody(body_.get());
  }
  ~Slider() { world_->removeMultiBody(body_.get()); }
  double x() const { return body_->getJointPos(0); }
  double v() const { return body_->getJointVel(0); }
  Eigen::Isometry3d handle() const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = Eigen::Vector3d(x(), 0, 1.0);
    return t;
  }
  /// One 1 ms step with an external force along the rail (the rail takes the rest).
  void step(double fx) {
    body_->addJointTorque(0, fx);
    world_->stepSimulation(0.001, 0, 0.001);
  }
  double mass() const { return m_; }

 private:
  double m_;
  std::unique_ptr<btDefaultCollisionConfiguration> config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btMultiBodyConstraintSolver> solver_;
  std::unique_ptr<btMultiBodyDynamicsWorld> world_;
  std::unique_ptr<btMultiBody> body_;
};

}  // namespace

TEST(SimHuman, LeaderReproducesItsVelocityProfileAndLogsTheForceItApplies) {
  Slider s(10.0);
  const double b = 50.0;  // stand-in damping [N s/m]
  HumanSettings hs;
  hs.behaviour = HumanBehaviour::kLeader;
  hs.speed = 0.1;
  hs.start = 1.0;
  hs.pauses = {{13.0, 15.0}};  // Fig. 12
  HumanPartner h(hs);
  h.reset(s.handle());
  const double dt = 0.001;
  double impulse = 0, v0 = s.v();
  double f_steady = 0;
  int n_steady = 0;
  for (int k = 0; k < 20000; ++k) {
    const double t = k * dt;
    const Wrench w = h.update(t, dt, s.handle(), Eigen::Vector3d(s.v(), 0, 0), Eigen::Vector3d::Zero());
    const double f = w.f.x() - b * s.v();
    impulse += f * dt;
    s.step(f);
    const double tn = t + dt;
    if (tn > 6.0 && tn < 13.0) {
      EXPECT_NEAR(s.v(), 0.1, 0.001) << tn;
      f_steady += h.last_wrench().f.x();
      ++n_steady;
    }
    if (tn > 14.0 && tn < 15.0) {
      EXPECT_NEAR(s.v(), 0.0, 0.002) << tn;
    }
    if (tn > 17.5) {
      EXPECT_NEAR(s.v(), 0.1, 0.001) << tn;
    }
  }
  // Newton along the rail: the logged force (minus the damper) is what changed the momentum.
  EXPECT_NEAR(s.mass() * (s.v() - v0), impulse, 1e-6);
  // Steady walking: the logged pull equals the stand-in's damping force b v.
  EXPECT_NEAR(f_steady / n_steady, b * 0.1, 0.01 * b * 0.1);
  // Distance walked: 0.1 m/s for 1..13 s and 15..20 s minus ramps (0.2 s each at 0.5 m/s^2).
  EXPECT_NEAR(s.x(), 0.1 * 17.0 - 2 * 0.1 * 0.1, 0.01);
}

TEST(SimHuman, FollowerMovesWithDampingUnderAPush) {
  Slider s(10.0);
  HumanSettings hs;
  hs.behaviour = HumanBehaviour::kFollower;
  hs.follower_damping = 60.0;
  HumanPartner h(hs);
  h.reset(s.handle());
  const double push = 20.0;  // the robot stand-in pushes the object toward the partner
  for (int k = 0; k < 10000; ++k) {
    const Wrench w = h.update(k * 0.001, 0.001, s.handle(), Eigen::Vector3d(s.v(), 0, 0), Eigen::Vector3d::Zero());
    s.step(push + w.f.x());
  }
  EXPECT_NEAR(s.v(), push / hs.follower_damping, 0.01 * push / hs.follower_damping);
  EXPECT_NEAR(h.last_wrench().f.x(), -push, 0.01 * push);
  EXPECT_NEAR(h.hand_velocity().x(), s.v(), 1e-3);
}

TEST(SimHuman, ScriptedPullIsAppliedAndLogged) {
  Slider s(10.0);
  HumanSettings hs;
  hs.behaviour = HumanBehaviour::kScripted;
  hs.grip = false;
  hs.forces = {{1.0, 3.0, Eigen::Vector3d(150.0, 0, -500.0), 0.5}};  // Fig. 6: 150 N pull, vertical load
  HumanPartner h(hs);
  h.reset(s.handle());
  double impulse = 0;
  for (int k = 0; k < 4000; ++k) {
    const double t = k * 0.001;
    const Wrench w = h.update(t, 0.001, s.handle(), Eigen::Vector3d(s.v(), 0, 0), Eigen::Vector3d::Zero());
    if (t > 1.6 && t < 2.4) {
      EXPECT_DOUBLE_EQ(w.f.x(), 150.0);
      EXPECT_DOUBLE_EQ(w.f.z(), -500.0);
    }
    impulse += w.f.x() * 0.001;
    s.step(w.f.x());
  }
  // Trapezoid: 150 N for 2 s minus two 0.5 s ramps -> 150 * 1.5 N s.
  EXPECT_NEAR(impulse, 150.0 * 1.5, 0.5);
  EXPECT_NEAR(s.v(), impulse / 10.0, 1e-6);
}

TEST(SimHuman, HorizontalArmStiffnessAndDampingApplyAcrossOnlyTheVerticalKeepsItsOwn) {
  // A hand held still (hold): the handle displaced by (0.02, -0.04, 0.01) m and moving at
  // (0.1, 0.2, -0.3) m/s. Horizontal 250 N/m, 40 N s/m; vertical 1000 N/m, 60 N s/m:
  // f = K (x_h - x) + D (v_h - v) per axis, worked out by hand.
  HumanSettings hs;
  hs.behaviour = HumanBehaviour::kHold;
  hs.k_lin = 1000.0;
  hs.d_lin = 60.0;
  hs.k_horizontal = 250.0;
  hs.d_horizontal = 40.0;
  HumanPartner h(hs);
  Eigen::Isometry3d grip = Eigen::Isometry3d::Identity();
  grip.translation() = Eigen::Vector3d(1.0, 2.0, 0.8);
  h.reset(grip);
  Eigen::Isometry3d handle = grip;
  handle.translation() += Eigen::Vector3d(0.02, -0.04, 0.01);
  const Wrench w = h.update(0.0, 0.001, handle, Eigen::Vector3d(0.1, 0.2, -0.3), Eigen::Vector3d::Zero());
  EXPECT_NEAR(w.f.x(), -250.0 * 0.02 - 40.0 * 0.1, 1e-9);   // -9 N
  EXPECT_NEAR(w.f.y(), 250.0 * 0.04 - 40.0 * 0.2, 1e-9);    // +2 N
  EXPECT_NEAR(w.f.z(), -1000.0 * 0.01 + 60.0 * 0.3, 1e-9);  // +8 N
  // Unset, the horizontal axes take the vertical values (the isotropic arm of every other scenario).
  HumanSettings iso = hs;
  iso.k_horizontal = iso.d_horizontal = -1.0;
  HumanPartner g(iso);
  g.reset(grip);
  const Wrench v = g.update(0.0, 0.001, handle, Eigen::Vector3d(0.1, 0.2, -0.3), Eigen::Vector3d::Zero());
  EXPECT_NEAR(v.f.x(), -1000.0 * 0.02 - 60.0 * 0.1, 1e-9);
  EXPECT_NEAR(v.f.y(), 1000.0 * 0.04 - 60.0 * 0.2, 1e-9);
  EXPECT_NEAR(v.f.z(), -1000.0 * 0.01 + 60.0 * 0.3, 1e-9);
}

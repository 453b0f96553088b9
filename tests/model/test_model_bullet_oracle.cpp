// Independent oracle: Bullet's btMultiBody (Featherstone ABA, double precision), built here from
// the same front-end description, must give the same forward-dynamics accelerations as our
// qdd = M^-1 (tau - nle) at random states, joint torques and base wrenches.
//
// Bullet's conventions differ from ours: each link frame sits at the body's centre of mass on its
// principal axes, base velocities are the com velocity and angular velocity in the world, and its
// base "acceleration" output is the classical com acceleration and angular acceleration, in the
// world (btMultiBody::computeAccelerationsArticulatedBodyAlgorithmMultiDof). Gravity is applied as
// m g at every com (no world object).
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <memory>
#include <random>

#include "fw/model/algorithms.hpp"
#include "tests/model/random_state.hpp"
#include "toolchain/modelc/robot_description.hpp"
#include "toolchain/modelc/runtime_tables.hpp"

namespace cocarry::model {
namespace {

using RuntimeModel = Model<double, 64, 128>;
using RuntimeData = Data<double, 64, 128>;

btVector3 bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d eig(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }
btQuaternion bt_quat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

/// Principal axes (right-handed) and moments of a body's inertia about its com.
void principal(const Eigen::Matrix3d& I, Eigen::Matrix3d& Q, Eigen::Vector3d& moments) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I);
  Q = es.eigenvectors();
  if (Q.determinant() < 0) Q.col(0) = -Q.col(0);
  moments = es.eigenvalues();
}

class BulletOracle : public ::testing::Test {
 protected:
  void SetUp() override {
    const modelc::LoadResult r = modelc::load_robot(COCARRY_ROBOTS_DIR "/jvrc1.yaml", desc_);
    ASSERT_TRUE(r.ok) << r.error;
    modelc::make_tables(desc_, tables_);
    model_ = std::make_unique<RuntimeModel>();
    ASSERT_EQ(build_model(tables_.tables, *model_), Status::kOk);
    data_ = std::make_unique<RuntimeData>(*model_);
    build_bullet();
  }

  void build_bullet() {
    const int n = desc_.njoints();
    Q_.resize(static_cast<size_t>(n + 1));
    moments_.resize(static_cast<size_t>(n + 1));
    for (int b = 0; b <= n; ++b) principal(desc_.bodies[static_cast<size_t>(b)].inertia.inertia_com, Q_[static_cast<size_t>(b)], moments_[static_cast<size_t>(b)]);
    const auto& base = desc_.bodies[0];
    mb_ = std::make_unique<btMultiBody>(n, base.inertia.mass, bt(moments_[0]), false, false);
    for (int b = 1; b <= n; ++b) {
      const auto& body = desc_.bodies[static_cast<size_t>(b)];
      ASSERT_EQ(body.kind, modelc::JointKind::kRevolute);
      const auto& parent = desc_.bodies[static_cast<size_t>(body.parent)];
      const Eigen::Matrix3d& Qp = Q_[static_cast<size_t>(body.parent)];
      const Eigen::Matrix3d& Qi = Q_[static_cast<size_t>(b)];
      // v_this = A v_parent between the com frames at q = 0.
      const Eigen::Matrix3d A = Qi.transpose() * body.placement.R.transpose() * Qp;
      mb_->setupRevolute(b - 1, body.inertia.mass, bt(moments_[static_cast<size_t>(b)]), body.parent - 1, bt_quat(A),
                         bt(Qi.transpose() * body.axis), bt(Qp.transpose() * (body.placement.p - parent.inertia.com)),
                         bt(Qi.transpose() * body.inertia.com), true);
    }
    mb_->finalizeMultiDof();
    mb_->setLinearDamping(0);
    mb_->setAngularDamping(0);
    mb_->setUseGyroTerm(true);
    mb_->setMaxCoordinateVelocity(1e6);
  }

  /// Sets Bullet's state from our (q, v).
  void set_state(const RuntimeModel::ConfigVector& q, const RuntimeModel::TangentVector& v) {
    const Eigen::Matrix3d R0 = Eigen::Quaterniond(q[6], q[3], q[4], q[5]).toRotationMatrix();
    const Eigen::Vector3d c0 = desc_.bodies[0].inertia.com;
    mb_->setBasePos(bt(q.head<3>() + R0 * c0));
    mb_->setWorldToBaseRot(bt_quat((R0 * Q_[0]).transpose()));
    const Eigen::Vector3d w = v.segment<3>(3);
    mb_->setBaseVel(bt(R0 * (v.head<3>() + w.cross(c0))));
    mb_->setBaseOmega(bt(R0 * w));
    for (int j = 0; j < desc_.njoints(); ++j) {
      mb_->setJointPos(j, q[7 + j]);
      mb_->setJointVel(j, v[6 + j]);
    }
  }

  std::unique_ptr<btMultiBody> mb_;
  modelc::RobotDescription desc_;
  modelc::RuntimeTables tables_;
  std::unique_ptr<RuntimeModel> model_;
  std::unique_ptr<RuntimeData> data_;
  std::vector<Eigen::Matrix3d> Q_;
  std::vector<Eigen::Vector3d> moments_;
};

TEST_F(BulletOracle, ForwardDynamicsMatchesMinvTauMinusNle) {
  std::mt19937 rng(2024);
  const int nv = model_->nv, n = desc_.njoints();
  btAlignedObjectArray<btScalar> scratch_r;
  btAlignedObjectArray<btVector3> scratch_v;
  btAlignedObjectArray<btMatrix3x3> scratch_m;
  double worst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const auto q = testing::random_configuration(*model_, rng);
    const auto v = testing::random_tangent(*model_, rng, 1.0);
    RuntimeModel::TangentVector tau = testing::random_tangent(*model_, rng, 20.0);
    // Ours: qdd = M^-1 (tau - nle).
    const Eigen::MatrixXd M = crba(*model_, *data_, q).topLeftCorner(nv, nv);
    const Eigen::VectorXd nle = nonlinear_effects(*model_, *data_, q, v).head(nv);
    const Eigen::VectorXd qdd = M.llt().solve(tau.head(nv) - nle);

    // Bullet: same state, same generalized forces (base wrench moved to the com, world frame).
    set_state(q, v);
    mb_->clearForcesAndTorques();
    const Eigen::Matrix3d R0 = Eigen::Quaterniond(q[6], q[3], q[4], q[5]).toRotationMatrix();
    const Eigen::Vector3d c0 = desc_.bodies[0].inertia.com;
    const Eigen::Vector3d f0 = tau.head<3>(), n0 = tau.segment<3>(3);
    const Eigen::Vector3d g(0, 0, -9.81);
    mb_->addBaseForce(bt(R0 * f0 + desc_.bodies[0].inertia.mass * g));
    mb_->addBaseTorque(bt(R0 * (n0 - c0.cross(f0))));
    for (int j = 0; j < n; ++j) {
      mb_->addJointTorque(j, tau[6 + j]);
      mb_->addLinkForce(j, bt(desc_.bodies[static_cast<size_t>(j + 1)].inertia.mass * g));
    }
    const double dt = 1.0;  // velocities += dt * accelerations: read the accelerations back exactly
    const Eigen::Vector3d vc_before = eig(mb_->getBaseVel()), w_before = eig(mb_->getBaseOmega());
    mb_->computeAccelerationsArticulatedBodyAlgorithmMultiDof(dt, scratch_r, scratch_v, scratch_m, false, false, false);
    const Eigen::Vector3d acc_com_bullet = (eig(mb_->getBaseVel()) - vc_before) / dt;
    const Eigen::Vector3d alpha_bullet = (eig(mb_->getBaseOmega()) - w_before) / dt;

    // Our base acceleration as Bullet reports it: classical com acceleration and angular acceleration, world.
    const Eigen::Vector3d w = v.segment<3>(3), vb = v.head<3>();
    const Eigen::Vector3d ab = qdd.head<3>(), alb = qdd.segment<3>(3);
    const Eigen::Vector3d acc_com = R0 * (w.cross(vb + w.cross(c0)) + ab + alb.cross(c0));
    const Eigen::Vector3d alpha = R0 * alb;
    Eigen::VectorXd ours(nv), theirs(nv);
    ours << acc_com, alpha, qdd.tail(n);
    theirs.head<3>() = acc_com_bullet;
    theirs.segment<3>(3) = alpha_bullet;
    for (int j = 0; j < n; ++j) theirs[6 + j] = (mb_->getJointVel(j) - v[6 + j]) / dt;
    const double rel = (ours - theirs).norm() / theirs.norm();
    worst = std::max(worst, rel);
    EXPECT_LT(rel, 1e-8) << "trial " << trial << "\nours   " << ours.transpose() << "\nbullet " << theirs.transpose();
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
  std::printf("Bullet oracle: worst relative error over 20 random states %.3g\n", worst);
}

}  // namespace
}  // namespace cocarry::model

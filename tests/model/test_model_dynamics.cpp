// Internal consistency of the rigid-body algorithms on the generated robots (JVRC-1, HRP-4C) at
// random states: CRBA vs RNEA columns, nle vs RNEA, gravity (subtree moments) vs RNEA, kinetic
// energy vs body velocities, Jacobians / CoM Jacobian / Jdot*qdot vs central finite differences
// of forward kinematics along q (+) v t, mass matrix SPD, URDF mass.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <memory>
#include <random>
#include <string>

#include "cocarry/model/hrp4c_model.hpp"
#include "cocarry/model/jvrc1_model.hpp"
#include "fw/model/algorithms.hpp"
#include "tests/model/random_state.hpp"

namespace cocarry::model {
namespace {

using testing::log3;
using testing::random_configuration;
using testing::random_tangent;
using testing::rel_error;

struct Jvrc1 {
  using M = Model<double, jvrc1::kNbodies, jvrc1::kNframes>;
  static const RobotTables& tables() { return jvrc1::kTables; }
  static constexpr double kMass = 62.4;  // models/README.md
};
struct Hrp4c {
  using M = Model<double, hrp4c::kNbodies, hrp4c::kNframes>;
  static const RobotTables& tables() { return hrp4c::kTables; }
  static constexpr double kMass = 42.7721167;  // sum of the URDF's <mass> values
};

template <typename Robot>
class ModelDynamics : public ::testing::Test {
 protected:
  using ModelT = typename Robot::M;
  using DataT = Data<double, ModelT::kMaxBodies, ModelT::kMaxFrames>;
  using Q = typename ModelT::ConfigVector;
  using V = typename ModelT::TangentVector;

  void SetUp() override {
    model_ = std::make_unique<ModelT>();
    ASSERT_EQ(build_model(Robot::tables(), *model_), Status::kOk);
    data_ = std::make_unique<DataT>(*model_);
  }
  const ModelT& m() const { return *model_; }
  DataT& d() { return *data_; }

  Q step(const Q& q, const V& v, double t) {
    Q out;
    integrate(m(), q, V(v * t), out);
    return out;
  }

  std::unique_ptr<ModelT> model_;
  std::unique_ptr<DataT> data_;
  std::mt19937 rng_{12345};
};

using Robots = ::testing::Types<Jvrc1, Hrp4c>;
TYPED_TEST_SUITE(ModelDynamics, Robots);

TYPED_TEST(ModelDynamics, TotalMassMatchesUrdf) {
  EXPECT_NEAR(this->m().total_mass, TypeParam::kMass, 1e-6);
  const auto q = random_configuration(this->m(), this->rng_);
  center_of_mass(this->m(), this->d(), q);
  EXPECT_NEAR(this->d().mass, TypeParam::kMass, 1e-6);
}

TYPED_TEST(ModelDynamics, CrbaColumnsEqualRneaDifferences) {
  using V = typename TestFixture::V;
  for (int trial = 0; trial < 5; ++trial) {
    const auto q = random_configuration(this->m(), this->rng_);
    const auto M = crba(this->m(), this->d(), q);
    const V zero = V::Zero();
    const V bias = rnea(this->m(), this->d(), q, zero, zero);
    for (int i = 0; i < this->m().nv; ++i) {
      V e = V::Zero();
      e[i] = 1.0;
      const V col = rnea(this->m(), this->d(), q, zero, e) - bias;
      ASSERT_LT(rel_error(M.col(i), col), 1e-12) << "column " << i;
    }
  }
}

TYPED_TEST(ModelDynamics, MassMatrixIsSymmetricPositiveDefinite) {
  for (int trial = 0; trial < 5; ++trial) {
    const auto q = random_configuration(this->m(), this->rng_);
    const Eigen::MatrixXd M = crba(this->m(), this->d(), q);
    EXPECT_LT((M - M.transpose()).norm(), 1e-12 * M.norm());
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(M);
    EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
    EXPECT_NEAR(M(0, 0), TypeParam::kMass, 1e-9);  // the base block carries the total mass
  }
}

TYPED_TEST(ModelDynamics, NonlinearEffectsEqualRneaAtZeroAcceleration) {
  using V = typename TestFixture::V;
  for (int trial = 0; trial < 5; ++trial) {
    const auto q = random_configuration(this->m(), this->rng_);
    const V v = random_tangent(this->m(), this->rng_, 2.0);
    const V nle = nonlinear_effects(this->m(), this->d(), q, v);
    const V tau = rnea(this->m(), this->d(), q, v, V::Zero());
    EXPECT_LT(rel_error(nle, tau), 1e-12);
  }
}

TYPED_TEST(ModelDynamics, GravityFromSubtreesEqualsRnea) {
  using V = typename TestFixture::V;
  for (int trial = 0; trial < 5; ++trial) {
    const auto q = random_configuration(this->m(), this->rng_);
    const V g = gravity_torques(this->m(), this->d(), q);
    const V tau = rnea(this->m(), this->d(), q, V::Zero(), V::Zero());
    EXPECT_LT(rel_error(g, tau), 1e-12);
    // Physics: the base must be held up by m g along world z.
    const Eigen::Vector3d f_world = this->d().oR[0] * g.template head<3>();
    EXPECT_NEAR(f_world.z(), 9.81 * TypeParam::kMass, 1e-9);
    EXPECT_NEAR(f_world.head<2>().norm(), 0.0, 1e-9);
  }
}

TYPED_TEST(ModelDynamics, KineticEnergyMatchesBodySum) {
  using V = typename TestFixture::V;
  for (int trial = 0; trial < 5; ++trial) {
    const auto q = random_configuration(this->m(), this->rng_);
    const V v = random_tangent(this->m(), this->rng_);
    const Eigen::MatrixXd M = crba(this->m(), this->d(), q);
    const double T = 0.5 * v.head(this->m().nv).dot(M * v.head(this->m().nv));
    forward_kinematics(this->m(), this->d(), q, v);
    double sum = 0.0;
    for (int b = 0; b < this->m().nbodies; ++b) {
      // Body b: com velocity and rotational energy about the com (independent of CRBA's composites).
      const Eigen::Vector3d c = this->m().com_local[b];
      const Eigen::Vector3d vc = this->d().v[b] + this->d().w[b].cross(c);
      const Eigen::Matrix3d Ic = this->m().inertia_origin[b] -
                                 this->m().mass[b] * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
      sum += 0.5 * this->m().mass[b] * vc.squaredNorm() + 0.5 * this->d().w[b].dot(Ic * this->d().w[b]);
    }
    EXPECT_NEAR(T, sum, 1e-10 * std::max(1.0, sum));
  }
}

TYPED_TEST(ModelDynamics, FrameJacobiansMatchFiniteDifferences) {
  using V = typename TestFixture::V;
  using J6 = typename TestFixture::DataT::Matrix6xNv;
  const double h = 1e-6;
  for (int trial = 0; trial < 3; ++trial) {
    const auto q = random_configuration(this->m(), this->rng_);
    for (int f = 0; f < this->m().nframes; f += 7) {
      forward_kinematics(this->m(), this->d(), q);
      J6 Jw, Jl;
      frame_jacobian(this->m(), this->d(), f, ReferenceFrame::kWorldAligned, Jw);
      frame_jacobian(this->m(), this->d(), f, ReferenceFrame::kLocal, Jl);
      const Eigen::Matrix3d R = this->d().oRf[f];
      for (int k = 0; k < this->m().nv; ++k) {
        V e = V::Zero();
        e[k] = 1.0;
        forward_kinematics(this->m(), this->d(), this->step(q, e, h));
        update_frame_placement(this->m(), this->d(), f);
        const Eigen::Vector3d pp = this->d().opf[f];
        const Eigen::Matrix3d Rp = this->d().oRf[f];
        forward_kinematics(this->m(), this->d(), this->step(q, e, -h));
        update_frame_placement(this->m(), this->d(), f);
        const Eigen::Vector3d lin = (pp - this->d().opf[f]) / (2 * h);
        const Eigen::Vector3d ang = log3(Rp * this->d().oRf[f].transpose()) / (2 * h);
        ASSERT_LT((Jw.col(k).template head<3>() - lin).norm(), 1e-6) << "frame " << f << " column " << k;
        ASSERT_LT((Jw.col(k).template tail<3>() - ang).norm(), 1e-6) << "frame " << f << " column " << k;
        ASSERT_LT((Jl.col(k).template head<3>() - R.transpose() * lin).norm(), 1e-6);
        ASSERT_LT((Jl.col(k).template tail<3>() - R.transpose() * ang).norm(), 1e-6);
      }
    }
  }
}

TYPED_TEST(ModelDynamics, JointJacobiansGiveFrameVelocities) {
  using V = typename TestFixture::V;
  using J6 = typename TestFixture::DataT::Matrix6xNv;
  const auto q = random_configuration(this->m(), this->rng_);
  const V v = random_tangent(this->m(), this->rng_);
  const J6 J0 = compute_joint_jacobians(this->m(), this->d(), q);
  forward_kinematics(this->m(), this->d(), q, v);
  for (int b = 0; b < this->m().nbodies; ++b) {
    // Spatial velocity at the world origin from the columns of the body's ancestors.
    Eigen::Matrix<double, 6, 1> s = J0.template leftCols<6>() * v.template head<6>();
    for (int j = b; j > 0; j = this->m().parent[j]) s += J0.col(5 + j) * v[5 + j];
    const Eigen::Vector3d w = this->d().oR[b] * this->d().w[b];
    const Eigen::Vector3d vo = this->d().oR[b] * this->d().v[b];  // velocity of the body origin
    EXPECT_LT((s.template tail<3>() - w).norm(), 1e-12);
    EXPECT_LT((s.template head<3>() + s.template tail<3>().cross(this->d().op[b]) - vo).norm(), 1e-12);
  }
}

TYPED_TEST(ModelDynamics, BiasAccelerationMatchesFiniteDifferenceOfJv) {
  using V = typename TestFixture::V;
  using J6 = typename TestFixture::DataT::Matrix6xNv;
  const double h = 1e-5;
  for (int trial = 0; trial < 3; ++trial) {
    const auto q = random_configuration(this->m(), this->rng_);
    const V v = random_tangent(this->m(), this->rng_);
    for (int f = 0; f < this->m().nframes; f += 5) {
      forward_kinematics(this->m(), this->d(), q, v);
      const Eigen::Matrix<double, 6, 1> bw = frame_bias_acceleration(this->m(), this->d(), f, ReferenceFrame::kWorldAligned);
      const Eigen::Matrix<double, 6, 1> bl = frame_bias_acceleration(this->m(), this->d(), f, ReferenceFrame::kLocal);
      update_frame_placement(this->m(), this->d(), f);
      const Eigen::Matrix3d R = this->d().oRf[f];
      J6 J;
      forward_kinematics(this->m(), this->d(), this->step(q, v, h));
      frame_jacobian(this->m(), this->d(), f, ReferenceFrame::kWorldAligned, J);
      const Eigen::Matrix<double, 6, 1> vp = J.leftCols(this->m().nv) * v.head(this->m().nv);
      forward_kinematics(this->m(), this->d(), this->step(q, v, -h));
      frame_jacobian(this->m(), this->d(), f, ReferenceFrame::kWorldAligned, J);
      const Eigen::Matrix<double, 6, 1> vm = J.leftCols(this->m().nv) * v.head(this->m().nv);
      const Eigen::Matrix<double, 6, 1> fd = (vp - vm) / (2 * h);
      ASSERT_LT((bw - fd).norm(), 1e-6 * std::max(1.0, fd.norm())) << "frame " << f;
      ASSERT_LT((bl.template head<3>() - R.transpose() * bw.template head<3>()).norm(), 1e-12);
      ASSERT_LT((bl.template tail<3>() - R.transpose() * bw.template tail<3>()).norm(), 1e-12);
    }
  }
}

TYPED_TEST(ModelDynamics, ComJacobianAndVelocityMatchFiniteDifferences) {
  using V = typename TestFixture::V;
  const double h = 1e-6;
  const auto q = random_configuration(this->m(), this->rng_);
  const V v = random_tangent(this->m(), this->rng_);
  const Eigen::MatrixXd Jc = com_jacobian(this->m(), this->d(), q).leftCols(this->m().nv);
  for (int k = 0; k < this->m().nv; ++k) {
    V e = V::Zero();
    e[k] = 1.0;
    const Eigen::Vector3d cp = center_of_mass(this->m(), this->d(), this->step(q, e, h));
    const Eigen::Vector3d cm = center_of_mass(this->m(), this->d(), this->step(q, e, -h));
    ASSERT_LT((Jc.col(k) - (cp - cm) / (2 * h)).norm(), 1e-7) << "column " << k;
  }
  center_of_mass(this->m(), this->d(), q, v);
  EXPECT_LT((this->d().vcom - Jc * v.head(this->m().nv)).norm(), 1e-12);
}

TYPED_TEST(ModelDynamics, IntegrateKeepsUnitQuaternionAndMatchesTwist) {
  using V = typename TestFixture::V;
  const auto q = random_configuration(this->m(), this->rng_);
  const V v = random_tangent(this->m(), this->rng_, 3.0);
  const auto q1 = this->step(q, v, 1.0);
  EXPECT_NEAR(q1.template segment<4>(3).norm(), 1.0, 1e-14);
  for (int j = 7; j < this->m().nq; ++j) EXPECT_DOUBLE_EQ(q1[j], q[j] + v[j - 1]);
  // q (+) v t is the flow of a constant body twist: the base velocity at q(t) stays v.
  const double h = 1e-6;
  const auto qp = this->step(q1, v, h), qm = this->step(q1, v, -h);
  const Eigen::Quaterniond Qp(qp[6], qp[3], qp[4], qp[5]), Qm(qm[6], qm[3], qm[4], qm[5]), Q1(q1[6], q1[3], q1[4], q1[5]);
  const Eigen::Vector3d w_body = log3((Qm.toRotationMatrix().transpose() * Qp.toRotationMatrix())) / (2 * h);
  const Eigen::Vector3d v_body = Q1.toRotationMatrix().transpose() * (qp.template head<3>() - qm.template head<3>()) / (2 * h);
  EXPECT_LT((w_body - v.template segment<3>(3)).norm(), 1e-6);
  EXPECT_LT((v_body - v.template head<3>()).norm(), 1e-6);
}

TYPED_TEST(ModelDynamics, FloatAgreesWithDouble) {
  using MF = Model<float, TypeParam::M::kMaxBodies, TypeParam::M::kMaxFrames>;
  using DF = Data<float, TypeParam::M::kMaxBodies, TypeParam::M::kMaxFrames>;
  auto mf = std::make_unique<MF>();
  ASSERT_EQ(build_model(TypeParam::tables(), *mf), Status::kOk);
  auto df = std::make_unique<DF>(*mf);
  const auto q = random_configuration(this->m(), this->rng_);
  const auto v = random_tangent(this->m(), this->rng_);
  const typename MF::ConfigVector qf = q.template cast<float>();
  const typename MF::TangentVector vf = v.template cast<float>();
  const Eigen::MatrixXd M = crba(this->m(), this->d(), q);
  const Eigen::MatrixXd Mf = crba(*mf, *df, qf).template cast<double>();
  EXPECT_LT((M - Mf).norm() / M.norm(), 1e-5);
  const Eigen::VectorXd nle = nonlinear_effects(this->m(), this->d(), q, v);
  const Eigen::VectorXd nlef = nonlinear_effects(*mf, *df, qf, vf).template cast<double>();
  EXPECT_LT((nle - nlef).norm() / nle.norm(), 1e-5);
}

TYPED_TEST(ModelDynamics, CheckStateRejectsBadInput) {
  using V = typename TestFixture::V;
  auto q = random_configuration(this->m(), this->rng_);
  V v = random_tangent(this->m(), this->rng_);
  EXPECT_EQ(check_state(this->m(), q, v), Status::kOk);
  v[this->m().nv - 1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(check_state(this->m(), q, v), Status::kInvalidInput);
  v[this->m().nv - 1] = 0.0;
  q[7] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(check_state(this->m(), q, v), Status::kInvalidInput);
  q[7] = 0.0;
  q[6] = 2.0;  // not a unit quaternion
  EXPECT_EQ(check_state(this->m(), q, v), Status::kInvalidInput);
}

TEST(ModelBuild, RefusesTablesAboveCapacityAndLeavesModelUntouched) {
  auto small = std::make_unique<Model<double, 8, 8>>();
  small->nbodies = 3;
  EXPECT_EQ(build_model(jvrc1::kTables, *small), Status::kCapacityExceeded);
  EXPECT_EQ(small->nbodies, 3);
}

TEST(ModelBuild, RefusesBadTables) {
  BodyRecord bodies[2] = {jvrc1::kBodies[0], jvrc1::kBodies[1]};
  RobotTables t = jvrc1::kTables;
  t.nbodies = 2;
  t.bodies = bodies;
  t.nframes = 0;
  auto m = std::make_unique<Model<double, 4, 4>>();
  EXPECT_EQ(build_model(t, *m), Status::kOk);
  bodies[1].mass = -1.0;
  EXPECT_EQ(build_model(t, *m), Status::kInvalidInput);
  bodies[1].mass = 1.0;
  bodies[1].parent = 1;  // a body cannot be its own parent
  EXPECT_EQ(build_model(t, *m), Status::kInvalidInput);
  bodies[1].parent = 0;
  bodies[1].p[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(build_model(t, *m), Status::kInvalidInput);
}

TEST(ModelTables, ConstexprLookupByName) {
  static_assert(find_frame(jvrc1::kTables, "RightFoot") == jvrc1::frames::kRightFoot);
  static_assert(find_frame(jvrc1::kTables, "NoSuchFrame") == -1);
  static_assert(find_joint(jvrc1::kTables, "R_HIP_P") == 0);
  static_assert(find_joint(jvrc1::kTables, "L_WRIST_Y") == 31);
  static_assert(jvrc1::kNq == 39 && jvrc1::kNv == 38 && jvrc1::kNjoints == 32);
  // The same lookups at run time (names from a runtime buffer, so nothing is folded): every frame
  // and joint of the tables is found at its own index, and a name that differs in its last
  // character or has one more is not found there.
  const RobotTables& t = jvrc1::kTables;
  for (int f = 0; f < t.nframes; ++f) {
    const std::string name = t.frames[f].name;
    const int found = find_frame(t, name.c_str());
    ASSERT_GE(found, 0) << name;
    EXPECT_EQ(std::string(t.frames[found].name), name);  // first entry of that name
    EXPECT_LE(found, f);
  }
  for (int j = 0; j < jvrc1::kNjoints; ++j) {
    const std::string name = t.bodies[j + 1].joint;
    EXPECT_EQ(find_joint(t, name.c_str()), j) << name;
    std::string other = name;
    other.back() = other.back() == 'X' ? 'Y' : 'X';
    EXPECT_NE(find_joint(t, other.c_str()), j) << other;
    EXPECT_EQ(find_joint(t, (name + "_").c_str()), -1) << name << "_";
  }
  EXPECT_EQ(find_frame(t, std::string("RightFoo").c_str()), -1);
  EXPECT_EQ(find_frame(t, std::string("RightFoott").c_str()), -1);
  EXPECT_EQ(find_frame(t, std::string("").c_str()), -1);
  EXPECT_EQ(std::string(t.frames[find_frame(t, std::string("RightFoot").c_str())].name), "RightFoot");
}

}  // namespace
}  // namespace cocarry::model

// The general path of the algorithms (prismatic and continuous joints, oblique axes, rotated joint
// origins), which the generated robots never take (all their joints are revolute about +x/+y/+z
// with unrotated origins): a run-time model of tests/model/data/general_joints.urdf, checked with
// the same physics and finite-difference identities as test_model_dynamics.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <memory>
#include <random>

#include "fw/model/algorithms.hpp"
#include "tests/model/random_state.hpp"
#include "toolchain/modelc/robot_description.hpp"
#include "toolchain/modelc/runtime_tables.hpp"

namespace cocarry::model {
namespace {

using M = Model<double, 8, 16>;
using D = Data<double, 8, 16>;

class GeneralJoints : public ::testing::Test {
 protected:
  void SetUp() override {
    const modelc::LoadResult r = modelc::load_urdf(COCARRY_MODEL_TEST_DATA "/general_joints.urdf", "", desc_);
    ASSERT_TRUE(r.ok) << r.error;
    modelc::make_tables(desc_, tables_);
    ASSERT_EQ(build_model(tables_.tables, m_), Status::kOk);
    d_ = std::make_unique<D>(m_);
  }
  M::ConfigVector step(const M::ConfigVector& q, const M::TangentVector& v, double t) {
    M::ConfigVector out;
    integrate(m_, q, M::TangentVector(v * t), out);
    return out;
  }
  modelc::RobotDescription desc_;
  modelc::RuntimeTables tables_;
  M m_;
  std::unique_ptr<D> d_;
  std::mt19937 rng_{99};
};

TEST_F(GeneralJoints, TakesTheGeneralPath) {
  ASSERT_EQ(m_.njoints, 3);
  EXPECT_EQ(m_.type[1], JointType::kPrismatic);
  EXPECT_EQ(m_.axis_code[2], -1);  // oblique axis
  EXPECT_FALSE(m_.placement_identity[1]);
  EXPECT_TRUE(std::isinf(m_.upper[2]));  // continuous: no position limit
}

TEST_F(GeneralJoints, CrbaRneaGravityAndEnergyAgree) {
  for (int trial = 0; trial < 10; ++trial) {
    const auto q = testing::random_configuration(m_, rng_);
    const auto v = testing::random_tangent(m_, rng_);
    const Eigen::MatrixXd Mm = crba(m_, *d_, q).topLeftCorner(m_.nv, m_.nv);
    const M::TangentVector zero = M::TangentVector::Zero();
    const M::TangentVector bias = rnea(m_, *d_, q, zero, zero);
    for (int i = 0; i < m_.nv; ++i) {
      M::TangentVector e = zero;
      e[i] = 1.0;
      const M::TangentVector col = rnea(m_, *d_, q, zero, e) - bias;
      for (int r = 0; r < m_.nv; ++r) ASSERT_NEAR(Mm(r, i), col[r], 1e-12) << "row " << r << " column " << i;
    }
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Mm).eigenvalues().minCoeff(), 0.0);
    EXPECT_LT((gravity_torques(m_, *d_, q) - bias).head(m_.nv).norm(), 1e-12);
    const M::TangentVector nle = nonlinear_effects(m_, *d_, q, v);
    EXPECT_LT((nle - rnea(m_, *d_, q, v, zero)).head(m_.nv).norm(), 1e-12);
    forward_kinematics(m_, *d_, q, v);
    double T = 0.0;
    for (int b = 0; b < m_.nbodies; ++b) {
      const Eigen::Vector3d c = m_.com_local[b];
      const Eigen::Vector3d vc = d_->v[b] + d_->w[b].cross(c);
      const Eigen::Matrix3d Ic = m_.inertia_origin[b] - m_.mass[b] * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
      T += 0.5 * m_.mass[b] * vc.squaredNorm() + 0.5 * d_->w[b].dot(Ic * d_->w[b]);
    }
    EXPECT_NEAR(0.5 * v.head(m_.nv).dot(Mm * v.head(m_.nv)), T, 1e-12);
  }
}

TEST_F(GeneralJoints, JacobiansAndBiasMatchFiniteDifferences) {
  const int tool = desc_.find_frame("tool");
  ASSERT_GE(tool, 0);
  const double h = 1e-6;
  for (int trial = 0; trial < 5; ++trial) {
    const auto q = testing::random_configuration(m_, rng_);
    const auto v = testing::random_tangent(m_, rng_);
    forward_kinematics(m_, *d_, q);
    D::Matrix6xNv J;
    frame_jacobian(m_, *d_, tool, ReferenceFrame::kWorldAligned, J);
    for (int k = 0; k < m_.nv; ++k) {
      M::TangentVector e = M::TangentVector::Zero();
      e[k] = 1.0;
      forward_kinematics(m_, *d_, step(q, e, h));
      update_frame_placement(m_, *d_, tool);
      const Eigen::Vector3d pp = d_->opf[tool];
      const Eigen::Matrix3d Rp = d_->oRf[tool];
      forward_kinematics(m_, *d_, step(q, e, -h));
      update_frame_placement(m_, *d_, tool);
      EXPECT_LT((J.col(k).head<3>() - (pp - d_->opf[tool]) / (2 * h)).norm(), 1e-6) << k;
      EXPECT_LT((J.col(k).tail<3>() - testing::log3(Rp * d_->oRf[tool].transpose()) / (2 * h)).norm(), 1e-6) << k;
    }
    forward_kinematics(m_, *d_, q, v);
    const Eigen::Matrix<double, 6, 1> bias = frame_bias_acceleration(m_, *d_, tool, ReferenceFrame::kWorldAligned);
    const double hb = 1e-5;
    forward_kinematics(m_, *d_, step(q, v, hb));
    frame_jacobian(m_, *d_, tool, ReferenceFrame::kWorldAligned, J);
    const Eigen::Matrix<double, 6, 1> vp = J.leftCols(m_.nv) * v.head(m_.nv);
    forward_kinematics(m_, *d_, step(q, v, -hb));
    frame_jacobian(m_, *d_, tool, ReferenceFrame::kWorldAligned, J);
    const Eigen::Matrix<double, 6, 1> vm = J.leftCols(m_.nv) * v.head(m_.nv);
    EXPECT_LT((bias - (vp - vm) / (2 * hb)).norm(), 1e-6);
    // CoM Jacobian against the CoM velocity.
    const Eigen::MatrixXd Jc = com_jacobian(m_, *d_, q).leftCols(m_.nv);
    center_of_mass(m_, *d_, q, v);
    EXPECT_LT((d_->vcom - Jc * v.head(m_.nv)).norm(), 1e-12);
  }
}

}  // namespace
}  // namespace cocarry::model

// Zero heap allocations after Data construction: every algorithm of the firmware robot (the
// explicitly instantiated double and float code of cocarry_model) runs under the counting
// interposer and Eigen's own no-malloc check.
#include <gtest/gtest.h>

#include <random>

#include "fw/model/robot.hpp"
#include "tests/model/random_state.hpp"
#include "toolchain/alloc_guard/alloc_guard.hpp"

namespace cocarry::model {
namespace {

template <typename S>
struct Storage {
  RobotModel<S> model;
  RobotData<S> data;
  typename RobotData<S>::Matrix6xNv J;
};

Storage<double> g_double;  // static storage, as in the firmware
Storage<float> g_float;

template <typename S>
std::uint64_t run_everything(Storage<S>& s, const typename RobotModel<S>::ConfigVector& q,
                             const typename RobotModel<S>::TangentVector& v) {
  using TV = typename RobotModel<S>::TangentVector;
  typename RobotModel<S>::ConfigVector q2;
  ::cocarry::testing::NoAllocScope scope;
  forward_kinematics(s.model, s.data, q);
  forward_kinematics(s.model, s.data, q, v);
  forward_kinematics(s.model, s.data, q, v, v);
  update_frame_placements(s.model, s.data);
  compute_joint_jacobians(s.model, s.data, q);
  forward_kinematics(s.model, s.data, q, v);
  for (int f = 0; f < s.model.nframes; ++f) {
    frame_jacobian(s.model, s.data, f, ReferenceFrame::kWorldAligned, s.J);
    frame_jacobian(s.model, s.data, f, ReferenceFrame::kLocal, s.J);
    frame_bias_acceleration(s.model, s.data, f, ReferenceFrame::kWorldAligned);
  }
  center_of_mass(s.model, s.data, q);
  center_of_mass(s.model, s.data, q, v);
  com_jacobian(s.model, s.data, q);
  crba(s.model, s.data, q);
  rnea(s.model, s.data, q, v, v);
  nonlinear_effects(s.model, s.data, q, v);
  gravity_torques(s.model, s.data, q);
  integrate(s.model, q, TV(v * S(0.005)), q2);
  (void)check_state(s.model, q2, v);
  return scope.allocations();
}

TEST(ModelNoAlloc, EveryAlgorithmRunsWithoutHeap) {
  ASSERT_TRUE(::cocarry::testing::interposer_active());
  ASSERT_EQ(build_robot_model(g_double.model), Status::kOk);
  ASSERT_EQ(build_robot_model(g_float.model), Status::kOk);
  std::mt19937 rng(7);
  const auto q = testing::random_configuration(g_double.model, rng);
  const auto v = testing::random_tangent(g_double.model, rng);
  const std::uint64_t nd = run_everything(g_double, q, v);
  const std::uint64_t nf = run_everything<float>(g_float, q.cast<float>(), v.cast<float>());
  EXPECT_EQ(nd, 0u);
  EXPECT_EQ(nf, 0u);
  // The guard is live: an Eigen dynamic allocation outside the scope is counted.
  ::cocarry::testing::AllocationCounter c;
  Eigen::VectorXd heap(64);
  heap.setZero();
  EXPECT_GE(c.allocations(), 1u);
}

}  // namespace
}  // namespace cocarry::model

#pragma once
// Shared set-up of the whole-body controller tests on the hand-made humanoid.
#include <memory>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "fw/wbc/whole_body_controller.hpp"
#include "tests/wbc/test_robot.hpp"

namespace cocarry::wbc::testing {

using Controller = WholeBodyController<double, kBodies, kFrames>;
}  // namespace cocarry::wbc::testing
// Instantiated once in test_controller_instance.cpp.
extern template class cocarry::wbc::WholeBodyController<double, cocarry::wbc::testing::kBodies,
                                                        cocarry::wbc::testing::kFrames>;
namespace cocarry::wbc::testing {

inline WbcSettings<double> test_settings() {
  WbcSettings<double> s;
  s.foot_frame[0] = kLeftFoot;
  s.foot_frame[1] = kRightFoot;
  const double cx[4] = {0.1, 0.1, -0.1, -0.1}, cy[4] = {0.05, -0.05, -0.05, 0.05};
  for (int f = 0; f < 2; ++f)
    for (int c = 0; c < 4; ++c) s.foot_corners[f][c] = Eigen::Vector3d(cx[c], cy[c], 0.0);
  s.torso_frame = kTorso;
  s.n_grasp = 2;
  s.grasp_frame[0] = kRightHand;
  s.grasp_frame[1] = kLeftHand;
  s.object_anchor = 0;
  s.object_p = Eigen::Vector3d(0.0, 0.15, 0.0);  // object centre between the hands
  return s;
}

/// Heap-allocated once per test (the controller is ~1 MB: static storage on the robot).
struct Rig {
  TestModel model;
  TestData data;
  std::unique_ptr<Controller> wbc = std::make_unique<Controller>();
  Controller::References ref;
  TestModel::ConfigVector q0;

  explicit Rig(const WbcSettings<double>& s = test_settings()) {
    EXPECT_EQ(build(model), Status::kOk);
    q0 = standing(model, data);
    EXPECT_EQ(wbc->configure(model, s, q0), Status::kOk);
    ref.posture = q0.tail<Controller::kNj>();
    model::center_of_mass(model, data, q0);
    ref.com = data.com;
    model::forward_kinematics(model, data, q0);
    model::update_frame_placements(model, data);
    ref.torso_R = data.oRf[kTorso];
    for (int i = 0; i < 2; ++i) {
      ref.grasp[i].R = data.oRf[i == 0 ? kRightHand : kLeftHand];
      ref.grasp[i].p = data.opf[i == 0 ? kRightHand : kLeftHand];
    }
    ref.object.R = data.oRf[kRightHand];
    ref.object.p = data.opf[kRightHand] + data.oRf[kRightHand] * s.object_p;
  }
};

}  // namespace cocarry::wbc::testing

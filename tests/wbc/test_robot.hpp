#pragma once
// A small hand-made humanoid for the whole-body controller's tests: floating pelvis, 6-joint legs,
// a waist yaw, 6-joint arms (25 joints, nv = 31), sole frames with 0.20 x 0.10 m corners, a torso
// frame and two hand (grasp) frames. Independent of the generated JVRC-1 tables.
#include <Eigen/Core>

#include "fw/model/algorithms.hpp"
#include "fw/model/model.hpp"

namespace cocarry::wbc::testing {

inline constexpr int kBodies = 26;
inline constexpr int kFrames = 5;
inline constexpr int kLeftFoot = 0, kRightFoot = 1, kTorso = 2, kRightHand = 3, kLeftHand = 4;

using TestModel = model::Model<double, kBodies, kFrames>;
using TestData = model::Data<double, kBodies, kFrames>;

namespace detail {
using model::BodyRecord;
using model::JointType;
constexpr double kX[3] = {1, 0, 0};
#define COCARRY_BODY(link, parent, ax, ay, az, px, py, pz, m, cx, cy, cz, ixx, iyy, izz)                       \
  BodyRecord {                                                                                                \
    link, link, parent, JointType::kRevolute, {ax, ay, az}, {1, 0, 0, 0, 1, 0, 0, 0, 1}, {px, py, pz}, m,     \
        {cx, cy, cz}, {ixx, iyy, izz, 0, 0, 0}, -2.5, 2.5, 6.0, 200.0                                          \
  }
inline const BodyRecord kBodyTable[kBodies] = {
    BodyRecord{"pelvis", "", -1, JointType::kFreeFlyer, {0, 0, 0}, {1, 0, 0, 0, 1, 0, 0, 0, 1}, {0, 0, 0}, 8.0,
               {0, 0, 0.05}, {0.08, 0.06, 0.05, 0, 0, 0}, 0, 0, 0, 0},
    COCARRY_BODY("L_HIP_Y", 0, 0, 0, 1, 0, 0.09, -0.05, 0.5, 0, 0, 0, 1e-3, 1e-3, 1e-3),
    COCARRY_BODY("L_HIP_R", 1, 1, 0, 0, 0, 0, -0.03, 0.5, 0, 0, 0, 1e-3, 1e-3, 1e-3),
    COCARRY_BODY("L_HIP_P", 2, 0, 1, 0, 0, 0, 0, 3.0, 0, 0, -0.16, 0.03, 0.03, 0.005),
    COCARRY_BODY("L_KNEE", 3, 0, 1, 0, 0, 0, -0.33, 2.0, 0, 0, -0.16, 0.02, 0.02, 0.003),
    COCARRY_BODY("L_ANKLE_P", 4, 0, 1, 0, 0, 0, -0.33, 0.3, 0, 0, 0, 1e-3, 1e-3, 1e-3),
    COCARRY_BODY("L_ANKLE_R", 5, 1, 0, 0, 0, 0, 0, 0.8, 0.02, 0, -0.04, 0.002, 0.004, 0.004),
    COCARRY_BODY("R_HIP_Y", 0, 0, 0, 1, 0, -0.09, -0.05, 0.5, 0, 0, 0, 1e-3, 1e-3, 1e-3),
    COCARRY_BODY("R_HIP_R", 7, 1, 0, 0, 0, 0, -0.03, 0.5, 0, 0, 0, 1e-3, 1e-3, 1e-3),
    COCARRY_BODY("R_HIP_P", 8, 0, 1, 0, 0, 0, 0, 3.0, 0, 0, -0.16, 0.03, 0.03, 0.005),
    COCARRY_BODY("R_KNEE", 9, 0, 1, 0, 0, 0, -0.33, 2.0, 0, 0, -0.16, 0.02, 0.02, 0.003),
    COCARRY_BODY("R_ANKLE_P", 10, 0, 1, 0, 0, 0, -0.33, 0.3, 0, 0, 0, 1e-3, 1e-3, 1e-3),
    COCARRY_BODY("R_ANKLE_R", 11, 1, 0, 0, 0, 0, 0, 0.8, 0.02, 0, -0.04, 0.002, 0.004, 0.004),
    COCARRY_BODY("WAIST_Y", 0, 0, 0, 1, 0, 0, 0.1, 10.0, 0, 0, 0.2, 0.2, 0.15, 0.1),
    COCARRY_BODY("R_SH_P", 13, 0, 1, 0, 0, -0.18, 0.32, 0.5, 0, 0, 0, 1e-3, 1e-3, 1e-3),
    COCARRY_BODY("R_SH_R", 14, 1, 0, 0, 0, 0, 0, 0.5, 0, 0, 0, 1e-3, 1e-3, 1e-3),
    COCARRY_BODY("R_SH_Y", 15, 0, 0, 1, 0, 0, -0.12, 1.0, 0, 0, -0.05, 0.005, 0.005, 0.001),
    COCARRY_BODY("R_ELB", 16, 0, 1, 0, 0, 0, -0.12, 0.8, 0, 0, -0.1, 0.004, 0.004, 0.001),
    COCARRY_BODY("R_WR_Y", 17, 0, 0, 1, 0, 0, -0.2, 0.2, 0, 0, 0, 1e-4, 1e-4, 1e-4),
    COCARRY_BODY("R_WR_P", 18, 0, 1, 0, 0, 0, 0, 0.3, 0, 0, -0.04, 5e-4, 5e-4, 2e-4),
    COCARRY_BODY("L_SH_P", 13, 0, 1, 0, 0, 0.18, 0.32, 0.5, 0, 0, 0, 1e-3, 1e-3, 1e-3),
    COCARRY_BODY("L_SH_R", 20, 1, 0, 0, 0, 0, 0, 0.5, 0, 0, 0, 1e-3, 1e-3, 1e-3),
    COCARRY_BODY("L_SH_Y", 21, 0, 0, 1, 0, 0, -0.12, 1.0, 0, 0, -0.05, 0.005, 0.005, 0.001),
    COCARRY_BODY("L_ELB", 22, 0, 1, 0, 0, 0, -0.12, 0.8, 0, 0, -0.1, 0.004, 0.004, 0.001),
    COCARRY_BODY("L_WR_Y", 23, 0, 0, 1, 0, 0, -0.2, 0.2, 0, 0, 0, 1e-4, 1e-4, 1e-4),
    COCARRY_BODY("L_WR_P", 24, 0, 1, 0, 0, 0, 0, 0.3, 0, 0, -0.04, 5e-4, 5e-4, 2e-4),
};
#undef COCARRY_BODY
inline const model::FrameRecord kFrameTable[kFrames] = {
    {"LeftFoot", model::FrameKind::kFoot, 6, {1, 0, 0, 0, 1, 0, 0, 0, 1}, {0.02, 0, -0.08}, -1},
    {"RightFoot", model::FrameKind::kFoot, 12, {1, 0, 0, 0, 1, 0, 0, 0, 1}, {0.02, 0, -0.08}, -1},
    {"Torso", model::FrameKind::kLink, 13, {1, 0, 0, 0, 1, 0, 0, 0, 1}, {0, 0, 0.3}, -1},
    {"RightHand", model::FrameKind::kGrasp, 19, {1, 0, 0, 0, 1, 0, 0, 0, 1}, {0, 0, -0.08}, -1},
    {"LeftHand", model::FrameKind::kGrasp, 25, {1, 0, 0, 0, 1, 0, 0, 0, 1}, {0, 0, -0.08}, -1},
};
inline const model::RobotTables kTables = {"test_humanoid", kBodies, kBodyTable, kFrames, kFrameTable, 0, nullptr, 0,
                                           nullptr};
}  // namespace detail

/// Joint index (0-based) by name in the test robot.
inline int joint(const char* name) { return model::find_joint(detail::kTables, name); }

inline cocarry::Status build(TestModel& m) { return model::build_model(detail::kTables, m); }

/// Standing posture, knees bent, arms forward; base height such that the soles are at z = 0.
inline TestModel::ConfigVector standing(const TestModel& m, TestData& d) {
  TestModel::ConfigVector q = TestModel::ConfigVector::Zero();
  q(6) = 1.0;  // identity quaternion (x, y, z, w)
  q(2) = 1.0;
  auto set = [&](const char* n, double v) { q(7 + joint(n)) = v; };
  for (const char* side : {"L_", "R_"}) {
    char buf[16];
    auto name = [&](const char* s) {
      int k = 0;
      for (const char* c = side; *c; ++c) buf[k++] = *c;
      for (const char* c = s; *c; ++c) buf[k++] = *c;
      buf[k] = '\0';
      return buf;
    };
    set(name("HIP_P"), -0.3);
    set(name("KNEE"), 0.6);
    set(name("ANKLE_P"), -0.3);
    set(name("SH_P"), -0.6);
    set(name("ELB"), -0.8);
  }
  set("R_SH_R", -0.2);
  set("L_SH_R", 0.2);
  model::forward_kinematics(m, d, q);
  model::update_frame_placements(m, d);
  q(2) -= d.opf[kLeftFoot].z();
  return q;
}

}  // namespace cocarry::wbc::testing

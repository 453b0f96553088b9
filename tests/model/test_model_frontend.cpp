// The model compiler's front end: one test per rule (each bad file is refused with a message
// naming the file, the link or joint, and the rule), the HRP-4C repair option, JVRC-1 facts from
// models/README.md, and the generated header matching the run-time tables.
#include <gtest/gtest.h>

#include <cmath>
#include <Eigen/Eigenvalues>
#include <string>

#include "cocarry/model/jvrc1_model.hpp"
#include "toolchain/modelc/generate_header.hpp"
#include "toolchain/modelc/robot_description.hpp"
#include "toolchain/modelc/runtime_tables.hpp"

namespace cocarry::modelc {
namespace {

const std::string kData = COCARRY_MODEL_TEST_DATA;
const std::string kRobots = COCARRY_ROBOTS_DIR;

struct BadInput {
  const char* file;   // in tests/model/data
  const char* rule;
  const char* names;  // the link or joint the message must name
};

class FrontEndRule : public ::testing::TestWithParam<BadInput> {};

TEST_P(FrontEndRule, IsRefusedWithFileElementAndRule) {
  const BadInput& in = GetParam();
  const std::string path = kData + "/" + in.file;
  RobotDescription d;
  const bool yaml = std::string(in.file).find(".yaml") != std::string::npos;
  const LoadResult r = yaml ? load_robot(path, d) : load_urdf(path, "", d);
  ASSERT_FALSE(r.ok) << in.file << " was accepted";
  EXPECT_EQ(r.rule, in.rule) << r.error;
  EXPECT_NE(r.error.find(in.file), std::string::npos) << "message does not name the file: " << r.error;
  EXPECT_NE(r.error.find(in.names), std::string::npos) << "message does not name the element: " << r.error;
  EXPECT_NE(r.error.find(std::string("rule ") + in.rule), std::string::npos) << r.error;
}

INSTANTIATE_TEST_SUITE_P(
    EveryRule, FrontEndRule,
    ::testing::Values(BadInput{"missing_inertia.urdf", "moving-link-inertia", "link 'arm'"},
                      BadInput{"zero_mass.urdf", "mass-positive", "link 'arm'"},
                      BadInput{"negative_mass.urdf", "mass-positive", "link 'arm'"},
                      BadInput{"inertia_not_pd.urdf", "inertia-positive-definite", "link 'arm'"},
                      BadInput{"inertia_triangle.urdf", "inertia-triangle-inequality", "link 'arm'"},
                      BadInput{"nan_origin.urdf", "non-finite", "joint 'shoulder'"},
                      BadInput{"inf_mass.urdf", "non-finite", "link 'arm'"},
                      BadInput{"unsupported_joint.urdf", "joint-type-unsupported", "joint 'shoulder'"},
                      BadInput{"loop.urdf", "kinematic-loop", "joint 'closing'"},
                      BadInput{"two_roots.urdf", "multiple-roots", "link 'orphan'"},
                      BadInput{"unknown_frame.yaml", "unknown-frame", "frame 'Tool'"},
                      BadInput{"unknown_frame_kind.yaml", "unknown-frame", "frame 'Tool'"},
                      BadInput{"unknown_joint.yaml", "unknown-joint", "joint 'elbow'"},
                      BadInput{"joint_order.yaml", "joint-order", "joint 'wrist'"}),
    [](const ::testing::TestParamInfo<BadInput>& info) {
      std::string n = info.param.file;
      for (char& c : n)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return n;
    });

TEST(FrontEnd, GoodArmMergesFixedChildAndOrdersJoints) {
  RobotDescription d;
  const LoadResult r = load_robot(kData + "/good.yaml", d);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(d.njoints(), 2);
  EXPECT_EQ(d.bodies[1].joint, "shoulder");
  EXPECT_EQ(d.bodies[2].joint, "wrist");
  EXPECT_EQ(d.bodies[2].parent, 1);
  EXPECT_NEAR(d.total_mass(), 3.5, 1e-12);
  const int tool = d.find_frame("Tool");
  ASSERT_GE(tool, 0);
  EXPECT_EQ(d.frames[static_cast<size_t>(tool)].body, 2);  // the fixed tool link rides on the hand body
  EXPECT_NEAR(d.frames[static_cast<size_t>(tool)].placement.p.z(), 0.1, 1e-15);
}

TEST(FrontEnd, InertiaRepairIsOptInAndFixesTheTriangleInequality) {
  RobotDescription d;
  EXPECT_FALSE(load_urdf(kData + "/inertia_triangle.urdf", "", d).ok);
  LoadOptions repair;
  repair.repair_inertia = true;
  const LoadResult r = load_urdf(kData + "/inertia_triangle.urdf", "", d, repair);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(d.repairs.size(), 1u);
  const Eigen::Vector3d l = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(d.bodies[1].inertia.inertia_com).eigenvalues();
  EXPECT_GE(l[0] + l[1], l[2]);
}

TEST(FrontEnd, Hrp4cIsRefusedByDefaultAndCompilesWithRepair) {
  RobotDescription d;
  const LoadResult refused = load_robot(kRobots + "/hrp4c.yaml", d);
  ASSERT_FALSE(refused.ok);
  EXPECT_NE(refused.error.find("HRP4Cmain.urdf"), std::string::npos) << refused.error;
  EXPECT_TRUE(refused.rule == "inertia-positive-definite" || refused.rule == "inertia-triangle-inequality" ||
              refused.rule == "mass-positive")
      << refused.error;
  LoadOptions repair;
  repair.repair_inertia = true;
  const LoadResult r = load_robot(kRobots + "/hrp4c.yaml", d, repair);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(d.njoints(), 42);
  EXPECT_FALSE(d.repairs.empty());
  EXPECT_NEAR(d.total_mass(), 42.77, 0.01);  // models/README.md: 42.8 kg
}

TEST(FrontEnd, Jvrc1MatchesTheModelFacts) {
  RobotDescription d;
  const LoadResult r = load_robot(kRobots + "/jvrc1.yaml", d);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(d.njoints(), 32);
  EXPECT_EQ(d.nq(), 39);
  EXPECT_EQ(d.nv(), 38);
  EXPECT_NEAR(d.total_mass(), 62.4, 1e-9);
  EXPECT_EQ(d.locked_joints.size(), 12u);  // the fingers
  const char* order[] = {"R_HIP_P", "R_HIP_R", "R_HIP_Y", "R_KNEE", "R_ANKLE_R", "R_ANKLE_P", "L_HIP_P", "L_HIP_R",
                         "L_HIP_Y", "L_KNEE", "L_ANKLE_R", "L_ANKLE_P", "WAIST_Y", "WAIST_P", "WAIST_R", "NECK_Y",
                         "NECK_R", "NECK_P", "R_SHOULDER_P", "R_SHOULDER_R", "R_SHOULDER_Y", "R_ELBOW_P", "R_ELBOW_Y",
                         "R_WRIST_R", "R_WRIST_Y", "L_SHOULDER_P", "L_SHOULDER_R", "L_SHOULDER_Y", "L_ELBOW_P",
                         "L_ELBOW_Y", "L_WRIST_R", "L_WRIST_Y"};
  for (int j = 0; j < 32; ++j) EXPECT_EQ(d.bodies[static_cast<size_t>(j + 1)].joint, order[j]);
  // Right sole: 0.20 x 0.08 m rectangle centred at (0.0303, -0.0012, -0.1077) in the ankle frame.
  const int foot = d.find_frame("RightFoot");
  ASSERT_GE(foot, 0);
  const Frame& f = d.frames[static_cast<size_t>(foot)];
  EXPECT_EQ(d.bodies[static_cast<size_t>(f.body)].link, "R_ANKLE_P_S");
  EXPECT_NEAR(f.placement.p.x(), 0.0303, 1e-4);
  EXPECT_NEAR(f.placement.p.y(), -0.0012, 1e-4);
  EXPECT_NEAR(f.placement.p.z(), -0.1077, 1e-4);
  const ContactSurface& s = d.surfaces[static_cast<size_t>(f.surface)];
  ASSERT_EQ(s.corners.size(), 4u);
  Eigen::Vector3d lo = s.corners[0], hi = s.corners[0];
  for (const auto& c : s.corners) {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  EXPECT_NEAR(hi.x() - lo.x(), 0.20, 1e-12);
  EXPECT_NEAR(hi.y() - lo.y(), 0.08, 1e-12);
  // F/T sensors at both ankles and both wrists.
  const char* sensors[][2] = {{"RightFootForceSensor", "R_ANKLE_P_S"}, {"LeftFootForceSensor", "L_ANKLE_P_S"},
                              {"RightWristForceSensor", "R_WRIST_Y_S"}, {"LeftWristForceSensor", "L_WRIST_Y_S"}};
  for (const auto& sn : sensors) {
    const int i = d.find_frame(sn[0]);
    ASSERT_GE(i, 0) << sn[0];
    EXPECT_EQ(d.frames[static_cast<size_t>(i)].kind, FrameKind::kForceSensor);
    EXPECT_EQ(d.bodies[static_cast<size_t>(d.frames[static_cast<size_t>(i)].body)].link, sn[1]);
  }
}

TEST(FrontEnd, GeneratedHeaderEqualsRuntimeTables) {
  RobotDescription d;
  ASSERT_TRUE(load_robot(kRobots + "/jvrc1.yaml", d).ok);
  RuntimeTables t;
  make_tables(d, t);
  ASSERT_EQ(t.tables.nbodies, model::jvrc1::kNbodies);
  ASSERT_EQ(t.tables.nframes, model::jvrc1::kNframes);
  for (int b = 0; b < t.tables.nbodies; ++b) {
    const model::BodyRecord& x = t.bodies[static_cast<size_t>(b)];
    const model::BodyRecord& y = model::jvrc1::kBodies[b];
    EXPECT_STREQ(x.joint, y.joint);
    EXPECT_EQ(x.parent, y.parent);
    EXPECT_EQ(x.mass, y.mass);  // %.17g round-trips exactly
    for (int i = 0; i < 9; ++i) EXPECT_EQ(x.R[i], y.R[i]);
    for (int i = 0; i < 6; ++i) EXPECT_EQ(x.inertia[i], y.inertia[i]);
  }
  const std::string text = generate_header(d, t, "test");
  EXPECT_NE(text.find("inline constexpr int kNv = 38;"), std::string::npos);
}

}  // namespace
}  // namespace cocarry::modelc

// Two independent readings of the same URDF must agree: the plant's urdfdom adapter
// (sim/plant/robot_description) and the model compiler's front end (toolchain/modelc), which
// the firmware's generated model comes from. Same joints, tree, placements, axes, inertias.
#include <gtest/gtest.h>

#include "sim/plant/robot_description.hpp"
#include "toolchain/modelc/robot_description.hpp"

using namespace cocarry;

TEST(SimFrontend, PlantAdapterAgreesWithTheModelCompiler) {
  sim::RobotDescription a;
  std::string err;
  ASSERT_TRUE(sim::load_robot_description(sim::default_urdf_path(), sim::LoadOptions{}, a, err)) << err;
  modelc::RobotDescription b;
  const modelc::LoadResult r = modelc::load_robot(COCARRY_JVRC1_YAML, b);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(a.num_joints(), b.njoints());
  EXPECT_NEAR(a.total_mass, b.total_mass(), 1e-9);
  for (std::size_t i = 0; i < a.bodies.size(); ++i) {
    const sim::BodyDesc& x = a.bodies[i];
    const modelc::Body& y = b.bodies[i];
    SCOPED_TRACE(x.name);
    EXPECT_EQ(x.joint, y.joint);
    EXPECT_EQ(x.parent, y.parent);
    EXPECT_NEAR(x.mass, y.inertia.mass, 1e-9);
    EXPECT_LT((x.com - y.inertia.com).norm(), 1e-9);
    EXPECT_LT((x.inertia - y.inertia.inertia_com).norm(), 1e-9);
    if (i == 0) continue;
    EXPECT_LT((x.joint_origin.translation() - y.placement.p).norm(), 1e-9);
    EXPECT_LT((x.joint_origin.linear() - y.placement.R).norm(), 1e-9);
    EXPECT_LT((x.axis - y.axis).norm(), 1e-9);
    EXPECT_NEAR(x.lower, y.lower, 1e-9);
    EXPECT_NEAR(x.upper, y.upper, 1e-9);
  }
  // Sensor frames on the same bodies at the same placements.
  for (const char* f : {"rfsensor", "lfsensor", "rhsensor", "lhsensor", "gyrometer"}) {
    const sim::FrameDesc* fa = a.frame(f);
    const int ib = b.find_frame(f);
    ASSERT_NE(fa, nullptr) << f;
    ASSERT_GE(ib, 0) << f;
    const modelc::Frame& fb = b.frames[static_cast<std::size_t>(ib)];
    EXPECT_EQ(fa->body, fb.body) << f;
    EXPECT_LT((fa->pose.translation() - fb.placement.p).norm(), 1e-9) << f;
  }
}

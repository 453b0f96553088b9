// URDF adapter: JVRC-1 facts from ../shared/models/README.md (not from the code under test).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "sim/plant/multibody_builder.hpp"
#include "sim/plant/robot_description.hpp"

using namespace cocarry::sim;

namespace {
const char* kModelOrder[] = {"R_HIP_P", "R_HIP_R", "R_HIP_Y", "R_KNEE", "R_ANKLE_R", "R_ANKLE_P",
                             "L_HIP_P", "L_HIP_R", "L_HIP_Y", "L_KNEE", "L_ANKLE_R", "L_ANKLE_P",
                             "WAIST_Y", "WAIST_P", "WAIST_R", "NECK_Y", "NECK_R", "NECK_P",
                             "R_SHOULDER_P", "R_SHOULDER_R", "R_SHOULDER_Y", "R_ELBOW_P", "R_ELBOW_Y", "R_WRIST_R", "R_WRIST_Y",
                             "L_SHOULDER_P", "L_SHOULDER_R", "L_SHOULDER_Y", "L_ELBOW_P", "L_ELBOW_Y", "L_WRIST_R", "L_WRIST_Y"};
}

TEST(SimDescription, Jvrc1BodiesMassAndModelOrder) {
  RobotDescription d;
  std::string err;
  ASSERT_TRUE(load_robot_description(default_urdf_path(), LoadOptions{}, d, err)) << err;
  ASSERT_EQ(d.num_joints(), 32);
  for (int i = 0; i < 32; ++i) EXPECT_EQ(d.bodies[static_cast<std::size_t>(i + 1)].joint, kModelOrder[i]) << i;
  EXPECT_NEAR(d.total_mass, 62.4, 1e-9);
  // Fingers (6 x 0.2 kg) are locked and merged into the wrist yaw link (0.5 kg).
  const BodyDesc& rw = d.bodies[static_cast<std::size_t>(d.body_of_joint("R_WRIST_Y"))];
  EXPECT_NEAR(rw.mass, 1.7, 1e-12);
  // Every body's parent comes first (Bullet's link order).
  for (std::size_t i = 1; i < d.bodies.size(); ++i) EXPECT_LT(d.bodies[i].parent, static_cast<int>(i));
  // Frames: sensors on the right bodies.
  ASSERT_NE(d.frame("rfsensor"), nullptr);
  EXPECT_EQ(d.frame("rfsensor")->body, d.body_of_joint("R_ANKLE_P"));
  EXPECT_EQ(d.frame("lhsensor")->body, d.body_of_joint("L_WRIST_Y"));
  EXPECT_EQ(d.frame("gyrometer")->body, 0);
  // Knee: URDF origin (-0.02, 0, -0.389), axis y, limits [0, 2.618].
  const BodyDesc& knee = d.bodies[static_cast<std::size_t>(d.body_of_joint("R_KNEE"))];
  EXPECT_NEAR(knee.joint_origin.translation().z(), -0.389, 1e-12);
  EXPECT_NEAR(knee.axis.y(), 1.0, 1e-12);
  EXPECT_NEAR(knee.upper, 2.61799387799, 1e-9);
}

TEST(SimDescription, MultibodyMatchesDescriptionKinematics) {
  // Bullet's forward kinematics vs the URDF chain composed by hand at a non-zero posture.
  RobotDescription d;
  std::string err;
  ASSERT_TRUE(load_robot_description(default_urdf_path(), LoadOptions{}, d, err)) << err;
  BuildOptions o = jvrc1_build_options();
  o.collision_geometry = false;
  MultibodyModel m;
  ASSERT_TRUE(build_multibody(d, o, m, err)) << err;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(39);
  q.head<3>() << 0.1, -0.2, 0.9;
  const Eigen::Quaterniond qb(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  q.segment<4>(3) << qb.x(), qb.y(), qb.z(), qb.w();
  for (int i = 0; i < 32; ++i) q(7 + i) = 0.1 * std::sin(1.0 + i);
  m.set_state(q);
  std::vector<Eigen::Isometry3d> T(d.bodies.size());
  T[0] = Eigen::Isometry3d::Identity();
  T[0].translation() = q.head<3>();
  T[0].linear() = qb.toRotationMatrix();
  for (std::size_t b = 1; b < d.bodies.size(); ++b) {
    const BodyDesc& bd = d.bodies[b];
    T[b] = T[static_cast<std::size_t>(bd.parent)] * bd.joint_origin * Eigen::AngleAxisd(q(6 + static_cast<int>(b)), bd.axis);
    const Eigen::Isometry3d B = m.body_pose(static_cast<int>(b));
    EXPECT_LT((B.translation() - T[b].translation()).norm(), 1e-9) << bd.name;
    EXPECT_LT((B.linear() - T[b].linear()).norm(), 1e-9) << bd.name;
  }
  // Round trip of the state convention.
  Eigen::VectorXd q2, v2;
  m.get_state(q2, v2);
  EXPECT_LT((q2 - q).norm(), 1e-9);
}

TEST(SimDescription, BadInputIsRejectedWithAMessage) {
  RobotDescription d;
  std::string err;
  EXPECT_FALSE(load_robot_description("/nonexistent.urdf", LoadOptions{}, d, err));
  EXPECT_NE(err.find("cannot open"), std::string::npos);
  const std::string bad = testing::TempDir() + "/bad.urdf";
  std::ofstream(bad) << "<robot name='x'><link name='a'/><joint name='j' type='revolute'><parent link='a'/>";
  EXPECT_FALSE(load_robot_description(bad, LoadOptions{}, d, err));
  EXPECT_NE(err.find("malformed"), std::string::npos);
  const std::string massless = testing::TempDir() + "/massless.urdf";
  std::ofstream(massless) << "<robot name='x'><link name='a'><inertial><mass value='1'/><inertia ixx='1' iyy='1' izz='1' ixy='0' ixz='0' iyz='0'/></inertial></link>"
                             "<link name='b'/><joint name='j' type='revolute'><parent link='a'/><child link='b'/><axis xyz='0 0 1'/>"
                             "<limit lower='-1' upper='1' effort='1' velocity='1'/></joint></robot>";
  EXPECT_FALSE(load_robot_description(massless, LoadOptions{}, d, err));
  EXPECT_NE(err.find("'b'"), std::string::npos) << err;  // names the link and the front end's rule
  EXPECT_NE(err.find("moving-link-inertia"), std::string::npos) << err;
}

// The plant reads the robot through the model compiler's front end (cocarry_urdf). Checked here:
// 1. the plant's path (the URDF with the finger joints locked by name) and the firmware's path
//    (toolchain/robots/jvrc1.yaml: explicit joint list and locks) give the same robot;
// 2. the Bullet multibody the plant builds carries the model compiler's masses, inertias and
//    limits (read back from btMultiBody, not from the description);
// 3. the collision meshes the front end carries reach every link the plant needs.
#include <gtest/gtest.h>

#include <urdf_parser/urdf_parser.h>

#include "sim/plant/multibody_builder.hpp"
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

TEST(SimFrontend, BulletMultibodyCarriesTheModelCompilersMassesInertiasAndLimits) {
  sim::RobotDescription a;
  std::string err;
  ASSERT_TRUE(sim::load_robot_description(sim::default_urdf_path(), sim::LoadOptions{}, a, err)) << err;
  sim::MultibodyModel mb;
  ASSERT_TRUE(sim::build_multibody(a, sim::jvrc1_build_options(), mb, err)) << err;
  modelc::RobotDescription b;
  const modelc::LoadResult r = modelc::load_robot(COCARRY_JVRC1_YAML, b);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(mb.body->getNumLinks(), b.njoints());
  double total = mb.body->getBaseMass();
  for (int i = 0; i < b.njoints(); ++i) {
    const modelc::Body& y = b.bodies[static_cast<std::size_t>(i + 1)];
    SCOPED_TRACE(y.joint);
    EXPECT_NEAR(mb.body->getLinkMass(i), y.inertia.mass, 1e-12);
    total += mb.body->getLinkMass(i);
    // Bullet keeps principal moments about the centre of mass: the eigenvalues of the compiler's tensor.
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(y.inertia.inertia_com);
    Eigen::Vector3d bullet = sim::to_eigen(mb.body->getLinkInertia(i));
    std::sort(bullet.data(), bullet.data() + 3);
    EXPECT_LT((bullet - es.eigenvalues()).norm(), 1e-9 * es.eigenvalues().norm());
  }
  EXPECT_NEAR(total, b.total_mass(), 1e-9);
  // One limit constraint per limited joint, with the compiler's bounds.
  ASSERT_EQ(static_cast<int>(mb.limits.size()), b.njoints());
  for (const auto& c : mb.limits) {
    const modelc::Body& y = b.bodies[static_cast<std::size_t>(c->getLinkA() + 1)];
    EXPECT_NEAR(c->getLowerBound(), y.lower, 1e-12) << y.joint;
    EXPECT_NEAR(c->getUpperBound(), y.upper, 1e-12) << y.joint;
  }
}

TEST(SimFrontend, CollisionMeshesReachTheLinksThatTouchObjects) {
  sim::RobotDescription a;
  std::string err;
  ASSERT_TRUE(sim::load_robot_description(sim::default_urdf_path(), sim::LoadOptions{}, a, err)) << err;
  int with_mesh = 0;
  for (const auto& body : a.bodies) with_mesh += body.collisions.empty() ? 0 : 1;
  EXPECT_GE(with_mesh, 20);
  for (const char* j : {"R_ANKLE_P", "WAIST_R", "R_SHOULDER_P", "R_ELBOW_P", "L_ELBOW_Y", "R_WRIST_Y"}) {
    const auto& body = a.bodies[static_cast<std::size_t>(a.body_of_joint(j))];
    ASSERT_FALSE(body.collisions.empty()) << j;
    EXPECT_EQ(body.collisions.front().mesh, body.name) << j;  // JVRC-1 meshes are named after their link
  }
  // Every mesh collision of the URDF (read here with urdfdom directly) reaches the body its link is
  // merged into, at the link's frame composed with the collision origin.
  const urdf::ModelInterfaceSharedPtr u = urdf::parseURDFFile(sim::default_urdf_path());
  ASSERT_TRUE(u);
  int checked = 0;
  for (const auto& [name, link] : u->links_) {
    const sim::FrameDesc* f = a.frame(name);
    ASSERT_NE(f, nullptr) << name;
    for (const auto& c : link->collision_array) {
      if (!c || !c->geometry || c->geometry->type != urdf::Geometry::MESH) continue;
      Eigen::Isometry3d o = Eigen::Isometry3d::Identity();
      o.linear() = Eigen::Quaterniond(c->origin.rotation.w, c->origin.rotation.x, c->origin.rotation.y, c->origin.rotation.z).toRotationMatrix();
      o.translation() << c->origin.position.x, c->origin.position.y, c->origin.position.z;
      const Eigen::Isometry3d expected = f->pose * o;
      bool found = false;
      for (const auto& cd : a.bodies[static_cast<std::size_t>(f->body)].collisions)
        found = found || (cd.pose.matrix() - expected.matrix()).norm() < 1e-12;
      EXPECT_TRUE(found) << name;
      ++checked;
    }
  }
  EXPECT_GE(checked, 20);
}

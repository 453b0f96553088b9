// The plant reads the robot through the model compiler's front end (cocarry_urdf). Checked here:
// 1. the plant's path (the URDF with the finger joints locked by name) and the firmware's path
//    (toolchain/robots/jvrc1.yaml: explicit joint list and locks) give the same robot;
// 2. the Bullet multibody the plant builds carries the model compiler's masses, inertias and
//    limits (read back from btMultiBody, not from the description);
// 3. the collision meshes the front end carries reach every link the plant needs;
// 4. the firmware's body grasp frames (jvrc1.yaml) lie on the faces of the plant's collision boxes.
#include <gtest/gtest.h>

#include <cstdio>

#include <urdf_parser/urdf_parser.h>

#include "sim/plant/multibody_builder.hpp"
#include "sim/plant/robot_description.hpp"
#include "fw/app/grasp_slots.hpp"
#include "fw/wbc/robot_wbc.hpp"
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

// The body frames of fw/fsm (chest, right shoulder, right upper arm) on the firmware's model, in
// its standing posture q0 (firmware forward kinematics), against the plant's collision box of the
// link (Bullet's forward kinematics of the same q0, the box built from the convex hull file): the
// frame's origin lies on one face of the box, inside its outline, and the frame's z axis (the
// contact normal into the body) is that face's inward normal.
TEST(SimFrontend, BodyGraspFramesLieOnThePlantsCollisionBoxes) {
  static model::RobotModel<double> m;
  static model::RobotData<double> d;
  model::RobotModel<double>::ConfigVector q0;
  ASSERT_TRUE(ok(model::build_robot_model(m)));
  ASSERT_TRUE(ok(wbc::robot_standing_configuration(m, d, q0)));
  model::forward_kinematics(m, d, q0);
  model::update_frame_placements(m, d);

  sim::RobotDescription a;
  std::string err;
  ASSERT_TRUE(sim::load_robot_description(sim::default_urdf_path(), sim::LoadOptions{}, a, err)) << err;
  sim::MultibodyModel mb;
  ASSERT_TRUE(sim::build_multibody(a, sim::jvrc1_build_options(), mb, err)) << err;
  Eigen::VectorXd q = q0;  // same layout: base position, quaternion (x, y, z, w), joints in model order
  mb.set_state(q);

  struct Case {
    fsm::BodyFrame frame;
    const char* joint;  ///< the joint whose child link carries the frame
  };
  const Case cases[] = {{fsm::BodyFrame::kChest, "WAIST_R"},
                        {fsm::BodyFrame::kRightShoulder, "R_SHOULDER_P"},
                        {fsm::BodyFrame::kRightUpperArm, "R_SHOULDER_Y"}};
  for (const Case& c : cases) {
    const char* name = app::model_frame_name(c.frame);
    SCOPED_TRACE(name);
    const int f = model::find_frame(model::robot::kTables, name);
    ASSERT_GE(f, 0);
    const Eigen::Vector3d p = d.opf[f];
    const Eigen::Vector3d n_in = d.oRf[f].col(2);
    const btMultiBodyLinkCollider* col = mb.collider(a.body_of_joint(c.joint));
    ASSERT_NE(col, nullptr);
    ASSERT_EQ(col->getCollisionShape()->getShapeType(), COMPOUND_SHAPE_PROXYTYPE);
    const auto* compound = static_cast<const btCompoundShape*>(col->getCollisionShape());
    ASSERT_EQ(compound->getNumChildShapes(), 1);
    ASSERT_EQ(compound->getChildShape(0)->getShapeType(), BOX_SHAPE_PROXYTYPE);
    const auto* box = static_cast<const btBoxShape*>(compound->getChildShape(0));
    const Eigen::Isometry3d T = sim::to_eigen(col->getWorldTransform() * compound->getChildTransform(0));
    const Eigen::Vector3d h = sim::to_eigen(box->getHalfExtentsWithMargin());
    const Eigen::Vector3d pb = T.inverse() * p;
    const Eigen::Vector3d nb = T.linear().transpose() * -n_in;  // outward normal in the box frame
    int k = 0;
    nb.cwiseAbs().maxCoeff(&k);
    const double side = nb(k) > 0 ? 1.0 : -1.0;
    std::printf("%s: world (%.4f, %.4f, %.4f), box face %c%c, off the face %.2f mm, normal alignment %.4f\n", name, p.x(),
                p.y(), p.z(), side > 0 ? '+' : '-', "xyz"[k], 1e3 * (side * pb(k) - h(k)), std::fabs(nb(k)));
    EXPECT_GT(std::fabs(nb(k)), 0.999);              // z is a face normal
    EXPECT_NEAR(side * pb(k), h(k), 0.003);          // on that face (3 mm: the hull's rounding to mm)
    for (int j = 0; j < 3; ++j) {
      if (j != k) {
        EXPECT_LT(std::fabs(pb(j)), h(j)) << j;  // inside its outline
      }
    }
  }
}

// Static validation of the F/T emulation against the applied wrench (Bullet's joint
// reaction feedback has been reported wrong, by a factor 2, upstream, so every reading is checked
// against statics).
#include <gtest/gtest.h>

#include "sim/runner/runner.hpp"

using namespace cocarry::sim;

namespace {
std::unique_ptr<Plant> make_plant(bool fixed_base) {
  RobotDescription d;
  std::string err;
  EXPECT_TRUE(load_robot_description(default_urdf_path(), LoadOptions{}, d, err)) << err;
  PlantSettings ps;
  ps.build.fixed_base = fixed_base;
  auto p = Plant::create(d, ps, err);
  EXPECT_TRUE(p) << err;
  return p;
}
std::vector<double> posture(const Plant& p) {
  std::vector<double> q(static_cast<std::size_t>(p.num_joints()), 0.0);
  for (const auto& [k, v] : default_standing_posture()) q[static_cast<std::size_t>(p.description().body_of_joint(k) - 1)] = v;
  return q;
}
}  // namespace

TEST(SimForceTorque, HangingMassReadsItsWeightAndMoment) {
  auto p = make_plant(true);  // fixed base in the air: only the arm carries the mass
  Eigen::VectorXd q = Eigen::VectorXd::Zero(39);
  q(2) = 1.5;
  q(6) = 1;
  const auto j = posture(*p);
  for (int i = 0; i < 32; ++i) q(7 + i) = j[static_cast<std::size_t>(i)];
  p->set_state(q);
  const double m = 3.0;
  const Eigen::Isometry3d sensor = p->frame_pose("rhsensor");
  Eigen::Isometry3d at = sensor;
  at.translation() += Eigen::Vector3d(0, 0, -0.095);
  Eigen::Isometry3d obj = Eigen::Isometry3d::Identity();
  obj.translation() = at.translation() + Eigen::Vector3d(0.06, -0.03, -0.08);  // offset: a real moment
  ObjectSpec spec = default_object(ObjectKind::kBox);
  spec.mass = m;
  spec.size = {0.1, 0.1, 0.1};
  CarriedObject box(p->world(), spec, obj, 0);
  const int id = p->attach(p->ft_body(kFtRightHand), box.body(), -1, at);
  const double mg = m * 9.81;
  Wrench mean;
  Eigen::Vector3d expected = Eigen::Vector3d::Zero();
  int n = 0;
  for (int k = 0; k < 4000; ++k) {
    p->step();
    if (k >= 3000) {
      mean.f += p->ft_world(kFtRightHand).f;
      mean.n += p->ft_world(kFtRightHand).n;
      // Moment about the sensor origin of the weight hanging at the object's centre of mass.
      const Eigen::Vector3d r = box.pose().translation() - p->frame_pose("rhsensor").translation();
      expected += r.cross(Eigen::Vector3d(0, 0, -mg));
      ++n;
    }
  }
  mean.f /= n;
  mean.n /= n;
  expected /= n;
  EXPECT_LT(box.velocity().norm(), 0.02);  // quasi-static (the light wrist servo still sways a little)
  EXPECT_NEAR(mean.f.z(), -mg, 0.01 * mg);
  EXPECT_LT(mean.f.head<2>().norm(), 0.01 * mg);
  EXPECT_LT((mean.n - expected).norm(), 0.01 * expected.norm()) << mean.n.transpose() << " vs " << expected.transpose();
  // The sensor-frame reading is the same wrench rotated.
  const Eigen::Matrix3d R = p->frame_pose("rhsensor").linear();
  EXPECT_LT((p->sensors().ft[kFtRightHand].f - R.transpose() * p->ft_world(kFtRightHand).f).norm(), 1e-9);
  p->detach(id);
}

TEST(SimForceTorque, AnkleFrictionBalancesAHorizontalPush) {
  auto p = make_plant(false);
  p->stand(posture(*p));
  const double push = 40.0;
  p->add_pre_step([push](Plant& pl) { pl.robot().body->addBaseForce(btVector3(push, 0, 0)); });
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  Eigen::Vector3d c_prev = p->com(), v0 = Eigen::Vector3d::Zero(), v1 = v0;
  for (int k = 0; k < 4000; ++k) {
    p->step();
    const Eigen::Vector3d c = p->com();
    if (k == 2000) v0 = (c - c_prev) / 0.001;
    if (k == 3999) v1 = (c - c_prev) / 0.001;
    c_prev = c;
    if (k >= 2000) {
      sum += p->ft_world(kFtRightFoot).f + p->ft_world(kFtLeftFoot).f;
      ++n;
    }
  }
  sum /= n;
  const double weight = 62.4 * 9.81;
  // Newton on the whole robot over the window: ground force + push = m dv/dt (the robot sways).
  const double inertial = 62.4 * (v1.x() - v0.x()) / (n * 0.001);
  EXPECT_NEAR(sum.x(), -push + inertial, 0.01 * push) << "inertial term " << inertial;
  EXPECT_NEAR(sum.z(), weight, 0.01 * weight);
}

TEST(SimForceTorque, WristSensorsSeeTheHeldObjectsWeight) {
  Scenario sc;
  std::string err;
  ASSERT_TRUE(parse_scenario("duration: 3\n"
                             "robot:\n  posture: {R_SHOULDER_P: 0.0, L_SHOULDER_P: 0.0, R_SHOULDER_R: 0.0, L_SHOULDER_R: 0.0,"
                             " R_ELBOW_P: -1.57, L_ELBOW_P: -1.57}\n"
                             "object:\n  kind: box\n  mass: 5.0\n  grasp: {type: hands, hands: [right, left]}\n"
                             "controller: {kind: posture_hold}\n",
                             "inline.yaml", sc, err))
      << err;
  auto r = Runner::create(sc, err);
  ASSERT_TRUE(r) << err;
  const RunSummary s = r->run(RunOptions{}, nullptr);
  ASSERT_TRUE(s.grasped) << s.grasp_message;
  EXPECT_FALSE(s.fell);
  const double mg = 5.0 * 9.81;
  EXPECT_NEAR(s.wrist_fz_sum, -mg, 0.01 * mg);
  const double total = (62.4 + 5.0) * 9.81;
  EXPECT_NEAR(s.ankle_fz_sum, total, 0.01 * total);
}

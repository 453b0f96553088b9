// Objects shared by the robot's hands and the partner (bucket, table): every grip is a point
// grip (robot: btMultiBodyPoint2Point, partner: no angular stiffness), so the loads are statically
// determinate. The test predicts the partner's vertical share from the moment balance about the
// robot's grasp point(s) using only the geometry (grasp points, centre of mass) and the partner's
// horizontal force, and checks the robot's wrist F/T sensors against m g minus that share.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "sim/runner/runner.hpp"
#include "tests/sim/scenario_runner.hpp"

using namespace cocarry::sim;

namespace {

struct Averages {
  Eigen::Vector3d wrist = Eigen::Vector3d::Zero();  ///< sum of both wrist F/T, world [N]
  Eigen::Vector3d human = Eigen::Vector3d::Zero();  ///< partner's force on the object, world [N]
  Eigen::Vector3d grip = Eigen::Vector3d::Zero();   ///< mean robot grasp point, world [m]
  Eigen::Vector3d hand = Eigen::Vector3d::Zero();   ///< partner's handle, world [m]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();    ///< object's centre of mass, world [m]
  Eigen::Vector3d travel = Eigen::Vector3d::Zero(); ///< object displacement over the window [m]
};

Averages run(Runner& r, int window) {
  Plant& p = r.plant();
  const long ticks = std::lround(r.scenario().duration / 0.005);
  Averages a;
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  for (long k = 0; k < ticks; ++k) {
    r.tick();
    if (k < ticks - window) continue;
    if (k == ticks - window) start = r.object()->pose().translation();
    a.wrist += (p.ft_world(kFtRightHand).f + p.ft_world(kFtLeftHand).f) / window;
    a.human += r.human()->last_wrench().f / window;
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    for (int id : r.grasp_ids()) g += p.attachment_point(id) / static_cast<double>(r.grasp_ids().size());
    a.grip += g / window;
    a.hand += r.object()->handle_pose(r.scenario().human_handle).translation() / window;
    a.com += r.object()->pose().translation() / window;
  }
  a.travel = r.object()->pose().translation() - start;
  return a;
}

// Moment balance of the object about the robot's grasp point, component along `axis` (horizontal,
// perpendicular to the robot-partner line): (p_h - p_r) x f_h + (c - p_r) x m g = 0 solved for f_h,z.
double predicted_partner_z(const Averages& a, double mg, const Eigen::Vector3d& axis) {
  const Eigen::Vector3d g(0, 0, -mg);
  // f_h,z enters linearly: moment = A f_hz + B.
  const Eigen::Vector3d fh_xy(a.human.x(), a.human.y(), 0);
  const double A = ((a.hand - a.grip).cross(Eigen::Vector3d::UnitZ())).dot(axis);
  const double B = ((a.hand - a.grip).cross(fh_xy) + (a.com - a.grip).cross(g)).dot(axis);
  return -B / A;
}

}  // namespace

class Table : public ::testing::TestWithParam<double> {};
class Bucket : public ::testing::TestWithParam<double> {};

TEST_P(Table, SharedAcrossItsLengthLoadsTheWristsAsTheMomentBalancePredicts) {
  auto r = load_scenario_runner("table.yaml", GetParam());
  ASSERT_TRUE(r);
  const Averages a = run(*r, 200);
  ASSERT_EQ(r->grasp_ids().size(), 2u);
  const double mg = r->object()->spec().mass * 9.81;
  // Line robot -> partner along the table's x axis; the balance is about the table's y axis.
  const Eigen::Vector3d axis = r->object()->pose().linear().col(1);
  const double fh = predicted_partner_z(a, mg, axis);
  // Geometry alone (no horizontal forces): partner share = m g (x_c - x_r) / (x_h - x_r) = 0.6 / 1.1.
  const double ideal = mg * 0.6 / 1.1;
  std::printf("table: wrists z %.3f N, predicted %.3f N (partner %.3f predicted %.3f, ideal %.3f), travel %.2f mm\n",
              a.wrist.z(), fh - mg, a.human.z(), fh, ideal, 1e3 * a.travel.norm());
  EXPECT_LT(a.travel.norm(), 0.002);                      // held still over the last second
  EXPECT_NEAR(a.wrist.z(), fh - mg, 0.01 * mg);           // the statics the geometry predicts
  EXPECT_NEAR(a.human.z(), fh, 0.01 * mg);
  EXPECT_NEAR(fh, ideal, 0.05 * mg);                      // and that is about the textbook share
  EXPECT_NEAR((a.wrist - a.human).head<2>().norm(), 0.0, 0.01 * mg);  // Newton, horizontally
  // Both hands carry (the right and left share are symmetric within 5 % of m g).
  Plant& p = r->plant();
  EXPECT_NEAR(p.ft_world(kFtRightHand).f.z(), p.ft_world(kFtLeftHand).f.z(), 0.05 * mg);
}

TEST_P(Bucket, HandleSharedSideBySideSplitsTheWeightByTheMomentBalance) {
  auto r = load_scenario_runner("bucket.yaml", GetParam());
  ASSERT_TRUE(r);
  const Averages a = run(*r, 200);
  ASSERT_EQ(r->grasp_ids().size(), 1u);
  const double mg = r->object()->spec().mass * 9.81;
  // Line robot -> partner along the handle (the bucket's y axis); balance about its x axis.
  const Eigen::Vector3d axis = r->object()->pose().linear().col(0);
  const double fh = predicted_partner_z(a, mg, axis);
  std::printf("bucket: wrist z %.3f N, predicted %.3f N (partner %.3f predicted %.3f, half %.3f), travel %.2f mm\n",
              a.wrist.z(), fh - mg, a.human.z(), fh, mg / 2, 1e3 * a.travel.norm());
  EXPECT_LT(a.travel.norm(), 0.002);
  EXPECT_NEAR(a.wrist.z(), fh - mg, 0.01 * mg);
  EXPECT_NEAR(a.human.z(), fh, 0.01 * mg);
  EXPECT_GT(a.human.z(), 0.2 * mg);   // a real share each
  EXPECT_LT(a.human.z(), 0.8 * mg);
}

// 0 = the scenario file's mass (10 kg table, 6 kg bucket), then a heavier perturbed version.
INSTANTIATE_TEST_SUITE_P(SimStatics, Table, ::testing::Values(0.0, 15.0));
INSTANTIATE_TEST_SUITE_P(SimStatics, Bucket, ::testing::Values(0.0, 10.0));

// Body grasps held by contact and friction only (no grasp constraint): the front-wrap box hugged
// to the chest on both forearms, and the beam on the right shoulder with the partner at its rear
// end. Checks: the object stays put for the whole run with a posture-holding robot, and its weight
// goes through the right links (statics computed here from the geometry, not by the plant).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "sim/runner/runner.hpp"
#include "tests/sim/scenario_runner.hpp"

using namespace cocarry::sim;

namespace {

struct LinkLoads {
  double total_z = 0;    ///< sum over all body-contact links, world z [N] (negative: pushed down)
  double forearm_z = 0;  ///< ELBOW_* links
  double wrist_z = 0;    ///< WRIST_* links (the wrist F/T sensor bodies and the hands)
  double shoulder_z = 0; ///< SHOULDER_* links
  double chest_x = 0;    ///< WAIST_R (torso), world x
  double wrist_ft_z = 0; ///< both wrist F/T sensors, world z
};

// Contact forces the object applies to each robot link, averaged over the last `window` ticks.
LinkLoads run_and_measure(Runner& r, int window, Eigen::Vector3d& drift_in_torso) {
  Plant& p = r.plant();
  const auto& bodies = p.description().bodies;
  const long ticks = std::lround(r.scenario().duration / 0.005);
  LinkLoads mean;
  const int torso = p.description().body_of_joint("WAIST_R");
  Eigen::Vector3d rel0 = Eigen::Vector3d::Zero();
  for (long k = 0; k < ticks; ++k) {
    r.tick();
    const Eigen::Vector3d rel = p.robot().body_pose(torso).inverse() * r.object()->pose().translation();
    if (std::abs(p.time() - (r.scenario().grasp_time + 0.5)) < 0.0025) rel0 = rel;  // settled on the body
    drift_in_torso = rel - rel0;
    if (k < ticks - window) continue;
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      if (!(p.robot().collider_group[b] & kGroupBodyContact)) continue;
      const Wrench w = contact_wrench_on(p.world(), p.robot().collider(static_cast<int>(b)), Eigen::Vector3d::Zero(), p.settings().dt);
      const std::string& n = bodies[b].name;
      mean.total_z += w.f.z() / window;
      if (n.find("ELBOW") != std::string::npos) mean.forearm_z += w.f.z() / window;
      if (n.find("WRIST") != std::string::npos) mean.wrist_z += w.f.z() / window;
      if (n.find("SHOULDER") != std::string::npos) mean.shoulder_z += w.f.z() / window;
      if (n.find("WAIST_R") != std::string::npos) mean.chest_x += w.f.x() / window;
    }
    mean.wrist_ft_z += (p.ft_world(kFtRightHand).f.z() + p.ft_world(kFtLeftHand).f.z()) / window;
  }
  return mean;
}

}  // namespace

class FrontWrap : public ::testing::TestWithParam<double> {};
class Beam : public ::testing::TestWithParam<double> {};

TEST_P(FrontWrap, BoxRestsOnTheForearmsAgainstTheChest) {
  auto r = load_scenario_runner("carry_box_front_wrap.yaml", GetParam());
  ASSERT_TRUE(r);
  Eigen::Vector3d drift;
  const LinkLoads l = run_and_measure(*r, 200, drift);  // last second
  const double mg = r->object()->spec().mass * 9.81;
  // Held: the box stays where it settled on the body (torso frame) for the 8.5 s after that.
  std::printf("front wrap: body links %.3f N (m g %.3f), forearms %.3f, wrists %.3f, wrist F/T %.3f, chest x %.3f, drift %.2f mm\n",
              l.total_z, mg, l.forearm_z, l.wrist_z, l.wrist_ft_z, l.chest_x, 1e3 * drift.norm());
  EXPECT_LT(drift.norm(), 0.005) << drift.transpose();
  // Load path: the body-contact links carry the whole weight, through the forearms, not the wrists.
  EXPECT_NEAR(l.total_z, -mg, 0.02 * mg);
  EXPECT_LT(l.forearm_z, -0.9 * mg);
  EXPECT_GT(l.wrist_z, -0.05 * mg);
  EXPECT_GT(l.wrist_ft_z, -0.05 * mg);  // the wrist F/T sensors see (almost) none of it
  EXPECT_LT(l.chest_x, -1.0);           // pressed back against the chest (force on the robot: -x)
  // The feet carry robot + box.
  Plant& p = r->plant();
  const double total = p.description().total_mass * 9.81 + mg;
  EXPECT_NEAR(p.ft_world(kFtRightFoot).f.z() + p.ft_world(kFtLeftFoot).f.z(), total, 0.01 * total);
}

TEST_P(Beam, OnTheShoulderSharesItsWeightWithThePartnerAsTheStaticsPredict) {
  auto r = load_scenario_runner("pipe_shoulder.yaml", GetParam());
  ASSERT_TRUE(r);
  Eigen::Vector3d drift;
  const LinkLoads l = run_and_measure(*r, 200, drift);
  const double mg = r->object()->spec().mass * 9.81;
  EXPECT_LT(drift.norm(), 0.005) << drift.transpose();
  const double human_z = r->human()->last_wrench().f.z();
  // Newton: shoulder + partner = m g.
  EXPECT_NEAR(-l.total_z + human_z, mg, 0.01 * mg);
  EXPECT_NEAR(l.shoulder_z, l.total_z, 0.01 * mg);  // all of the robot's share on the shoulder
  EXPECT_GT(l.wrist_ft_z, -0.01 * mg);
  // Moment balance about the shoulder support: the partner's share is m g (xs - xc) / (xs - xh) for a
  // support point xs somewhere on the shoulder's flat top [lo, hi] (x of its collider box).
  Plant& p = r->plant();
  const int shoulder = p.description().body_of_joint("R_SHOULDER_P");
  btVector3 lo, hi;
  p.robot().collider(shoulder)->getCollisionShape()->getAabb(p.robot().collider(shoulder)->getWorldTransform(), lo, hi);
  const double xc = r->object()->pose().translation().x();
  const double xh = r->object()->handle_pose("human").translation().x();
  auto share = [&](double xs) { return mg * (xs - xc) / (xs - xh); };
  std::printf("beam: shoulder %.3f N, partner %.3f N (statics %.3f..%.3f), sum %.3f (m g %.3f), wrist F/T %.3f, drift %.2f mm\n",
              -l.shoulder_z, human_z, share(lo.x()), share(hi.x()), -l.total_z + human_z, mg, l.wrist_ft_z, 1e3 * drift.norm());
  EXPECT_GT(human_z, share(lo.x()) * 0.99);
  EXPECT_LT(human_z, share(hi.x()) * 1.01);
  EXPECT_GT(human_z, 0.15 * mg);  // the partner really carries its part
}

// 0 = the scenario file's mass (5 kg box, 8 kg beam), then a heavier perturbed version.
INSTANTIATE_TEST_SUITE_P(SimBodyGrasp, FrontWrap, ::testing::Values(0.0, 8.0));
INSTANTIATE_TEST_SUITE_P(SimBodyGrasp, Beam, ::testing::Values(0.0, 12.0));

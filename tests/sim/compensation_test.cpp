// The posture hold with static (gravity + measured load) compensation: the PD then only corrects
// what the model does not know, so the torso, neck and arm joints sit on their targets (the support
// legs stay PD-only, see sim/runner/static_compensation.hpp). Checked against the same runs
// with the stiff PD alone, and the standing validation still holds with it.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "sim/runner/runner.hpp"

using namespace cocarry::sim;

namespace {

struct Result {
  RunSummary summary;
  double max_error = 0;      ///< max |q - q_target| over the compensated joints (torso, neck, arms) at the end [rad]
  double max_leg_error = 0;  ///< same over the support legs (PD only in both runs)
  std::string worst;
};

Result run(const std::string& file, bool compensate, double duration) {
  Scenario sc;
  std::string err;
  EXPECT_TRUE(load_scenario(std::string(COCARRY_SIM_SCENARIO_DIR) + "/" + file, sc, err)) << err;
  sc.gravity_compensation = compensate;
  sc.duration = duration;
  auto r = Runner::create(sc, err);
  EXPECT_TRUE(r) << err;
  Result res;
  if (!r) return res;
  res.summary = r->run(RunOptions{}, nullptr);
  const auto& q = r->plant().sensors().q;
  for (std::size_t j = 0; j < q.size(); ++j) {
    const std::string& name = r->plant().joint_names()[j];
    const bool leg = name.find("HIP") != std::string::npos || name.find("KNEE") != std::string::npos ||
                     name.find("ANKLE") != std::string::npos;
    const double e = std::abs(q[j] - r->initial_posture()[j]);
    if (leg) {
      res.max_leg_error = std::max(res.max_leg_error, e);
      continue;
    }
    if (e > res.max_error) {
      res.max_error = e;
      res.worst = r->plant().joint_names()[j];
    }
  }
  return res;
}

}  // namespace

TEST(SimCompensation, StandingJointsSitOnTheirTargetsAndTheValidationStillHolds) {
  const Result pd = run("stand.yaml", false, 10.0);
  const Result gc = run("stand.yaml", true, 10.0);
  std::printf("standing: max upper-body joint error PD %.5f rad (%s), compensated %.5f rad (%s); legs %.5f / %.5f; drift %.4f / %.4f mm\n",
              pd.max_error, pd.worst.c_str(), gc.max_error, gc.worst.c_str(), pd.max_leg_error, gc.max_leg_error,
              pd.summary.max_foot_drift_mm, gc.summary.max_foot_drift_mm);
  EXPECT_FALSE(gc.summary.fell);
  EXPECT_LT(gc.summary.max_foot_drift_mm, 1.0);
  EXPECT_LT(gc.summary.ankle_error_pct, 1.0);
  EXPECT_LT(gc.max_error, 0.05 * pd.max_error);
  EXPECT_LT(gc.max_leg_error, 1.2 * pd.max_leg_error);
}

TEST(SimCompensation, HeldBoxLoadIsCompensatedFromTheWristSensors) {
  const Result pd = run("carry_box.yaml", false, 4.0);
  const Result gc = run("carry_box.yaml", true, 4.0);
  std::printf("carrying: max joint error PD %.5f rad (%s), compensated %.5f rad (%s); wrists %.3f / %.3f N\n", pd.max_error,
              pd.worst.c_str(), gc.max_error, gc.worst.c_str(), pd.summary.wrist_fz_sum, gc.summary.wrist_fz_sum);
  EXPECT_FALSE(gc.summary.fell);
  EXPECT_TRUE(gc.summary.grasped);
  EXPECT_LT(gc.max_error, 0.05 * pd.max_error);
}

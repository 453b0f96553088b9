// Lockstep determinism: the same scenario gives the same log, bit for bit.
#include <gtest/gtest.h>

#include "sim/runner/runner.hpp"

using namespace cocarry::sim;

namespace {
std::string run_csv(const std::string& yaml) {
  Scenario sc;
  std::string err;
  EXPECT_TRUE(parse_scenario(yaml, "det.yaml", sc, err)) << err;
  auto r = Runner::create(sc, err);
  EXPECT_TRUE(r) << err;
  RunLog log;
  r->run(RunOptions{}, &log);
  return log.to_csv();
}
const char* kCarry =
    "duration: 2\n"
    "robot:\n  posture: {R_SHOULDER_P: 0.0, L_SHOULDER_P: 0.0, R_SHOULDER_R: 0.0, L_SHOULDER_R: 0.0, R_ELBOW_P: -1.57, L_ELBOW_P: -1.57}\n"
    "controller: {kind: posture_hold, target: {WAIST_P: 0.2}, start: 0.2, ramp: 1.0}\n"
    "object:\n  kind: box\n  grasp: {type: hands}\n"
    "human:\n  behaviour: follower\n  forces: [{t0: 0.5, t1: 1.5, force: [20, 0, 0]}]\n";
}  // namespace

TEST(SimDeterminism, TwoRunsGiveIdenticalLogs) {
  const std::string a = run_csv(kCarry), b = run_csv(kCarry);
  ASSERT_GT(a.size(), 100000u);
  EXPECT_TRUE(a == b);
}

TEST(SimDeterminism, SeededNoiseIsReproducibleAndSeedMatters) {
  const std::string noisy = std::string(kCarry) + "plant:\n  noise: {ft_force_std: 0.5, gyro_std: 0.001, seed: 7}\n";
  const std::string other = std::string(kCarry) + "plant:\n  noise: {ft_force_std: 0.5, gyro_std: 0.001, seed: 8}\n";
  const std::string a = run_csv(noisy), b = run_csv(noisy), c = run_csv(other);
  EXPECT_TRUE(a == b);
  EXPECT_FALSE(a == c);
}

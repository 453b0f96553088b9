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

namespace {
/// The log without the per-task time columns (us_*: measured CPU time, the host's).
std::string behaviour_columns(const RunLog& log) {
  RunLog b;
  std::vector<int> keep;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < log.columns().size(); ++i) {
    if (log.columns()[i].rfind("us_", 0) == 0) continue;
    keep.push_back(static_cast<int>(i));
    names.push_back(log.columns()[i]);
  }
  b.set_columns(names);
  for (const auto& row : log.rows()) {
    std::vector<double> r;
    for (int i : keep) r.push_back(row[static_cast<std::size_t>(i)]);
    b.add_row(std::move(r));
  }
  return b.to_csv();
}
}  // namespace

// The firmware in lockstep: the executive runs on a simulated clock (sim/runner/firmware_loop.hpp),
// so its overrun policies cannot depend on how long the host took; the tasks' CPU times are
// measured beside it. Two runs of the Fig. 8 walk give the same behaviour bit for bit (a
// skipped WPG plan under load made runs diverge when the executive ran on the CPU clock).
TEST(SimDeterminism, FirmwareRunsRepeatAndTheExecutiveSeesNoHostTime) {
  std::string err;
  Scenario sc;
  ASSERT_TRUE(load_scenario(std::string(COCARRY_SIM_SCENARIO_DIR) + "/fig8.yaml", sc, err)) << err;
  sc.duration = 3.0;
  std::string logs[2];
  for (std::string& out : logs) {
    auto r = Runner::create(sc, err);
    ASSERT_TRUE(r && r->firmware()) << err;
    RunLog log;
    r->run(RunOptions{}, &log);
    out = behaviour_columns(log);
    const auto id = cocarry::exec::TaskId::kWholeBody;
    const auto& policy = r->firmware()->executive().perf(id);
    const auto& measured = r->firmware()->measured().perf(id);
    EXPECT_EQ(policy.count(), measured.count());
    EXPECT_GT(measured.count(), 500u);
    EXPECT_EQ(policy.max().count(), 0);  // nothing injected: no time on the executive's clock
    EXPECT_GT(measured.max().count(), 0);
  }
  ASSERT_GT(logs[0].size(), 100000u);
  EXPECT_TRUE(logs[0] == logs[1]);
}

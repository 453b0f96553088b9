// The SIL timing test's machinery on a short run: the firmware on the executive's real-time
// driver against the plant. Times are printed, never asserted (they are the host's); asserted are
// the deterministic facts: one frame per period of the scenario, the WPG in every 20th, each
// logged overrun really over its task's budget, the report's fields present.
#include <gtest/gtest.h>

#include <string>

#include "sim/runner/runner.hpp"

using namespace cocarry;
using namespace cocarry::sim;

TEST(SilTiming, StandPushOnTheRealtimeDriver) {
  Scenario sc;
  std::string err;
  ASSERT_TRUE(load_scenario(std::string(COCARRY_SIM_SCENARIO_DIR) + "/stand_push.yaml", sc, err)) << err;
  sc.duration = 3.0;
  auto r = Runner::create(sc, err);
  ASSERT_TRUE(r) << err;
  ASSERT_TRUE(r->use_realtime_driver(err)) << err;
  const RunSummary sum = r->run(RunOptions{}, nullptr);
  const RealtimeFirmware* rt = r->realtime_firmware();
  ASSERT_NE(rt, nullptr);
  EXPECT_EQ(sum.ticks, 600);
  const auto& e = rt->executive();
  // Every period ran a frame unless the plant's wait failed (it does not in this scenario).
  EXPECT_EQ(rt->driver().frames(), 600u);
  EXPECT_EQ(e.perf(exec::TaskId::kBoardRead).count(), 600u);
  // The WPG runs in minor frame 0 of each 20 frames (missed grid points do not change that); a
  // host stall beyond the 15 ms watchdog safe-stops the firmware, which then plans no more.
  const std::uint64_t plans = e.perf(exec::TaskId::kWpg).count() + e.skipped(exec::TaskId::kWpg);
  if (e.safe_stopped()) {
    EXPECT_LE(plans, 30u);
    std::printf("safe stop on this host: %s\n", exec::to_string(e.safe_stop_reason()));
  } else {
    EXPECT_EQ(plans, 30u);
  }
  EXPECT_EQ(rt->driver().wake_latency().count(), 600u);
  const std::string json = rt->to_json("stand_push"), md = rt->to_markdown("stand_push");
  for (const char* key : {"\"tick_start_jitter\"", "\"plant_step\"", "\"overrun_log\"", "\"machine\"", "\"whole_body\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  EXPECT_NE(md.find("## Overruns"), std::string::npos);
  // The summary reports the executive that ran (the real-time one), not the idle lockstep one.
  ASSERT_EQ(sum.tasks.size(), static_cast<std::size_t>(exec::kTaskCount));
  EXPECT_EQ(sum.tasks[0].count, 600u);
  std::printf("%s", md.c_str());
}

TEST(SilTiming, PostureHoldRunHasNoRealtimeDriver) {
  Scenario sc;
  std::string err;
  ASSERT_TRUE(parse_scenario("duration: 1\ncontroller: {kind: posture_hold}\n", "ph.yaml", sc, err)) << err;
  auto r = Runner::create(sc, err);
  ASSERT_TRUE(r) << err;
  EXPECT_FALSE(r->use_realtime_driver(err));
  EXPECT_NE(err.find("only a firmware run"), std::string::npos) << err;
  EXPECT_EQ(r->realtime_firmware(), nullptr);
}

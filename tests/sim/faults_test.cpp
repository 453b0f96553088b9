// The fault campaign (sim/faults, docs/faults.md): the short subset passes every check, and the
// checks themselves fail when the declared outcome is wrong (a negative control, so a check that
// cannot fail would show here).
#include <gtest/gtest.h>

#include <string>

#include "sim/faults/campaign.hpp"

namespace cocarry::faults {
namespace {

std::string scenario(const char* name) { return std::string(COCARRY_SIM_SCENARIO_DIR) + "/" + name + ".yaml"; }

const Check* find(const RowResult& r, const std::string& name) {
  for (const Check& c : r.checks)
    if (c.name == name) return &c;
  return nullptr;
}

CampaignOptions quick() {
  CampaignOptions o;
  o.settle_s = 1.5;  // enough for the 20 ms / 100 ms confirmations and the safe state's first second
  return o;
}

// A wrist F/T dropout while walking: the board marks the sensor stale, the FSM confirms a sensor
// fault (20 ms) and leaves walk_to_object for safe_stop, the robot stands.
TEST(Faults, WristDropoutWhileWalkingIsASensorFaultToSafeStop) {
  const RowResult r = run_row(scenario("carry_stretcher"), *find_fault("ft_dropout"), Phase::kWalk, quick());
  ASSERT_TRUE(r.reached);
  for (const Check& c : r.checks) EXPECT_TRUE(c.pass) << c.name << ": " << c.detail;
  EXPECT_EQ(r.fault_taken, "sensor_fault");
  EXPECT_EQ(r.fault_from, "walk_to_object");
  EXPECT_EQ(r.fault_to, "safe_stop");
  // Confirmed within the 20 ms confirm time plus the stale timeout (12 ms) and a frame or two.
  EXPECT_LE(static_cast<double>(r.fault_tick) * 0.005 - r.t_inject, 0.06);
}

// Negative control: the same injection declared as harmless must fail its transition check (and
// only that one: the robot still stands and the commands stay in their limits).
TEST(Faults, AWrongDeclarationFailsTheRow) {
  FaultSpec wrong = *find_fault("ft_dropout");
  wrong.detect = Detect::kStale;
  wrong.fsm_fault = fsm::Fault::kNone;
  const RowResult r = run_row(scenario("carry_stretcher"), wrong, Phase::kWalk, quick());
  ASSERT_TRUE(r.reached);
  EXPECT_FALSE(r.pass());
  ASSERT_NE(find(r, "transition"), nullptr);
  EXPECT_FALSE(find(r, "transition")->pass);
  EXPECT_TRUE(find(r, "detected")->pass) << find(r, "detected")->detail;  // the stale events are counted
  EXPECT_TRUE(find(r, "no_fall")->pass);
  EXPECT_TRUE(find(r, "commands_in_limits")->pass);
}

// An 8 ms whole-body overrun while walking: counted by the executive, nothing else happens.
TEST(Faults, OneWholeBodyOverrunIsCountedAndTolerated) {
  const RowResult r = run_row(scenario("carry_stretcher"), *find_fault("wbc_overrun_8ms"), Phase::kWalk, quick());
  ASSERT_TRUE(r.reached);
  for (const Check& c : r.checks) EXPECT_TRUE(c.pass) << c.name << ": " << c.detail;
  EXPECT_TRUE(r.fault_taken.empty());
}

// A 15 ms CRC burst (three frames): counted as CRC errors, shorter than the sensor fault's confirm
// time, no transition.
TEST(Faults, AShortCrcBurstIsCountedAndTolerated) {
  const RowResult r = run_row(scenario("carry_stretcher"), *find_fault("crc_burst_15ms"), Phase::kWalk, quick());
  ASSERT_TRUE(r.reached);
  for (const Check& c : r.checks) EXPECT_TRUE(c.pass) << c.name << ": " << c.detail;
}

// A wrist dropout during the lift: sensor_fault, lift -> safe_hold, and the held stretcher stays
// up with the partner's force under the limit (the safe hold freezes the upper body; with q0's
// posture the arms swung, the partner took 250 N and the stretcher slipped out).
TEST(Faults, WristDropoutDuringTheLiftHoldsTheObject) {
  const RowResult r = run_row(scenario("carry_stretcher"), *find_fault("ft_dropout"), Phase::kLift, CampaignOptions{});
  ASSERT_TRUE(r.reached);
  for (const Check& c : r.checks) EXPECT_TRUE(c.pass) << c.name << ": " << c.detail;
  EXPECT_EQ(r.fault_from, "lift");
  EXPECT_EQ(r.fault_to, "safe_hold");
}

// A one-frame 500 N spike on the wrist during the squeeze: no transition, no fall (the wrist
// median; on its own the spike latched the guarded squeeze short of the handle and the robot fell).
TEST(Faults, AOneFrameWristSpikeDuringTheSqueezeChangesNothing) {
  const RowResult r = run_row(scenario("carry_stretcher"), *find_fault("ft_spike_+500N"), Phase::kGrasp, CampaignOptions{});
  ASSERT_TRUE(r.reached);
  for (const Check& c : r.checks) EXPECT_TRUE(c.pass) << c.name << ": " << c.detail;
}

TEST(Faults, PhasesOutsideAFaultsSetAreNotApplicable) {
  const RowResult r = run_row(scenario("carry_stretcher"), *find_fault("partner_lets_go"), Phase::kWalk, quick());
  EXPECT_FALSE(r.applicable);
  EXPECT_TRUE(r.checks.empty());
}

TEST(Faults, AMissingScenarioFailsWithTheLoadersMessage) {
  const RowResult r = run_row("/nonexistent/x.yaml", *find_fault("ft_dropout"), Phase::kWalk, quick());
  EXPECT_FALSE(r.pass());
  ASSERT_FALSE(r.checks.empty());
  EXPECT_EQ(r.checks[0].name, "scenario");
  EXPECT_FALSE(r.checks[0].detail.empty());
}

}  // namespace
}  // namespace cocarry::faults

// The fault campaign (sim/faults, docs/faults.md): the short subset passes every check, and the
// checks themselves fail when the declared outcome is wrong (a negative control, so a check that
// cannot fail would show here).
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "sim/faults/campaign.hpp"
#include "sim/runner/runner.hpp"
#include "sim/runner/scenario.hpp"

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

// The stands' force on the object (the plant truth the let-go rows use) is its weight while it
// rests on the bench before anyone touches it: m g from Bullet's contact impulses.
TEST(Faults, ObjectSupportForceIsTheWeightOnTheBench) {
  std::string error;
  sim::Scenario sc;
  ASSERT_TRUE(sim::load_scenario(scenario("carry_stretcher"), sc, error)) << error;
  std::unique_ptr<sim::Runner> rn = sim::Runner::create(sc, error);
  ASSERT_TRUE(rn) << error;
  for (int k = 0; k < 100; ++k) rn->tick();  // 0.5 s: the robot ramps, far from the stretcher
  const double weight = sc.object.mass * 9.81;
  EXPECT_NEAR(rn->object_support_force(), weight, 0.05 * weight);
}

// A let-go over the bench (the stretcher rides 2-5 cm above a bench along its whole path): the
// bench takes the partner's share, the robot's wrists see no change; the row says so and checks
// the outcome only. Vertical balance: the bench's gain is the partner's share.
TEST(Faults, ALetGoOverTheBenchIsAbsorbedByIt) {
  const RowResult r = run_row(scenario("carry_stretcher"), *find_fault("partner_lets_go"), Phase::kLift, quick());
  ASSERT_TRUE(r.reached);
  EXPECT_GT(r.partner_share_N, 5.0);
  EXPECT_NEAR(r.support_gain_N, r.partner_share_N, 0.3 * r.partner_share_N);
  const Check* d = find(r, "detected");
  ASSERT_NE(d, nullptr);
  EXPECT_NE(d->detail.find("absorbed"), std::string::npos) << d->detail;
  for (const Check& c : r.checks) EXPECT_TRUE(c.pass) << c.name << ": " << c.detail;
}

// The table has nothing under its far end: the let-go unloads the wrists and the FSM takes
// partner_let_go to safe_hold.
TEST(Faults, ALetGoInTheOpenIsDetected) {
  const RowResult r = run_row(scenario("carry_table"), *find_fault("partner_lets_go"), Phase::kCarry, quick());
  ASSERT_TRUE(r.reached);
  EXPECT_LT(r.support_gain_N, 0.1 * r.partner_share_N);
  EXPECT_EQ(r.fault_taken, "partner_let_go");
  for (const Check& c : r.checks) EXPECT_TRUE(c.pass) << c.name << ": " << c.detail;
}

// Solver faults: an operator caps the whole-body QP at one active-set change while the robot
// walks to the stretcher. The real solver stops at its cap at the next contact switch, the tick
// takes its failure policy, the FSM confirms qp_failed (3 ticks) and goes to safe_stop; the robot
// stays up. The MPC capped at one: its plans fail (counted in telemetry), nothing else reacts.
TEST(Faults, AnIterationCapOfOneWhileWalkingIsAQpFailureToSafeStop) {
  const RowResult r = run_row(scenario("carry_stretcher"), *find_fault("wbc_iteration_cap_1"), Phase::kWalk, quick());
  ASSERT_TRUE(r.reached);
  EXPECT_EQ(r.fault_taken, "qp_failed");
  EXPECT_EQ(r.fault_to, "safe_stop");
  for (const Check& c : r.checks) EXPECT_TRUE(c.pass) << c.name << ": " << c.detail;
  const RowResult p = run_row(scenario("carry_stretcher"), *find_fault("wpg_iteration_cap_1"), Phase::kWalk, quick());
  ASSERT_TRUE(p.reached);
  for (const Check& c : p.checks) EXPECT_TRUE(c.pass) << c.name << ": " << c.detail;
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

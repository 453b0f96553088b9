// Command validation (fw/comm/command_check): malformed samples are refused with the right
// reason and leave the checker's state as it was; valid ones become the CommandRecord the tick
// applies. The limits are the controller's own (app::ModeLimits).
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "cocarry.h"
#include "fw/comm/command_check.hpp"
#include "tests/comm/command_sample.hpp"

using namespace cocarry;
using namespace cocarry::comm;

namespace {

constexpr std::int64_t kMs = 1'000'000;

cocarry_comm_Command mode(std::uint64_t seq, std::uint8_t behaviour, double vx, double vy = 0, double yaw = 0) {
  cocarry_comm_Command c{};
  c.seq = seq;
  c.kind = static_cast<std::uint8_t>(app::CommandKind::kMode);
  c.behaviour = behaviour;
  c.vx = vx;
  c.vy = vy;
  c.yaw_rate = yaw;
  return c;
}

cocarry_comm_Command param(std::uint64_t seq, std::uint8_t id, double value) {
  cocarry_comm_Command c = cocarry::testing::command_sample(seq, app::CommandKind::kParam);
  c.param = id;
  c.value = value;
  return c;
}

constexpr std::uint8_t kLead = static_cast<std::uint8_t>(app::Behaviour::kLead);
constexpr std::uint8_t kFollow = static_cast<std::uint8_t>(app::Behaviour::kFollow);

}  // namespace

TEST(CommandCheck, ValidModeBecomesTheRecord) {
  CommandCheck chk;
  const CheckResult r = chk.check(mode(7, kLead, 0.1, -0.05, 0.2), 0);
  ASSERT_EQ(r.reject, Reject::kNone) << r.reason;
  EXPECT_TRUE(r.reason.empty());
  EXPECT_EQ(r.record.sequence, 7u);
  EXPECT_EQ(r.record.kind, app::CommandKind::kMode);
  EXPECT_EQ(r.record.mode.behaviour, app::Behaviour::kLead);
  EXPECT_EQ(r.record.mode.vx, 0.1);
  EXPECT_EQ(r.record.mode.vy, -0.05);
  EXPECT_EQ(r.record.mode.yaw_rate, 0.2);
  EXPECT_EQ(chk.last_sequence(), 7u);
}

TEST(CommandCheck, MalformedSamplesAreRefusedWithTheirReason) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    cocarry_comm_Command c;
    Reject want;
  };
  cocarry_comm_Command unknown_param = param(1, app::kParamCount, 1.0);
  cocarry_comm_Command unknown_param2 = param(1, 255, 1.0);
  cocarry_comm_Command nan_param = param(1, static_cast<std::uint8_t>(app::ParamId::kFollowDampingX), nan);
  cocarry_comm_Command inf_param = param(1, static_cast<std::uint8_t>(app::ParamId::kZmpMarginY), -inf);
  cocarry_comm_Command low_param = param(1, static_cast<std::uint8_t>(app::ParamId::kFollowDampingX), 0.0);
  cocarry_comm_Command high_param = param(1, static_cast<std::uint8_t>(app::ParamId::kMaxSpeed), 0.5);
  cocarry_comm_Command bad_role = cocarry::testing::command_sample(1, app::CommandKind::kRole);
  bad_role.role = 2;  // CommandRole has leader 0, follower 1
  const Case cases[] = {
      {cocarry::testing::command_sample(1, app::CommandKind::kCount), Reject::kUnknownKind},
      {cocarry::testing::command_sample(1, static_cast<app::CommandKind>(255)), Reject::kUnknownKind},
      {mode(1, 3, 0.0), Reject::kUnknownBehaviour},
      {mode(1, 200, 0.0), Reject::kUnknownBehaviour},
      {bad_role, Reject::kUnknownRole},
      {mode(1, kLead, nan), Reject::kNotFinite},
      {mode(1, kLead, 0.0, inf), Reject::kNotFinite},
      {mode(1, kLead, 0.0, 0.0, -inf), Reject::kNotFinite},
      {mode(1, kLead, 0.31), Reject::kOutOfRange},   // ModeLimits: 0.3 m/s
      {mode(1, kLead, 0.0, -0.5), Reject::kOutOfRange},
      {mode(1, kLead, 0.0, 0.0, 0.4), Reject::kOutOfRange},  // 0.3 rad/s
      {mode(1, kFollow, 0.1), Reject::kInvalid},     // only the leader tracks a velocity
      {mode(0, kLead, 0.1), Reject::kWrongSequence},  // 0 is never a sequence number
      {unknown_param, Reject::kUnknownParam},
      {unknown_param2, Reject::kUnknownParam},
      {nan_param, Reject::kNotFinite},
      {inf_param, Reject::kNotFinite},
      {low_param, Reject::kOutOfRange},   // B >= 50 N s/m
      {high_param, Reject::kOutOfRange},  // the speed limit only goes down from 0.3 m/s
  };
  for (const Case& k : cases) {
    CommandCheck chk;
    const CheckResult r = chk.check(k.c, 0);
    EXPECT_EQ(r.reject, k.want) << "kind " << int(k.c.kind) << " behaviour " << int(k.c.behaviour) << ": " << r.reason;
    EXPECT_EQ(r.reason.rfind(to_string(k.want), 0), 0u) << r.reason;  // the reason starts with the code's name
    EXPECT_EQ(chk.last_sequence(), 0u) << "a refused command changed the sequence";
  }
}

TEST(CommandCheck, SequenceMustIncrease) {
  CommandCheck chk(app::ModeLimits{}, 0);
  ASSERT_EQ(chk.check(cocarry::testing::command_sample(10, app::CommandKind::kStop), 0).reject, Reject::kNone);
  EXPECT_EQ(chk.check(cocarry::testing::command_sample(10, app::CommandKind::kStop), 1).reject, Reject::kWrongSequence);  // replay
  EXPECT_EQ(chk.check(cocarry::testing::command_sample(9, app::CommandKind::kStop), 2).reject, Reject::kWrongSequence);   // older
  EXPECT_EQ(chk.last_sequence(), 10u);
  EXPECT_EQ(chk.check(cocarry::testing::command_sample(11, app::CommandKind::kStop), 3).reject, Reject::kNone);
}

TEST(CommandCheck, TooFrequentIsRefusedUntilTheIntervalPassed) {
  CommandCheck chk(app::ModeLimits{}, 20 * kMs);
  ASSERT_EQ(chk.check(cocarry::testing::command_sample(1, app::CommandKind::kStart), 100 * kMs).reject, Reject::kNone);
  const CheckResult r = chk.check(cocarry::testing::command_sample(2, app::CommandKind::kPlace), 119 * kMs);
  EXPECT_EQ(r.reject, Reject::kTooFrequent) << r.reason;
  // The refused one did not restart the interval nor take its sequence number.
  EXPECT_EQ(chk.check(cocarry::testing::command_sample(2, app::CommandKind::kPlace), 120 * kMs).reject, Reject::kNone);
}

TEST(CommandCheck, AbortIsNeverRateLimitedNorSequenceChecked) {
  CommandCheck chk(app::ModeLimits{}, 20 * kMs);
  ASSERT_EQ(chk.check(cocarry::testing::command_sample(5, app::CommandKind::kStop), 0).reject, Reject::kNone);
  const CheckResult r = chk.check(cocarry::testing::command_sample(1, app::CommandKind::kAbort), 1 * kMs);  // old seq, 1 ms later
  EXPECT_EQ(r.reject, Reject::kNone) << r.reason;
  EXPECT_EQ(r.record.kind, app::CommandKind::kAbort);
  EXPECT_EQ(chk.last_sequence(), 5u);
}

TEST(CommandCheck, TheLimitsAreTheControllers) {
  app::ModeLimits tight;
  tight.max_speed = 0.05;
  CommandCheck chk(tight, 0);
  EXPECT_EQ(chk.check(mode(1, kLead, 0.1), 0).reject, Reject::kOutOfRange);
  EXPECT_EQ(chk.check(mode(1, kLead, 0.05), 0).reject, Reject::kNone);
}

TEST(CommandCheck, RoleCommandCarriesTheRole) {
  CommandCheck chk;
  cocarry_comm_Command c = cocarry::testing::command_sample(3, app::CommandKind::kRole);
  c.role = static_cast<std::uint8_t>(app::CommandRole::kFollower);
  const CheckResult r = chk.check(c, 0);
  ASSERT_EQ(r.reject, Reject::kNone);
  EXPECT_EQ(r.record.role, app::CommandRole::kFollower);
}

TEST(CommandCheck, EveryParameterIsAcceptedOnItsRangeAndRefusedOutsideIt) {
  for (int i = 0; i < app::kParamCount; ++i) {
    const app::ParamSpec& p = app::kParamSpecs[i];
    const auto id = static_cast<std::uint8_t>(i);
    const double span = p.max - p.min;
    const double mid = p.integer ? std::floor(0.5 * (p.min + p.max)) : 0.5 * (p.min + p.max);
    for (const double v : {p.min, p.max, mid}) {
      CommandCheck chk(app::ModeLimits{}, 0);
      const CheckResult r = chk.check(param(1, id, v), 0);
      ASSERT_EQ(r.reject, Reject::kNone) << p.name << " " << v << ": " << r.reason;
      EXPECT_EQ(r.record.kind, app::CommandKind::kParam);
      EXPECT_EQ(r.record.param, static_cast<app::ParamId>(i));
      EXPECT_EQ(r.record.value, v);
    }
    const double beyond = p.integer ? 1.0 : 1e-6 * span;
    for (const double v : {p.min - beyond, p.max + beyond}) {
      CommandCheck chk(app::ModeLimits{}, 0);
      const CheckResult r = chk.check(param(1, id, v), 0);
      EXPECT_EQ(r.reject, Reject::kOutOfRange) << p.name << " " << v;
      // The reason names the parameter and its range.
      EXPECT_NE(r.reason.find(p.name), std::string::npos) << r.reason;
      EXPECT_NE(r.reason.find(p.unit), std::string::npos) << r.reason;
    }
  }
}

// An iteration cap is a whole number: a fraction is refused as invalid (not as out of range,
// not silently truncated), naming the parameter.
TEST(CommandCheck, AWholeNumberParameterRefusesAFraction) {
  int integers = 0;
  for (int i = 0; i < app::kParamCount; ++i) {
    const app::ParamSpec& p = app::kParamSpecs[i];
    if (!p.integer) continue;
    ++integers;
    CommandCheck chk(app::ModeLimits{}, 0);
    const CheckResult r = chk.check(param(1, static_cast<std::uint8_t>(i), p.min + 0.5), 0);
    EXPECT_EQ(r.reject, Reject::kInvalid) << p.name;
    EXPECT_NE(r.reason.find(p.name), std::string::npos) << r.reason;
    EXPECT_NE(r.reason.find("whole number"), std::string::npos) << r.reason;
  }
  EXPECT_EQ(integers, 2);  // wbc_max_iterations, wpg_max_iterations
}

TEST(CommandCheck, ParameterNamesAreUniqueAndFindTheirId) {
  for (int i = 0; i < app::kParamCount; ++i) {
    app::ParamId id{};
    ASSERT_TRUE(app::param_from_name(app::kParamSpecs[i].name, id)) << app::kParamSpecs[i].name;
    EXPECT_EQ(static_cast<int>(id), i);
    EXPECT_LT(app::kParamSpecs[i].min, app::kParamSpecs[i].max);
  }
  app::ParamId id{};
  EXPECT_FALSE(app::param_from_name("follow_damping", id));
  EXPECT_FALSE(app::param_from_name(nullptr, id));
}

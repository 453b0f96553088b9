// The bridge over DDS on loopback (one process: the test's subscribers are separate participants):
// a telemetry record comes out as the samples with the same values; commands, valid and
// malformed, reach the command ring or the events topic with their reason; overflows of either
// ring are counted and reported.
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "cocarry.h"
#include "fw/comm/bridge.hpp"
#include "fw/comm/events.hpp"
#include "tests/comm/command_sample.hpp"
#include "tests/comm/dds_test_env.hpp"

using namespace cocarry;
using namespace cocarry::comm;
using namespace std::chrono_literals;

namespace {

struct Rig {
  app::TelemetryRing telemetry;
  app::CommandRing commands;
  std::unique_ptr<Bridge> bridge;
  dds_entity_t pp = 0;
  DomainConfig cfg;

  explicit Rig(BridgeSettings s = {}) {
    cfg = cocarry::testing::test_domain();
    bridge = std::make_unique<Bridge>(telemetry, commands, nullptr, s);
    std::string why;
    EXPECT_EQ(bridge->open(cfg, &why), Status::kOk) << why;
    pp = create_participant(cfg, &why);
    EXPECT_GT(pp, 0) << why;
  }
  ~Rig() {
    bridge.reset();
    if (pp > 0) dds_delete(pp);
  }
  /// Polls the bridge until pred() or the timeout.
  template <typename F>
  bool poll_until(F pred, std::chrono::milliseconds timeout = 3000ms) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      bridge->poll_once();
      if (pred()) return true;
      std::this_thread::sleep_for(2ms);
    }
    return false;
  }
};

app::TelemetryRecord sample_record(std::uint64_t tick) {
  app::TelemetryRecord r;
  r.tick = tick;
  r.stamp_ns = static_cast<std::int64_t>(tick) * 5'000'000;
  r.phase = app::Phase::kActive;
  r.behaviour = 1;
  r.qp_iterations = 17;
  r.n_joints = 32;
  for (int j = 0; j < 32; ++j) {
    r.q[j] = 0.01 * j;
    r.qdot[j] = -0.02 * j;
    r.tau[j] = 0.5 * j;
  }
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 6; ++i) r.wrench[k][i] = 10.0 * k + i;
  r.base_pos[2] = 0.8;
  r.base_quat[0] = 0.1;
  r.base_quat[3] = std::sqrt(1 - 0.01);
  r.com_ref[0] = 0.03;
  r.zmp_meas[1] = -0.02;
  r.h_ext[0] = 12.5;
  r.imu_accel[2] = 9.81;
  r.fsm_state = 4;
  r.n_footsteps = 2;
  r.footstep_foot[1] = 1;
  r.footstep_pose[1][0] = 0.35;
  r.footstep_land_ns[1] = 7'000'000'000;
  r.param_revision = 3;
  r.param_pending = 0x10;
  r.params[app::kParamCount - 1] = 0.25;
  return r;
}

}  // namespace

TEST(CommBridge, TelemetryRecordArrivesWithItsValues) {
  Rig rig;
  const dds_entity_t rs = cocarry::testing::make_reader(rig.pp, &cocarry_comm_RobotState_desc, topic_name(Topic::kRobotState),
                                               Topic::kRobotState);
  const dds_entity_t cs = cocarry::testing::make_reader(rig.pp, &cocarry_comm_ControllerState_desc,
                                               topic_name(Topic::kControllerState), Topic::kControllerState);
  ASSERT_GT(rs, 0);
  ASSERT_GT(cs, 0);
  ASSERT_TRUE(cocarry::testing::wait_reader_matched(rs, 1, 3000ms));
  ASSERT_TRUE(cocarry::testing::wait_reader_matched(cs, 1, 3000ms));
  const app::TelemetryRecord r = sample_record(42);
  ASSERT_EQ(rig.telemetry.push(r), Status::kOk);
  EXPECT_EQ(rig.bridge->poll_once(), 1u);
  cocarry_comm_RobotState got{};
  ASSERT_EQ(cocarry::testing::take_flat(rs, &got, 1, 3000ms), 1);
  EXPECT_EQ(got.tick, 42u);
  EXPECT_EQ(got.stamp_ns, 42 * 5'000'000);
  EXPECT_EQ(got.n_joints, 32);
  for (int j = 0; j < 32; ++j) {
    EXPECT_EQ(got.q[j], 0.01 * j);
    EXPECT_EQ(got.qdot[j], -0.02 * j);
    EXPECT_EQ(got.tau[j], 0.5 * j);
  }
  EXPECT_EQ(got.wrench[3][5], 35.0);  // right wrist (hal::ForceSensor 3), torque z
  EXPECT_EQ(got.wrench[0][0], 0.0);
  EXPECT_EQ(got.base_position[2], 0.8);
  EXPECT_EQ(got.base_orientation[0], 0.1);
  EXPECT_EQ(got.imu_accel[2], 9.81);
  cocarry_comm_ControllerState c{};
  ASSERT_EQ(cocarry::testing::take_flat(cs, &c, 1, 3000ms), 1);
  EXPECT_EQ(c.tick, 42u);
  EXPECT_EQ(c.phase, static_cast<std::uint8_t>(app::Phase::kActive));
  EXPECT_EQ(c.qp_iterations, 17);
  EXPECT_EQ(c.com_ref[0], 0.03);
  EXPECT_EQ(c.zmp_meas[1], -0.02);
  EXPECT_EQ(c.h_ext[0], 12.5);
  EXPECT_EQ(c.fsm_state, 4);
  EXPECT_EQ(c.n_footsteps, 2);
  EXPECT_EQ(c.footstep_foot[1], 1);
  EXPECT_EQ(c.footstep_pose[1][0], 0.35);
  EXPECT_EQ(c.footstep_land_ns[1], 7'000'000'000);
  EXPECT_EQ(c.param_revision, 3u);
  EXPECT_EQ(c.param_pending, 0x10);
  EXPECT_EQ(c.params[app::kParamCount - 1], 0.25);
  EXPECT_EQ(rig.bridge->stats().published, 1u);
}

TEST(CommBridge, CommandsAreValidatedAndRejectionsExplained) {
  BridgeSettings s;
  s.min_command_interval_ns = 0;  // the rate check has its own test below
  Rig rig(s);
  const dds_entity_t w = cocarry::testing::make_writer(rig.pp, &cocarry_comm_Command_desc, topic_name(Topic::kCommand), Topic::kCommand);
  const dds_entity_t ev = cocarry::testing::make_reader(rig.pp, &cocarry_comm_Event_desc, topic_name(Topic::kEvents), Topic::kEvents);
  ASSERT_GT(w, 0);
  ASSERT_GT(ev, 0);
  ASSERT_TRUE(cocarry::testing::wait_matched(w, 1, 3000ms));
  ASSERT_TRUE(cocarry::testing::wait_reader_matched(ev, 1, 3000ms));

  cocarry_comm_Command good = cocarry::testing::command_sample(1, app::CommandKind::kMode);
  good.behaviour = static_cast<std::uint8_t>(app::Behaviour::kLead);
  good.vx = 0.1;
  cocarry_comm_Command nan = cocarry::testing::command_sample(2, app::CommandKind::kMode);
  nan.behaviour = good.behaviour;
  nan.vy = std::numeric_limits<double>::quiet_NaN();
  cocarry_comm_Command fast = good;
  fast.seq = 3;
  fast.vx = 1.0;
  const cocarry_comm_Command unknown = cocarry::testing::command_sample(4, static_cast<app::CommandKind>(99));
  const cocarry_comm_Command replay = cocarry::testing::command_sample(1, app::CommandKind::kStop);
  const cocarry_comm_Command start = cocarry::testing::command_sample(5, app::CommandKind::kStart);
  // Parameter updates: one valid, then an unknown id, a NaN and a value outside the range.
  cocarry_comm_Command damping = cocarry::testing::command_sample(6, app::CommandKind::kParam);
  damping.param = static_cast<std::uint8_t>(app::ParamId::kFollowDampingX);
  damping.value = 400.0;
  cocarry_comm_Command no_param = damping;
  no_param.seq = 7;
  no_param.param = 42;
  cocarry_comm_Command nan_param = damping;
  nan_param.seq = 8;
  nan_param.value = std::numeric_limits<double>::quiet_NaN();
  cocarry_comm_Command far_param = damping;
  far_param.seq = 9;
  far_param.param = static_cast<std::uint8_t>(app::ParamId::kZmpMarginX);
  far_param.value = 0.2;
  const cocarry_comm_Command* all[] = {&good, &nan, &fast, &unknown, &replay, &start,
                                       &damping, &no_param, &nan_param, &far_param};
  constexpr int kSent = 10;
  for (const cocarry_comm_Command* c : all) {
    ASSERT_EQ(dds_write(w, c), DDS_RETCODE_OK);
  }
  ASSERT_TRUE(rig.poll_until([&] { return rig.bridge->stats().commands_accepted + rig.bridge->stats().commands_rejected == kSent; }));
  EXPECT_EQ(rig.bridge->stats().commands_accepted, 3u);
  EXPECT_EQ(rig.bridge->stats().commands_rejected, 7u);
  // Only the valid ones are in the ring, in order, as the tick will read them.
  app::CommandRecord rec;
  ASSERT_EQ(rig.commands.pop(rec), Status::kOk);
  EXPECT_EQ(rec.sequence, 1u);
  EXPECT_EQ(rec.kind, app::CommandKind::kMode);
  EXPECT_EQ(rec.mode.vx, 0.1);
  ASSERT_EQ(rig.commands.pop(rec), Status::kOk);
  EXPECT_EQ(rec.sequence, 5u);
  EXPECT_EQ(rec.kind, app::CommandKind::kStart);
  ASSERT_EQ(rig.commands.pop(rec), Status::kOk);
  EXPECT_EQ(rec.sequence, 6u);
  EXPECT_EQ(rec.kind, app::CommandKind::kParam);
  EXPECT_EQ(rec.param, app::ParamId::kFollowDampingX);
  EXPECT_EQ(rec.value, 400.0);
  EXPECT_EQ(rig.commands.pop(rec), Status::kNotReady);

  cocarry_comm_Event events[16];
  int n = 0;
  const auto end = std::chrono::steady_clock::now() + 3000ms;
  while (n < kSent && std::chrono::steady_clock::now() < end) n += cocarry::testing::take_flat(ev, events + n, 16 - n, 200ms);
  ASSERT_EQ(n, kSent);
  const struct {
    std::uint64_t seq;
    EventKind kind;
    Reject reject;
    const char* text;
  } want[] = {
      {1, EventKind::kCommandAccepted, Reject::kNone, "mode"},
      {2, EventKind::kCommandRejected, Reject::kNotFinite, "not_finite: vx 0 vy nan"},
      {3, EventKind::kCommandRejected, Reject::kOutOfRange, "out_of_range: vx 1 vy 0 yaw_rate 0 (limits 0.3 m/s, 0.3 rad/s)"},
      {4, EventKind::kCommandRejected, Reject::kUnknownKind, "unknown_kind: kind 99"},
      {1, EventKind::kCommandRejected, Reject::kWrongSequence, "wrong_sequence: seq 1 after 1"},
      {5, EventKind::kCommandAccepted, Reject::kNone, "start"},
      {6, EventKind::kCommandAccepted, Reject::kNone, "param"},
      {7, EventKind::kCommandRejected, Reject::kUnknownParam, "unknown_param: param 42"},
      {8, EventKind::kCommandRejected, Reject::kNotFinite, "not_finite: follow_damping_x nan"},
      {9, EventKind::kCommandRejected, Reject::kOutOfRange, "out_of_range: zmp_margin_x 0.2 (range 0 .. 0.06 m)"},
  };
  for (int i = 0; i < kSent; ++i) {
    EXPECT_EQ(events[i].seq, want[i].seq) << i;
    EXPECT_EQ(events[i].kind, static_cast<std::uint8_t>(want[i].kind)) << i;
    if (want[i].kind == EventKind::kCommandRejected) {
      EXPECT_EQ(events[i].code, static_cast<std::uint8_t>(want[i].reject)) << i;
    }
    EXPECT_NE(std::strstr(events[i].reason, want[i].text), nullptr) << i << ": " << events[i].reason;
  }
}

TEST(CommBridge, TooFrequentCommandsAreRejected) {
  BridgeSettings s;
  s.min_command_interval_ns = 10'000'000'000;  // 10 s: the second of a burst is always too soon
  Rig rig(s);
  const dds_entity_t w = cocarry::testing::make_writer(rig.pp, &cocarry_comm_Command_desc, topic_name(Topic::kCommand), Topic::kCommand);
  ASSERT_TRUE(cocarry::testing::wait_matched(w, 1, 3000ms));
  const cocarry_comm_Command a = cocarry::testing::command_sample(1, app::CommandKind::kStop), b = cocarry::testing::command_sample(2, app::CommandKind::kStop);
  ASSERT_EQ(dds_write(w, &a), DDS_RETCODE_OK);
  ASSERT_EQ(dds_write(w, &b), DDS_RETCODE_OK);
  ASSERT_TRUE(rig.poll_until([&] { return rig.bridge->stats().commands_accepted + rig.bridge->stats().commands_rejected == 2; }));
  EXPECT_EQ(rig.bridge->stats().commands_accepted, 1u);
  EXPECT_EQ(rig.bridge->stats().commands_rejected, 1u);
  EXPECT_EQ(rig.commands.size(), 1u);
}

TEST(CommBridge, OverflowsAreCountedAndReported) {
  BridgeSettings s;
  s.min_command_interval_ns = 0;
  Rig rig(s);
  const dds_entity_t ev = cocarry::testing::make_reader(rig.pp, &cocarry_comm_Event_desc, topic_name(Topic::kEvents), Topic::kEvents);
  const dds_entity_t w = cocarry::testing::make_writer(rig.pp, &cocarry_comm_Command_desc, topic_name(Topic::kCommand), Topic::kCommand);
  ASSERT_TRUE(cocarry::testing::wait_matched(w, 1, 3000ms));
  ASSERT_TRUE(cocarry::testing::wait_reader_matched(ev, 1, 3000ms));
  // Telemetry: the tick pushes 10 records more than the ring holds while the bridge is away.
  std::uint32_t refused = 0;
  for (std::uint64_t t = 0; t < app::kTelemetryCapacity + 10; ++t) refused += ok(rig.telemetry.push(sample_record(t))) ? 0 : 1;
  EXPECT_EQ(refused, 10u);
  // Commands: the tick is not draining; one more than the ring holds, in two bursts (the
  // command topic keeps 16 samples per reader).
  const std::uint64_t bursts[2][2] = {{1, 8}, {9, app::kCommandCapacity + 1}};
  for (const auto& b : bursts) {
    for (std::uint64_t q = b[0]; q <= b[1]; ++q) {
      const cocarry_comm_Command c = cocarry::testing::command_sample(q, app::CommandKind::kStop);
      ASSERT_EQ(dds_write(w, &c), DDS_RETCODE_OK);
    }
    ASSERT_TRUE(rig.poll_until([&] {
      const BridgeStats st = rig.bridge->stats();
      return st.commands_accepted + st.commands_rejected == b[1];
    }));
  }
  const BridgeStats st = rig.bridge->stats();
  EXPECT_EQ(st.telemetry_overflows, 10u);
  EXPECT_EQ(st.published, app::kTelemetryCapacity);
  EXPECT_EQ(st.command_overflows, 1u);
  EXPECT_EQ(st.commands_accepted, app::kCommandCapacity);
  bool telemetry_reported = false, command_reported = false, ring_full = false;
  cocarry_comm_Event e[64];
  const auto end = std::chrono::steady_clock::now() + 3000ms;
  while (!(telemetry_reported && command_reported && ring_full) && std::chrono::steady_clock::now() < end) {
    const int n = cocarry::testing::take_flat(ev, e, 64, 200ms);
    for (int i = 0; i < n; ++i) {
      if (e[i].kind == static_cast<std::uint8_t>(EventKind::kOverflow) && e[i].code == 0) {
        telemetry_reported = std::strstr(e[i].reason, "10 records lost") != nullptr;
      }
      if (e[i].kind == static_cast<std::uint8_t>(EventKind::kOverflow) && e[i].code == 1) command_reported = true;
      if (e[i].kind == static_cast<std::uint8_t>(EventKind::kCommandRejected) &&
          e[i].code == static_cast<std::uint8_t>(Reject::kRingFull)) {
        ring_full = e[i].seq == app::kCommandCapacity + 1;
      }
    }
  }
  EXPECT_TRUE(telemetry_reported);
  EXPECT_TRUE(command_reported);
  EXPECT_TRUE(ring_full);
}

TEST(CommBridge, PhaseChangesAndAppliedCommandsBecomeEvents) {
  Rig rig;
  const dds_entity_t ev = cocarry::testing::make_reader(rig.pp, &cocarry_comm_Event_desc, topic_name(Topic::kEvents), Topic::kEvents);
  ASSERT_TRUE(cocarry::testing::wait_reader_matched(ev, 1, 3000ms));
  app::TelemetryRecord a = sample_record(1);
  a.phase = app::Phase::kRamp;
  app::TelemetryRecord b = sample_record(2);  // kActive, and the tick applied command 9 (refused: not_ready)
  b.commands_applied = 1;
  b.command_sequence = 9;
  b.command_kind = static_cast<std::uint8_t>(app::CommandKind::kStart);
  b.command_status = static_cast<std::uint8_t>(Status::kNotReady);
  ASSERT_EQ(rig.telemetry.push(a), Status::kOk);
  ASSERT_EQ(rig.telemetry.push(b), Status::kOk);
  rig.bridge->poll_once();
  cocarry_comm_Event e[8];
  int n = 0;
  const auto end = std::chrono::steady_clock::now() + 3000ms;
  while (n < 3 && std::chrono::steady_clock::now() < end) n += cocarry::testing::take_flat(ev, e + n, 8 - n, 200ms);
  ASSERT_EQ(n, 3);
  EXPECT_EQ(e[0].kind, static_cast<std::uint8_t>(EventKind::kPhaseChanged));
  EXPECT_EQ(e[0].code, static_cast<std::uint8_t>(app::Phase::kRamp));
  EXPECT_EQ(e[1].kind, static_cast<std::uint8_t>(EventKind::kPhaseChanged));
  EXPECT_STREQ(e[1].reason, "phase active");
  EXPECT_EQ(e[2].kind, static_cast<std::uint8_t>(EventKind::kCommandApplied));
  EXPECT_EQ(e[2].seq, 9u);
  EXPECT_STREQ(e[2].reason, "start: not_ready");
}

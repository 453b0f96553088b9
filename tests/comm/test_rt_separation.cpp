// Real-time separation: the controller's tick (app::Controller on a board that echoes its
// commands) runs on its own thread while the bridge thread publishes its telemetry and feeds it
// commands over DDS. Counted on the tick's thread only (thread_alloc_probe): no allocation and no
// DDS call, while the bridge thread does call DDS (the wrapping is live) and the commands take
// effect in the tick (applied, reported back in the telemetry, an abort stops the robot).
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

#include <gtest/gtest.h>

#include "cocarry.h"
#include "fw/app/controller.hpp"
#include "fw/comm/bridge.hpp"
#include "tests/comm/command_sample.hpp"
#include "tests/comm/echo_board.hpp"
#include "tests/comm/dds_test_env.hpp"
#include "tests/comm/thread_alloc_probe.hpp"

using namespace cocarry;
using namespace std::chrono_literals;

namespace {

using cocarry::testing::EchoBoard;
using App = app::Controller<EchoBoard>;
App g_app;  // static storage, as on the robot
EchoBoard g_board;

void tick(App& a, std::uint64_t t) { cocarry::testing::run_tick(a, t); }

}  // namespace

TEST(CommRealTime, ProbeCountsOnlyTheMarkedThread) {
  const std::uint64_t before = cocarry::testing::probed_allocations();
  cocarry::testing::mark_probed_thread();
  void* volatile p = std::malloc(32);
  cocarry::testing::mark_probed_thread(false);
  std::free(p);
  EXPECT_EQ(cocarry::testing::probed_allocations(), before + 1);
  std::thread([] { void* volatile q = std::malloc(32); std::free(q); }).join();
  EXPECT_EQ(cocarry::testing::probed_allocations(), before + 1);
}

TEST(CommRealTime, TickMakesNoDdsCallAndNoAllocationWhileTheBridgeRuns) {
  const comm::DomainConfig cfg = cocarry::testing::test_domain();
  ASSERT_EQ(g_app.init(g_board), Status::kOk);
  comm::BridgeSettings bs;
  bs.limits = g_app.settings().mode_limits;
  bs.min_command_interval_ns = 0;
  comm::Bridge bridge(g_app.telemetry(), g_app.commands(), nullptr, bs);
  std::string why;
  ASSERT_EQ(bridge.open(cfg, &why), Status::kOk) << why;
  const dds_entity_t pp = comm::create_participant(cfg, &why);
  ASSERT_GT(pp, 0) << why;
  const dds_entity_t w = cocarry::testing::make_writer(pp, &cocarry_comm_Command_desc, comm::topic_name(comm::Topic::kCommand),
                                                       comm::Topic::kCommand);
  const dds_entity_t cs = cocarry::testing::make_reader(pp, &cocarry_comm_ControllerState_desc,
                                                        comm::topic_name(comm::Topic::kControllerState),
                                                        comm::Topic::kControllerState);
  ASSERT_TRUE(cocarry::testing::wait_matched(w, 1, 3000ms));
  ASSERT_TRUE(cocarry::testing::wait_reader_matched(cs, 1, 3000ms));
  ASSERT_EQ(bridge.start(), Status::kOk);

  // The real-time thread: ticks at about 1 kHz (faster than real time) until told to stop.
  std::atomic<bool> stop{false};
  std::atomic<std::uint64_t> ticks{0};
  std::uint64_t rt_allocs = 0, rt_dds = 0;
  std::thread rt([&] {
    cocarry::testing::mark_probed_thread();
    const std::uint64_t a0 = cocarry::testing::probed_allocations(), d0 = cocarry::testing::probed_dds_calls();
    for (std::uint64_t t = 0; t < 20000 && !stop.load(std::memory_order_relaxed); ++t) {
      tick(g_app, t);
      ticks.store(t + 1, std::memory_order_relaxed);
      std::this_thread::sleep_for(1ms);
    }
    rt_allocs = cocarry::testing::probed_allocations() - a0;
    rt_dds = cocarry::testing::probed_dds_calls() - d0;
    cocarry::testing::mark_probed_thread(false);
  });

  // The operator: a mode request, a malformed one, a stop; then, once active, an abort.
  cocarry_comm_Command lead = cocarry::testing::command_sample(1, app::CommandKind::kMode);
  lead.behaviour = static_cast<std::uint8_t>(app::Behaviour::kLead);
  lead.vx = 0.1;
  cocarry_comm_Command bad = cocarry::testing::command_sample(2, app::CommandKind::kMode);
  bad.vx = std::numeric_limits<double>::quiet_NaN();
  cocarry_comm_Command stand = cocarry::testing::command_sample(3, app::CommandKind::kStop);
  const cocarry_comm_Command abort = cocarry::testing::command_sample(4, app::CommandKind::kAbort);
  std::this_thread::sleep_for(50ms);
  for (const cocarry_comm_Command* c : {&lead, &bad, &stand}) {
    ASSERT_EQ(dds_write(w, c), DDS_RETCODE_OK);
    std::this_thread::sleep_for(20ms);
  }
  // Wait for the tick to report both valid commands applied, and for the active phase.
  cocarry_comm_ControllerState s{};
  bool applied = false, active = false;
  const auto end = std::chrono::steady_clock::now() + 20s;
  while (!(applied && active) && std::chrono::steady_clock::now() < end) {
    cocarry_comm_ControllerState buf[64];
    const int n = cocarry::testing::take_flat(cs, buf, 64, 100ms);
    for (int i = 0; i < n; ++i) {
      s = buf[i];
      if (s.commands_applied == 2 && s.command_sequence == 3) applied = true;
      if (s.phase == static_cast<std::uint8_t>(app::Phase::kActive)) active = true;
    }
  }
  EXPECT_TRUE(applied) << "commands_applied " << s.commands_applied << " last seq " << s.command_sequence;
  EXPECT_TRUE(active) << "phase " << int(s.phase) << " after " << ticks.load() << " ticks";
  EXPECT_EQ(s.command_status, static_cast<std::uint8_t>(Status::kOk));
  ASSERT_EQ(dds_write(w, &abort), DDS_RETCODE_OK);
  bool stopped = false;
  const auto end2 = std::chrono::steady_clock::now() + 5s;
  while (!stopped && std::chrono::steady_clock::now() < end2) {
    cocarry_comm_ControllerState buf[64];
    const int n = cocarry::testing::take_flat(cs, buf, 64, 100ms);
    for (int i = 0; i < n; ++i) stopped = stopped || buf[i].phase == static_cast<std::uint8_t>(app::Phase::kSafeStop);
  }
  EXPECT_TRUE(stopped);
  EXPECT_EQ(g_app.safe_stop_reason(), exec::SafeStopReason::kCommanded);
  stop = true;
  rt.join();
  bridge.stop();

  const comm::BridgeStats st = bridge.stats();
  EXPECT_EQ(rt_allocs, 0u) << "allocations on the real-time thread over " << ticks.load() << " ticks";
  EXPECT_EQ(rt_dds, 0u) << "DDS calls on the real-time thread";
  EXPECT_GT(cocarry::testing::other_dds_calls(), st.published) << "the DDS wrapping is not live";
  EXPECT_GT(ticks.load(), 400u);  // the ramp (2 s = 400 ticks) ended: the active tick was probed too
  EXPECT_EQ(st.commands_accepted, 3u);
  EXPECT_EQ(st.commands_rejected, 1u);
  EXPECT_GT(st.published, 400u);
  dds_delete(pp);
}

namespace {
App g_app2;
EchoBoard g_board2;
}  // namespace

TEST(CommRealTime, CommandsApplyThroughTheControllersEntryPoints) {
  // Pushed straight into the command ring (no bridge): what the tick does with each kind.
  ASSERT_EQ(g_app2.init(g_board2), Status::kOk);
  ASSERT_FALSE(g_app2.carry().enabled());  // default settings: scripted modes, no carrying FSM
  std::uint64_t t = 0;
  const auto apply = [&](app::CommandRecord c) {
    EXPECT_EQ(g_app2.commands().push(c), Status::kOk);
    tick(g_app2, t++);
    return g_app2.last_record();
  };
  app::CommandRecord c;
  c.sequence = 1;
  c.kind = app::CommandKind::kStart;  // needs the carrying FSM
  app::TelemetryRecord r = apply(c);
  EXPECT_EQ(r.command_sequence, 1u);
  EXPECT_EQ(r.command_status, static_cast<std::uint8_t>(Status::kNotReady));
  EXPECT_EQ(r.commands_applied, 1u);
  c = app::CommandRecord{};
  c.sequence = 2;
  c.kind = app::CommandKind::kRole;
  c.role = static_cast<app::CommandRole>(7);  // the bridge refuses it; the tick does too
  EXPECT_EQ(apply(c).command_status, static_cast<std::uint8_t>(Status::kInvalidInput));
  c = app::CommandRecord{};
  c.sequence = 3;
  c.kind = app::CommandKind::kMode;
  c.mode = app::ModeCommand{app::Behaviour::kLead, false, 0.2, 0.0, 0.1};
  r = apply(c);
  EXPECT_EQ(r.command_status, static_cast<std::uint8_t>(Status::kOk));
  EXPECT_TRUE(g_app2.mode_pending());  // applied in the first double-support tick, as any request
  c.sequence = 4;
  c.mode.vx = 0.5;  // above ModeLimits: request_mode refuses it, the current mode stays
  const std::uint32_t refused = g_app2.rejected_requests();
  EXPECT_EQ(apply(c).command_status, static_cast<std::uint8_t>(Status::kOutOfRange));
  EXPECT_EQ(g_app2.rejected_requests(), refused + 1);
  // Two in one tick: both applied, in order, the last one reported.
  app::CommandRecord s;
  s.sequence = 5;
  s.kind = app::CommandKind::kStop;
  ASSERT_EQ(g_app2.commands().push(s), Status::kOk);
  s.sequence = 6;
  s.kind = app::CommandKind::kAbort;
  ASSERT_EQ(g_app2.commands().push(s), Status::kOk);
  tick(g_app2, t++);
  r = g_app2.last_record();
  EXPECT_EQ(r.commands_applied, 6u);
  EXPECT_EQ(r.command_sequence, 6u);
  EXPECT_EQ(r.command_kind, static_cast<std::uint8_t>(app::CommandKind::kAbort));
  EXPECT_EQ(g_app2.phase(), app::Phase::kSafeStop);
  EXPECT_EQ(g_app2.safe_stop_reason(), exec::SafeStopReason::kCommanded);
}

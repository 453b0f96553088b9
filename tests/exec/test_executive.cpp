// Executive<Clock> with a fake clock the test app advances inside run_task: every duration the
// executive measures is one the test scripted, so the expected values are the script's own.
#include "fw/exec/executive.hpp"

#include <gtest/gtest.h>

#include "tests/exec/fake_app.hpp"
#include "toolchain/alloc_guard/alloc_guard.hpp"

namespace {

using namespace cocarry;
using namespace cocarry::exec;
using cocarry::exec::testing::FakeApp;
using cocarry::exec::testing::FakeClock;
using core::Nanoseconds;

constexpr Nanoseconds us(std::int64_t v) { return Nanoseconds::from_micros(v); }

class ExecutiveTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(exec.configure(kControllerFrameTable, kControllerFrameTableSize, ExecSettings{}, clock), Status::kOk);
  }
  // Runs n frames, each starting at tick x 5 ms on the fake clock's time line (as lockstep).
  void run(int n) {
    for (int i = 0; i < n; ++i) {
      const FrameOutcome o = exec.run_frame(app, core::TickCounter(exec.ticks()).start());
      ASSERT_EQ(o.status, Status::kOk);
    }
  }
  // The tasks called in one tick, in call order.
  int tasks_of_tick(std::uint64_t tick, TaskId* out) const {
    int n = 0;
    for (int i = 0; i < app.calls(); ++i) {
      if (app.call(i).tick == tick && n < kTaskCount) out[n++] = app.call(i).id;
    }
    return n;
  }

  FakeClock clock;
  FakeApp app{clock};
  Executive<FakeClock> exec;
};

TEST_F(ExecutiveTest, RunsTheTableInOrderWithTheWpgOnlyInTheMajorTick) {
  run(41);
  const TaskId major[] = {TaskId::kBoardRead, TaskId::kEstimation, TaskId::kMode,      TaskId::kWpg,
                          TaskId::kWholeBody, TaskId::kBoardWrite, TaskId::kTelemetry};
  const TaskId minor[] = {TaskId::kBoardRead,  TaskId::kEstimation, TaskId::kMode,
                          TaskId::kWholeBody, TaskId::kBoardWrite, TaskId::kTelemetry};
  for (std::uint64_t tick = 0; tick < 41; ++tick) {
    TaskId got[kTaskCount];
    const int n = tasks_of_tick(tick, got);
    const bool is_major = tick % 20 == 0;
    ASSERT_EQ(n, is_major ? 7 : 6) << "tick " << tick;
    for (int i = 0; i < n; ++i) EXPECT_EQ(got[i], is_major ? major[i] : minor[i]) << "tick " << tick << " #" << i;
  }
  EXPECT_EQ(app.count(TaskId::kWpg), 3);  // ticks 0, 20, 40
  EXPECT_EQ(app.calls(), 3 * 7 + 38 * 6);
  EXPECT_EQ(exec.ticks(), 41u);
  EXPECT_FALSE(exec.safe_stopped());
}

TEST_F(ExecutiveTest, FrameContextCarriesTickMinorIndexMajorFlagAndFrameStart) {
  run(25);
  for (int i = 0; i < app.calls(); ++i) {
    const auto& c = app.call(i);
    EXPECT_EQ(c.minor_index, static_cast<std::uint32_t>(c.tick % 20));
    EXPECT_EQ(c.major_tick, c.tick % 20 == 0);
    EXPECT_EQ(c.frame_start, Nanoseconds(5000000 * static_cast<std::int64_t>(c.tick)));
    EXPECT_FALSE(c.safe_stopped);
  }
}

TEST_F(ExecutiveTest, PerfCountersEqualTheScriptedDurations) {
  const std::int64_t wb[] = {100, 300, 200, 400, 50, 2500};  // the last one over the 2 ms budget
  for (std::uint64_t t = 0; t < 6; ++t) app.set_duration_at(TaskId::kWholeBody, t, us(wb[t]));
  app.set_duration(TaskId::kBoardRead, us(30));
  run(6);
  const core::PerfCounter& p = exec.perf(TaskId::kWholeBody);
  EXPECT_STREQ(p.name(), "whole_body");
  EXPECT_EQ(p.count(), 6u);
  EXPECT_EQ(p.min(), us(50));
  EXPECT_EQ(p.max(), us(2500));
  EXPECT_EQ(p.mean(), Nanoseconds((100 + 300 + 200 + 400 + 50 + 2500) * 1000 / 6));  // rounded down
  EXPECT_EQ(p.overruns(), 1u);
  EXPECT_EQ(exec.perf(TaskId::kBoardRead).min(), us(30));
  EXPECT_EQ(exec.perf(TaskId::kBoardRead).max(), us(30));
  EXPECT_EQ(exec.perf(TaskId::kWpg).count(), 1u);
  // Frame: 10 us for each other task; tick 0 has the WPG (5 others x 10 + 30 read + wb).
  const core::PerfCounter& f = exec.frame_perf();
  EXPECT_EQ(f.count(), 6u);
  EXPECT_EQ(f.min(), us(30 + 4 * 10 + 50));
  EXPECT_EQ(f.max(), us(30 + 4 * 10 + 2500));
  EXPECT_EQ(f.overruns(), 0u);  // 2.57 ms < 5 ms
  EXPECT_FALSE(exec.safe_stopped());
  EXPECT_EQ(exec.consecutive_overruns(TaskId::kWholeBody), 1u);
}

TEST_F(ExecutiveTest, WpgOverrunSkipsItsNextRunThenItRunsAgain) {
  app.set_duration_at(TaskId::kWpg, 0, us(1600));  // budget 1500
  run(61);
  EXPECT_EQ(exec.skipped(TaskId::kWpg), 1u);
  EXPECT_EQ(app.count(TaskId::kWpg), 4 - 1);  // slots 0, 20, 40, 60: not at 20
  TaskId got[kTaskCount];
  EXPECT_EQ(tasks_of_tick(20, got), 6);
  EXPECT_EQ(tasks_of_tick(40, got), 7);
  EXPECT_EQ(tasks_of_tick(60, got), 7);
  EXPECT_EQ(exec.perf(TaskId::kWpg).overruns(), 1u);
  EXPECT_EQ(exec.consecutive_overruns(TaskId::kWpg), 0u);  // tick 40 was within budget
  EXPECT_FALSE(exec.safe_stopped());
  EXPECT_EQ(app.count(TaskId::kWholeBody), 61);  // nothing else skipped
}

TEST_F(ExecutiveTest, WpgOverrunningEveryRunLeadsToSafeStopAfterThreeRuns) {
  app.set_duration(TaskId::kWpg, us(1600));
  run(81);  // runs at 0 (over), skip 20, 40 (over), skip 60, 80 (over): 3 consecutive
  EXPECT_TRUE(exec.safe_stopped());
  EXPECT_EQ(exec.safe_stop_reason(), SafeStopReason::kRepeatedOverrun);
  EXPECT_EQ(app.count(TaskId::kWpg), 3);
  EXPECT_EQ(exec.skipped(TaskId::kWpg), 2u);
  EXPECT_EQ(app.safe_stop_calls(), 1);
}

TEST_F(ExecutiveTest, IsolatedWholeBodyOverrunsAreCountedOnly) {
  for (std::uint64_t t : {3u, 4u, 6u, 7u, 9u}) app.set_duration_at(TaskId::kWholeBody, t, us(2100));
  run(12);  // never three in a row
  EXPECT_EQ(exec.perf(TaskId::kWholeBody).overruns(), 5u);
  EXPECT_FALSE(exec.safe_stopped());
  EXPECT_EQ(app.safe_stop_calls(), 0);
  EXPECT_EQ(app.count(TaskId::kWholeBody), 12);
  EXPECT_EQ(exec.skipped(TaskId::kWholeBody), 0u);
}

TEST_F(ExecutiveTest, ThreeConsecutiveWholeBodyOverrunsSafeStop) {
  for (std::uint64_t t : {5u, 6u, 7u}) app.set_duration_at(TaskId::kWholeBody, t, us(2100));
  for (int i = 0; i < 7; ++i) {
    const FrameOutcome o = exec.run_frame(app, Nanoseconds(0));
    EXPECT_FALSE(o.entered_safe_stop) << i;
  }
  EXPECT_EQ(exec.consecutive_overruns(TaskId::kWholeBody), 2u);
  const FrameOutcome o = exec.run_frame(app, Nanoseconds(0));  // tick 7
  EXPECT_TRUE(o.entered_safe_stop);
  EXPECT_EQ(o.safe_stop_reason, SafeStopReason::kRepeatedOverrun);
  EXPECT_EQ(app.reason(), SafeStopReason::kRepeatedOverrun);
  // In that frame the board write and telemetry still ran after the whole-body task.
  TaskId got[kTaskCount];
  ASSERT_EQ(tasks_of_tick(7, got), 6);
  EXPECT_EQ(got[4], TaskId::kBoardWrite);
  EXPECT_EQ(got[5], TaskId::kTelemetry);
}

TEST_F(ExecutiveTest, TheMaxConsecutiveSettingIsHonouredAndZeroDisablesIt) {
  ExecSettings s;
  s.max_consecutive_overruns = 0;
  ASSERT_EQ(exec.configure(kControllerFrameTable, kControllerFrameTableSize, s, clock), Status::kOk);
  app.set_duration(TaskId::kWholeBody, us(2100));
  run(30);
  EXPECT_FALSE(exec.safe_stopped());
  EXPECT_EQ(exec.perf(TaskId::kWholeBody).overruns(), 30u);

  s.max_consecutive_overruns = 5;
  ASSERT_EQ(exec.configure(kControllerFrameTable, kControllerFrameTableSize, s, clock), Status::kOk);
  run(4);
  EXPECT_FALSE(exec.safe_stopped());
  run(1);
  EXPECT_TRUE(exec.safe_stopped());
  EXPECT_EQ(exec.safe_stop_reason(), SafeStopReason::kRepeatedOverrun);
}

TEST_F(ExecutiveTest, AFrameOfExactlyTwoPeriodsIsNotGrossOneNanosecondMoreIs) {
  // Tick 1 (no WPG): 5 tasks x 10 us + whole body = 10 ms exactly.
  app.set_duration_at(TaskId::kWholeBody, 1, us(10000 - 50));
  app.set_duration_at(TaskId::kWholeBody, 2, us(10000 - 50) + Nanoseconds(1));
  run(2);
  EXPECT_EQ(exec.frame_perf().max(), Nanoseconds::from_millis(10));
  EXPECT_FALSE(exec.safe_stopped());
  const FrameOutcome o = exec.run_frame(app, Nanoseconds(0));
  EXPECT_EQ(o.duration, Nanoseconds::from_millis(10) + Nanoseconds(1));
  EXPECT_TRUE(o.entered_safe_stop);
  EXPECT_EQ(exec.safe_stop_reason(), SafeStopReason::kGrossOverrun);
  EXPECT_EQ(exec.frame_perf().overruns(), 2u);  // both over the 5 ms period
}

TEST_F(ExecutiveTest, AfterSafeStopOnlyReadWriteAndTelemetryRun) {
  exec.request_safe_stop(SafeStopReason::kCommanded);
  EXPECT_FALSE(exec.safe_stopped());  // applied at the start of the next frame
  run(45);
  EXPECT_TRUE(exec.safe_stopped());
  EXPECT_EQ(exec.safe_stop_reason(), SafeStopReason::kCommanded);
  EXPECT_EQ(app.safe_stop_calls(), 1);
  EXPECT_EQ(app.safe_stop_at_call(), 0);  // before any task of the first frame
  EXPECT_EQ(app.calls(), 45 * 3);
  EXPECT_EQ(app.count(TaskId::kBoardRead), 45);
  EXPECT_EQ(app.count(TaskId::kBoardWrite), 45);
  EXPECT_EQ(app.count(TaskId::kTelemetry), 45);
  for (int i = 0; i < app.calls(); ++i) EXPECT_TRUE(app.call(i).safe_stopped);
  // A later cause does not re-enter or change the reason.
  exec.request_safe_stop(SafeStopReason::kWatchdog);
  app.set_duration(TaskId::kBoardWrite, Nanoseconds::from_millis(20));
  run(3);
  EXPECT_EQ(app.safe_stop_calls(), 1);
  EXPECT_EQ(exec.safe_stop_reason(), SafeStopReason::kCommanded);
}

TEST_F(ExecutiveTest, WatchdogExpiresWhenTheGapBetweenFramesExceedsItsTimeout) {
  run(3);
  EXPECT_TRUE(exec.watchdog().armed());
  clock.advance(Nanoseconds::from_millis(15));  // exactly the timeout: not expired
  EXPECT_FALSE(exec.check_watchdog());
  run(1);
  EXPECT_FALSE(exec.safe_stopped());
  clock.advance(Nanoseconds::from_millis(15) + Nanoseconds(1));
  const FrameOutcome o = exec.run_frame(app, Nanoseconds(0));
  EXPECT_TRUE(o.entered_safe_stop);
  EXPECT_EQ(o.safe_stop_reason, SafeStopReason::kWatchdog);
  TaskId got[kTaskCount];
  EXPECT_EQ(tasks_of_tick(4, got), 3);  // entered before the frame's tasks
}

TEST_F(ExecutiveTest, WatchdogIsNotArmedBeforeTheFirstFrame) {
  clock.advance(Nanoseconds::from_millis(500));  // long initialisation
  EXPECT_FALSE(exec.check_watchdog());
  run(1);
  EXPECT_FALSE(exec.safe_stopped());
}

TEST_F(ExecutiveTest, CheckWatchdogBetweenFramesLatchesTheStopForTheNextFrame) {
  run(1);
  clock.advance(Nanoseconds::from_millis(16));
  EXPECT_TRUE(exec.check_watchdog());
  EXPECT_FALSE(exec.safe_stopped());
  run(1);
  EXPECT_EQ(exec.safe_stop_reason(), SafeStopReason::kWatchdog);
}

// A table in which the mode task is critical: policy kSafeStop.
constexpr TaskSpec kCriticalModeTable[] = {
    {TaskId::kBoardRead, "read", Nanoseconds::from_micros(500), 1, 0, OverrunPolicy::kCount},
    {TaskId::kEstimation, "estim", Nanoseconds::from_micros(500), 1, 0, OverrunPolicy::kCount},
    {TaskId::kMode, "mode", Nanoseconds::from_micros(100), 1, 0, OverrunPolicy::kSafeStop},
    {TaskId::kBoardWrite, "write", Nanoseconds::from_micros(500), 1, 0, OverrunPolicy::kCount},
};

TEST_F(ExecutiveTest, AFaultOfASafeStopTaskStopsAFaultOfACountedTaskIsCounted) {
  ASSERT_EQ(exec.configure(kCriticalModeTable, 4, ExecSettings{}, clock), Status::kOk);
  app.set_status(TaskId::kEstimation, Status::kStale);
  run(5);
  EXPECT_EQ(exec.faults(TaskId::kEstimation), 5u);
  EXPECT_EQ(exec.last_status(TaskId::kEstimation), Status::kStale);
  EXPECT_FALSE(exec.safe_stopped());
  app.set_status(TaskId::kMode, Status::kFault);
  const FrameOutcome o = exec.run_frame(app, Nanoseconds(0));
  EXPECT_EQ(o.task_faults, 2u);
  EXPECT_TRUE(o.entered_safe_stop);
  EXPECT_EQ(exec.safe_stop_reason(), SafeStopReason::kTaskFault);
  EXPECT_EQ(app.count(TaskId::kMode), 6);
  run(2);
  EXPECT_EQ(app.count(TaskId::kMode), 6);
  EXPECT_EQ(app.count(TaskId::kEstimation), 6);
  EXPECT_EQ(app.count(TaskId::kBoardWrite), 8);
}

TEST_F(ExecutiveTest, AnyOverrunOfASafeStopTaskStops) {
  ASSERT_EQ(exec.configure(kCriticalModeTable, 4, ExecSettings{}, clock), Status::kOk);
  app.set_duration_at(TaskId::kMode, 2, us(100));  // at the budget: fine
  app.set_duration_at(TaskId::kMode, 3, us(100) + Nanoseconds(1));
  run(3);
  EXPECT_FALSE(exec.safe_stopped());
  run(1);
  EXPECT_TRUE(exec.safe_stopped());
  EXPECT_EQ(exec.safe_stop_reason(), SafeStopReason::kTaskOverrun);
}

TEST(ExecutiveUnconfigured, RunsNothingAndSaysNotReady) {
  FakeClock clock;
  FakeApp app(clock);
  Executive<FakeClock> exec;
  EXPECT_FALSE(exec.configured());
  EXPECT_EQ(exec.run_frame(app, Nanoseconds(0)).status, Status::kNotReady);
  EXPECT_FALSE(exec.check_watchdog());
  // A rejected table leaves it unconfigured, with the rule that failed.
  TaskSpec bad[] = {kControllerFrameTable[0], kControllerFrameTable[0]};
  EXPECT_EQ(exec.configure(bad, 2, ExecSettings{}, clock), Status::kInvalidInput);
  EXPECT_EQ(exec.last_check().error, TableError::kDuplicateId);
  EXPECT_EQ(exec.last_check().index, 1);
  EXPECT_FALSE(exec.configured());
  EXPECT_EQ(exec.run_frame(app, Nanoseconds(0)).status, Status::kNotReady);
  EXPECT_EQ(app.calls(), 0);
  EXPECT_EQ(exec.ticks(), 0u);
  EXPECT_EQ(exec.perf(TaskId::kCount).count(), 0u);
  EXPECT_EQ(exec.skipped(static_cast<TaskId>(77)), 0u);
}

TEST_F(ExecutiveTest, ConfigureAgainResetsEveryCounter) {
  app.set_duration(TaskId::kWholeBody, us(2100));
  run(3);
  ASSERT_TRUE(exec.safe_stopped());
  ASSERT_EQ(exec.configure(kControllerFrameTable, kControllerFrameTableSize, ExecSettings{}, clock), Status::kOk);
  EXPECT_FALSE(exec.safe_stopped());
  EXPECT_EQ(exec.ticks(), 0u);
  EXPECT_EQ(exec.perf(TaskId::kWholeBody).count(), 0u);
  EXPECT_EQ(exec.frame_perf().count(), 0u);
  EXPECT_FALSE(exec.watchdog().armed());
}

TEST_F(ExecutiveTest, RunFrameNeverAllocates) {
  ASSERT_TRUE(cocarry::testing::interposer_active());
  app.set_duration_at(TaskId::kWpg, 20, us(1600));            // a skip
  app.set_duration_at(TaskId::kWholeBody, 50, us(2100));      // a counted overrun
  app.set_duration_at(TaskId::kWholeBody, 150, Nanoseconds::from_millis(11));  // gross -> safe stop
  cocarry::testing::NoAllocScope guard;
  for (int i = 0; i < 200; ++i) (void)exec.run_frame(app, core::TickCounter(exec.ticks()).start());
  (void)exec.configure(kControllerFrameTable, kControllerFrameTableSize, ExecSettings{}, clock);
  const std::uint64_t n = guard.allocations();
  EXPECT_EQ(n, 0u);
  EXPECT_EQ(exec.ticks(), 0u);  // reconfigured after the 200 frames
}

}  // namespace

namespace {
/// An App that stops itself inside a task (as the controller does when kBoardRead drains an
/// operator's abort) and reports it through safe_stop_reason().
class SelfStoppingApp : public FakeApp {
 public:
  SelfStoppingApp(FakeClock& c, std::uint64_t stop_tick) : FakeApp(c), stop_tick_(stop_tick) {}
  Status run_task(TaskId id, const FrameContext& ctx) {
    const Status s = FakeApp::run_task(id, ctx);
    if (id == TaskId::kBoardRead && ctx.tick == stop_tick_) own_ = SafeStopReason::kCommanded;
    return s;
  }
  SafeStopReason safe_stop_reason() const { return own_; }

 private:
  std::uint64_t stop_tick_;
  SafeStopReason own_ = SafeStopReason::kNone;
};
static_assert(reports_safe_stop<SelfStoppingApp>::value, "the detection sees safe_stop_reason()");
static_assert(!reports_safe_stop<FakeApp>::value, "an App without it is not asked");
}  // namespace

TEST(ExecutiveAppStop, AStopTheAppEnteredItselfIsFollowedAfterThatTask) {
  FakeClock clock;
  SelfStoppingApp app(clock, 3);
  Executive<FakeClock> exec;
  ASSERT_EQ(exec.configure(kControllerFrameTable, kControllerFrameTableSize, ExecSettings{}, clock), Status::kOk);
  FrameOutcome o{};
  for (int i = 0; i < 3; ++i) o = exec.run_frame(app, core::TickCounter(exec.ticks()).start());
  EXPECT_FALSE(exec.safe_stopped());
  const int before = app.calls();
  o = exec.run_frame(app, core::TickCounter(exec.ticks()).start());  // tick 3: the abort in kBoardRead
  EXPECT_TRUE(o.entered_safe_stop);
  EXPECT_EQ(o.safe_stop_reason, SafeStopReason::kCommanded);
  EXPECT_TRUE(exec.safe_stopped());
  EXPECT_EQ(exec.safe_stop_reason(), SafeStopReason::kCommanded);
  EXPECT_EQ(app.safe_stop_calls(), 1);  // told once (the App ignores it: it is stopped already)
  EXPECT_EQ(app.reason(), SafeStopReason::kCommanded);
  // The rest of that frame runs as a safe-stopped one: read, then write and telemetry only.
  ASSERT_EQ(app.calls() - before, 3);
  EXPECT_EQ(app.call(before).id, TaskId::kBoardRead);
  EXPECT_EQ(app.call(before + 1).id, TaskId::kBoardWrite);
  EXPECT_TRUE(app.call(before + 1).safe_stopped);
  EXPECT_EQ(app.call(before + 2).id, TaskId::kTelemetry);
  // A later gross overrun does not overwrite the reason (the first stop wins).
  app.set_duration(TaskId::kBoardWrite, us(20000));
  o = exec.run_frame(app, core::TickCounter(exec.ticks()).start());
  EXPECT_EQ(exec.safe_stop_reason(), SafeStopReason::kCommanded);
  EXPECT_EQ(app.safe_stop_calls(), 1);
}

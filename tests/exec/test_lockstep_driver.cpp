// LockstepDriver over a fake board that satisfies the hal Board concept.
#include "fw/exec/lockstep_driver.hpp"

#include <gtest/gtest.h>

#include "fw/exec/simulated_clock.hpp"
#include "tests/exec/fake_app.hpp"
#include "toolchain/alloc_guard/alloc_guard.hpp"

namespace {

using namespace cocarry;
using namespace cocarry::exec;
using cocarry::exec::testing::FakeApp;
using cocarry::exec::testing::FakeClock;
using core::Nanoseconds;

// Steps "the plant": each wait advances the fake clock by the time the plant takes (if given a
// clock) and may fail on scripted calls.
class FakeBoard {
 public:
  explicit FakeBoard(FakeClock* clock = nullptr) : clock_(clock) {}
  Status wait_next_frame() {
    ++waits_;
    if (clock_ != nullptr) clock_->advance(plant_time_);
    if (fail_from_ != 0 && waits_ >= fail_from_ && waits_ < fail_until_) return fail_status_;
    ++frame_counter_;
    return Status::kOk;
  }
  Status read(hal::SensorFrame& out) {
    out.cycle.frame_counter = frame_counter_;
    return Status::kOk;
  }
  Status write(const hal::CommandFrame&) { return Status::kOk; }
  std::uint32_t frame_counter() const { return frame_counter_; }
  std::uint32_t missed_frames() const { return 0; }
  std::uint16_t model_joint_count() const { return 32; }

  /// Waits number from..until-1 (1-based) fail with s.
  void fail_waits(std::uint32_t from, std::uint32_t until, Status s) {
    fail_from_ = from;
    fail_until_ = until;
    fail_status_ = s;
  }
  void set_plant_time(Nanoseconds d) { plant_time_ = d; }
  std::uint32_t waits() const { return waits_; }

 private:
  FakeClock* clock_;
  Nanoseconds plant_time_ = Nanoseconds::from_millis(4);
  std::uint32_t waits_ = 0;
  std::uint32_t frame_counter_ = 0;
  std::uint32_t fail_from_ = 0;
  std::uint32_t fail_until_ = 0;
  Status fail_status_ = Status::kOk;
};
static_assert(hal::is_board_v<FakeBoard>, "the fake board is a hal Board");

class LockstepTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(exec.configure(kControllerFrameTable, kControllerFrameTableSize, ExecSettings{}, clock), Status::kOk);
  }
  FakeClock clock;
  FakeApp app{clock};
  FakeBoard board{&clock};
  Executive<FakeClock> exec;
  LockstepDriver<FakeBoard, FakeClock> driver{board, exec, clock};
};

TEST_F(LockstepTest, OneWaitPerFrameAndFrameStartIsTickTimesFivems) {
  ASSERT_EQ(driver.run(app, 45), Status::kOk);
  EXPECT_EQ(board.waits(), 45u);
  EXPECT_EQ(exec.ticks(), 45u);
  EXPECT_EQ(app.calls(), 3 * 7 + 42 * 6);
  for (int i = 0; i < app.calls(); ++i) {
    EXPECT_EQ(app.call(i).frame_start, Nanoseconds(5000000) * static_cast<std::int64_t>(app.call(i).tick));
  }
  EXPECT_EQ(driver.wait_failures(), 0u);
  EXPECT_FALSE(exec.safe_stopped());
}

TEST_F(LockstepTest, AFailedWaitRunsNoTaskAndDoesNotAdvanceTheTick) {
  board.fail_waits(4, 5, Status::kTimeout);
  ASSERT_EQ(driver.run(app, 3), Status::kOk);
  const int calls = app.calls();
  const FrameOutcome o = driver.step(app);
  EXPECT_EQ(o.status, Status::kTimeout);
  EXPECT_EQ(o.tasks_run, 0u);
  EXPECT_EQ(app.calls(), calls);
  EXPECT_EQ(exec.ticks(), 3u);
  EXPECT_EQ(driver.wait_failures(), 1u);
  const FrameOutcome next = driver.step(app);
  EXPECT_EQ(next.status, Status::kOk);
  EXPECT_EQ(next.tick, 3u);
  EXPECT_FALSE(exec.safe_stopped());  // one 8 ms gap: under the 15 ms watchdog
}

TEST_F(LockstepTest, RunStopsAtTheFirstFailedWaitAndReturnsItsStatus) {
  board.fail_waits(10, 1000, Status::kCorrupt);
  EXPECT_EQ(driver.run(app, 100), Status::kCorrupt);
  EXPECT_EQ(exec.ticks(), 9u);
  EXPECT_EQ(board.waits(), 10u);
}

TEST_F(LockstepTest, APlantThatStopsAnsweringTripsTheWatchdog) {
  board.fail_waits(3, 7, Status::kTimeout);  // waits 3..6 fail, each one 4 ms of plant time
  ASSERT_EQ(driver.run(app, 2), Status::kOk);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(driver.step(app).status, Status::kTimeout);  // gaps 4, 8, 12 ms
  EXPECT_FALSE(exec.check_watchdog());
  EXPECT_EQ(driver.step(app).status, Status::kTimeout);  // 16 ms > 15 ms: latched by the driver
  EXPECT_TRUE(exec.check_watchdog());
  EXPECT_FALSE(exec.safe_stopped());
  const FrameOutcome o = driver.step(app);  // wait 7 succeeds: the stop is entered first
  EXPECT_EQ(o.status, Status::kOk);
  EXPECT_TRUE(o.entered_safe_stop);
  EXPECT_EQ(exec.safe_stop_reason(), SafeStopReason::kWatchdog);
  EXPECT_EQ(app.reason(), SafeStopReason::kWatchdog);
  EXPECT_EQ(o.tasks_run, 3u);  // read, write, telemetry
  EXPECT_EQ(driver.wait_failures(), 4u);
}

// An app that takes no simulated time: only counts.
struct CountingApp {
  int runs[kTaskCount] = {};
  int stops = 0;
  Status run_task(TaskId id, const FrameContext&) {
    ++runs[index_of(id)];
    return Status::kOk;
  }
  void enter_safe_stop(SafeStopReason) { ++stops; }
};

TEST(LockstepSimulatedClock, TheClockIsSetToEachFrameStartSoTimingIsDeterministic) {
  SimulatedClock clock;
  FakeBoard board;  // no clock to advance: the simulated time is the frame count
  Executive<SimulatedClock> exec;
  ASSERT_EQ(exec.configure(kControllerFrameTable, kControllerFrameTableSize, ExecSettings{}, clock), Status::kOk);
  LockstepDriver<FakeBoard, SimulatedClock> driver(board, exec, clock);
  CountingApp app;
  ASSERT_EQ(driver.run(app, 200), Status::kOk);
  EXPECT_EQ(clock.now(), Nanoseconds::from_millis(5) * 199);  // start of the last frame
  EXPECT_EQ(exec.frame_perf().count(), 200u);
  EXPECT_EQ(exec.frame_perf().max(), Nanoseconds(0));
  EXPECT_EQ(exec.perf(TaskId::kWholeBody).max(), Nanoseconds(0));
  EXPECT_EQ(app.runs[index_of(TaskId::kWpg)], 10);
  EXPECT_EQ(app.runs[index_of(TaskId::kWholeBody)], 200);
  EXPECT_EQ(app.stops, 0);
  EXPECT_FALSE(exec.safe_stopped());
}

TEST_F(LockstepTest, StepNeverAllocates) {
  ASSERT_TRUE(cocarry::testing::interposer_active());
  cocarry::testing::NoAllocScope guard;
  for (int i = 0; i < 100; ++i) (void)driver.step(app);
  const std::uint64_t n = guard.allocations();
  EXPECT_EQ(n, 0u);
  EXPECT_EQ(exec.ticks(), 100u);
}

}  // namespace

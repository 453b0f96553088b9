// RealtimeDriver on this machine: a trivial app on the 5 ms grid. Only deterministic facts are
// asserted (grid arithmetic, no early wake-up, no burst after a late frame, counts); the timing
// figures are printed (frames, misses, wake-up latency median / p99 / max).
// COCARRY_EXEC_RT_FRAMES=<n> runs n frames instead of 100 (docs/exec.md figures).
#include "fw/exec/realtime_driver.hpp"

#include <gtest/gtest.h>
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "fw/exec/realtime_setup.hpp"

namespace {

using namespace cocarry;
using namespace cocarry::exec;
using core::Nanoseconds;

struct TrivialApp {
  int runs[kTaskCount] = {};
  Nanoseconds sleep_in_whole_body_at{0};  // a deliberately long frame, when tick == long_tick
  std::uint64_t long_tick = ~0ull;
  Status run_task(TaskId id, const FrameContext& ctx) {
    ++runs[index_of(id)];
    if (id == TaskId::kWholeBody && ctx.tick == long_tick) {
      const timespec ts = MonotonicClock::to_timespec(sleep_in_whole_body_at);
      nanosleep(&ts, nullptr);
    }
    return Status::kOk;
  }
  void enter_safe_stop(SafeStopReason) {}
};

// Thresholds so loose that the VM's scheduling cannot trip them in a short run.
ExecSettings tolerant() {
  ExecSettings s;
  s.max_consecutive_overruns = 0;
  s.gross_overrun_factor = ExecSettings::kMaxGrossOverrunFactor;
  s.watchdog_timeout = ExecSettings::kMaxWatchdogTimeout;
  return s;
}

std::uint64_t frames_requested() {
  const char* env = std::getenv("COCARRY_EXEC_RT_FRAMES");
  const long n = env != nullptr ? std::strtol(env, nullptr, 10) : 0;
  return n > 0 ? static_cast<std::uint64_t>(n) : 100u;
}

class RealtimeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    RealtimeSettings rs;
    rs.fifo_priority = 10;
    setup = enter_realtime(rs);
    ASSERT_EQ(exec.configure(kControllerFrameTable, kControllerFrameTableSize, tolerant(), clock), Status::kOk);
  }
  void TearDown() override { leave_realtime(setup); }

  RealtimeSetup setup;
  MonotonicClock clock;
  Executive<MonotonicClock> exec;
};

TEST_F(RealtimeTest, RunsOnTheAbsoluteGridAndReportsItsFigures) {
  const std::uint64_t n = frames_requested();
  RealtimeDriver driver(exec, clock);
  TrivialApp app;
  std::vector<RealtimeFrame> frames(n);  // test-side storage, allocated before the loop
  driver.start();
  for (std::uint64_t i = 0; i < n; ++i) frames[i] = driver.next_frame(app);

  EXPECT_EQ(driver.frames(), n);
  EXPECT_EQ(exec.ticks(), n);
  std::uint64_t missed = 0;
  for (std::uint64_t i = 0; i < n; ++i) {
    const RealtimeFrame& f = frames[i];
    ASSERT_EQ(f.sleep_status, Status::kOk);
    ASSERT_EQ(f.outcome.status, Status::kOk);
    EXPECT_GE(f.latency, Nanoseconds(0)) << "TIMER_ABSTIME never wakes early";
    EXPECT_EQ((f.scheduled - driver.origin()).count() % kMinorPeriod.count(), 0) << "on the grid";
    if (i + 1 < n) {
      EXPECT_EQ(frames[i + 1].scheduled - f.scheduled, kMinorPeriod * (1 + static_cast<std::int64_t>(f.missed)));
    }
    missed += f.missed;
  }
  EXPECT_EQ(driver.missed_frames(), missed);
  EXPECT_EQ(frames[0].scheduled, driver.origin());
  // Frames run + grid points skipped (before the last frame) cover the grid without a gap.
  const std::int64_t grid_points = (frames[n - 1].scheduled - driver.origin()).count() / kMinorPeriod.count() + 1;
  EXPECT_EQ(static_cast<std::uint64_t>(grid_points), n + missed - frames[n - 1].missed);
  // Read / write / telemetry run in every frame, stopped or not.
  EXPECT_EQ(app.runs[index_of(TaskId::kBoardRead)], static_cast<int>(n));
  EXPECT_EQ(app.runs[index_of(TaskId::kTelemetry)], static_cast<int>(n));
  if (!exec.safe_stopped()) {
    EXPECT_EQ(app.runs[index_of(TaskId::kWpg)], static_cast<int>((n + 19) / 20));
  }

  std::vector<std::int64_t> lat(n);
  for (std::uint64_t i = 0; i < n; ++i) lat[i] = frames[i].latency.count();
  std::sort(lat.begin(), lat.end());
  const double median_us = static_cast<double>(lat[n / 2]) / 1e3;
  const double p99_us = static_cast<double>(lat[std::min<std::uint64_t>(n - 1, (n * 99) / 100)]) / 1e3;
  const double max_us = static_cast<double>(lat[n - 1]) / 1e3;
  std::printf("realtime: mlockall %s, SCHED_FIFO %s; frames %llu, missed grid points %llu, safe stop %s; "
              "wake-up latency median %.1f us, p99 %.1f us, max %.1f us; frame time max %.1f us\n",
              setup.memory_locked ? "ok" : "refused", setup.fifo ? "ok" : "refused",
              static_cast<unsigned long long>(n), static_cast<unsigned long long>(missed),
              to_string(exec.safe_stop_reason()), median_us, p99_us, max_us,
              static_cast<double>(exec.frame_perf().max().count()) / 1e3);
  RecordProperty("frames", static_cast<int>(n));
  RecordProperty("missed", static_cast<int>(missed));
  RecordProperty("latency_median_ns", static_cast<int>(lat[n / 2]));
  RecordProperty("latency_max_ns", static_cast<int>(lat[n - 1]));
}

TEST_F(RealtimeTest, ALateFrameSkipsAheadOnTheGridInsteadOfBursting) {
  RealtimeDriver driver(exec, clock);
  TrivialApp app;
  app.long_tick = 10;
  app.sleep_in_whole_body_at = Nanoseconds::from_millis(12);
  RealtimeFrame f[20];
  for (auto& x : f) x = driver.next_frame(app);
  // Frame 10 lasted >= 12 ms from its grid point s: the points s+5 and s+10 are gone.
  EXPECT_GE(f[10].missed, 2u);
  EXPECT_GE(f[11].scheduled, f[10].woke + Nanoseconds::from_millis(12)) << "never a catch-up burst";
  EXPECT_EQ(f[11].scheduled - f[10].scheduled, kMinorPeriod * (1 + static_cast<std::int64_t>(f[10].missed)));
  EXPECT_GE(driver.missed_frames(), 2u);
  EXPECT_GE(exec.perf(TaskId::kWholeBody).overruns(), 1u);  // 12 ms > the 2 ms budget
}

TEST_F(RealtimeTest, RunStopsWhenRequested) {
  RealtimeDriver driver(exec, clock);
  TrivialApp app;
  driver.request_stop();
  EXPECT_EQ(driver.run(app, 50), Status::kOk);
  EXPECT_EQ(driver.frames(), 0u);
  RealtimeDriver second(exec, clock);
  EXPECT_EQ(second.run(app, 5), Status::kOk);
  EXPECT_EQ(second.frames(), 5u);
}

TEST(MonotonicClock, TimespecRoundTrip) {
  const Nanoseconds t(1234567890123);
  const timespec ts = MonotonicClock::to_timespec(t);
  EXPECT_EQ(ts.tv_sec, 1234);
  EXPECT_EQ(ts.tv_nsec, 567890123);
  EXPECT_EQ(MonotonicClock::from_timespec(ts), t);
  MonotonicClock c;
  const Nanoseconds a = c.now();
  const Nanoseconds b = c.now();
  EXPECT_GE(b, a);
}

}  // namespace

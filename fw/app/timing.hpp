#pragma once
// The cyclic executive's per-task cost as a plain record, for a non-real-time consumer (the DDS
// bridge's timing topic). The loop that runs the executive copies one in a TimingRing now and
// then (once a second); the copy reads the counters, it never resets them.
#include <cstdint>

#include "fw/core/perf_counter.hpp"
#include "fw/core/spsc_ring.hpp"
#include "fw/exec/frame_table.hpp"

namespace cocarry::app {

struct TaskTimingRecord {
  std::uint64_t count = 0;
  std::uint64_t overruns = 0;
  std::int64_t mean_ns = 0;
  std::int64_t max_ns = 0;
  std::int64_t p99_upper_ns = 0;  ///< upper edge of the p99 bin (within a factor 2)
};

struct TimingRecord {
  std::uint64_t tick = 0;
  TaskTimingRecord task[exec::kTaskCount]{};  ///< exec::TaskId order
  TaskTimingRecord frame{};
};

inline TaskTimingRecord to_record(const core::PerfCounter& p) {
  TaskTimingRecord r;
  r.count = p.count();
  r.overruns = p.overruns();
  r.mean_ns = p.mean().count();
  r.max_ns = p.max().count();
  r.p99_upper_ns = p.quantile_upper_bound(0.99).count();
  return r;
}

/// Exec: an exec::Executive (perf(TaskId), frame_perf()).
template <class Exec>
TimingRecord timing_of(const Exec& e, std::uint64_t tick) {
  TimingRecord r;
  r.tick = tick;
  for (int k = 0; k < exec::kTaskCount; ++k) r.task[k] = to_record(e.perf(static_cast<exec::TaskId>(k)));
  r.frame = to_record(e.frame_perf());
  return r;
}

inline constexpr std::uint32_t kTimingCapacity = 4;
using TimingRing = core::SpscRing<TimingRecord, kTimingCapacity>;

}  // namespace cocarry::app

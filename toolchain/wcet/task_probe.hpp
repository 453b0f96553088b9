#pragma once
// What cocarry-wcet times: the executive's tasks of the controller's frame table, the WPG's
// sample (inside the whole-body task) on its own, and the executive's overhead between the tasks.
// ProbeApp is the App the executive runs during a replay: it forwards each task to the firmware
// and times it on CLOCK_MONOTONIC (wall time, as the board's cycle sees it).
#include <time.h>

#include <cstdint>

#include "fw/core/time.hpp"
#include "fw/exec/frame_table.hpp"
#include "sim/runner/sil_replay.hpp"
#include "toolchain/wcet/cache_evict.hpp"

namespace cocarry::wcet {

enum class Probe : int {
  kBoardRead = 0,
  kEstimation,
  kMode,
  kWpgPlan,
  kWpgSample,
  kWholeBody,
  kBoardWrite,
  kTelemetry,
  kExecutive,
  kCount
};
inline constexpr int kProbeCount = static_cast<int>(Probe::kCount);

inline const char* probe_name(int p) {
  static const char* const kNames[kProbeCount] = {"board_read", "estimation",  "mode",      "wpg_plan",  "wpg_sample",
                                                  "whole_body", "board_write", "telemetry", "executive"};
  return p >= 0 && p < kProbeCount ? kNames[p] : "?";
}

inline Probe probe_of(exec::TaskId id) {
  switch (id) {
    case exec::TaskId::kBoardRead: return Probe::kBoardRead;
    case exec::TaskId::kEstimation: return Probe::kEstimation;
    case exec::TaskId::kMode: return Probe::kMode;
    case exec::TaskId::kWpg: return Probe::kWpgPlan;
    case exec::TaskId::kWholeBody: return Probe::kWholeBody;
    case exec::TaskId::kBoardWrite: return Probe::kBoardWrite;
    case exec::TaskId::kTelemetry: return Probe::kTelemetry;
    case exec::TaskId::kCount: break;
  }
  return Probe::kCount;
}

/// CPU time of this thread [ns]: excludes the time other processes had the CPU (not the
/// hypervisor's steal), so it separates the firmware's own cost from the host's preemption.
inline std::int64_t thread_cpu_ns() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

inline std::int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

struct ProbeApp {
  using App = sim::SilReplay::App;
  App* app = nullptr;
  CacheEvictor* evictor = nullptr;  ///< non-null: caches evicted before each timed piece
  std::int64_t ns[kProbeCount] = {};   ///< this frame's wall times [ns], -1: did not run
  std::int64_t cpu[kProbeCount] = {};  ///< the same on the thread's CPU clock
  std::int64_t last_end = -1, last_end_cpu = -1;
  wpg::WpgReference<double> scratch{};

  void begin_frame() {
    for (auto& v : ns) v = -1;
    for (auto& v : cpu) v = -1;
    last_end = -1;
  }

  Status run_task(exec::TaskId id, const exec::FrameContext& ctx) {
    const std::int64_t entry = monotonic_ns();
    // Between two tasks the executive records the last one's time, checks its budget and policy
    // and picks the next (the frame's prologue and epilogue are not in this figure).
    const std::int64_t entry_cpu = thread_cpu_ns();
    const int ex = static_cast<int>(Probe::kExecutive);
    if (last_end >= 0) {
      ns[ex] += entry - last_end;
      cpu[ex] += entry_cpu - last_end_cpu;
    } else {
      ns[ex] = 0;
      cpu[ex] = 0;
    }
    if (id == exec::TaskId::kWholeBody && app->phase() == app::Phase::kActive) {
      // The WPG sample the whole-body task starts with, timed alone: sample() at the same time
      // twice leaves the generator as one call does (the swing spline is re-targeted only when
      // the goal changed), so the replay stays exact (checked).
      if (evictor) evictor->evict();
      const std::int64_t c0 = thread_cpu_ns(), t0 = monotonic_ns();
      (void)app->walking().sample(core::to_micros(ctx.frame_start), scratch);
      const std::int64_t t1 = monotonic_ns(), c1 = thread_cpu_ns();
      ns[static_cast<int>(Probe::kWpgSample)] = t1 - t0;
      cpu[static_cast<int>(Probe::kWpgSample)] = c1 - c0;
    }
    if (evictor) evictor->evict();
    const std::int64_t c0 = thread_cpu_ns(), t0 = monotonic_ns();
    const Status s = app->run_task(id, ctx);
    const std::int64_t t1 = monotonic_ns(), c1 = thread_cpu_ns();
    ns[static_cast<int>(probe_of(id))] = t1 - t0;
    cpu[static_cast<int>(probe_of(id))] = c1 - c0;
    last_end = monotonic_ns();
    last_end_cpu = thread_cpu_ns();
    return s;
  }
  void enter_safe_stop(exec::SafeStopReason why) { app->enter_safe_stop(why); }
};

}  // namespace cocarry::wcet

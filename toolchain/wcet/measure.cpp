#include "toolchain/wcet/measure.hpp"

#include <time.h>

#include <algorithm>
#include <memory>

namespace cocarry::wcet {

namespace {

using App = sim::SilReplay::App;

std::unique_ptr<sim::SilReplay> open_replay(const std::string& path, std::string& error) {
  auto rp = sim::SilReplay::open(path, error);
  if (!rp) error = path + ": " + error;
  return rp;
}

/// Linux throttles a SCHED_FIFO thread that ran 950 ms of a second (sched_rt_runtime_us) for the
/// remaining 50 ms: a replay under --fifo would measure those as 50 ms tasks. So between two
/// ticks, outside every timed piece, the replay sleeps 1 ms once it ran 200 ms.
void yield_before_throttle(std::int64_t& since) {
  const std::int64_t now = monotonic_ns();
  if (now - since < 200000000) return;
  const timespec ts{0, 1000000};
  nanosleep(&ts, nullptr);
  since = monotonic_ns();
}

/// Replays the whole recording through `probe`; fills one TickRecord per frame.
enum class Pass { kFirstWarm, kRepeatWarm, kCold };

/// One replay of the whole recording through `probe`. The first warm pass appends one TickRecord
/// per frame (from `base` on); a repeated warm pass keeps each piece's smallest and largest time;
/// the cold pass fills the cold times of the sampled ticks. The replay is deterministic, so frame
/// i of every pass is the same tick.
void replay(sim::SilReplay& rp, ProbeApp& probe, int index, std::vector<TickRecord>& out, std::size_t base, Pass pass,
            int cold_every, CacheEvictor* evictor) {
  const bool cold = pass == Pass::kCold;
  probe.app = &rp.app();
  int last_wbc = -1, last_fsm = -1;
  app::ModeCommand last_mode = rp.app().mode();
  bool was_active = false;
  std::int64_t since_sleep = monotonic_ns();
  for (;;) {
    yield_before_throttle(since_sleep);
    const std::uint64_t k = rp.ticks();
    probe.begin_frame();
    probe.evictor = cold && cold_every > 0 && k % static_cast<std::uint64_t>(cold_every) == 0 ? evictor : nullptr;
    const bool more = rp.step(probe);
    if (rp.ticks() == k) break;  // no frame ran: the end
    const App& a = rp.app();
    const app::TelemetryRecord& rec = a.last_record();
    const std::size_t at = base + static_cast<std::size_t>(k);
    if (pass == Pass::kRepeatWarm && at < out.size()) {
      TickRecord& t = out[at];
      for (int p = 0; p < kProbeCount; ++p) {
        if (probe.ns[p] < 0) continue;
        t.warm[p] = std::min(t.warm[p], probe.ns[p]);
        t.observed[p] = std::max(t.observed[p], probe.ns[p]);
        t.warm_cpu[p] = std::min(t.warm_cpu[p], probe.cpu[p]);
      }
    } else if (pass == Pass::kFirstWarm) {
      TickRecord t{};
      t.recording = index;
      t.tick = k;
      t.phase = static_cast<std::uint8_t>(a.phase());
      t.wbc_state = rec.wbc_state;
      t.fsm_state = a.carry().enabled() ? rec.fsm_state : 255;
      t.qp_iterations = rec.qp_iterations;
      t.qp_ok = a.tick_output().wbc_status == wbc::WbcStatus::kOk;
      const bool active = a.phase() == app::Phase::kActive;
      t.state_switch = active && ((last_wbc >= 0 && last_wbc != t.wbc_state) || (last_fsm >= 0 && last_fsm != t.fsm_state));
      t.mode_switch = active && !(a.mode() == last_mode);
      t.first_plan = active && !was_active;
      last_wbc = active ? t.wbc_state : -1;
      last_fsm = active && t.fsm_state != 255 ? t.fsm_state : -1;
      last_mode = a.mode();
      was_active = active;
      for (int p = 0; p < kProbeCount; ++p) {
        t.warm[p] = probe.ns[p];
        t.observed[p] = probe.ns[p];
        t.warm_cpu[p] = probe.cpu[p];
        t.cold[p] = -1;
      }
      out.push_back(t);
    } else if (cold && probe.evictor != nullptr && at < out.size()) {
      for (int p = 0; p < kProbeCount; ++p) out[at].cold[p] = probe.ns[p];
    }
    if (!more) break;
  }
}

// One never-inlined function per task: callgrind's inclusive cost of each is that task's
// instruction count over the replay.
#define COCARRY_WCET_COUNTED(name, id)                                                          \
  __attribute__((noinline)) Status count_##name(App& a, const exec::FrameContext& ctx) {         \
    return a.run_task(id, ctx);                                                                  \
  }
COCARRY_WCET_COUNTED(board_read, exec::TaskId::kBoardRead)
COCARRY_WCET_COUNTED(estimation, exec::TaskId::kEstimation)
COCARRY_WCET_COUNTED(mode, exec::TaskId::kMode)
COCARRY_WCET_COUNTED(wpg_plan, exec::TaskId::kWpg)
COCARRY_WCET_COUNTED(whole_body, exec::TaskId::kWholeBody)
COCARRY_WCET_COUNTED(board_write, exec::TaskId::kBoardWrite)
COCARRY_WCET_COUNTED(telemetry, exec::TaskId::kTelemetry)
#undef COCARRY_WCET_COUNTED

struct CountingApp {
  App* app = nullptr;
  Status run_task(exec::TaskId id, const exec::FrameContext& ctx) {
    switch (id) {
      case exec::TaskId::kBoardRead: return count_board_read(*app, ctx);
      case exec::TaskId::kEstimation: return count_estimation(*app, ctx);
      case exec::TaskId::kMode: return count_mode(*app, ctx);
      case exec::TaskId::kWpg: return count_wpg_plan(*app, ctx);
      case exec::TaskId::kWholeBody: return count_whole_body(*app, ctx);
      case exec::TaskId::kBoardWrite: return count_board_write(*app, ctx);
      case exec::TaskId::kTelemetry: return count_telemetry(*app, ctx);
      case exec::TaskId::kCount: break;
    }
    return Status::kInvalidInput;
  }
  void enter_safe_stop(exec::SafeStopReason why) { app->enter_safe_stop(why); }
};

}  // namespace

bool measure_recording(const std::string& path, int index, int cold_every, CacheEvictor* evictor, Measurement& m,
                       std::string& error) {
  auto rp = open_replay(path, error);
  if (!rp) return false;
  RecordingInfo info;
  info.path = path;
  info.scenario = rp->recording().scenario();
  const std::size_t base = m.ticks.size();
  ProbeApp probe;
  replay(*rp, probe, index, m.ticks, base, Pass::kFirstWarm, 0, nullptr);
  const sim::ReplayCheck& c = rp->check();
  info.ticks = rp->ticks();
  info.exact = c.exact();
  info.frames_compared = c.frames_compared;
  info.frame_mismatches = c.frame_mismatches;
  info.schedule_mismatches = c.schedule_mismatches;
  info.message = c.message;
  m.recordings.push_back(info);
  for (int r = 1; r < m.warm_passes; ++r) {
    rp = open_replay(path, error);
    if (!rp) return false;
    ProbeApp again;
    replay(*rp, again, index, m.ticks, base, Pass::kRepeatWarm, 0, nullptr);
  }
  if (cold_every > 0 && evictor != nullptr) {
    rp = open_replay(path, error);
    if (!rp) return false;
    ProbeApp cold;
    replay(*rp, cold, index, m.ticks, base, Pass::kCold, cold_every, evictor);
  }
  return true;
}

bool count_recording(const std::string& path, std::uint64_t& ticks, bool& exact, std::string& error) {
  auto rp = open_replay(path, error);
  if (!rp) return false;
  CountingApp a;
  a.app = &rp->app();
  while (rp->step(a)) {
  }
  ticks = rp->ticks();
  exact = rp->check().exact();
  return true;
}

}  // namespace cocarry::wcet

#pragma once
// What one cocarry-wcet measurement collects: per replayed tick, each piece's time in the warm
// and (on sampled ticks) the cold pass, and the firmware state it ran in.
#include <cstdint>
#include <string>
#include <vector>

#include "toolchain/wcet/task_probe.hpp"

namespace cocarry::wcet {

struct TickRecord {
  int recording = 0;
  std::uint64_t tick = 0;
  std::uint8_t phase = 0;      ///< app::Phase
  std::uint8_t wbc_state = 0;  ///< wbc::WbcState of the tick (telemetry)
  std::uint8_t fsm_state = 255;  ///< fsm::State (255: no carrying FSM)
  std::uint16_t qp_iterations = 0;
  bool qp_ok = true;
  bool state_switch = false;   ///< WBC or FSM state differs from the previous tick's
  bool mode_switch = false;    ///< the WPG's behaviour or hold changed since the previous tick
  bool first_plan = false;     ///< the activation tick: the WPG's first plan, every slot cold
  std::int64_t warm[kProbeCount];      ///< the smallest of the warm passes' times: the input's cost
  std::int64_t observed[kProbeCount];  ///< the largest: with whatever the host did meanwhile
  std::int64_t warm_cpu[kProbeCount];  ///< the warm passes on the thread's CPU clock (smallest)
  std::int64_t cold[kProbeCount];  ///< -1: not measured cold
};

struct RecordingInfo {
  std::string path, scenario;
  std::uint64_t ticks = 0;
  bool exact = false;            ///< the warm replay sent the recorded command frames bit for bit
  std::uint64_t frames_compared = 0, frame_mismatches = 0, schedule_mismatches = 0;
  std::string message;
};

struct Measurement {
  std::vector<RecordingInfo> recordings;
  std::vector<TickRecord> ticks;
  int cold_every = 0;
  int warm_passes = 1;
  std::size_t evict_bytes = 0;
};

}  // namespace cocarry::wcet

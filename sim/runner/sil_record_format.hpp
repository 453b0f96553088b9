#pragma once
// The file format of a SIL recording (sil_recorder.hpp writes it, sil_replay.hpp reads it).
//
// Header: magic, version, the byte sizes of the structures stored raw (a replay built with
// another layout refuses the file), the firmware's settings as initialised (app::AppSettings,
// initial mode and ramp included), the scenario's timed mode requests, the scenario name.
// Then one event per call the firmware made on its BusPort, and per tick the inputs the runner
// gives the application outside the bus, in the order they happened:
//
//   T  tick start: k (u64), plant time t [s] (f64)          (runner)
//   C  carrying operator request (u8)                       (runner)
//   P  perceived object: valid, stamp, position, quaternion  (runner)
//   W  wait_next_frame: status, frame start [ns], missed      (port)
//   R  receive: length (u16, 0 = nothing), bytes            (port)
//   N  now(): [ns]                                          (port)
//   S  send: length, bytes, status                          (port: the command frames, checked)
//   F  flush: status                                        (port)
//   O  frame outcome: tasks run, skipped, overruns, safe stop (runner: the schedule, checked)
//   E  end of the recording
//
// Host byte order and the build's struct layout: a recording is an artefact of one build, like
// its object files (toolchain/wcet replays it with the same build).
#include <cstdint>

namespace cocarry::sim::record {

inline constexpr char kMagic[8] = {'C', 'O', 'C', 'R', 'E', 'C', '0', '1'};
inline constexpr std::uint32_t kVersion = 1;
/// Longest bus frame the format carries (the bus codec's frames are far shorter).
inline constexpr std::uint16_t kMaxFrameBytes = 1024;

enum class Tag : std::uint8_t {
  kTick = 'T',
  kCarry = 'C',
  kPerceive = 'P',
  kWait = 'W',
  kReceive = 'R',
  kNow = 'N',
  kSend = 'S',
  kFlush = 'F',
  kOutcome = 'O',
  kEnd = 'E',
};

}  // namespace cocarry::sim::record

#pragma once
// Replays recordings through the firmware and times every piece (cocarry-wcet measure), or runs
// them once through named, never-inlined task functions for callgrind (cocarry-wcet count).
#include <string>

#include "toolchain/wcet/wcet_data.hpp"

namespace cocarry::wcet {

/// m.warm_passes warm passes (every tick; per tick the smallest and the largest time kept) and a
/// cold pass (caches evicted before each piece, every `cold_every`-th tick; 0: none) of one
/// recording, appended to m. false with a message.
bool measure_recording(const std::string& path, int index, int cold_every, CacheEvictor* evictor, Measurement& m,
                       std::string& error);

/// One replay through count_<task>() functions (callgrind's inclusive cost per function is the
/// task's instruction count). Prints the ticks replayed; false with a message.
bool count_recording(const std::string& path, std::uint64_t& ticks, bool& exact, std::string& error);

}  // namespace cocarry::wcet

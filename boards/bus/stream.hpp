#pragma once
// Per-device stream checks: sequence numbers and staleness (docs/boards.md, "Sequence rules").
#include <cstdint>

#include "boards/hal/time.hpp"

namespace cocarry::bus {

struct StreamTracker {
  bool synced = false;            ///< a frame was accepted since start / since going stale
  bool stale = true;              ///< no accepted frame within the timeout (true before the first)
  bool ever_fresh = false;
  std::uint16_t last_seq = 0;
  hal::Nanoseconds last_rx{};   ///< when the last frame was accepted [ns]
};

enum class SeqVerdict : std::uint8_t {
  kAccept,     ///< next in sequence, first after (re)sync, or after a gap (lost > 0)
  kDuplicate,  ///< same or older sequence number: drop the frame
};

/// Sequence rule: d = (seq - last_seq) mod 2^16. d == 0 or d >= 2^15: duplicate / reordered,
/// dropped. 1 <= d < 2^15: accepted, d - 1 frames counted as lost. An unsynced stream (start,
/// or stale) accepts any sequence number (devices may restart at 0) except, once it has been
/// fresh, the last one it accepted: a device stuck repeating its last frame would otherwise
/// resync on every repeat and look alive one frame in three (the fault campaign's ft_stale).
constexpr SeqVerdict check_sequence(StreamTracker& t, std::uint16_t seq, std::uint32_t& lost) {
  lost = 0;
  if (!t.synced) {
    if (t.ever_fresh && seq == t.last_seq) return SeqVerdict::kDuplicate;
    t.synced = true;
    t.last_seq = seq;
    return SeqVerdict::kAccept;
  }
  const std::uint16_t d = static_cast<std::uint16_t>(seq - t.last_seq);
  if (d == 0u || d >= 0x8000u) return SeqVerdict::kDuplicate;
  lost = static_cast<std::uint32_t>(d) - 1u;
  t.last_seq = seq;
  return SeqVerdict::kAccept;
}

/// Records an accepted frame at time now.
constexpr void mark_fresh(StreamTracker& t, hal::Nanoseconds now) {
  t.last_rx = now;
  t.stale = false;
  t.ever_fresh = true;
}

/// Staleness rule: stale when now - last_rx > timeout. Returns true when the stream BECOMES
/// stale (one stale event); a stale stream loses sync, so its next frame resyncs.
constexpr bool update_staleness(StreamTracker& t, hal::Nanoseconds now, hal::Nanoseconds timeout) {
  if (t.stale) return false;
  if (now - t.last_rx > timeout) {
    t.stale = true;
    t.synced = false;
    return true;
  }
  return false;
}

}  // namespace cocarry::bus

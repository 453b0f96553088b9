#pragma once
// Transports. A FrameLink carries whole bus frames in both directions; a BusPort is the
// controller's end of it and also provides the 5 ms cycle signal and the clock.
// Implementations: sil::LockstepLink (in-process), sil::UdpBusPort / UdpPlantLink (host UDP),
// and, on the robot, the controller board's bus driver (not in this repository).
// Virtual calls are used here (no RTTI, no heap needed); everything else is concrete.
#include <cstddef>
#include <cstdint>

#include "boards/hal/time.hpp"
#include "fw/core/status.hpp"

namespace cocarry::bus {

class FrameLink {
 public:
  /// Queue one frame for sending. kCapacityExceeded if the transmit buffer is full.
  virtual Status send(const std::uint8_t* frame, std::size_t n) = 0;
  /// End of this cycle's batch: hand the queued frames to the medium.
  virtual Status flush() = 0;
  /// Copy the next received frame (at most cap bytes) into buf and return its length; 0 = none.
  /// A frame longer than cap is truncated to cap bytes (the decoder then reports it).
  virtual std::size_t receive(std::uint8_t* buf, std::size_t cap) = 0;

 protected:
  ~FrameLink() = default;
};

class BusPort : public FrameLink {
 public:
  /// Block until the next 5 ms frame starts. frame_start: its time; missed_total: frames that
  /// passed without the controller waiting for them (cumulative). kTimeout when the cycle
  /// source is silent (SIL: the plant stopped answering).
  virtual Status wait_next_frame(hal::Nanoseconds& frame_start, std::uint32_t& missed_total) = 0;
  /// Monotonic clock used for sample stamps and staleness [ns].
  virtual hal::Nanoseconds now() const = 0;

 protected:
  ~BusPort() = default;
};

}  // namespace cocarry::bus

#pragma once
// The SIL board's bus over DDS, in lockstep, between a plant process and a firmware process
// (cocarry-plant, cocarry-fw). Topics cocarry/sil/to_plant and cocarry/sil/to_controller carry
// one BusCycle per 5 ms frame and direction. The plant is the clock: it sends frame k's sensor
// frames, then waits for the firmware's commands of frame k before simulating the next 5 ms.
// The order is the in-process LockstepLink's (the firmware's commands of frame k are what the
// plant applies while simulating towards frame k + 1), and time is the plant's simulated time
// (frame k starts at k x 5 ms), so a run over DDS repeats an in-process run.
#include <cstdint>
#include <string>

#include <dds/dds.h>

#include "boards/bus/link.hpp"
#include "boards/sil/udp_link.hpp"
#include "fw/comm/domain.hpp"
#include "sil.h"

namespace cocarry::comm {

/// One end: a writer on its outgoing topic, a reader on the other.
class SilDdsEnd {
 public:
  ~SilDdsEnd();
  Status open(const DomainConfig& c, bool plant_side, std::string* reason);
  /// Both directions matched with the other process (discovery), within timeout.
  bool wait_peer(std::int64_t timeout_ns);
  Status queue(const std::uint8_t* f, std::size_t n);  ///< kCapacityExceeded past kMaxCycleBytes
  Status send(std::uint64_t cycle);                    ///< the queued bytes as one sample
  /// The next sample within timeout (false: none). Samples of cycles below min_cycle are dropped.
  bool receive(cocarry_comm_BusCycle& out, std::uint64_t min_cycle, std::int64_t timeout_ns);
  /// The next sample's fields outside the bus frames (kept from one send to the next).
  cocarry_comm_BusCycle& outgoing() { return tx_; }

 private:
  dds_entity_t pp_ = 0, w_ = 0, r_ = 0, ws_ = 0;
  cocarry_comm_BusCycle tx_{};
  cocarry_comm_BusCycle rx_{};
};

/// Controller end (a SilBoard in the firmware process).
class DdsBusPort final : public bus::BusPort {
 public:
  /// timeout: how long wait_next_frame() waits for the plant. Waits up to peer_timeout for it.
  Status open(const DomainConfig& c, hal::Nanoseconds timeout, hal::Nanoseconds peer_timeout, std::string* reason);
  Status send(const std::uint8_t* f, std::size_t n) override { return end_.queue(f, n); }
  /// The cycle's frames leave together at the next wait_next_frame() (one sample per cycle).
  Status flush() override { return Status::kOk; }
  std::size_t receive(std::uint8_t* buf, std::size_t cap) override { return reader_.next(buf, cap); }
  /// Sends this cycle's commands (from the second frame on), then waits for the plant's next
  /// frame. kTimeout (counted as missed) when the plant is silent.
  Status wait_next_frame(hal::Nanoseconds& start, std::uint32_t& missed) override;
  /// The plant's simulated time: the start of the current frame.
  hal::Nanoseconds now() const override { return now_; }
  std::uint64_t cycle() const { return cycle_; }
  /// The side channel (sil.idl): the plant's last frame as received, the firmware's next answer.
  const cocarry_comm_BusCycle& received() const { return rx_; }
  void set_firmware_state(std::uint8_t gripper, std::uint8_t fsm_state) {
    end_.outgoing().gripper = gripper;
    end_.outgoing().fsm_state = fsm_state;
  }

 private:
  SilDdsEnd end_;
  sil::DatagramReader reader_;
  cocarry_comm_BusCycle rx_{};
  hal::Nanoseconds timeout_{};
  hal::Nanoseconds now_{};
  std::uint64_t cycle_ = 0;
  std::uint32_t missed_ = 0;
};

/// Plant end (a sil::PlantPort in the plant process).
class DdsPlantLink final : public bus::FrameLink {
 public:
  Status open(const DomainConfig& c, hal::Nanoseconds peer_timeout, std::string* reason);
  Status send(const std::uint8_t* f, std::size_t n) override { return end_.queue(f, n); }
  /// Sends the queued sensor frames as frame `cycle() + 1`.
  Status flush() override;
  std::size_t receive(std::uint8_t* buf, std::size_t cap) override { return reader_.next(buf, cap); }
  /// Waits for the firmware's commands answering the last frame sent (true), or timeout (false).
  bool wait_commands(hal::Nanoseconds timeout);
  std::uint64_t cycle() const { return cycle_; }
  /// The side channel (sil.idl): the firmware's last answer, the plant's next frame.
  const cocarry_comm_BusCycle& received() const { return rx_; }
  cocarry_comm_BusCycle& outgoing() { return end_.outgoing(); }

 private:
  SilDdsEnd end_;
  sil::DatagramReader reader_;
  cocarry_comm_BusCycle rx_{};
  std::uint64_t cycle_ = 0;
};

}  // namespace cocarry::comm

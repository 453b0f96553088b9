#pragma once
// UDP loopback transport between a controller process (UdpBusPort) and a plant process
// (UdpPlantLink). Host / Linux only (sockets, poll, clock_gettime): not part of the firmware.
//
// One datagram per direction per 5 ms frame: the concatenated bus frames of that cycle (frames are
// self-delimiting by their type byte, docs/boards.md). The plant is the clock: the controller's
// wait_next_frame() blocks until the plant's sensor datagram arrives (or times out); sensor
// datagrams that piled up unread are counted as missed frames (their frames are still decoded,
// the sequence numbers make the newest win).
#include <cstddef>
#include <cstdint>

#include "boards/hal/time.hpp"
#include "boards/bus/link.hpp"

namespace cocarry::sil {

constexpr std::size_t kMaxDatagram = 4096;  ///< JVRC-1 cycle: 44x28 + 4x36 + 36 = 1412 bytes

/// Splits a datagram into frames (shared by both ends).
class DatagramReader {
 public:
  void load(const std::uint8_t* data, std::size_t n);
  /// Next frame (or the undecodable remainder) copied into buf; 0 when the datagram is used up.
  std::size_t next(std::uint8_t* buf, std::size_t cap);
  bool empty() const { return pos_ >= len_; }

 private:
  std::uint8_t data_[kMaxDatagram] = {};
  std::size_t len_ = 0;
  std::size_t pos_ = 0;
};

class UdpEndpoint {
 public:
  UdpEndpoint() = default;
  ~UdpEndpoint();
  UdpEndpoint(const UdpEndpoint&) = delete;
  UdpEndpoint& operator=(const UdpEndpoint&) = delete;
  /// Bind 127.0.0.1:local_port (0 = any free port) and aim at 127.0.0.1:peer_port.
  Status open(std::uint16_t local_port, std::uint16_t peer_port);  ///< kFault if already open
  std::uint16_t local_port() const { return local_port_; }
  void set_peer_port(std::uint16_t p) { peer_port_ = p; }
  /// Queue / send / receive. recv returns bytes (0: nothing within timeout_ns; <0 never).
  Status queue(const std::uint8_t* frame, std::size_t n);
  Status send_queued();
  std::size_t recv(std::uint8_t* buf, std::size_t cap, hal::Nanoseconds timeout_ns);
  std::uint32_t send_errors() const { return send_errors_; }

 private:
  int fd_ = -1;
  std::uint16_t local_port_ = 0;
  std::uint16_t peer_port_ = 0;
  std::uint8_t tx_[kMaxDatagram] = {};
  std::size_t tx_len_ = 0;
  std::uint32_t send_errors_ = 0;
};

/// Controller end (used by a SilBoard in the controller process).
class UdpBusPort final : public bus::BusPort {
 public:
  /// timeout: how long wait_next_frame() waits for the plant [ns] (default 4 frames).
  Status open(std::uint16_t local_port, std::uint16_t plant_port, hal::Nanoseconds timeout = hal::kFramePeriod * 4);
  std::uint16_t local_port() const { return ep_.local_port(); }
  void set_plant_port(std::uint16_t p) { ep_.set_peer_port(p); }

  Status send(const std::uint8_t* f, std::size_t n) override { return ep_.queue(f, n); }
  Status flush() override { return ep_.send_queued(); }
  std::size_t receive(std::uint8_t* buf, std::size_t cap) override;
  Status wait_next_frame(hal::Nanoseconds& start, std::uint32_t& missed) override;
  hal::Nanoseconds now() const override;

 private:
  static constexpr std::size_t kBacklog = 8;  ///< sensor datagrams kept per frame
  UdpEndpoint ep_;
  DatagramReader pending_[kBacklog];
  std::size_t n_pending_ = 0;
  std::size_t current_ = 0;
  hal::Nanoseconds timeout_{};
  std::uint32_t missed_ = 0;
};

/// Plant end (used by sil::PlantPort in the plant process).
class UdpPlantLink final : public bus::FrameLink {
 public:
  Status open(std::uint16_t local_port, std::uint16_t controller_port);
  std::uint16_t local_port() const { return ep_.local_port(); }
  void set_controller_port(std::uint16_t p) { ep_.set_peer_port(p); }
  /// Block until a command datagram arrives (true) or timeout_ns passes (false).
  bool wait_commands(hal::Nanoseconds timeout_ns);

  Status send(const std::uint8_t* f, std::size_t n) override { return ep_.queue(f, n); }
  Status flush() override { return ep_.send_queued(); }
  std::size_t receive(std::uint8_t* buf, std::size_t cap) override;

 private:
  UdpEndpoint ep_;
  DatagramReader reader_;
};

}  // namespace cocarry::sil

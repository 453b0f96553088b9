#include "boards/sil/udp_link.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <cstring>

#include "boards/bus/frames.hpp"

namespace cocarry::sil {
namespace {

hal::Nanoseconds monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return hal::from_ns(static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec);
}

sockaddr_in loopback(std::uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  return a;
}

}  // namespace

// ---- DatagramReader ---------------------------------------------------------------------------

void DatagramReader::load(const std::uint8_t* data, std::size_t n) {
  len_ = n < kMaxDatagram ? n : kMaxDatagram;
  if (len_ != 0) std::memcpy(data_, data, len_);
  pos_ = 0;
}

std::size_t DatagramReader::next(std::uint8_t* buf, std::size_t cap) {
  if (pos_ >= len_) return 0;
  const std::size_t left = len_ - pos_;
  std::size_t n = left;  // unknown type / truncated: hand over the rest, the decoder rejects it
  if (left >= 2) {
    const std::size_t size = bus::frame_size(data_[pos_ + 1]);
    if (size != 0 && size <= left) n = size;
  }
  const std::size_t copied = n < cap ? n : cap;
  if (copied != 0) std::memcpy(buf, data_ + pos_, copied);
  pos_ += n;
  return copied;
}

// ---- UdpEndpoint ------------------------------------------------------------------------------

UdpEndpoint::~UdpEndpoint() {
  if (fd_ >= 0) ::close(fd_);
}

Status UdpEndpoint::open(std::uint16_t local_port, std::uint16_t peer_port) {
  if (fd_ >= 0) return Status::kFault;
  fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd_ < 0) return Status::kFault;
  sockaddr_in a = loopback(local_port);
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) return Status::kFault;
  socklen_t len = sizeof a;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
  local_port_ = ntohs(a.sin_port);
  peer_port_ = peer_port;
  return Status::kOk;
}

Status UdpEndpoint::queue(const std::uint8_t* frame, std::size_t n) {
  if (tx_len_ + n > kMaxDatagram || (frame == nullptr && n != 0)) return Status::kCapacityExceeded;
  if (n != 0) std::memcpy(tx_ + tx_len_, frame, n);
  tx_len_ += n;
  return Status::kOk;
}

Status UdpEndpoint::send_queued() {
  if (tx_len_ == 0) return Status::kOk;
  const sockaddr_in to = loopback(peer_port_);
  const ssize_t r = ::sendto(fd_, tx_, tx_len_, 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
  tx_len_ = 0;
  if (r < 0) {
    ++send_errors_;
    return Status::kFault;
  }
  return Status::kOk;
}

std::size_t UdpEndpoint::recv(std::uint8_t* buf, std::size_t cap, hal::Nanoseconds timeout_ns) {
  if (fd_ < 0) return 0;
  pollfd p{fd_, POLLIN, 0};
  const std::int64_t t = hal::count_ns(timeout_ns);
  const int ms = t <= 0 ? 0 : static_cast<int>((t + 999'999) / 1'000'000);
  if (::poll(&p, 1, ms) <= 0) return 0;
  const ssize_t r = ::recv(fd_, buf, cap, MSG_DONTWAIT);
  return r > 0 ? static_cast<std::size_t>(r) : 0;
}

// ---- UdpBusPort -------------------------------------------------------------------------------

Status UdpBusPort::open(std::uint16_t local_port, std::uint16_t plant_port, hal::Nanoseconds timeout) {
  timeout_ = timeout;
  return ep_.open(local_port, plant_port);
}

Status UdpBusPort::wait_next_frame(hal::Nanoseconds& start, std::uint32_t& missed) {
  std::uint8_t dgram[kMaxDatagram];
  n_pending_ = 0;
  current_ = 0;
  std::size_t n = ep_.recv(dgram, sizeof dgram, timeout_);
  if (n == 0) {
    ++missed_;
    missed = missed_;
    start = now();
    return Status::kTimeout;
  }
  pending_[n_pending_++].load(dgram, n);
  // Drain datagrams that piled up: each extra one is a frame the controller was late for.
  while ((n = ep_.recv(dgram, sizeof dgram, hal::Nanoseconds{})) != 0) {
    ++missed_;
    if (n_pending_ < kBacklog) pending_[n_pending_++].load(dgram, n);
  }
  start = now();
  missed = missed_;
  return Status::kOk;
}

std::size_t UdpBusPort::receive(std::uint8_t* buf, std::size_t cap) {
  while (current_ < n_pending_) {
    const std::size_t n = pending_[current_].next(buf, cap);
    if (n != 0) return n;
    ++current_;
  }
  return 0;
}

hal::Nanoseconds UdpBusPort::now() const { return monotonic_ns(); }

// ---- UdpPlantLink -----------------------------------------------------------------------------

Status UdpPlantLink::open(std::uint16_t local_port, std::uint16_t controller_port) {
  return ep_.open(local_port, controller_port);
}

bool UdpPlantLink::wait_commands(hal::Nanoseconds timeout_ns) {
  std::uint8_t dgram[kMaxDatagram];
  const std::size_t n = ep_.recv(dgram, sizeof dgram, timeout_ns);
  if (n == 0) return false;
  reader_.load(dgram, n);
  return true;
}

std::size_t UdpPlantLink::receive(std::uint8_t* buf, std::size_t cap) {
  for (;;) {
    const std::size_t n = reader_.next(buf, cap);
    if (n != 0) return n;
    std::uint8_t dgram[kMaxDatagram];
    const std::size_t d = ep_.recv(dgram, sizeof dgram, hal::Nanoseconds{});
    if (d == 0) return 0;
    reader_.load(dgram, d);
  }
}

}  // namespace cocarry::sil

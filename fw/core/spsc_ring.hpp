#pragma once
// SpscRing<T, N>: lock-free single-producer / single-consumer ring of fixed capacity N, for the
// telemetry and command paths between the real-time tick and a non-real-time thread (DDS).
//
// - Exactly one thread calls push() and exactly one (other) thread calls pop(); any thread may
//   read the counters. Wait-free on both sides: one atomic load and one atomic store each.
// - When the ring is full, push() refuses the new element (the ring keeps the older ones, which
//   the consumer has not seen yet), returns kCapacityExceeded and counts it in overflows(): a
//   loss is never silent.
// - Elements are copied (T must be trivially copyable: plain telemetry/command structs).
// Indices are free-running 32-bit counters; N a power of two keeps (head - tail) exact across
// their wrap-around.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "fw/core/status.hpp"

namespace cocarry::core {

template <typename T, std::uint32_t N>
class SpscRing {
  static_assert(N >= 2 && (N & (N - 1)) == 0, "SpscRing capacity must be a power of two >= 2");
  static_assert(std::is_trivially_copyable<T>::value, "SpscRing elements are copied as plain data");
  static_assert(std::atomic<std::uint32_t>::is_always_lock_free, "needs lock-free 32-bit atomics");

 public:
  static constexpr std::uint32_t capacity() { return N; }

  /// Producer side. kCapacityExceeded (element dropped, overflow counted) when full.
  [[nodiscard]] Status push(const T& value) {
    const std::uint32_t head = head_.load(std::memory_order_relaxed);
    const std::uint32_t tail = tail_.load(std::memory_order_acquire);
    if (head - tail == N) {
      overflows_.store(overflows_.load(std::memory_order_relaxed) + 1u, std::memory_order_relaxed);
      return Status::kCapacityExceeded;
    }
    slots_[head & (N - 1)] = value;
    head_.store(head + 1u, std::memory_order_release);  // publishes the slot
    return Status::kOk;
  }

  /// Consumer side. kNotReady (out untouched) when empty.
  [[nodiscard]] Status pop(T& out) {
    const std::uint32_t tail = tail_.load(std::memory_order_relaxed);
    const std::uint32_t head = head_.load(std::memory_order_acquire);
    if (head == tail) return Status::kNotReady;
    out = slots_[tail & (N - 1)];
    tail_.store(tail + 1u, std::memory_order_release);  // hands the slot back
    return Status::kOk;
  }

  /// Number of elements waiting (exact from either side, a snapshot from a third thread).
  std::uint32_t size() const {
    return head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_acquire);
  }
  bool empty() const { return size() == 0; }
  /// Elements refused because the ring was full, since construction.
  std::uint32_t overflows() const { return overflows_.load(std::memory_order_relaxed); }

 private:
  // Producer- and consumer-owned indices on separate cache lines (no false sharing).
  alignas(64) std::atomic<std::uint32_t> head_{0};
  std::atomic<std::uint32_t> overflows_{0};  // written by the producer only (wraps after 2^32)
  alignas(64) std::atomic<std::uint32_t> tail_{0};
  alignas(64) T slots_[N]{};
};

}  // namespace cocarry::core

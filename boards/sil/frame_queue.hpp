#pragma once
// A fixed-capacity FIFO of bus frames (single thread; the lockstep link's two directions).
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "fw/core/status.hpp"

namespace cocarry::sil {

class FrameQueue {
 public:
  static constexpr std::size_t kCapacity = 128;   ///< frames (a JVRC-1 cycle needs 49)
  static constexpr std::size_t kSlotBytes = 64;   ///< longest frame it carries (the bus's is 36)

  /// kCapacityExceeded when full or when n > kSlotBytes (nothing queued).
  Status push(const std::uint8_t* data, std::size_t n) {
    if (count_ == kCapacity || n > kSlotBytes || (data == nullptr && n != 0)) return Status::kCapacityExceeded;
    const std::size_t tail = (head_ + count_) % kCapacity;
    if (n != 0) std::memcpy(slot_[tail], data, n);
    len_[tail] = n;
    ++count_;
    return Status::kOk;
  }
  /// Oldest frame copied into buf (truncated to cap); returns its (possibly truncated) length.
  /// Empty queue: returns 0 and pops nothing. A zero-length frame is popped and returns 0 too.
  std::size_t pop(std::uint8_t* buf, std::size_t cap) {
    if (count_ == 0) return 0;
    const std::size_t n = len_[head_] < cap ? len_[head_] : cap;
    if (n != 0) std::memcpy(buf, slot_[head_], n);
    head_ = (head_ + 1) % kCapacity;
    --count_;
    return n;
  }
  std::size_t size() const { return count_; }
  void clear() { head_ = count_ = 0; }

 private:
  std::uint8_t slot_[kCapacity][kSlotBytes] = {};
  std::size_t len_[kCapacity] = {};
  std::size_t head_ = 0;
  std::size_t count_ = 0;
};

}  // namespace cocarry::sil

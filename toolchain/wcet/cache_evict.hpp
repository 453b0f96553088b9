#pragma once
// Cold-cache runs: before a measured task, every line of a buffer larger than the caches is
// written and read back, so the task's code and data come from memory (its instructions too, on
// a unified L2/L3; the L1 instruction cache is displaced by the loop's own code only in part).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace cocarry::wcet {

class CacheEvictor {
 public:
  explicit CacheEvictor(std::size_t bytes) : buf_(bytes / sizeof(std::uint64_t) + 1, 1) {}
  /// Touches the whole buffer (one write and one read per 64-byte line).
  void evict();
  std::size_t bytes() const { return buf_.size() * sizeof(std::uint64_t); }

 private:
  std::vector<std::uint64_t> buf_;
  std::uint64_t round_ = 0;
};

}  // namespace cocarry::wcet

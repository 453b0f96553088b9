#include "toolchain/wcet/cache_evict.hpp"

namespace cocarry::wcet {

void CacheEvictor::evict() {
  constexpr std::size_t kLine = 64 / sizeof(std::uint64_t);
  ++round_;
  for (std::size_t i = 0; i < buf_.size(); i += kLine) buf_[i] += round_;
  volatile std::uint64_t sink = 0;  // the reads cannot be optimised away
  std::uint64_t acc = 0;
  for (std::size_t i = 0; i < buf_.size(); i += kLine) acc ^= buf_[i];
  sink = acc;
  (void)sink;
}

}  // namespace cocarry::wcet

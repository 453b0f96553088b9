#pragma once
// A DDS command sample of one kind with its sequence number, the other fields zero (the tests of
// the command validator, the bridge and the real-time separation build on it).
#include <cstdint>

#include "cocarry.h"
#include "fw/app/command.hpp"

namespace cocarry::testing {

inline cocarry_comm_Command command_sample(std::uint64_t seq, app::CommandKind k) {
  cocarry_comm_Command c{};
  c.seq = seq;
  c.kind = static_cast<std::uint8_t>(k);
  return c;
}

}  // namespace cocarry::testing

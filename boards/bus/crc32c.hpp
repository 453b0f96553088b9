#pragma once
// CRC-32C (Castagnoli): polynomial 0x1EDC6F41, reflected (0x82F63B78), init 0xFFFFFFFF,
// reflected in/out, final XOR 0xFFFFFFFF. Check value of "123456789" = 0xE3069283.
// Chosen over CRC-16 for its Hamming distance 6 up to 5243 bits (all our frames are < 64 bytes).
// The 256-entry table is generated at compile time.
#include <cstddef>
#include <cstdint>

namespace cocarry::bus {

struct Crc32cTable {
  std::uint32_t entry[256];
};

constexpr Crc32cTable make_crc32c_table() {
  Crc32cTable t{};
  for (std::uint32_t i = 0; i < 256u; ++i) {
    std::uint32_t c = i;
    for (int bit = 0; bit < 8; ++bit) {
      c = (c & 1u) != 0u ? (c >> 1u) ^ 0x82F63B78u : (c >> 1u);
    }
    t.entry[i] = c;
  }
  return t;
}

inline constexpr Crc32cTable kCrc32cTable = make_crc32c_table();
static_assert(kCrc32cTable.entry[1] == 0xF26B8303u, "CRC-32C table entry 1 (reflected poly)");
static_assert(kCrc32cTable.entry[128] == 0x82F63B78u, "CRC-32C table entry 128 == polynomial");

constexpr std::uint32_t crc32c(const std::uint8_t* data, std::size_t n) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) {
    c = kCrc32cTable.entry[(c ^ data[i]) & 0xFFu] ^ (c >> 8u);
  }
  return c ^ 0xFFFFFFFFu;
}

}  // namespace cocarry::bus

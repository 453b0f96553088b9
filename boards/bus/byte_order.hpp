#pragma once
// Little-endian field access on byte buffers. Built from unsigned shifts of single bytes (no type
// punning, no alignment assumption, no shift of a signed value); signed values go through
// memcpy of the unsigned pattern, which is defined for every bit pattern (two's complement).
#include <cstdint>
#include <cstring>

namespace cocarry::bus {

constexpr std::uint16_t load_u16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(static_cast<unsigned>(p[0]) | (static_cast<unsigned>(p[1]) << 8u));
}
constexpr std::uint32_t load_u32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8u) |
         (static_cast<std::uint32_t>(p[2]) << 16u) | (static_cast<std::uint32_t>(p[3]) << 24u);
}
inline std::int16_t load_i16(const std::uint8_t* p) {
  const std::uint16_t u = load_u16(p);
  std::int16_t s;
  std::memcpy(&s, &u, sizeof s);
  return s;
}
inline std::int32_t load_i32(const std::uint8_t* p) {
  const std::uint32_t u = load_u32(p);
  std::int32_t s;
  std::memcpy(&s, &u, sizeof s);
  return s;
}

constexpr void store_u16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v & 0xFFu);
  p[1] = static_cast<std::uint8_t>((v >> 8u) & 0xFFu);
}
constexpr void store_u32(std::uint8_t* p, std::uint32_t v) {
  p[0] = static_cast<std::uint8_t>(v & 0xFFu);
  p[1] = static_cast<std::uint8_t>((v >> 8u) & 0xFFu);
  p[2] = static_cast<std::uint8_t>((v >> 16u) & 0xFFu);
  p[3] = static_cast<std::uint8_t>((v >> 24u) & 0xFFu);
}
inline void store_i16(std::uint8_t* p, std::int16_t v) {
  std::uint16_t u;
  std::memcpy(&u, &v, sizeof u);
  store_u16(p, u);
}
inline void store_i32(std::uint8_t* p, std::int32_t v) {
  std::uint32_t u;
  std::memcpy(&u, &v, sizeof u);
  store_u32(p, u);
}

}  // namespace cocarry::bus

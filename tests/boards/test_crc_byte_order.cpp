// CRC-32C against published check values, and the little-endian field helpers.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include "boards/bus/byte_order.hpp"
#include "boards/bus/crc32c.hpp"

namespace cocarry::bus {
namespace {

TEST(Crc32c, CatalogueCheckValue) {
  // "123456789" -> 0xE3069283 (CRC catalogue, CRC-32/ISCSI).
  const char* s = "123456789";
  EXPECT_EQ(crc32c(reinterpret_cast<const std::uint8_t*>(s), 9), 0xE3069283u);
}

TEST(Crc32c, Rfc3720TestVectors) {
  // RFC 3720 (iSCSI) appendix B.4: 32 bytes of zeros, of 0xFF, and an incrementing pattern.
  std::uint8_t buf[32];
  std::memset(buf, 0, sizeof buf);
  EXPECT_EQ(crc32c(buf, 32), 0x8A9136AAu);
  std::memset(buf, 0xFF, sizeof buf);
  EXPECT_EQ(crc32c(buf, 32), 0x62A8AB43u);
  for (int i = 0; i < 32; ++i) buf[i] = static_cast<std::uint8_t>(i);
  EXPECT_EQ(crc32c(buf, 32), 0x46DD794Eu);
  for (int i = 0; i < 32; ++i) buf[i] = static_cast<std::uint8_t>(31 - i);
  EXPECT_EQ(crc32c(buf, 32), 0x113FDB5Cu);
}

TEST(Crc32c, EmptyInputIsZero) { EXPECT_EQ(crc32c(nullptr, 0), 0u); }

TEST(Crc32c, DetectsEverySingleBitFlip) {
  std::uint8_t buf[32];
  for (int i = 0; i < 32; ++i) buf[i] = static_cast<std::uint8_t>(7 * i + 3);
  const std::uint32_t good = crc32c(buf, 32);
  for (int bit = 0; bit < 32 * 8; ++bit) {
    buf[bit / 8] = static_cast<std::uint8_t>(buf[bit / 8] ^ (1u << (bit % 8)));
    EXPECT_NE(crc32c(buf, 32), good) << "bit " << bit;
    buf[bit / 8] = static_cast<std::uint8_t>(buf[bit / 8] ^ (1u << (bit % 8)));
  }
}

TEST(ByteOrder, LittleEndianLayout) {
  std::uint8_t b[4] = {};
  store_u32(b, 0x11223344u);
  EXPECT_EQ(b[0], 0x44);
  EXPECT_EQ(b[1], 0x33);
  EXPECT_EQ(b[2], 0x22);
  EXPECT_EQ(b[3], 0x11);
  store_u16(b, 0xABCDu);
  EXPECT_EQ(b[0], 0xCD);
  EXPECT_EQ(b[1], 0xAB);
}

TEST(ByteOrder, SignedValuesTwosComplement) {
  std::uint8_t b[4] = {};
  store_i32(b, -2);
  EXPECT_EQ(b[0], 0xFE);
  EXPECT_EQ(b[3], 0xFF);
  EXPECT_EQ(load_i32(b), -2);
  const std::uint8_t min32[4] = {0x00, 0x00, 0x00, 0x80};
  EXPECT_EQ(load_i32(min32), INT32_MIN);
  const std::uint8_t max16[2] = {0xFF, 0x7F};
  EXPECT_EQ(load_i16(max16), INT16_MAX);
  const std::uint8_t m1[2] = {0xFF, 0xFF};
  EXPECT_EQ(load_i16(m1), -1);
  store_i16(b, INT16_MIN);
  EXPECT_EQ(b[0], 0x00);
  EXPECT_EQ(b[1], 0x80);
}

TEST(ByteOrder, UnalignedAccess) {
  std::uint8_t b[9] = {};
  store_u32(b + 1, 0xDEADBEEFu);
  EXPECT_EQ(load_u32(b + 1), 0xDEADBEEFu);
  EXPECT_EQ(b[1], 0xEF);
}

}  // namespace
}  // namespace cocarry::bus

// Encode/decode of every frame type: round trips, and every kind of damage rejected.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include "boards/bus/byte_order.hpp"
#include "boards/bus/crc32c.hpp"
#include "boards/bus/frames.hpp"

namespace cocarry::bus {
namespace {

JointCommandMsg sample_command() {
  JointCommandMsg m;
  m.address = 0x42;
  m.flags = cmd_flag::kServoOn | cmd_flag::kPowerOn | (1u << cmd_flag::kModeShift);
  m.seq = 0xFFFE;
  m.tau_ff = -1234;
  m.position = -1'000'000;
  m.velocity = 123'456;
  m.kp = 40000;
  m.kd = 1500;
  return m;
}

JointStatusMsg sample_status() {
  JointStatusMsg m;
  m.address = 0x13;
  m.state = 1u | status_flag::kPowerOn | (1u << status_flag::kModeShift);
  m.seq = 7;
  m.alarms = 0x0105;
  m.position = INT32_MIN;
  m.velocity = INT32_MAX;
  m.current = -32768;
  m.temperature = 455;
  m.cmd_seq = 6;
  return m;
}

ForceTorqueMsg sample_ft() {
  ForceTorqueMsg m;
  m.address = 0x63;
  m.status = sensor_flag::kSaturated;
  m.seq = 300;
  const std::int32_t raw[6] = {1, -2, 392'400, -40'000, 50'000, -1};
  std::memcpy(m.raw, raw, sizeof raw);
  return m;
}

ImuMsg sample_imu() {
  ImuMsg m;
  m.address = 0x70;
  m.seq = 65535;
  const std::int32_t g[3] = {10, -20, 30};
  const std::int32_t a[3] = {-1000, 2000, 981'000};
  std::memcpy(m.gyro, g, sizeof g);
  std::memcpy(m.accel, a, sizeof a);
  return m;
}

TEST(Frames, SizesMatchTheDocumentedLayouts) {
  EXPECT_EQ(frame_size(0x01), 24u);
  EXPECT_EQ(frame_size(0x02), 28u);
  EXPECT_EQ(frame_size(0x03), 36u);
  EXPECT_EQ(frame_size(0x04), 36u);
  EXPECT_EQ(frame_size(0x00), 0u);
  EXPECT_EQ(frame_size(0xFF), 0u);
}

TEST(Frames, JointCommandBytesAreLittleEndianAtTheirOffsets) {
  std::uint8_t b[kMaxFrameSize];
  ASSERT_EQ(encode(sample_command(), b, sizeof b), kJointCommandSize);
  EXPECT_EQ(b[0], 0xA5);
  EXPECT_EQ(b[1], 0x01);
  EXPECT_EQ(b[2], 0x42);
  EXPECT_EQ(b[3], 0x13);  // servo on | power on | position mode
  EXPECT_EQ(b[4], 0xFE);
  EXPECT_EQ(b[5], 0xFF);
  // tau_ff -1234 = 0xFB2E
  EXPECT_EQ(b[6], 0x2E);
  EXPECT_EQ(b[7], 0xFB);
  // position -1000000 = 0xFFF0BDC0
  EXPECT_EQ(b[8], 0xC0);
  EXPECT_EQ(b[9], 0xBD);
  EXPECT_EQ(b[10], 0xF0);
  EXPECT_EQ(b[11], 0xFF);
  // kp 40000 = 0x9C40 at 16
  EXPECT_EQ(b[16], 0x40);
  EXPECT_EQ(b[17], 0x9C);
  // CRC over bytes 0..19, little endian at 20
  const std::uint32_t crc = crc32c(b, 20);
  EXPECT_EQ(b[20], crc & 0xFF);
  EXPECT_EQ(b[23], crc >> 24);
}

template <class Msg>
void expect_round_trip(const Msg& in, std::size_t size) {
  std::uint8_t b[kMaxFrameSize];
  ASSERT_EQ(encode(in, b, sizeof b), size);
  Msg out;
  ASSERT_EQ(decode(b, size, out), DecodeStatus::kOk);
  std::uint8_t again[kMaxFrameSize];
  ASSERT_EQ(encode(out, again, sizeof again), size);
  EXPECT_EQ(std::memcmp(b, again, size), 0);
}

TEST(Frames, RoundTripEveryType) {
  expect_round_trip(sample_command(), kJointCommandSize);
  expect_round_trip(sample_status(), kJointStatusSize);
  expect_round_trip(sample_ft(), kForceTorqueSize);
  expect_round_trip(sample_imu(), kImuSize);

  std::uint8_t b[kMaxFrameSize];
  encode(sample_status(), b, sizeof b);
  JointStatusMsg s;
  ASSERT_EQ(decode(b, kJointStatusSize, s), DecodeStatus::kOk);
  EXPECT_EQ(s.position, INT32_MIN);
  EXPECT_EQ(s.velocity, INT32_MAX);
  EXPECT_EQ(s.current, -32768);
  EXPECT_EQ(s.alarms, 0x0105);
  EXPECT_EQ(s.cmd_seq, 6);
  encode(sample_ft(), b, sizeof b);
  ForceTorqueMsg f;
  ASSERT_EQ(decode(b, kForceTorqueSize, f), DecodeStatus::kOk);
  EXPECT_EQ(f.raw[2], 392'400);
  EXPECT_EQ(f.raw[5], -1);
  encode(sample_imu(), b, sizeof b);
  ImuMsg m;
  ASSERT_EQ(decode(b, kImuSize, m), DecodeStatus::kOk);
  EXPECT_EQ(m.accel[2], 981'000);
  EXPECT_EQ(m.seq, 65535);
}

TEST(Frames, EncoderRefusesSmallBuffers) {
  std::uint8_t b[kMaxFrameSize];
  EXPECT_EQ(encode(sample_command(), b, kJointCommandSize - 1), 0u);
  EXPECT_EQ(encode(sample_imu(), nullptr, 100), 0u);
}

template <class Msg>
void expect_every_damage_rejected(const Msg& in, std::size_t size) {
  std::uint8_t good[kMaxFrameSize + 1];
  ASSERT_EQ(encode(in, good, sizeof good), size);
  Msg out;
  out.seq = 0x1234;  // sentinel: a rejected decode must not write out
  // every truncation
  for (std::size_t n = 0; n < size; ++n) {
    EXPECT_EQ(decode(good, n, out), DecodeStatus::kShort) << "length " << n;
  }
  EXPECT_EQ(decode(nullptr, 0, out), DecodeStatus::kShort);
  // one extra byte
  good[size] = 0;
  EXPECT_EQ(decode(good, size + 1, out), DecodeStatus::kLong);
  // every single-bit flip anywhere in the frame
  for (std::size_t bit = 0; bit < size * 8; ++bit) {
    std::uint8_t b[kMaxFrameSize];
    std::memcpy(b, good, size);
    b[bit / 8] = static_cast<std::uint8_t>(b[bit / 8] ^ (1u << (bit % 8)));
    const DecodeStatus s = decode(b, size, out);
    EXPECT_NE(s, DecodeStatus::kOk) << "bit " << bit;
    if (bit < 8) {
      EXPECT_EQ(s, DecodeStatus::kBadMagic);
    }
  }
  EXPECT_EQ(out.seq, 0x1234);
}

TEST(Frames, TruncationBitFlipsAndExtraBytesRejected) {
  expect_every_damage_rejected(sample_command(), kJointCommandSize);
  expect_every_damage_rejected(sample_status(), kJointStatusSize);
  expect_every_damage_rejected(sample_ft(), kForceTorqueSize);
  expect_every_damage_rejected(sample_imu(), kImuSize);
}

TEST(Frames, CorruptCrcIsReportedAsCrc) {
  std::uint8_t b[kMaxFrameSize];
  encode(sample_status(), b, sizeof b);
  b[10] ^= 0x01;  // payload byte
  JointStatusMsg s;
  EXPECT_EQ(decode(b, kJointStatusSize, s), DecodeStatus::kBadCrc);
  encode(sample_status(), b, sizeof b);
  b[kJointStatusSize - 1] ^= 0x80;  // CRC byte itself
  EXPECT_EQ(decode(b, kJointStatusSize, s), DecodeStatus::kBadCrc);
}

TEST(Frames, WrongTypeIsNotDecodedAsAnother) {
  std::uint8_t b[kMaxFrameSize];
  encode(sample_ft(), b, sizeof b);
  ImuMsg m;  // same size as an F/T frame
  EXPECT_EQ(decode(b, kForceTorqueSize, m), DecodeStatus::kWrongType);
}

/// Re-seal a frame after editing it, so that only the semantic check can reject it.
void reseal(std::uint8_t* b, std::size_t size) { store_u32(b + size - 4, crc32c(b, size - 4)); }

TEST(Frames, ReservedBitsAndEnumValuesRejectedEvenWithGoodCrc) {
  std::uint8_t b[kMaxFrameSize];
  JointCommandMsg c;
  encode(sample_command(), b, sizeof b);
  b[3] = static_cast<std::uint8_t>(b[3] | 0x80);  // reserved flag bit
  reseal(b, kJointCommandSize);
  EXPECT_EQ(decode(b, kJointCommandSize, c), DecodeStatus::kBadReserved);
  encode(sample_command(), b, sizeof b);
  b[3] = static_cast<std::uint8_t>((b[3] & ~cmd_flag::kModeMask) | (3u << cmd_flag::kModeShift));  // mode 3
  reseal(b, kJointCommandSize);
  EXPECT_EQ(decode(b, kJointCommandSize, c), DecodeStatus::kBadReserved);

  JointStatusMsg s;
  encode(sample_status(), b, sizeof b);
  b[3] = static_cast<std::uint8_t>(b[3] | 0x03);  // servo state 3 does not exist
  reseal(b, kJointStatusSize);
  EXPECT_EQ(decode(b, kJointStatusSize, s), DecodeStatus::kBadReserved);
  encode(sample_status(), b, sizeof b);
  b[22] = 1;  // reserved u16
  reseal(b, kJointStatusSize);
  EXPECT_EQ(decode(b, kJointStatusSize, s), DecodeStatus::kBadReserved);

  ForceTorqueMsg f;
  encode(sample_ft(), b, sizeof b);
  b[6] = 1;
  reseal(b, kForceTorqueSize);
  EXPECT_EQ(decode(b, kForceTorqueSize, f), DecodeStatus::kBadReserved);
  ImuMsg m;
  encode(sample_imu(), b, sizeof b);
  b[3] = 0x04;
  reseal(b, kImuSize);
  EXPECT_EQ(decode(b, kImuSize, m), DecodeStatus::kBadReserved);
}

}  // namespace
}  // namespace cocarry::bus

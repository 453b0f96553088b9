#include "boards/bus/frames.hpp"

#include "boards/bus/byte_order.hpp"
#include "boards/bus/crc32c.hpp"

namespace cocarry::bus {
namespace {

constexpr std::size_t kHeaderSize = 6;

void put_header(std::uint8_t* out, FrameType type, std::uint8_t address, std::uint8_t flags,
                std::uint16_t seq) {
  out[0] = kFrameMagic;
  out[1] = static_cast<std::uint8_t>(type);
  out[2] = address;
  out[3] = flags;
  store_u16(out + 4, seq);
}

std::size_t seal(std::uint8_t* out, std::size_t size) {
  store_u32(out + size - 4, crc32c(out, size - 4));
  return size;
}

/// Length, magic, type and CRC checks shared by every decoder.
DecodeStatus check_frame(const std::uint8_t* data, std::size_t n, FrameType type, std::size_t size) {
  if (data == nullptr || n < kHeaderSize) return DecodeStatus::kShort;
  if (data[0] != kFrameMagic) return DecodeStatus::kBadMagic;
  if (data[1] != static_cast<std::uint8_t>(type)) return DecodeStatus::kWrongType;
  if (n < size) return DecodeStatus::kShort;
  if (n > size) return DecodeStatus::kLong;
  if (load_u32(data + size - 4) != crc32c(data, size - 4)) return DecodeStatus::kBadCrc;
  return DecodeStatus::kOk;
}

}  // namespace

std::size_t encode(const JointCommandMsg& m, std::uint8_t* out, std::size_t cap) {
  if (out == nullptr || cap < kJointCommandSize) return 0;
  put_header(out, FrameType::kJointCommand, m.address, m.flags, m.seq);
  store_i16(out + 6, m.tau_ff);
  store_i32(out + 8, m.position);
  store_i32(out + 12, m.velocity);
  store_u16(out + 16, m.kp);
  store_u16(out + 18, m.kd);
  return seal(out, kJointCommandSize);
}

std::size_t encode(const JointStatusMsg& m, std::uint8_t* out, std::size_t cap) {
  if (out == nullptr || cap < kJointStatusSize) return 0;
  put_header(out, FrameType::kJointStatus, m.address, m.state, m.seq);
  store_u16(out + 6, m.alarms);
  store_i32(out + 8, m.position);
  store_i32(out + 12, m.velocity);
  store_i16(out + 16, m.current);
  store_i16(out + 18, m.temperature);
  store_u16(out + 20, m.cmd_seq);
  store_u16(out + 22, 0);
  return seal(out, kJointStatusSize);
}

std::size_t encode(const ForceTorqueMsg& m, std::uint8_t* out, std::size_t cap) {
  if (out == nullptr || cap < kForceTorqueSize) return 0;
  put_header(out, FrameType::kForceTorque, m.address, m.status, m.seq);
  store_u16(out + 6, 0);
  for (int i = 0; i < 6; ++i) store_i32(out + 8 + 4 * i, m.raw[i]);
  return seal(out, kForceTorqueSize);
}

std::size_t encode(const ImuMsg& m, std::uint8_t* out, std::size_t cap) {
  if (out == nullptr || cap < kImuSize) return 0;
  put_header(out, FrameType::kImu, m.address, m.status, m.seq);
  store_u16(out + 6, 0);
  for (int i = 0; i < 3; ++i) store_i32(out + 8 + 4 * i, m.gyro[i]);
  for (int i = 0; i < 3; ++i) store_i32(out + 20 + 4 * i, m.accel[i]);
  return seal(out, kImuSize);
}

DecodeStatus decode(const std::uint8_t* data, std::size_t n, JointCommandMsg& out) {
  const DecodeStatus s = check_frame(data, n, FrameType::kJointCommand, kJointCommandSize);
  if (s != DecodeStatus::kOk) return s;
  const std::uint8_t flags = data[3];
  if ((flags & cmd_flag::kReservedMask) != 0u ||
      ((flags & cmd_flag::kModeMask) >> cmd_flag::kModeShift) > 2u) {
    return DecodeStatus::kBadReserved;
  }
  out.address = data[2];
  out.flags = flags;
  out.seq = load_u16(data + 4);
  out.tau_ff = load_i16(data + 6);
  out.position = load_i32(data + 8);
  out.velocity = load_i32(data + 12);
  out.kp = load_u16(data + 16);
  out.kd = load_u16(data + 18);
  return DecodeStatus::kOk;
}

DecodeStatus decode(const std::uint8_t* data, std::size_t n, JointStatusMsg& out) {
  const DecodeStatus s = check_frame(data, n, FrameType::kJointStatus, kJointStatusSize);
  if (s != DecodeStatus::kOk) return s;
  const std::uint8_t state = data[3];
  if ((state & status_flag::kReservedMask) != 0u || (state & status_flag::kServoMask) > 2u ||
      ((state & status_flag::kModeMask) >> status_flag::kModeShift) > 2u || load_u16(data + 22) != 0u) {
    return DecodeStatus::kBadReserved;
  }
  out.address = data[2];
  out.state = state;
  out.seq = load_u16(data + 4);
  out.alarms = load_u16(data + 6);
  out.position = load_i32(data + 8);
  out.velocity = load_i32(data + 12);
  out.current = load_i16(data + 16);
  out.temperature = load_i16(data + 18);
  out.cmd_seq = load_u16(data + 20);
  return DecodeStatus::kOk;
}

DecodeStatus decode(const std::uint8_t* data, std::size_t n, ForceTorqueMsg& out) {
  const DecodeStatus s = check_frame(data, n, FrameType::kForceTorque, kForceTorqueSize);
  if (s != DecodeStatus::kOk) return s;
  if ((data[3] & sensor_flag::kReservedMask) != 0u || load_u16(data + 6) != 0u) {
    return DecodeStatus::kBadReserved;
  }
  out.address = data[2];
  out.status = data[3];
  out.seq = load_u16(data + 4);
  for (int i = 0; i < 6; ++i) out.raw[i] = load_i32(data + 8 + 4 * i);
  return DecodeStatus::kOk;
}

DecodeStatus decode(const std::uint8_t* data, std::size_t n, ImuMsg& out) {
  const DecodeStatus s = check_frame(data, n, FrameType::kImu, kImuSize);
  if (s != DecodeStatus::kOk) return s;
  if ((data[3] & sensor_flag::kReservedMask) != 0u || load_u16(data + 6) != 0u) {
    return DecodeStatus::kBadReserved;
  }
  out.address = data[2];
  out.status = data[3];
  out.seq = load_u16(data + 4);
  for (int i = 0; i < 3; ++i) out.gyro[i] = load_i32(data + 8 + 4 * i);
  for (int i = 0; i < 3; ++i) out.accel[i] = load_i32(data + 20 + 4 * i);
  return DecodeStatus::kOk;
}

}  // namespace cocarry::bus

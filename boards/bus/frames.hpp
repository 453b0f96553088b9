#pragma once
// Bus frames: fixed-size, little-endian, one device per frame, CRC-32C trailer.
// Byte layouts are in docs/boards.md. Every frame starts with
//   [0] magic 0xA5   [1] type   [2] device address   [3] flags/state   [4..5] sequence (u16 LE)
// and ends with the CRC-32C of all preceding bytes (u32 LE). Messages below hold the fields in
// bus units (counts, mA, 0.01 Nm, sensor LSBs); spec.hpp converts them to model units.
#include <cstddef>
#include <cstdint>

namespace cocarry::bus {

constexpr std::uint8_t kFrameMagic = 0xA5;

enum class FrameType : std::uint8_t {
  kJointCommand = 0x01,  ///< controller -> joint driver
  kJointStatus = 0x02,   ///< joint driver -> controller
  kForceTorque = 0x03,   ///< F/T sensor -> controller
  kImu = 0x04,           ///< IMU -> controller
};

constexpr std::size_t kJointCommandSize = 24;
constexpr std::size_t kJointStatusSize = 28;
constexpr std::size_t kForceTorqueSize = 36;
constexpr std::size_t kImuSize = 36;
constexpr std::size_t kMaxFrameSize = 36;

/// Frame size of a type byte, 0 for an unknown type.
constexpr std::size_t frame_size(std::uint8_t type) {
  switch (type) {
    case 0x01: return kJointCommandSize;
    case 0x02: return kJointStatusSize;
    case 0x03: return kForceTorqueSize;
    case 0x04: return kImuSize;
    default: return 0;
  }
}

/// Outcome of a frame decode, in the order the checks run.
enum class DecodeStatus : std::uint8_t {
  kOk = 0,
  kShort,        ///< fewer bytes than the type's size (or than a header)
  kLong,         ///< more bytes than the type's size
  kBadMagic,
  kWrongType,    ///< a valid type, but not the one this decoder reads
  kBadCrc,
  kBadReserved,  ///< a reserved field or flag bit is not zero / an enum field is out of range
};

// Command flags (byte 3 of a joint command).
namespace cmd_flag {
constexpr std::uint8_t kServoOn = 1u << 0;
constexpr std::uint8_t kPowerOn = 1u << 1;
constexpr std::uint8_t kClearAlarms = 1u << 2;
constexpr std::uint8_t kModeShift = 4;           ///< bits 4-5: 0 free, 1 position, 2 torque
constexpr std::uint8_t kModeMask = 0x30;
constexpr std::uint8_t kReservedMask = 0xC8;     ///< bits 3, 6, 7 must be 0
}  // namespace cmd_flag

// Status state (byte 3 of a joint status).
namespace status_flag {
constexpr std::uint8_t kServoMask = 0x03;        ///< bits 0-1: 0 off, 1 on, 2 fault
constexpr std::uint8_t kPowerOn = 1u << 2;
constexpr std::uint8_t kModeShift = 4;           ///< bits 4-5: mode the driver runs
constexpr std::uint8_t kModeMask = 0x30;
constexpr std::uint8_t kReservedMask = 0xC8;
}  // namespace status_flag

// Sensor status (byte 3 of F/T and IMU frames).
namespace sensor_flag {
constexpr std::uint8_t kSaturated = 1u << 0;
constexpr std::uint8_t kFault = 1u << 1;
constexpr std::uint8_t kReservedMask = 0xFC;
}  // namespace sensor_flag

struct JointCommandMsg {
  std::uint8_t address = 0;
  std::uint8_t flags = 0;           ///< cmd_flag bits
  std::uint16_t seq = 0;
  std::int16_t tau_ff = 0;          ///< [0.01 Nm], joint side, bus sign
  std::int32_t position = 0;        ///< target [counts]
  std::int32_t velocity = 0;        ///< target [counts/s]
  std::uint16_t kp = 0;             ///< [0.1 Nm/rad], joint side
  std::uint16_t kd = 0;             ///< [0.01 Nm s/rad], joint side
};

struct JointStatusMsg {
  std::uint8_t address = 0;
  std::uint8_t state = 0;           ///< status_flag bits
  std::uint16_t seq = 0;
  std::uint16_t alarms = 0;         ///< hal::alarm bits
  std::int32_t position = 0;        ///< [counts]
  std::int32_t velocity = 0;        ///< [counts/s]
  std::int16_t current = 0;         ///< motor current [mA], bus sign
  std::int16_t temperature = 0;     ///< [0.1 degC]
  std::uint16_t cmd_seq = 0;        ///< sequence number of the last command frame applied
};

struct ForceTorqueMsg {
  std::uint8_t address = 0;
  std::uint8_t status = 0;          ///< sensor_flag bits
  std::uint16_t seq = 0;
  std::int32_t raw[6] = {};         ///< [fx fy fz nx ny nz] in sensor LSBs
};

struct ImuMsg {
  std::uint8_t address = 0;
  std::uint8_t status = 0;          ///< sensor_flag bits
  std::uint16_t seq = 0;
  std::int32_t gyro[3] = {};        ///< [gyro LSB]
  std::int32_t accel[3] = {};       ///< [accel LSB]
};

// Encoders write exactly frame_size() bytes and return it, or 0 when cap is too small.
std::size_t encode(const JointCommandMsg& m, std::uint8_t* out, std::size_t cap);
std::size_t encode(const JointStatusMsg& m, std::uint8_t* out, std::size_t cap);
std::size_t encode(const ForceTorqueMsg& m, std::uint8_t* out, std::size_t cap);
std::size_t encode(const ImuMsg& m, std::uint8_t* out, std::size_t cap);

// Decoders accept any (data, n), data may be null when n == 0; out is written only on kOk.
DecodeStatus decode(const std::uint8_t* data, std::size_t n, JointCommandMsg& out);
DecodeStatus decode(const std::uint8_t* data, std::size_t n, JointStatusMsg& out);
DecodeStatus decode(const std::uint8_t* data, std::size_t n, ForceTorqueMsg& out);
DecodeStatus decode(const std::uint8_t* data, std::size_t n, ImuMsg& out);

}  // namespace cocarry::bus

#pragma once
// The two messages the firmware exchanges with a board every 5 ms frame:
//   Status board.read(SensorFrame&)         sensed state, every sample stamped + validity flag
//   Status board.write(const CommandFrame&) joint targets in the firmware's model joint order
// Joints are in MODEL order (the robot model's joint order without the joints the board holds,
// e.g. fingers). Capacities are compile-time; n_joints says how many entries are used.
#include <cstdint>

#include "boards/hal/joint.hpp"
#include "boards/hal/sensors.hpp"
#include "boards/hal/time.hpp"

namespace cocarry::hal {

constexpr std::uint16_t kMaxJoints = 40;  ///< model joints per frame (JVRC-1: 32, HRP-4: 30)

/// The cycle signal: one entry per 5 ms frame.
struct CycleInfo {
  Nanoseconds stamp{};            ///< start of this frame [ns]
  std::uint32_t frame_counter = 0;  ///< frames since the board started (wraps after 248 days)
  std::uint32_t missed_frames = 0;  ///< frames the firmware did not wait for in time (total)
};

/// Bus health counters, cumulative since start (never reset by the board).
struct BusHealth {
  std::uint32_t frames_ok = 0;        ///< received frames accepted
  std::uint32_t length_errors = 0;    ///< wrong size for its type, or truncated
  std::uint32_t header_errors = 0;    ///< bad magic / unknown type / unknown address
  std::uint32_t crc_errors = 0;       ///< CRC-32C mismatch
  std::uint32_t frames_lost = 0;      ///< sequence gaps: frames missing between two received ones
  std::uint32_t duplicates = 0;       ///< same or older sequence number (dropped)
  std::uint32_t stale_events = 0;     ///< a device went silent beyond its timeout
  std::uint32_t range_errors = 0;     ///< decoded values outside the physical range
  std::uint32_t frames_sent = 0;      ///< command frames handed to the transport
  std::uint32_t send_errors = 0;      ///< transport refused a frame
  std::uint32_t rejected_commands = 0;///< write() refused a CommandFrame (NaN, range, size)
};

struct SensorFrame {
  CycleInfo cycle;
  std::uint16_t n_joints = 0;          ///< model joints used in joints[]
  JointSample joints[kMaxJoints];      ///< model order
  ForceTorqueSample ft[kNumForceSensors];  ///< indexed by ForceSensor
  ImuSample imu;
  BusHealth health;
  bool all_valid = false;              ///< every joint, F/T and IMU sample is valid
  bool held_joints_ok = false;         ///< every joint the board holds (fingers) is valid, no alarm
};

struct CommandFrame {
  Nanoseconds stamp{};             ///< when the firmware computed it [ns]
  std::uint16_t n_joints = 0;        ///< must equal the board's model joint count
  bool power_on = false;             ///< motor power for every joint the firmware controls
  bool clear_alarms = false;         ///< request the drivers to clear latched alarms
  JointCommand joints[kMaxJoints];   ///< model order
};

}  // namespace cocarry::hal

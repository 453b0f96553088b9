#pragma once
// The controller end of the bus: a hal Board (boards/hal/board.hpp) over any BusPort and any
// BoardSpec. sil::SilBoard is this class with JVRC-1's table; a robot whose drivers speak this
// project's frame format uses it with its own table (HRP-4's real interface is hrpsys-base's iob:
// boards/hrp4/iob_board.hpp). No heap: all state is sized by kMaxBusJoints.
#include <cstddef>
#include <cstdint>

#include "boards/hal/frames.hpp"
#include "boards/hal/validate.hpp"
#include "boards/bus/frames.hpp"
#include "boards/bus/link.hpp"
#include "boards/bus/spec.hpp"
#include "boards/bus/stream.hpp"
#include "fw/core/status.hpp"

namespace cocarry::bus {

/// Per-device counters (the bus-wide ones are in hal::BusHealth): which device is in trouble.
struct DeviceCounters {
  std::uint32_t frames_ok = 0;
  std::uint32_t rejected = 0;      ///< length / header / CRC failures of frames carrying its address
  std::uint32_t duplicates = 0;
  std::uint32_t frames_lost = 0;
  std::uint32_t range_errors = 0;
  std::uint32_t stale_events = 0;
};

class BusBoard {
 public:
  /// spec must satisfy check_board_spec (static_assert'ed next to every table); a spec built at
  /// run time that fails it makes read/write/ingest return kInvalidInput (spec_ok() is false).
  BusBoard(const BoardSpec& spec, BusPort& port, const hal::CommandLimits& limits = {});

  /// Wait for the next 5 ms frame (port's cycle signal). kTimeout if the cycle source is silent.
  Status wait_next_frame();

  /// Drain the port, decode and check every frame, fill out (model order). Returns kNotReady
  /// before any device answered, kStale if some sample is not valid, kFault if a driver reports
  /// an alarm or a sensor a fault, kOk otherwise. out is always filled; valid flags tell.
  Status read(hal::SensorFrame& out);

  /// Check cmd (hal::validate_command + each q_ref within its joint limits), convert it, add
  /// the held joints' targets and send one command frame per bus joint. A rejected cmd returns
  /// its status (kInvalidInput / kOutOfRange / kCapacityExceeded) and RE-SENDS the last accepted
  /// targets (new sequence numbers), so drivers keep holding instead of timing out.
  Status write(const hal::CommandFrame& cmd);

  /// Decode one received frame (what read() does per frame; public for fuzzing and tests).
  Status ingest(const std::uint8_t* data, std::size_t n);

  std::uint32_t frame_counter() const { return frame_counter_; }
  std::uint32_t missed_frames() const { return missed_frames_; }
  std::uint16_t model_joint_count() const { return spec_.n_model_joints; }
  const hal::BusHealth& health() const { return health_; }
  /// Device index: bus joint 0..n_joints-1, then the 4 F/T sensors, then the IMU (clamped).
  const DeviceCounters& device_counters(std::uint16_t device) const;
  const BoardSpec& spec() const { return spec_; }
  bool spec_ok() const { return spec_ok_; }

 private:
  struct JointState {
    StreamTracker stream;
    hal::JointSample sample;
  };
  struct ForceState {
    StreamTracker stream;
    hal::ForceTorqueSample sample;
    bool fault = false;
  };
  struct ImuState {
    StreamTracker stream;
    hal::ImuSample sample;
    bool fault = false;
  };

  Status ingest_joint(const std::uint8_t* data, std::size_t n, std::uint16_t i);
  Status ingest_ft(const std::uint8_t* data, std::size_t n, std::uint8_t k);
  Status ingest_imu(const std::uint8_t* data, std::size_t n);
  Status convert(const hal::CommandFrame& cmd);
  Status send_targets();
  void count(DecodeStatus s);

  const BoardSpec& spec_;
  BusPort& port_;
  hal::CommandLimits limits_;
  bool spec_ok_;
  hal::BusHealth health_;
  DeviceCounters dev_[kMaxBusJoints + hal::kNumForceSensors + 1];
  JointState joints_[kMaxBusJoints];
  ForceState ft_[hal::kNumForceSensors];
  ImuState imu_;
  JointCommandMsg targets_[kMaxBusJoints];   ///< last accepted targets, bus order and units
  double q_cmd_[kMaxBusJoints] = {};         ///< the same, [rad] model convention
  JointCommandMsg scratch_targets_[kMaxBusJoints];  ///< write() builds here, commits if all good
  double scratch_q_[kMaxBusJoints] = {};
  bool have_targets_ = false;
  std::uint16_t tx_seq_[kMaxBusJoints] = {};
  std::int16_t device_of_address_[256];      ///< 0..n-1 joints, n+k F/T k, n+4 IMU, -1 none
  std::uint32_t frame_counter_ = 0;
  std::uint32_t missed_frames_ = 0;
  hal::Nanoseconds frame_start_{};
};

}  // namespace cocarry::bus

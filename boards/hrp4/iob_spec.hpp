#pragma once
// What an iob board needs to know about a robot: which iob joint id each table joint has, which
// iob force sensor feeds each F/T slot, the gyro and accelerometer ids, and when a sensor that
// stops changing counts as stale. Names, model order, limits, held joints and sensor ranges come
// from the robot's joint and sensor table (a bus::BoardSpec; the bus-only fields, encoder counts
// and addresses, are unused here), so each number has one source.
#include <cstdint>

#include "boards/bus/spec.hpp"
#include "boards/hal/sensors.hpp"

namespace cocarry::hrp4 {

constexpr std::uint16_t kMaxIobJoints = 64;  ///< capacity of the board's per-id arrays

struct IobSpec {
  const bus::BoardSpec* table;           ///< joints (table order), F/T slots, IMU ranges, margins
  const std::int16_t* joint_id;          ///< iob joint id of table joint i (table->n_joints entries)
  std::int16_t ft_id[hal::kNumForceSensors];  ///< iob force sensor id of each F/T slot
  std::int16_t gyro_id;
  std::int16_t accel_id;
  /// F/T or IMU readings bit-identical for this many consecutive frames: the sensor stopped
  /// updating (analog channels always carry noise). 0: never (a noiseless simulated iob).
  std::uint16_t frozen_frames;
  /// Send tau_ff (write_command_torques, JCM_POSITION_TORQUE) instead of plain JCM_POSITION.
  bool torque_feedforward;
};

/// Table consistency: ids in range and unique, the table itself valid.
constexpr bool check_iob_spec(const IobSpec& s) {
  if (s.table == nullptr || s.joint_id == nullptr || !bus::check_board_spec(*s.table)) return false;
  if (s.table->n_joints > kMaxIobJoints) return false;
  for (std::uint16_t i = 0; i < s.table->n_joints; ++i) {
    if (s.joint_id[i] < 0 || s.joint_id[i] >= static_cast<std::int16_t>(s.table->n_joints)) return false;
    for (std::uint16_t k = 0; k < i; ++k) {
      if (s.joint_id[k] == s.joint_id[i]) return false;
    }
  }
  for (int f = 0; f < hal::kNumForceSensors; ++f) {
    if (s.ft_id[f] < 0) return false;
    for (int g = 0; g < f; ++g) {
      if (s.ft_id[g] == s.ft_id[f]) return false;
    }
  }
  return s.gyro_id >= 0 && s.accel_id >= 0;
}

}  // namespace cocarry::hrp4

#pragma once
// Board description tables: what is on the bus, and how bus units map to the model's units.
// A board (HRP-4, SIL/JVRC-1) is one constexpr BoardSpec; check_board_spec() is evaluated in a
// static_assert next to each table, so a wrong table does not compile.
#include <cstdint>

#include "boards/hal/frames.hpp"
#include "boards/hal/sensors.hpp"
#include "boards/hal/target.hpp"

namespace cocarry::bus {

constexpr double kTwoPi = 6.283185307179586476925286766559;
constexpr std::uint16_t kMaxBusJoints = 48;   ///< joint drivers on one bus
constexpr std::int16_t kHeldByBoard = -1;     ///< JointSpec::model_index of a board-held joint

struct JointSpec {
  const char* name;
  std::uint8_t address;                 ///< bus address of the driver (unique, 0x01..0xEF)
  std::int16_t model_index;             ///< index in the model joint order, or kHeldByBoard
  std::uint32_t counts_per_motor_rev;   ///< encoder resolution after quadrature [counts/rev]
  double gear_ratio;                    ///< motor revolutions per joint revolution [-]
  std::int8_t direction;                ///< +1 / -1: bus positive sense vs model positive sense
  std::int32_t offset_counts;           ///< encoder count at model angle 0 [counts]
  double lower;                         ///< model angle limit [rad]
  double upper;                         ///< model angle limit [rad]
  double max_velocity;                  ///< [rad/s]
  double torque_constant;               ///< motor [Nm/A]; 0: no torque estimate for this joint
  double hold_position;                 ///< held joints: target angle [rad]
  double hold_kp;                       ///< held joints: stiffness [Nm/rad]
  double hold_kd;                       ///< held joints: damping [Nm s/rad]
};

struct ForceSensorSpec {
  const char* name;
  std::uint8_t address;
  hal::ForceSensor slot;      ///< where it goes in SensorFrame::ft
  double force_lsb;           ///< [N/count]
  double torque_lsb;          ///< [Nm/count]
  double force_range;         ///< |f_i| rated range [N]
  double torque_range;        ///< |n_i| rated range [Nm]
};

struct ImuSpec {
  const char* name;
  std::uint8_t address;
  double gyro_lsb;            ///< [rad/s per count]
  double accel_lsb;           ///< [m/s^2 per count]
  double gyro_range;          ///< [rad/s]
  double accel_range;         ///< [m/s^2]
};

struct BoardSpec {
  const JointSpec* joints;     ///< bus order
  std::uint16_t n_joints;      ///< bus joints
  std::uint16_t n_model_joints;///< joints the firmware commands (the others are held)
  const ForceSensorSpec* ft;   ///< hal::kNumForceSensors entries
  ImuSpec imu;
  hal::Nanoseconds stale_timeout;  ///< a device with no accepted frame for longer is stale [ns]
  double range_margin;         ///< angle range check: [lower - margin, upper + margin] [rad]
};

// ---- unit conversions (model convention <-> bus counts) -------------------------------------

/// Encoder counts per joint radian: resolution x gear / 2 pi.
constexpr double counts_per_rad(const JointSpec& j) {
  return static_cast<double>(j.counts_per_motor_rev) * j.gear_ratio / kTwoPi;
}
/// q = direction (counts - offset) / counts_per_rad.
constexpr double counts_to_rad(const JointSpec& j, std::int32_t counts) {
  return static_cast<double>(j.direction) *
         (static_cast<double>(counts) - static_cast<double>(j.offset_counts)) / counts_per_rad(j);
}
/// Velocity: [counts/s] -> [rad/s] (no offset).
constexpr double counts_to_rad_s(const JointSpec& j, std::int32_t counts_per_s) {
  return static_cast<double>(j.direction) * static_cast<double>(counts_per_s) / counts_per_rad(j);
}
/// Joint torque from motor current: direction x I x kt x gear [Nm] (ideal gearbox).
constexpr double current_to_torque(const JointSpec& j, double amps) {
  return static_cast<double>(j.direction) * amps * j.torque_constant * j.gear_ratio;
}

// ---- compile-time table checks --------------------------------------------------------------

constexpr bool joint_is_sane(const JointSpec& j) {
  const double max_counts = 2147483647.0;
  const double span = (j.upper > -j.lower ? j.upper : -j.lower) + 1.0;  // + margin [rad]
  return j.name != nullptr && j.address >= 0x01 && j.address <= 0xEF && j.counts_per_motor_rev > 0 &&
         j.gear_ratio > 0.0 && (j.direction == 1 || j.direction == -1) && j.lower < j.upper &&
         j.max_velocity > 0.0 && j.torque_constant >= 0.0 &&
         // every reachable angle and velocity fits the bus's int32 fields
         span * counts_per_rad(j) + (j.offset_counts < 0 ? -1.0 : 1.0) * j.offset_counts < max_counts &&
         4.0 * j.max_velocity * counts_per_rad(j) < max_counts &&
         (j.model_index != kHeldByBoard ||
          (j.hold_position >= j.lower && j.hold_position <= j.upper && j.hold_kp >= 0.0 && j.hold_kd >= 0.0));
}

/// The model-order <-> bus-order map is a bijection: each model index 0..n_model-1 is used by
/// exactly one bus joint, every other bus joint is held by the board.
constexpr bool model_map_is_bijection(const JointSpec* joints, std::uint16_t n, std::uint16_t n_model) {
  std::uint16_t held = 0;
  for (std::uint16_t i = 0; i < n; ++i) {
    if (joints[i].model_index == kHeldByBoard) {
      ++held;
      continue;
    }
    if (joints[i].model_index < 0 || joints[i].model_index >= static_cast<std::int16_t>(n_model)) return false;
    for (std::uint16_t k = 0; k < i; ++k) {
      if (joints[k].model_index == joints[i].model_index) return false;
    }
  }
  return static_cast<std::uint16_t>(n - held) == n_model;  // injective + count => surjective
}

constexpr bool addresses_unique(const BoardSpec& b) {
  // joints, F/T sensors and the IMU share one address space
  std::uint8_t seen[hal::kMaxJoints + kMaxBusJoints + 8] = {};
  std::uint16_t n = 0;
  for (std::uint16_t i = 0; i < b.n_joints; ++i) seen[n++] = b.joints[i].address;
  for (std::uint8_t k = 0; k < hal::kNumForceSensors; ++k) seen[n++] = b.ft[k].address;
  seen[n++] = b.imu.address;
  for (std::uint16_t i = 0; i < n; ++i) {
    if (seen[i] == 0 || seen[i] > 0xEF) return false;
    for (std::uint16_t k = 0; k < i; ++k) {
      if (seen[k] == seen[i]) return false;
    }
  }
  return true;
}

constexpr bool sensors_are_sane(const BoardSpec& b) {
  for (std::uint8_t k = 0; k < hal::kNumForceSensors; ++k) {
    const ForceSensorSpec& f = b.ft[k];
    if (static_cast<std::uint8_t>(f.slot) != k) return false;  // table order = slot order
    if (!(f.force_lsb > 0.0 && f.torque_lsb > 0.0 && f.force_range > 0.0 && f.torque_range > 0.0)) return false;
    if (2.0 * f.force_range / f.force_lsb > 2147483647.0 || 2.0 * f.torque_range / f.torque_lsb > 2147483647.0) return false;
  }
  const ImuSpec& m = b.imu;
  return m.gyro_lsb > 0.0 && m.accel_lsb > 0.0 && m.gyro_range > 0.0 && m.accel_range > 0.0 &&
         2.0 * m.gyro_range / m.gyro_lsb < 2147483647.0 && 2.0 * m.accel_range / m.accel_lsb < 2147483647.0;
}

constexpr bool check_board_spec(const BoardSpec& b) {
  if (b.n_joints == 0 || b.n_joints > kMaxBusJoints || b.n_model_joints > hal::kMaxJoints) return false;
  for (std::uint16_t i = 0; i < b.n_joints; ++i) {
    if (!joint_is_sane(b.joints[i])) return false;
  }
  return model_map_is_bijection(b.joints, b.n_joints, b.n_model_joints) && addresses_unique(b) &&
         sensors_are_sane(b) && b.stale_timeout > hal::Nanoseconds{} && b.range_margin >= 0.0;
}

/// The board table is the table of its target (boards/hal/targets/): same joint counts, F/T
/// slots with the target's ranges, IMU ranges. Evaluated in a static_assert next to each table.
constexpr bool board_matches_target(const BoardSpec& b, const hal::TargetConfig& t) {
  if (b.n_joints != t.bus_joints || b.n_model_joints != t.model_joints) return false;
  for (std::uint8_t k = 0; k < hal::kNumForceSensors; ++k) {
    const hal::WrenchRange& r = t.ft_range[k];
    if (b.ft[k].force_range != r.force || b.ft[k].torque_range != r.torque) return false;
  }
  return b.imu.gyro_range == t.gyro_range && b.imu.accel_range == t.accel_range;
}

}  // namespace cocarry::bus

#pragma once
// The estimators' saturation limits are the target's sensor ranges (boards/hal/target.hpp): the
// defaults of ExternalWrenchSettings, ZmpSettings and AttitudeSettings read the firmware target
// (boards/hal/firmware_target.hpp); an application built for another board sets them from that
// board's target with the same functions at initialisation.
#include "boards/hal/firmware_target.hpp"
#include "boards/hal/target.hpp"

namespace cocarry::estim {

template <typename S>
struct SensorLimits {
  S force;   ///< [N] per axis
  S torque;  ///< [N m] per axis
};

/// Range of a pair of F/T sensors (both sides are the same sensor: hal::check_target).
template <typename S>
constexpr SensorLimits<S> limits_of(const hal::TargetConfig& t, hal::ForceSensor f) {
  return SensorLimits<S>{static_cast<S>(t.range(f).force), static_cast<S>(t.range(f).torque)};
}
template <typename S>
constexpr SensorLimits<S> wrist_limits(const hal::TargetConfig& t = hal::kFirmwareTarget) {
  return limits_of<S>(t, hal::wrist_sensor(hal::Side::kLeft));
}
template <typename S>
constexpr SensorLimits<S> ankle_limits(const hal::TargetConfig& t = hal::kFirmwareTarget) {
  return limits_of<S>(t, hal::ankle_sensor(hal::Side::kLeft));
}
template <typename S>
constexpr S gyro_limit(const hal::TargetConfig& t = hal::kFirmwareTarget) {
  return static_cast<S>(t.gyro_range);
}
template <typename S>
constexpr S accel_limit(const hal::TargetConfig& t = hal::kFirmwareTarget) {
  return static_cast<S>(t.accel_range);
}

}  // namespace cocarry::estim

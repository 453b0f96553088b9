#pragma once
// Board frame -> the estimation stage's samples (model conventions). The board's per-sample valid
// flag is the firmware's sample validation verdict (fresh, CRC/sequence checked, in range): a sample
// the board did not validate is handed on as NaN, so the estimator concerned rejects it and holds
// its last valid output (estim's rule), and the count of rejected samples is reported.
#include <cstdint>
#include <limits>

#include "boards/hal/frames.hpp"
#include "fw/estim/robot_state_estimator.hpp"

namespace cocarry::app {

/// Which hal F/T sensor feeds which estimator input (one map: the estimators' foot order is
/// [left, right], their wrist order [grasp point 1 = right hand, 2 = left hand]).
inline constexpr hal::ForceSensor kAnkleSensorOf[estim::kFeet] = {hal::ForceSensor::kLeftAnkle,
                                                                  hal::ForceSensor::kRightAnkle};
inline constexpr hal::ForceSensor kWristSensorOf[2] = {hal::ForceSensor::kRightWrist, hal::ForceSensor::kLeftWrist};

/// Samples of one frame that the board did not validate.
struct InputFaults {
  std::uint16_t joints = 0, ft = 0, imu = 0;
  bool any() const { return joints + ft + imu > 0; }
};

/// Board time [ns] -> the estimators' unsigned [us] stamps (core::to_micros, clamped at 0).
inline std::uint64_t to_us(hal::Nanoseconds t) {
  const std::int64_t us = core::to_micros(t);
  return us <= 0 ? 0u : static_cast<std::uint64_t>(us);
}

template <typename S>
void to_wrench_sample(const hal::ForceTorqueSample& in, estim::WrenchSample<S>& out, std::uint16_t& faults) {
  const bool good = in.valid && !in.saturated;
  const S nan = std::numeric_limits<S>::quiet_NaN();
  for (int i = 0; i < 3; ++i) {
    out.force(i) = good ? static_cast<S>(in.wrench[i]) : nan;
    out.torque(i) = good ? static_cast<S>(in.wrench[3 + i]) : nan;
  }
  out.stamp_us = to_us(in.stamp);
  faults = static_cast<std::uint16_t>(faults + (good ? 0 : 1));
}

/// Converts one board frame (its joints in model order, n_joints == the model's) into the
/// estimation stage's samples. The IMU frame is the base frame on the firmware robot.
template <typename S>
InputFaults to_robot_sensors(const hal::SensorFrame& f, estim::RobotSensors<S>& out) {
  InputFaults faults;
  const S nan = std::numeric_limits<S>::quiet_NaN();
  for (int i = 0; i < estim::kFeet; ++i) {
    to_wrench_sample(f.ft[hal::sensor_index(kAnkleSensorOf[i])], out.ankle[i], faults.ft);
  }
  for (int i = 0; i < 2; ++i) to_wrench_sample(f.ft[hal::sensor_index(kWristSensorOf[i])], out.wrist[i], faults.ft);
  const bool imu_ok = f.imu.valid;
  for (int i = 0; i < 3; ++i) {
    out.imu.gyro(i) = imu_ok ? static_cast<S>(f.imu.gyro[i]) : nan;
    out.imu.accel(i) = imu_ok ? static_cast<S>(f.imu.accel[i]) : nan;
  }
  out.imu.stamp_us = to_us(f.imu.stamp);
  faults.imu = imu_ok ? 0 : 1;
  hal::Nanoseconds oldest = hal::Nanoseconds::max();
  for (int j = 0; j < estim::RobotSensors<S>::kNj; ++j) {
    const hal::JointSample& js = f.joints[j];
    const bool good = j < f.n_joints && js.valid;
    out.encoders(j) = good ? static_cast<S>(js.q) : nan;
    if (!good) ++faults.joints;
    if (js.stamp < oldest) oldest = js.stamp;
  }
  out.encoder_stamp_us = to_us(oldest);
  return faults;
}

}  // namespace cocarry::app

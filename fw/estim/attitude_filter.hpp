#pragma once
// IMU -> base attitude: complementary filter. The gyro is integrated on the unit quaternion;
// the accelerometer's gravity direction corrects roll and pitch (yaw is gyro only) with a
// proportional feedback w_c = k_acc (a_hat x v_hat), v_hat = R^T e_z the predicted specific-force
// direction (Mahony's passive filter without the integral term). The correction is skipped when
// |a| departs from g by more than the tolerance (walking impacts, saturation): gyro only.
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "fw/core/status.hpp"
#include "fw/estim/samples.hpp"
#include "fw/estim/sensor_ranges.hpp"

namespace cocarry::estim {

template <typename S>
struct AttitudeSettings {
  S accel_gain = S(1);             ///< [1/s] k_acc: crossover of the complementary filter
  S accel_tolerance = S(0.1);      ///< relative | |a| / g - 1 | above which the accel is ignored
  S gyro_limit = estim::gyro_limit<S>();    ///< [rad/s] per axis sensor range (the target's IMU)
  S accel_limit = estim::accel_limit<S>();  ///< [m/s^2] per axis sensor range
  S max_dt = S(0.05);              ///< [s] larger gaps are integrated as max_dt (and reported stale)
  std::uint64_t timeout_us = 20000;
  S gravity = S(9.81);
  bool init_from_accel = true;     ///< first valid sample sets roll/pitch from the accel
  [[nodiscard]] Status validate() const;
};

template <typename S>
struct AttitudeEstimate {
  Eigen::Quaternion<S> orientation = Eigen::Quaternion<S>::Identity();  ///< base -> world
  Eigen::Matrix<S, 3, 1> angular_velocity = Eigen::Matrix<S, 3, 1>::Zero();  ///< [rad/s] base frame
  bool accel_used = false;  ///< the accel corrected this tick
  /// kOk; kInvalidInput / kOutOfRange / kStale: sample rejected, attitude held; kNotReady: no
  /// valid sample yet.
  Status status = Status::kNotReady;
  std::uint64_t stamp_us = 0;
};

template <typename S>
class AttitudeFilter {
 public:
  [[nodiscard]] Status configure(const AttitudeSettings<S>& settings, const Eigen::Quaternion<S>& initial);
  const AttitudeEstimate<S>& update(const ImuSample<S>& sample, std::uint64_t now_us);
  const AttitudeEstimate<S>& output() const { return out_; }

 private:
  AttitudeSettings<S> settings_{};
  bool configured_ = false;
  bool initialised_ = false;
  std::uint64_t last_stamp_us_ = 0;
  AttitudeEstimate<S> out_{};
};

/// Roll/pitch/yaw (R = Rz(yaw) Ry(pitch) Rx(roll)) of a quaternion, [rad].
template <typename S>
Eigen::Matrix<S, 3, 1> roll_pitch_yaw(const Eigen::Quaternion<S>& q);

extern template class AttitudeFilter<double>;
extern template class AttitudeFilter<float>;
extern template struct AttitudeSettings<double>;
extern template struct AttitudeSettings<float>;

}  // namespace cocarry::estim

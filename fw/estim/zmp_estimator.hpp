#pragma once
// Ankle F/T readings -> measured ZMP (centre of pressure of the ground reaction) on the ground
// plane, in single and double support. The ground reaction is transported to the world origin,
// n0 = sum(p_i x f_i + n_i), and the ZMP is the point r = (x, y, h) where the moment about r has
// no horizontal component: x = (h f_x - n0_y) / f_z, y = (n0_x + h f_y) / f_z.
#include <cstdint>

#include <Eigen/Core>

#include "fw/core/status.hpp"
#include "fw/estim/samples.hpp"
#include "fw/estim/sensor_compensation.hpp"
#include "fw/estim/sensor_ranges.hpp"

namespace cocarry::estim {

/// Samples and poses are [left, right]: the firmware's side order (hal::Side, side_index()).
using FootIndex = hal::Side;

enum class MeasuredSupport : std::uint8_t { kNone, kLeft, kRight, kDouble };

template <typename S>
struct ZmpSettings {
  SensorCompensation<S> compensation[2] = {};  ///< [left, right] sole mass below the sensor, bias
  S contact_force = S(20);                     ///< [N] normal force above which a foot is in contact
  S ground_height = S(0);                      ///< [m] world z of the ground plane
  S force_limit = ankle_limits<S>().force;     ///< [N] per axis sensor range (the target's ankle F/T)
  S torque_limit = ankle_limits<S>().torque;   ///< [N m] per axis sensor range
  std::uint64_t timeout_us = 20000;
  S gravity = S(9.81);
  [[nodiscard]] Status validate() const;
};

template <typename S>
struct ZmpEstimate {
  Eigen::Matrix<S, 3, 1> zmp = Eigen::Matrix<S, 3, 1>::Zero();  ///< [m] world, z = ground height
  Eigen::Matrix<S, 3, 1> force = Eigen::Matrix<S, 3, 1>::Zero();  ///< [N] total ground reaction, world
  Eigen::Matrix<S, 3, 1> cop[2] = {Eigen::Matrix<S, 3, 1>::Zero(), Eigen::Matrix<S, 3, 1>::Zero()};  ///< per foot
  bool contact[2] = {false, false};            ///< [left, right]
  MeasuredSupport support = MeasuredSupport::kNone;
  /// kOk; kInvalidInput / kOutOfRange / kStale: a sample was rejected and the whole estimate of
  /// the previous tick is kept; kNotReady: no foot in contact (zmp undefined, previous kept).
  Status status = Status::kNotReady;
  std::uint64_t stamp_us = 0;
};

template <typename S>
class ZmpEstimator {
 public:
  [[nodiscard]] Status configure(const ZmpSettings<S>& settings);
  /// samples/poses indexed by FootIndex (left, right).
  const ZmpEstimate<S>& update(const WrenchSample<S> samples[2], const FramePose<S> poses[2], std::uint64_t now_us);
  const ZmpEstimate<S>& output() const { return out_; }

 private:
  ZmpSettings<S> settings_{};
  bool configured_ = false;
  ZmpEstimate<S> out_{};
};

extern template class ZmpEstimator<double>;
extern template class ZmpEstimator<float>;
extern template struct ZmpSettings<double>;
extern template struct ZmpSettings<float>;

}  // namespace cocarry::estim

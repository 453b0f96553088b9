#pragma once
// Wrist F/T readings -> external wrench h_ext = [f; n] at the CoM, in a frame of fixed (world)
// orientation placed at the CoM: the input of the LIPM with external wrench (eq. 7).
//
// Held object's weight (explicit, see docs/estim.md): h_ext is everything the hands feel, so
// the object's weight share is in f_ext^z, as eq. 7 and Sect. 5 require (it stabilises the walk).
// A second output, h_partner, subtracts a load model so that only the partner's intention
// remains (the follower WPG's input). The load is either captured at grasp (capture_load(): the
// static per-hand wrench, world frame, when the object is held and the partner is passive) or
// set from a known mass and share (set_load_share(): e.g. share 0.5 of the object's weight when
// the partner carries the other half, Sect. 5).
#include <cstdint>

#include <Eigen/Core>

#include "fw/core/status.hpp"
#include "fw/estim/samples.hpp"
#include "fw/estim/sensor_compensation.hpp"
#include "fw/estim/sensor_ranges.hpp"

namespace cocarry::estim {

inline constexpr int kMaxWristSensors = 2;

template <typename S>
struct ExternalWrenchSettings {
  int n_sensors = 2;                                 ///< active wrist sensors (<= kMaxWristSensors)
  SensorCompensation<S> compensation[kMaxWristSensors] = {};
  S force_limit = wrist_limits<S>().force;           ///< [N] per axis range (the target's wrist F/T)
  S torque_limit = wrist_limits<S>().torque;         ///< [N m] per axis range
  std::uint64_t timeout_us = 20000;                  ///< older samples are stale (4 ticks)
  S gravity = S(9.81);                               ///< [m/s^2]
  [[nodiscard]] Status validate() const;
};

template <typename S>
struct ExternalWrench {
  using Vec6 = Eigen::Matrix<S, 6, 1>;
  Vec6 h_ext = Vec6::Zero();      ///< [N; N m] total, CoM frame of world orientation (eq. 7)
  Vec6 h_partner = Vec6::Zero();  ///< [N; N m] h_ext minus the held object's load model
  Status sensor_status[kMaxWristSensors] = {Status::kNotReady, Status::kNotReady};
  Status status = Status::kNotReady;  ///< worst sensor status this tick (kOk: all fresh)
  std::uint64_t stamp_us = 0;
};

template <typename S>
class ExternalWrenchEstimator {
 public:
  using Vec3 = Eigen::Matrix<S, 3, 1>;

  /// kInvalidInput if the settings do not validate (the estimator is then unusable).
  [[nodiscard]] Status configure(const ExternalWrenchSettings<S>& settings);

  /// One tick. A sensor whose sample is NaN/saturated/stale contributes its last valid
  /// reading (held, re-expressed with the current pose); its status is reported. Until a sensor
  /// has given one valid sample it contributes nothing and reports kNotReady.
  const ExternalWrench<S>& update(const WrenchSample<S>* samples, const FramePose<S>* poses, const Vec3& com,
                                  std::uint64_t now_us);

  /// Takes the current compensated per-hand wrenches (world frame) as the load model.
  /// kNotReady unless every active sensor is fresh this tick (never capture held values).
  [[nodiscard]] Status capture_load();
  /// Load model from a known object mass [kg] and the robot's share of its weight in [0, 1],
  /// split equally between the active hands.
  [[nodiscard]] Status set_load_share(S object_mass, S share);
  void clear_load();

  const ExternalWrench<S>& output() const { return out_; }
  /// Compensated force of wrist sensor i (world axes) used by the last update(): the guarded
  /// move's contact measure. Zero for an inactive sensor or one without a valid sample yet.
  const Vec3& hand_force(int i) const { return force_world_[i < 0 || i >= kMaxWristSensors ? 0 : i]; }

 private:
  ExternalWrenchSettings<S> settings_{};
  bool configured_ = false;
  bool has_valid_[kMaxWristSensors] = {false, false};
  WrenchSample<S> last_valid_[kMaxWristSensors] = {};
  Vec3 force_world_[kMaxWristSensors] = {Vec3::Zero(), Vec3::Zero()};
  Vec3 torque_world_[kMaxWristSensors] = {Vec3::Zero(), Vec3::Zero()};
  Vec3 load_force_[kMaxWristSensors] = {Vec3::Zero(), Vec3::Zero()};
  Vec3 load_torque_[kMaxWristSensors] = {Vec3::Zero(), Vec3::Zero()};
  ExternalWrench<S> out_{};
};

extern template class ExternalWrenchEstimator<double>;
extern template class ExternalWrenchEstimator<float>;
extern template struct ExternalWrenchSettings<double>;
extern template struct ExternalWrenchSettings<float>;

}  // namespace cocarry::estim

#pragma once
// The estimation stage of the 5 ms tick (DESIGN "one tick", step 2): raw sensor samples + the
// model state the whole-body controller integrated last tick -> the estimated state the WPG
// (h_ext, eq. 7) and the stabilizer (CoM, ZMP, tilt) consume. It never calls the controller: the
// application hands it the model state and the contact set.
//
//   1. model state of the previous tick -> poses of the sensor frames, CoM and its velocity
//   2. ankle F/T -> measured ZMP; IMU -> base attitude; wrist F/T -> h_ext at the CoM (eq. 7)
//      and the per-hand force of the guarded move
//   3. tilt-corrected CoM about the support point (small angles):
//      c_est = c + d x (c - p_support), d = (d_roll, d_pitch, 0) measured minus model tilt; its
//      velocity c_dot + d_dot x (c - p) + d x c_dot, d_dot from the gyro minus the model's base
//      angular velocity (the attitude estimate is never differentiated)
//   4. encoders validated and compared with the previous command (reported, not fed back)
//
// Sensor faults (NaN/Inf, saturation, stale): the estimator concerned keeps its last valid output
// (estim's rule) and reports it; the consumers drop the term that sensor feeds.
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "fw/core/status.hpp"
#include "boards/hal/sensors.hpp"
#include "fw/estim/attitude_filter.hpp"
#include "fw/estim/external_wrench.hpp"
#include "fw/estim/zmp_estimator.hpp"
#include "fw/model/robot.hpp"

namespace cocarry::estim {

inline constexpr int kFeet = hal::kNumSides;  ///< [left, right]: hal::Side order, as the whole-body controller

template <typename S>
struct RobotStateSettings {
  ZmpSettings<S> zmp{};
  AttitudeSettings<S> attitude{};
  ExternalWrenchSettings<S> wrench{};
  int foot_frame[kFeet] = {-1, -1};          ///< [left, right] sole frames (support point)
  int ankle_sensor_frame[kFeet] = {-1, -1};  ///< [left, right] ankle F/T frames
  int wrist_sensor_frame[2] = {-1, -1};      ///< wrist F/T of grasp points 1 (right), 2 (left)
  S encoder_tolerance = S(0.05);             ///< [rad] |encoder - command| above which kOutOfRange
  std::uint64_t encoder_timeout_us = 20000;
  [[nodiscard]] Status validate() const;
};

/// Frames of the firmware robot (LeftFoot/RightFoot soles, Left/RightFootForceSensor,
/// RightWristForceSensor, LeftWristForceSensor), two wrist sensors.
template <typename S>
[[nodiscard]] Status robot_default_state_settings(RobotStateSettings<S>& s);

/// Raw samples of one tick in model conventions (the application converts the board's frame).
template <typename S>
struct RobotSensors {
  static constexpr int kNj = model::kNjoints;
  WrenchSample<S> ankle[kFeet]{};  ///< [left, right], sensor frame
  WrenchSample<S> wrist[2]{};      ///< grasp points 1 (right), 2 (left), sensor frame
  ImuSample<S> imu{};              ///< base frame
  Eigen::Matrix<S, kNj, 1> encoders = Eigen::Matrix<S, kNj, 1>::Zero();  ///< [rad] model joint order
  std::uint64_t encoder_stamp_us = 0;
};

template <typename S>
struct RobotStateEstimate {
  using Vec2 = Eigen::Matrix<S, 2, 1>;
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  using Vec6 = Eigen::Matrix<S, 6, 1>;
  Vec3 com = Vec3::Zero();            ///< [m] tilt-corrected CoM, world
  Vec3 com_vel = Vec3::Zero();        ///< [m/s]
  Vec3 com_model = Vec3::Zero();      ///< [m] CoM of the integrated model state
  Vec3 zmp = Vec3::Zero();            ///< [m] measured ZMP (ankle F/T), world
  Vec2 tilt_measured = Vec2::Zero();  ///< [rad] roll, pitch (IMU)
  Vec2 tilt_model = Vec2::Zero();     ///< [rad] roll, pitch of the model base
  Vec6 h_ext = Vec6::Zero();          ///< [N; N m] at the CoM, world axes: the WPG's eq. 7 input
  Vec6 h_partner = Vec6::Zero();      ///< h_ext minus the held object's load model
  S hand_force[2] = {S(0), S(0)};     ///< [N] |force| per grasp point (guarded move)
  Vec3 hand_force_world[2] = {Vec3::Zero(), Vec3::Zero()};  ///< [N] world, on the robot, per grasp point
  S encoder_error = S(0);             ///< [rad] max |encoder - previous command|
  Status zmp_status = Status::kNotReady, attitude_status = Status::kNotReady,
         wrench_status = Status::kNotReady, encoder_status = Status::kNotReady;
  std::uint64_t stamp_us = 0;
  bool zmp_valid() const { return ok(zmp_status); }
  bool attitude_valid() const { return ok(attitude_status); }
  bool all_ok() const { return ok(zmp_status) && ok(attitude_status) && ok(wrench_status) && ok(encoder_status); }
};

template <typename S>
class RobotStateEstimator {
 public:
  using ModelT = model::RobotModel<S>;
  using DataT = model::RobotData<S>;
  using ConfigVector = typename ModelT::ConfigVector;
  using TangentVector = typename ModelT::TangentVector;
  using JointVector = Eigen::Matrix<S, model::kNjoints, 1>;
  using Vec3 = Eigen::Matrix<S, 3, 1>;

  /// The model must outlive the estimator. base0: the base orientation the IMU filter starts from.
  [[nodiscard]] Status configure(const ModelT& model, const RobotStateSettings<S>& settings, const Eigen::Quaternion<S>& base0);

  /// One tick (allocation-free, never throws). q, v: the model state the controller integrated
  /// last tick; q_cmd: its joint command; contact: [left, right] feet in contact in that state.
  const RobotStateEstimate<S>& update(const ConfigVector& q, const TangentVector& v, const JointVector& q_cmd,
                                      const bool (&contact)[kFeet], const RobotSensors<S>& sensors,
                                      std::uint64_t now_us);

  const RobotStateEstimate<S>& output() const { return out_; }
  ExternalWrenchEstimator<S>& wrench_estimator() { return wrench_; }
  const DataT& data() const { return data_; }
  bool configured() const { return model_ != nullptr; }

 private:
  const ModelT* model_ = nullptr;
  RobotStateSettings<S> settings_{};
  DataT data_{};
  ZmpEstimator<S> zmp_{};
  AttitudeFilter<S> attitude_{};
  ExternalWrenchEstimator<S> wrench_{};
  Eigen::Matrix<S, 2, 1> tilt_error_ = Eigen::Matrix<S, 2, 1>::Zero();  ///< held on IMU faults
  RobotStateEstimate<S> out_{};
};

extern template struct RobotStateSettings<double>;
extern template struct RobotStateSettings<float>;
extern template class RobotStateEstimator<double>;
extern template class RobotStateEstimator<float>;
extern template Status robot_default_state_settings<double>(RobotStateSettings<double>&);
extern template Status robot_default_state_settings<float>(RobotStateSettings<float>&);

}  // namespace cocarry::estim

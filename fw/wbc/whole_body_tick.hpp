#pragma once
// The firmware whole-body tick, called every 5 ms by the cyclic executive:
//
//   WPG reference (fw/wpg/reference.hpp) + raw sensors + FSM state
//     1. model state of the previous tick -> poses of the sensor frames, CoM and its velocity
//     2. estim: ankle F/T -> measured ZMP; IMU -> base attitude; wrist F/T -> h_ext at the CoM
//        (eq. 7, the WPG's input) and the per-hand force of the guarded move
//     3. stabilizer (stabilizer.hpp): DCM/ZMP feedback -> corrected CoM reference, torso
//        correction, swing-foot landing shift
//     4. WBC QP (eq. 25-50), warm-started, integrated (eq. 35)
//   -> joint commands + status + the estimated external wrench for the next WPG sample.
//
// Contact set: the FSM gives the subtask family; for the walking families (DS/LSS/RSS and the
// holding ones, eq. 44, 45, 49, 50) the WPG's support phase picks the member, so that the contact
// constraints always match the reference. The other states (pregrasp .. hold_place) are used as
// given (both feet on the ground).
//
// Estimated CoM: the model CoM rotated about the support point by the measured-minus-model base
// tilt (small angles): c_est = c + d x (c - p_support), d = (d_roll, d_pitch, 0); its velocity is
// the model CoM velocity plus d_dot x (c - p) + d x c_dot, d_dot from the gyro minus the model's
// base angular velocity (the attitude estimate is never differentiated).
//
// Sensor faults (NaN/Inf, saturation, stale): the estimator concerned keeps its last valid output
// (estim's rule) and reports it; the stabilizer then drops the term that sensor feeds (ZMP term for
// the ankles, tilt term for the IMU), the wrench estimator holds the hand's last valid reading,
// and the tick status is kSensorFault while the command is still computed by the QP: a single bad
// sample must not stop a walking robot. Non-finite WPG references or a QP failure apply the
// controller's failure policy (last command kept, velocities damped): kControllerFault.
// Encoders are validated and their tracking error reported, not used (the tick starts from the
// integrated model state, see whole_body_controller.hpp).
#include <cstdint>

#include <Eigen/Core>

#include "fw/core/status.hpp"
#include "fw/estim/attitude_filter.hpp"
#include "fw/estim/external_wrench.hpp"
#include "fw/estim/zmp_estimator.hpp"
#include "fw/wbc/robot_wbc.hpp"
#include "fw/wbc/stabilizer.hpp"
#include "fw/wpg/reference.hpp"

namespace cocarry::wbc {

template <typename S>
struct TickSettings {
  WbcSettings<S> wbc{};
  StabilizerSettings<S> stabilizer{};
  estim::ZmpSettings<S> zmp{};
  estim::AttitudeSettings<S> attitude{};
  estim::ExternalWrenchSettings<S> wrench{};
  int ankle_sensor_frame[kFeet] = {-1, -1};  ///< [left, right] ankle F/T frames
  int wrist_sensor_frame[2] = {-1, -1};      ///< wrist F/T of grasp points 1, 2
  S encoder_tolerance = S(0.05);             ///< [rad] |encoder - command| above which kOutOfRange
  std::uint64_t encoder_timeout_us = 20000;
  Status validate() const;
};

/// Defaults for the firmware robot: robot_default_settings() plus the JVRC-1 sensor frames
/// (LeftFootForceSensor, RightFootForceSensor, RightWristForceSensor, LeftWristForceSensor).
template <typename S>
Status robot_default_tick_settings(TickSettings<S>& s);

template <typename S>
struct SensorReadings {
  static constexpr int kNj = RobotController<S>::kNj;
  estim::WrenchSample<S> ankle[kFeet]{};  ///< [left, right], sensor frame
  estim::WrenchSample<S> wrist[2]{};      ///< grasp points 1 (right), 2 (left), sensor frame
  estim::ImuSample<S> imu{};              ///< base frame
  Eigen::Matrix<S, kNj, 1> encoders = Eigen::Matrix<S, kNj, 1>::Zero();  ///< [rad] model joint order
  std::uint64_t encoder_stamp_us = 0;
};

/// Manipulation targets from the FSM (pregrasp, squeeze, lift, place): grasp points and object.
template <typename S>
struct ManipulationReference {
  using Pose = typename RobotController<S>::Pose;
  Pose grasp[kMaxGraspPoints]{};
  Pose object{};
};

enum class TickStatus : std::uint8_t {
  kOk = 0,
  kNotConfigured,    ///< configure() not called or failed: no command
  kInvalidInput,     ///< FSM state out of range: previous state kept, tick run with it
  kSensorFault,      ///< a sensor sample was rejected: its last valid value held, command computed
  kControllerFault,  ///< WBC failure policy applied (see wbc_status): last command kept, damped
};

constexpr const char* to_string(TickStatus s) {
  switch (s) {
    case TickStatus::kOk: return "ok";
    case TickStatus::kNotConfigured: return "not_configured";
    case TickStatus::kInvalidInput: return "invalid_input";
    case TickStatus::kSensorFault: return "sensor_fault";
    case TickStatus::kControllerFault: return "controller_fault";
  }
  return "?";
}

template <typename S>
struct TickOutput {
  static constexpr int kNj = RobotController<S>::kNj;
  using Vec2 = Eigen::Matrix<S, 2, 1>;
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  using Vec6 = Eigen::Matrix<S, 6, 1>;
  Eigen::Matrix<S, kNj, 1> q_cmd = Eigen::Matrix<S, kNj, 1>::Zero();     ///< [rad]
  Eigen::Matrix<S, kNj, 1> qdot_cmd = Eigen::Matrix<S, kNj, 1>::Zero();  ///< [rad/s]
  Vec6 h_ext = Vec6::Zero();      ///< [N; N m] at the CoM, world axes: the WPG's eq. 7 input
  Vec6 h_partner = Vec6::Zero();  ///< h_ext minus the held object's load model
  Vec3 zmp_measured = Vec3::Zero();
  Vec3 com_estimated = Vec3::Zero();
  Vec3 com_target = Vec3::Zero();  ///< the CoM reference given to the QP (after the stabilizer)
  Vec2 dcm_error = Vec2::Zero(), zmp_correction = Vec2::Zero(), swing_correction = Vec2::Zero();
  S encoder_error = S(0);          ///< [rad] max |encoder - previous command|
  WbcState state = WbcState::kDoubleSupport;  ///< the subtask solved this tick
  TickStatus status = TickStatus::kNotConfigured;
  WbcStatus wbc_status = WbcStatus::kNotConfigured;
  Status zmp_status = Status::kNotReady, attitude_status = Status::kNotReady, wrench_status = Status::kNotReady,
         encoder_status = Status::kNotReady, stabilizer_status = Status::kNotReady;
  std::uint32_t tick = 0;
};

template <typename S>
class WholeBodyTick {
 public:
  using Controller = RobotController<S>;
  using ModelT = model::RobotModel<S>;
  using DataT = model::RobotData<S>;
  using ConfigVector = typename ModelT::ConfigVector;
  using Vec2 = Eigen::Matrix<S, 2, 1>;
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  using Mat3 = Eigen::Matrix<S, 3, 3>;

  /// The model must outlive the tick. q0: the standing configuration the robot starts from; the
  /// posture task's target and the torso's reference orientation (relative to the feet's yaw)
  /// are taken from it. kInvalidInput for bad settings or q0.
  Status configure(const ModelT& model, const TickSettings<S>& settings, const ConfigVector& q0);
  /// One 5 ms tick (allocation-free, never throws).
  const TickOutput<S>& update(const wpg::WpgReference<S>& ref, const SensorReadings<S>& sensors,
                              const ManipulationReference<S>& manip, WbcState fsm_state, std::uint64_t now_us);

  const TickOutput<S>& output() const { return out_; }
  Controller& controller() { return wbc_; }
  const Controller& controller() const { return wbc_; }
  Stabilizer<S>& stabilizer() { return stabilizer_; }
  estim::ExternalWrenchEstimator<S>& wrench_estimator() { return wrench_; }
  const typename Controller::References& last_references() const { return wref_; }
  const DataT& data() const { return data_; }

  /// The subtask solved for an FSM state and a WPG support phase (see the header comment).
  static WbcState select_state(WbcState fsm_state, wpg::SupportPhase phase);

 private:
  void estimate(const SensorReadings<S>& sensors, std::uint64_t now_us);
  void build_references(const wpg::WpgReference<S>& ref, const ManipulationReference<S>& manip,
                        const StabilizerOutput<S>& st);

  const ModelT* model_ = nullptr;
  TickSettings<S> settings_{};
  bool configured_ = false;
  WbcState fsm_state_ = WbcState::kDoubleSupport;
  Mat3 torso_in_feet_ = Mat3::Identity();  ///< torso orientation of q0 relative to the feet's yaw
  Vec2 tilt_error_ = Vec2::Zero();         ///< measured - model (roll, pitch), held on IMU faults

  DataT data_{};
  Controller wbc_{};
  Stabilizer<S> stabilizer_{};
  estim::ZmpEstimator<S> zmp_{};
  estim::AttitudeFilter<S> attitude_{};
  estim::ExternalWrenchEstimator<S> wrench_{};
  StabilizerInput<S> st_in_{};
  typename Controller::References wref_{};
  TickOutput<S> out_{};
};

extern template class WholeBodyTick<double>;
extern template class WholeBodyTick<float>;
extern template Status robot_default_tick_settings<double>(TickSettings<double>&);
extern template Status robot_default_tick_settings<float>(TickSettings<float>&);

}  // namespace cocarry::wbc

#pragma once
// The whole-body stage of the 5 ms tick: "reference + estimated state -> command".
//
//   WPG reference (fw/wpg/reference.hpp) + estimated state (fw/estim/robot_state_estimator.hpp)
//   + FSM state + manipulation targets
//     1. stabilizer (stabilizer.hpp): DCM/ZMP feedback -> corrected CoM reference, torso
//        correction, swing-foot landing shift
//     2. WBC QP (eq. 25-50), warm-started, integrated (eq. 35)
//   -> joint commands + status.
// It neither reads sensors nor calls the WPG: fw/app owns the order board -> estim -> WPG ->
// mode/FSM -> this stage -> board.
//
// Contact set: the FSM gives the subtask family; for the walking families (DS/LSS/RSS and the
// holding ones, eq. 44, 45, 49, 50) the WPG's support phase picks the member, so that the contact
// constraints always match the reference. The other states (pregrasp .. hold_place) are used as
// given (both feet on the ground).
//
// Sensor faults reach this stage as estimate statuses: the stabilizer drops the term a faulty
// sensor feeds (ZMP term for the ankles, tilt term for the IMU) and the tick status is
// kSensorFault while the command is still computed by the QP: a single bad sample must not stop
// a walking robot. Non-finite WPG references or a QP failure apply the controller's failure
// policy (last command kept, velocities damped): kControllerFault.
#include <cstdint>

#include <Eigen/Core>

#include "fw/core/median3.hpp"
#include "fw/core/status.hpp"
#include "fw/estim/robot_state_estimator.hpp"
#include "fw/wbc/robot_wbc.hpp"
#include "fw/wbc/stabilizer.hpp"
#include "fw/wpg/reference.hpp"

namespace cocarry::wbc {

template <typename S>
struct TickSettings {
  WbcSettings<S> wbc{};
  StabilizerSettings<S> stabilizer{};
  [[nodiscard]] Status validate() const;
};

/// Defaults for the firmware robot: robot_default_settings() plus the contact drift correction.
template <typename S>
[[nodiscard]] Status robot_default_tick_settings(TickSettings<S>& s);

/// Manipulation targets from the FSM (pregrasp, squeeze, lift, place): grasp points and object.
template <typename S>
struct ManipulationReference {
  using Pose = typename RobotController<S>::Pose;
  Pose grasp[kMaxGraspPoints]{};
  Pose object{};
  /// Walking holds: servo the object's height to object.p.z() (the carry; References::object_height)
  bool object_height = false;
};

enum class [[nodiscard]] TickStatus : std::uint8_t {
  kOk = 0,
  kNotConfigured,    ///< configure() not called or failed: no command
  kInvalidInput,     ///< FSM state out of range: previous state kept, tick run with it
  kSensorFault,      ///< an estimate was degraded (sensor rejected): command computed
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
  Eigen::Matrix<S, kNj, 1> q_cmd = Eigen::Matrix<S, kNj, 1>::Zero();     ///< [rad]
  Eigen::Matrix<S, kNj, 1> qdot_cmd = Eigen::Matrix<S, kNj, 1>::Zero();  ///< [rad/s]
  Eigen::Matrix<S, kNj, 1> tau = Eigen::Matrix<S, kNj, 1>::Zero();       ///< [N m] of the QP solution (eq. 33)
  Vec3 com_target = Vec3::Zero();  ///< the CoM reference given to the QP (after the stabilizer)
  Vec2 dcm_error = Vec2::Zero(), zmp_correction = Vec2::Zero(), swing_correction = Vec2::Zero();
  WbcState state = WbcState::kDoubleSupport;  ///< the subtask solved this tick
  TickStatus status = TickStatus::kNotConfigured;
  WbcStatus wbc_status = WbcStatus::kNotConfigured;
  Status stabilizer_status = Status::kNotReady;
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
  [[nodiscard]] Status configure(const ModelT& model, const TickSettings<S>& settings, const ConfigVector& q0);
  /// One 5 ms tick (allocation-free, never throws).
  const TickOutput<S>& update(const wpg::WpgReference<S>& ref, const estim::RobotStateEstimate<S>& est,
                              const ManipulationReference<S>& manip, WbcState fsm_state);

  const TickOutput<S>& output() const { return out_; }
  Controller& controller() { return wbc_; }
  const Controller& controller() const { return wbc_; }
  Stabilizer<S>& stabilizer() { return stabilizer_; }
  const typename Controller::References& last_references() const { return wref_; }
  /// The posture reference of eq. 28 (model joint order; configure() sets q0's), used from the
  /// next update(): the application holds a carrying posture with it (fw/app carrying stage).
  /// weight: per-joint factor on w_posture (>= 0; ones = the uniform task).
  void set_posture(const Eigen::Matrix<S, Controller::kNj, 1>& q, const Eigen::Matrix<S, Controller::kNj, 1>& weight) {
    wref_.posture = q;
    wref_.posture_weight = weight;
  }
  /// [left, right] feet in contact in the state last solved (the estimator's support point).
  void contacts(bool (&out)[kFeet]) const {
    out[0] = subtask(out_.state).contact[0];
    out[1] = subtask(out_.state).contact[1];
  }

  /// The subtask solved for an FSM state and a WPG support phase (see the header comment).
  static WbcState select_state(WbcState fsm_state, wpg::SupportPhase phase);

 private:
  void build_references(const wpg::WpgReference<S>& ref, const estim::RobotStateEstimate<S>& est,
                        const ManipulationReference<S>& manip, const StabilizerOutput<S>& st);

  const ModelT* model_ = nullptr;
  core::Median3<S> grasp_force_filter_[2];  ///< the guarded move's force magnitude per hand
  TickSettings<S> settings_{};
  bool configured_ = false;
  WbcState fsm_state_ = WbcState::kDoubleSupport;
  Mat3 torso_in_feet_ = Mat3::Identity();  ///< torso orientation of q0 relative to the feet's yaw
  DataT data_{};                           ///< kinematics of q0 (configure only)

  Controller wbc_{};
  Stabilizer<S> stabilizer_{};
  StabilizerInput<S> st_in_{};
  typename Controller::References wref_{};
  TickOutput<S> out_{};
};

extern template class WholeBodyTick<double>;
extern template class WholeBodyTick<float>;
extern template Status robot_default_tick_settings<double>(TickSettings<double>&);
extern template Status robot_default_tick_settings<float>(TickSettings<float>&);

}  // namespace cocarry::wbc

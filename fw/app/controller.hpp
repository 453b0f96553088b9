#pragma once
// The controller application: one 5 ms tick wired from board read to board write, each stage a
// component with its own inputs and outputs (DESIGN "One 5 ms tick"). The cyclic executive
// (fw/exec) calls run_task() in the order of its frame table:
//
//   kBoardRead   board.read() -> SensorFrame -> the estimators' samples (sensor_input.hpp)
//   kEstimation  estim::RobotStateEstimator: model state of the last tick + samples -> CoM, ZMP,
//                tilt, h_ext (eq. 7)
//   kMode        a pending mode request takes effect in double support (mode.hpp)
//   kWpg         major tick: the WPG's MPC with the mean h_ext of the last major frame
//   kWholeBody   WPG sample (Sect. 5 interpolation) -> stabilizer + QP (wbc::WholeBodyTick)
//   kBoardWrite  q_cmd, qdot_cmd, tau_ff (eq. 33) and the servo gains -> board.write()
//   kTelemetry   one TelemetryRecord into the SPSC ring
//
// Life cycle: init() (model, solvers, plan slots: everything that allocates or takes long) is
// separate from the tick; then kStartup (until a frame with every joint valid), kRamp (joint-space
// ramp from the measured posture to the controller's standing posture q0, position servo), kActive
// (from the first major tick after the ramp: WBC from q0, WPG, estimation), kSafeStop (the last
// command held). After init(): no allocation, no exception, bounded loops.
#include <cmath>
#include <cstdint>

#include "boards/hal/board.hpp"
#include "fw/app/carry_stage.hpp"
#include "fw/app/command.hpp"
#include "fw/app/joint_health.hpp"
#include "fw/app/mode.hpp"
#include "fw/app/parameters.hpp"
#include "fw/app/sensor_input.hpp"
#include "fw/app/servo_gains.hpp"
#include "fw/app/telemetry.hpp"
#include "fw/app/walking_stage.hpp"
#include "fw/estim/robot_state_estimator.hpp"
#include "fw/exec/executive.hpp"
#include "fw/wbc/whole_body_tick.hpp"

namespace cocarry::app {

template <typename S>
struct AppSettings {
  wbc::TickSettings<S> tick{};
  estim::RobotStateSettings<S> estimation{};
  wpg::Settings<S> wpg{};        ///< robot, feet and timing; the behaviour sets mode and walking
  ModeCommand initial_mode{};
  ModeLimits mode_limits{};
  CarrySettings carry{};         ///< the carrying FSM (enabled: it owns the mode, request_mode() refused)
  S ramp_time = S(2.0);          ///< [s] startup ramp to q0
  bool torque_feedforward = true;  ///< send the QP's joint torques (eq. 33) as tau_ff
  Status validate() const {
    if (!ok(tick.validate()) || !ok(estimation.validate()) || !wpg.validate()) return Status::kInvalidInput;
    if (!(ramp_time >= S(0)) || !std::isfinite(ramp_time) || ramp_time > S(60)) return Status::kOutOfRange;
    if (!ok(carry.validate())) return Status::kInvalidInput;
    return mode_limits.check(initial_mode);
  }
};

/// The firmware robot's defaults (JVRC-1 tables): tick, estimation, and the WPG with the model's
/// mass and standing CoM height.
template <typename S>
Status robot_default_app_settings(const model::RobotModel<S>& m, model::RobotData<S>& d,
                                  const typename model::RobotModel<S>::ConfigVector& q0, AppSettings<S>& s) {
  if (!ok(wbc::robot_default_tick_settings(s.tick)) || !ok(estim::robot_default_state_settings(s.estimation))) {
    return Status::kInvalidInput;
  }
  model::center_of_mass(m, d, q0);
  s.wpg.mass = m.total_mass;
  s.wpg.com_height = d.com.z();
  s.tick.stabilizer.gravity = s.wpg.gravity;
  // The DCM stabilizer stays off on the firmware robot by default: in SIL on Bullet's contacts
  // it turned a 15 N s pelvis push the bare whole-body controller recovers from into a fall (the
  // model-based CoM estimate lags once a foot rocks on its toe), and it doubled the CoM tracking
  // error of the 0.1 m/s walk (35 vs 13 mm RMS). docs/app.md lists the figures.
  s.tick.stabilizer.enabled = false;
  // The orientation task holds the pelvis (the IMU's body), not the chest: with the chest task the
  // QP leaned the robot by pitching the pelvis (1 rad under a 60 N pull at the hands, then a fall)
  // and rolled it +-0.15 rad in single support; the waist joints follow the posture task.
  s.tick.wbc.torso_frame = model::find_frame(model::robot::kTables, "base_link");
  // The measured wrist loads stay out of the QP's dynamics (eq. 33 as the spec writes it,
  // WbcSettings::external_forces off): with them in, the 0.1 m/s walk leading the partner fell at
  // its first lift-off (the held box sank 0.3 m); without them it walks. Standing under a
  // sustained pull is the opposite case (docs/app.md): a scenario may switch them on.
  s.tick.wbc.external_forces = false;
  // Grasp set points (pregrasp, squeeze, release: the carrying FSM) weigh as much as the CoM: at
  // 100 the hands stalled 3-4 cm short of a table top (the FSM's contact tolerance is 3 cm), and
  // a placed table hung 2.4 cm above the floor.
  s.tick.wbc.w_grasp = S(1000);
  s.tick.wbc.w_object = S(1000);  // the same for the object set point (lift, place)
  // The hold constraints (Sect. 4.3.5) are acceleration-level: a relative hand velocity left over
  // from the squeeze stayed for ever (the hands closed in on each other at 1.9 cm/s while carrying a
  // table, the rigid object squeezed them with 240 N). Damping the grasp pairs' relative velocity
  // (20 1/s) removes it within 0.1 s.
  s.tick.wbc.hold_velocity_damping = S(20);
  if (s.tick.wbc.torso_frame < 0) return Status::kInvalidInput;
  return Status::kOk;
}

template <class Board, typename S = double>
class Controller {
  static_assert(hal::is_board_v<Board>, "Controller needs a hal Board");

 public:
  static constexpr int kNj = model::kNjoints;
  using ModelT = model::RobotModel<S>;
  using ConfigVector = typename ModelT::ConfigVector;
  using JointVector = Eigen::Matrix<S, kNj, 1>;

  /// Builds the model and the standing posture q0, configures every stage. Not real-time.
  Status init(Board& board, const AppSettings<S>* settings = nullptr);

  Status run_task(exec::TaskId id, const exec::FrameContext& ctx);
  void enter_safe_stop(exec::SafeStopReason why);

  /// Validated now; takes effect in the first double-support tick (kOutOfRange / kInvalidInput:
  /// refused, the current mode kept).
  Status request_mode(const ModeCommand& m) {
    if (carry_.enabled()) {  // the carrying FSM owns the mode
      ++rejected_requests_;
      return Status::kNotReady;
    }
    const Status s = settings_.mode_limits.check(m);
    if (!ok(s)) {
      ++rejected_requests_;
      return s;
    }
    pending_ = m;
    has_pending_ = true;
    return Status::kOk;
  }

  /// A run-time parameter update (parameters.hpp), checked again here: kInvalidInput (unknown id,
  /// not finite), kOutOfRange, kNotReady (safe stop; a speed limit below the mode in force, the
  /// pending one or the carrying FSM's leader velocity). A walking or stabilizer parameter takes
  /// effect at the first tick with a double-support reference while active (in kWholeBody, after
  /// the reference is sampled; pending until then), at once before;
  /// a limit at once. Each value that takes effect advances parameter_revision().
  Status set_parameter(ParamId id, double value);
  /// The value in force (not a pending one).
  double parameter(ParamId id) const;
  std::uint32_t parameter_revision() const { return param_revision_; }
  bool parameter_pending(ParamId id) const {
    return valid_param(static_cast<std::uint8_t>(id)) && param_pending_[static_cast<int>(id)];
  }

  /// The carrying stage's perception input (SIL: the runner; robot: vision). Takes effect at the
  /// next kMode task.
  void perceive_object(const PerceivedObject& p) { carry_.perceive(p); }
  /// An operator command to the carrying FSM (latched until the FSM acts on it).
  void carry_request(CarryRequest r) { carry_.request(r); }
  const CarryStage<S>& carry() const { return carry_; }
  /// Gripper command (kGripRight | kGripLeft): closed while the FSM squeezes or holds.
  std::uint8_t gripper_command() const { return carry_.gripper(); }

  Phase phase() const { return phase_; }
  const ModeCommand& mode() const { return walking_.mode(); }
  bool mode_pending() const { return has_pending_; }
  std::uint32_t rejected_requests() const { return rejected_requests_; }
  exec::SafeStopReason safe_stop_reason() const { return stop_reason_; }
  TelemetryRing& telemetry() { return ring_; }
  /// Commands from a non-real-time thread (the DDS bridge: the only producer), drained and
  /// applied at the start of each tick (command.hpp).
  CommandRing& commands() { return commands_; }
  std::uint32_t telemetry_dropped() const { return telemetry_dropped_; }
  const TelemetryRecord& last_record() const { return record_; }
  /// The standing posture the ramp goes to: joint j in model order [rad].
  S standing_posture(int j) const { return q0_(7 + j); }
  const ModelT& model() const { return model_; }
  const AppSettings<S>& settings() const { return settings_; }
  const estim::RobotStateEstimate<S>& estimate() const { return estimator_.output(); }
  const wbc::TickOutput<S>& tick_output() const { return tick_.output(); }
  const wbc::WholeBodyTick<S>& whole_body_tick() const { return tick_; }
  const wpg::WpgReference<S>& reference() const { return ref_; }
  const WalkingStage<S>& walking() const { return walking_; }
  WalkingStage<S>& walking() { return walking_; }
  const hal::SensorFrame& frame() const { return frame_; }
  const JointHealth& joint_health() const { return joint_health_; }
  const hal::CommandFrame& command() const { return cmd_; }

 private:
  Status read(const exec::FrameContext& ctx);
  Status estimate();
  Status step_mode(const exec::FrameContext& ctx);
  Status plan(const exec::FrameContext& ctx);
  Status whole_body(const exec::FrameContext& ctx);
  Status write();
  Status publish(const exec::FrameContext& ctx);
  Status activate(const exec::FrameContext& ctx);
  void apply_commands();
  Status apply(const CommandRecord& c);
  void free_com_height();
  struct Tunables {
    wpg::Settings<S> wpg;
    wbc::StabilizerSettings<S> stabilizer;
    ModeLimits limits;
    int wbc_max_iterations;
  };
  Tunables tunables() const {
    return {settings_.wpg, settings_.tick.stabilizer, settings_.mode_limits, settings_.tick.wbc.qp.max_iterations};
  }
  // Out of line: the copies of the settings it prepares stay off the whole-body task's frame.
  __attribute__((noinline)) void apply_pending_parameters();
  static void write_parameter(Tunables& s, ParamId id, double value);
  static constexpr S kComHeightRate = S(0.015);  ///< [m/s] CoM height offset back to the WPG's c_z
  static constexpr S kComHeightLead = S(0.04);   ///< [m] saturation of the hands' height error the CoM follows
  wbc::WbcState fsm_state() const {
    if (carry_.enabled()) return carry_.wbc_state();
    return walking_.mode().hold ? wbc::WbcState::kHoldDoubleSupport : wbc::WbcState::kDoubleSupport;
  }
  static std::int64_t to_wpg_us(core::Nanoseconds t) { return core::to_micros(t); }

  Board* board_ = nullptr;
  AppSettings<S> settings_{};
  ModelT model_{};
  model::RobotData<S> data_{};
  ConfigVector q0_ = ConfigVector::Zero();
  estim::RobotStateEstimator<S> estimator_{};
  wbc::WholeBodyTick<S> tick_{};
  WalkingStage<S> walking_{};
  wbc::ManipulationReference<S> manip_{};
  CarryStage<S> carry_{};
  S com_z_offset_ = S(0);  ///< [m] CoM height set point - WPG c_z (free while manipulating)

  Phase phase_ = Phase::kStartup;
  exec::SafeStopReason stop_reason_ = exec::SafeStopReason::kNone;
  hal::SensorFrame frame_{};
  hal::CommandFrame cmd_{};
  Status read_status_ = Status::kNotReady;
  InputFaults faults_{};
  JointHealth joint_health_{};
  estim::RobotSensors<S> sensors_{};
  wpg::WpgReference<S> ref_{};
  wpg::WpgStatus plan_status_ = wpg::WpgStatus::kNotReady;
  JointVector q_start_ = JointVector::Zero();  ///< measured posture the ramp starts from
  JointVector q_cmd_ = JointVector::Zero(), qdot_cmd_ = JointVector::Zero(), tau_ff_ = JointVector::Zero();
  bool command_ready_ = false;
  core::Nanoseconds ramp_start_{};
  ModeCommand pending_{};
  bool has_pending_ = false;
  std::uint32_t rejected_requests_ = 0;
  TelemetryRing ring_{};
  TelemetryRecord record_{};
  std::uint32_t telemetry_dropped_ = 0;
  CommandRing commands_{};
  CommandRecord last_command_{};
  Status command_status_ = Status::kOk;
  std::uint32_t commands_applied_ = 0;
  double param_value_[kParamCount] = {};   ///< pending values (param_pending_)
  bool param_pending_[kParamCount] = {};
  bool params_pending_ = false;            ///< any param_pending_
  std::uint32_t param_revision_ = 0;
};

}  // namespace cocarry::app

#include "fw/app/controller_impl.hpp"
#include "fw/app/controller_params_impl.hpp"

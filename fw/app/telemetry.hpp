#pragma once
// One telemetry record per 5 ms tick, copied into an SPSC ring by the telemetry task; a
// non-real-time consumer (the DDS bridge, the SIL runner's log) drains it. Plain data, fixed
// size, world frame of the firmware (its odometry frame: origin between the feet at start-up).
#include <cstdint>

#include "boards/hal/frames.hpp"
#include "fw/app/parameters.hpp"
#include "fw/core/spsc_ring.hpp"
#include "fw/wpg/config.hpp"

namespace cocarry::app {

/// Where the controller is in its life cycle.
enum class Phase : std::uint8_t {
  kStartup = 0,  ///< waiting for a frame with every joint valid (no command sent)
  kRamp,         ///< joint-space ramp from the measured posture to the controller's standing posture
  kActive,       ///< WPG + whole-body control
  kSafeStop,     ///< the last command is held (position servo), nothing is planned
};

constexpr const char* to_string(Phase p) {
  switch (p) {
    case Phase::kStartup: return "startup";
    case Phase::kRamp: return "ramp";
    case Phase::kActive: return "active";
    case Phase::kSafeStop: return "safe_stop";
  }
  return "?";
}

struct TelemetryRecord {
  std::uint64_t tick = 0;
  std::int64_t stamp_ns = 0;        ///< [ns] frame start (executive time)
  Phase phase = Phase::kStartup;
  std::uint8_t behaviour = 0;       ///< app::Behaviour
  bool hold = false;
  std::uint8_t support = 0;         ///< wpg::SupportPhase of the reference
  std::uint8_t wbc_state = 0;       ///< wbc::WbcState solved
  std::uint8_t tick_status = 0;     ///< wbc::TickStatus
  std::uint8_t plan_status = 0;     ///< wpg::WpgStatus of the latest plan()
  std::uint8_t read_status = 0;     ///< cocarry::Status of board.read()
  std::uint16_t input_faults = 0;   ///< samples the board did not validate this frame
  hal::BusHealth bus{};             ///< the board's cumulative bus counters (CRC, lost, stale, ...)
  std::uint16_t joints_lost = 0;    ///< joints invalid for longer than JointHealth::kLostAfterTicks
  std::uint16_t joints_alarmed = 0; ///< joints whose driver reports an alarm
  std::uint16_t qp_iterations = 0;
  std::uint32_t plan_sequence = 0;
  double com_ref[3] = {0, 0, 0};     ///< [m] WPG reference
  double com_target[3] = {0, 0, 0};  ///< [m] after the stabilizer
  double com_est[3] = {0, 0, 0};     ///< [m] estimated (tilt-corrected model CoM)
  double zmp_ref[2] = {0, 0};        ///< [m] WPG
  double zmp_meas[2] = {0, 0};       ///< [m] ankle F/T
  double dcm_error[2] = {0, 0};      ///< [m]
  double h_ext[6] = {0, 0, 0, 0, 0, 0};  ///< [N; N m] at the CoM (the WPG's input)
  double left_foot[3] = {0, 0, 0};   ///< [m, m, rad] planned sole pose
  double right_foot[3] = {0, 0, 0};
  // The plan's footsteps over the horizon: its landings after this tick, in time order.
  std::uint8_t n_footsteps = 0;
  std::uint8_t footstep_foot[wpg::kMaxFootsteps] = {};          ///< wpg::Foot
  double footstep_pose[wpg::kMaxFootsteps][3] = {};             ///< [m, m, rad] sole centre, world
  std::int64_t footstep_land_ns[wpg::kMaxFootsteps] = {};       ///< [ns] touch-down (executive time)
  double encoder_error = 0;          ///< [rad] max |encoder - command|
  // Carrying FSM (zero / 255 when the FSM is off).
  std::uint8_t fsm_state = 255;      ///< fsm::State (255: no carrying FSM)
  std::uint8_t fsm_last_guard = 0;   ///< fsm::Guard of the last transition
  std::uint8_t gripper = 0;          ///< kGripRight | kGripLeft: the gripper command
  std::uint8_t fsm_fault_mask = 0;   ///< FaultLog::active_mask
  std::uint32_t fsm_faults = 0;      ///< fault transitions taken
  std::uint64_t fsm_entry_tick = 0;  ///< tick the current state was entered
  double fsm_frame_error = 0;        ///< [m] largest grasp frame to target distance (0: no target)
  double hand_target[2][3] = {{0, 0, 0}, {0, 0, 0}};  ///< [m] grasp set points [right, left] sent to the WBC
  double hand_pos[2][3] = {{0, 0, 0}, {0, 0, 0}};     ///< [m] grasp frames (model state) [right, left]
  double anchor_target[3] = {0, 0, 0};  ///< [m] the WBC's object set point (anchor hand, lift / place)
  double object_est[3] = {0, 0, 0};     ///< [m] the object position the FSM reads (perceived / from the hands)
  // Robot state: this tick's board samples (model order, hal::ForceSensor order, IMU frame; an
  // unvalidated sample as the board gave it, counted in input_faults) and the base of the
  // whole-body model state (zero before kActive).
  std::uint16_t n_joints = 0;
  double q[hal::kMaxJoints] = {};      ///< [rad] encoders
  double qdot[hal::kMaxJoints] = {};   ///< [rad/s]
  double tau[hal::kMaxJoints] = {};    ///< [N m] measured (0 where the board has no torque)
  double wrench[hal::kNumForceSensors][6] = {};  ///< [N; N m] sensor frame, on the robot
  double imu_gyro[3] = {0, 0, 0};      ///< [rad/s]
  double imu_accel[3] = {0, 0, 0};     ///< [m/s^2] specific force
  double base_pos[3] = {0, 0, 0};      ///< [m] world
  double base_quat[4] = {0, 0, 0, 1};  ///< x y z w (world_R_base)
  double base_twist[6] = {0, 0, 0, 0, 0, 0};  ///< [m/s; rad/s] base frame
  // Commands (fw/app/command.hpp): the last one applied at the start of a tick.
  std::uint64_t command_sequence = 0;  ///< 0: none yet
  std::uint8_t command_kind = 0;       ///< app::CommandKind
  std::uint8_t command_status = 0;     ///< cocarry::Status of applying it (kNotReady: refused in this state)
  std::uint32_t commands_applied = 0;  ///< records taken from the command ring
  // Run-time parameters (fw/app/parameters.hpp): the values in force, ParamId order.
  std::uint32_t param_revision = 0;    ///< values that took effect since init()
  std::uint16_t param_pending = 0;     ///< bit i: a value of ParamId i waits for double support
  double params[kParamCount] = {};
};

/// Records the ring holds: 256 = 1.28 s of 5 ms ticks for the DDS bridge's drain. A board with
/// less RAM sets COCARRY_TELEMETRY_RECORDS for the whole build (a power of two; docs/board.md:
/// 64 on the 2 MiB Cortex-R5 board, whose drain is its own link).
#ifndef COCARRY_TELEMETRY_RECORDS
#define COCARRY_TELEMETRY_RECORDS 256
#endif
inline constexpr std::uint32_t kTelemetryCapacity = COCARRY_TELEMETRY_RECORDS;
using TelemetryRing = core::SpscRing<TelemetryRecord, kTelemetryCapacity>;

}  // namespace cocarry::app

#pragma once
// The fault campaign's table (data, the one source of truth): every fault the SIL injects, where
// it applies, how the firmware must detect it and which carrying-FSM fault transition it must
// take (the destination state then comes from the firmware's own table, fsm::kTransitions).
// docs/faults.md explains each row.
#include <cstddef>
#include <cstdint>

#include "fw/app/parameters.hpp"
#include "fw/fsm/guards.hpp"
#include "fw/fsm/states.hpp"

namespace cocarry::faults {

/// Where a fault is injected: the carrying FSM's state seen in telemetry (plus an offset).
enum class Phase : std::uint8_t { kWalk = 0, kGrasp, kLift, kCarry, kPlace, kCount };
inline constexpr int kPhaseCount = static_cast<int>(Phase::kCount);

constexpr const char* to_string(Phase p) {
  switch (p) {
    case Phase::kWalk: return "walk";
    case Phase::kGrasp: return "grasp";
    case Phase::kLift: return "lift";
    case Phase::kCarry: return "carry";
    case Phase::kPlace: return "place";
    case Phase::kCount: break;
  }
  return "?";
}

/// The FSM state whose entry arms a phase's fault.
constexpr fsm::State trigger_state(Phase p) {
  switch (p) {
    case Phase::kWalk: return fsm::State::kWalkToObject;
    case Phase::kGrasp: return fsm::State::kSqueeze;
    case Phase::kLift: return fsm::State::kLift;
    case Phase::kCarry: return fsm::State::kCarry;
    case Phase::kPlace: return fsm::State::kPlace;
    case Phase::kCount: break;
  }
  return fsm::State::kIdle;
}

constexpr std::uint8_t bit(Phase p) { return static_cast<std::uint8_t>(1u << static_cast<unsigned>(p)); }
inline constexpr std::uint8_t kAllPhases = 0x1f;
inline constexpr std::uint8_t kHeldPhases = bit(Phase::kLift) | bit(Phase::kCarry) | bit(Phase::kPlace);

enum class Kind : std::uint8_t {
  kFtSpike,        ///< magnitude [N] added to the right wrist's F_z for one frame
  kFtDropout,      ///< the right wrist sensor sends no frame
  kFtStale,        ///< the right wrist sensor repeats its last frame (same sequence number)
  kFtSaturation,   ///< the right wrist sensor flags saturation
  kWristBiasRamp,  ///< the right wrist's F_z drifts at magnitude [N/s]
  kImuBiasStep,    ///< the gyro's x axis gets a bias of magnitude [rad/s]
  kEncoderGlitch,  ///< `joint` reads magnitude [rad] off for one frame
  kFrameLoss,      ///< every frame, both directions, lost with probability magnitude
  kCrcBurst,       ///< every frame to the firmware has a flipped bit (CRC fails)
  kDriverSilent,   ///< `joint`'s driver stops answering (keeps its last command)
  kServoAlarm,     ///< `joint`'s driver latches an alarm and turns its servo off
  kTaskOverrun,    ///< exec task `param` measures magnitude [s] longer, once
  kLateCommand,    ///< the firmware's command frames reach the drivers one frame late
  kPartnerLetGo,   ///< the partner lets go of its end
  kPartnerDrift,   ///< the partner's hand drifts at magnitude [m/s] along axis `param` (0 x, 1 y)
  kPartnerSpeed,   ///< a leading partner walks at magnitude [m/s] whatever its profile says
  kCommands,       ///< operator commands through fw/comm's validator into the command ring, every
                   ///< frame: `param` 0 malformed (kind out of its enum), 1 out of range (a mode at
                   ///< 5 m/s, then a NaN yaw rate), 2 a flood (magnitude stop commands per frame)
  kSolverCap,      ///< an operator's param command (through the validator) caps the iterations of
                   ///< solver parameter `param` (app::ParamId) at magnitude; at the window's end a
                   ///< second one restores the value in force before
};

/// What the firmware must show (telemetry / its executive's counters) once the fault is active.
enum class Detect : std::uint8_t {
  kFsmFault,       ///< the FSM takes `fsm_fault` (counted, logged with tick and the state it left)
  kInputFault,     ///< a sample the board did not validate (telemetry input_faults)
  kCrcErrors,      ///< bus CRC errors counted (telemetry bus.crc_errors)
  kFramesLost,     ///< bus sequence gaps counted (telemetry bus.frames_lost)
  kStale,          ///< a device went stale (telemetry bus.stale_events)
  kOverrun,        ///< the executive counted the task's overrun
  kSkipped,        ///< the executive skipped the task's next run (kKeepPreviousPlan)
  kCommandRejected,  ///< the validator refused them (a flood: all but the rate limit's share)
  kWrench,         ///< the measured external wrench (telemetry h_ext) moves by >= kWrenchSeen
  kPlanFailed,     ///< a WPG plan did not solve (telemetry plan_status not ok)
  kFiltered,       ///< by design below every detector (a one-frame spike): nothing may react
  kUnobservable,   ///< the firmware has no signal for it (docs/faults.md): outcome checks only
};

constexpr const char* to_string(Detect d) {
  switch (d) {
    case Detect::kFsmFault: return "fsm_fault";
    case Detect::kInputFault: return "input_fault";
    case Detect::kCrcErrors: return "crc_errors";
    case Detect::kFramesLost: return "frames_lost";
    case Detect::kStale: return "stale_events";
    case Detect::kOverrun: return "task_overrun";
    case Detect::kSkipped: return "task_skipped";
    case Detect::kCommandRejected: return "command_rejected";
    case Detect::kWrench: return "h_ext";
    case Detect::kPlanFailed: return "plan_failed";
    case Detect::kFiltered: return "filtered";
    case Detect::kUnobservable: return "unobservable";
  }
  return "?";
}

/// [N] a change of the measured external force the firmware must show for Detect::kWrench
/// (below the 30-300 N the rows below inject, above the estimate's ripple while standing).
inline constexpr double kWrenchSeen = 20.0;

struct FaultSpec {
  const char* name;
  Kind kind;
  double magnitude;   ///< unit by kind (above)
  double duration_s;  ///< how long it is active (one frame: 0.005)
  int param;          ///< exec::TaskId / axis, by kind
  const char* joint;  ///< the joint of the joint faults (bus name), else nullptr
  std::uint8_t phases;
  Detect detect;
  fsm::Fault fsm_fault;  ///< the fault transition the FSM must take; kNone: it must take none
  bool may_drop;         ///< the object may be dropped (the partner let go)
};

// The iteration caps' app::ParamId values (the rows' `param`).
inline constexpr int kParamWbcIterations = static_cast<int>(app::ParamId::kWbcMaxIterations);
inline constexpr int kParamWpgIterations = static_cast<int>(app::ParamId::kWpgMaxIterations);

// exec::TaskId values (fw/exec/frame_table.hpp; checked in fault_table.cpp).
inline constexpr int kTaskWpg = 3;
inline constexpr int kTaskWholeBody = 4;

inline constexpr double kOneFrame = 0.005;  ///< [s] (checked against hal::kFramePeriod)

// clang-format off
inline constexpr FaultSpec kFaults[] = {
  // Sensors
  {"ft_spike_+500N",     Kind::kFtSpike,       500.0, kOneFrame, 0, nullptr, kAllPhases, Detect::kFiltered,    fsm::Fault::kNone,          false},
  {"ft_spike_-500N",     Kind::kFtSpike,      -500.0, kOneFrame, 0, nullptr, kAllPhases, Detect::kFiltered,    fsm::Fault::kNone,          false},
  {"ft_dropout",         Kind::kFtDropout,       0.0, 0.2,       0, nullptr, kAllPhases, Detect::kFsmFault,    fsm::Fault::kSensorFault,   false},
  {"ft_stale",           Kind::kFtStale,         0.0, 0.2,       0, nullptr, kAllPhases, Detect::kFsmFault,    fsm::Fault::kSensorFault,   false},
  {"ft_saturation",      Kind::kFtSaturation,    0.0, 0.1,       0, nullptr, kAllPhases, Detect::kFsmFault,    fsm::Fault::kSensorFault,   false},
  {"wrist_bias_ramp",    Kind::kWristBiasRamp,  10.0, 1e9,       0, nullptr, kAllPhases, Detect::kWrench, fsm::Fault::kNone,         false},
  {"imu_bias_step",      Kind::kImuBiasStep,     0.02, 1e9,      0, nullptr, kAllPhases, Detect::kUnobservable, fsm::Fault::kNone,         false},
  {"encoder_glitch",     Kind::kEncoderGlitch,   0.3, kOneFrame, 0, "R_KNEE", kAllPhases, Detect::kFiltered, fsm::Fault::kNone, false},
  // Buses
  {"frame_loss_1pct",    Kind::kFrameLoss,       0.01, 5.0,      0, nullptr, kAllPhases, Detect::kFramesLost,  fsm::Fault::kNone,          false},
  {"frame_loss_10pct",   Kind::kFrameLoss,       0.10, 5.0,      0, nullptr, kAllPhases, Detect::kFramesLost,  fsm::Fault::kNone,          false},
  {"crc_burst_15ms",     Kind::kCrcBurst,        0.0, 0.015,     0, nullptr, kAllPhases, Detect::kCrcErrors,   fsm::Fault::kNone,          false},
  {"crc_burst_100ms",    Kind::kCrcBurst,        0.0, 0.1,       0, nullptr, kAllPhases, Detect::kFsmFault,    fsm::Fault::kSensorFault,   false},
  {"driver_silent",      Kind::kDriverSilent,    0.0, 1e9,       0, "R_ELBOW_P", kAllPhases, Detect::kFsmFault, fsm::Fault::kSensorFault, false},
  {"servo_alarm",        Kind::kServoAlarm,      0.0, 1e9,       0, "R_ELBOW_P", kAllPhases, Detect::kFsmFault, fsm::Fault::kSensorFault, false},
  // Timing
  {"wbc_overrun_3ms",    Kind::kTaskOverrun,     0.003, kOneFrame, kTaskWholeBody, nullptr, kAllPhases, Detect::kOverrun, fsm::Fault::kNone,   false},
  {"wbc_overrun_8ms",    Kind::kTaskOverrun,     0.008, kOneFrame, kTaskWholeBody, nullptr, kAllPhases, Detect::kOverrun, fsm::Fault::kNone,   false},
  {"wpg_missed_frame",   Kind::kTaskOverrun,     0.002, kOneFrame, kTaskWpg, nullptr, kAllPhases, Detect::kSkipped, fsm::Fault::kNone,         false},
  {"late_command",       Kind::kLateCommand,     0.0, 0.1,       0, nullptr, kAllPhases, Detect::kUnobservable, fsm::Fault::kNone,         false},
  // Partner
  {"partner_lets_go",    Kind::kPartnerLetGo,    0.0, 1e9,       0, nullptr, bit(Phase::kLift) | bit(Phase::kCarry), Detect::kFsmFault, fsm::Fault::kPartnerLetGo, true},
  {"partner_pulls_300N", Kind::kPartnerDrift,    0.3, 1.0,       0, nullptr, kHeldPhases, Detect::kWrench, fsm::Fault::kNone,        false},
  {"partner_pushes_side",Kind::kPartnerDrift,    0.2, 0.5,       1, nullptr, kHeldPhases, Detect::kWrench, fsm::Fault::kNone,        false},
  {"partner_stops",      Kind::kPartnerSpeed,    0.0, 1e9,       0, nullptr, bit(Phase::kCarry), Detect::kUnobservable, fsm::Fault::kNone, false},
  // Commands (fw/comm's validator and the command ring; no DDS transport in the SIL)
  {"command_malformed",  Kind::kCommands,        0.0, 1.0,       0, nullptr, kAllPhases, Detect::kCommandRejected, fsm::Fault::kNone, false},
  {"command_out_of_range",Kind::kCommands,       0.0, 1.0,       1, nullptr, kAllPhases, Detect::kCommandRejected, fsm::Fault::kNone, false},
  {"command_flood",      Kind::kCommands,       50.0, 1.0,       2, nullptr, kAllPhases, Detect::kCommandRejected, fsm::Fault::kNone, false},
  {"partner_too_fast",   Kind::kPartnerSpeed,    0.3, 3.0,       0, nullptr, bit(Phase::kCarry), Detect::kFsmFault, fsm::Fault::kForceTooLarge, false},
  // Solvers (an operator caps an iteration count: the real solver stops short)
  {"wbc_iteration_cap_1", Kind::kSolverCap,      1.0, 1.0,       kParamWbcIterations, nullptr, bit(Phase::kWalk) | bit(Phase::kCarry), Detect::kFsmFault, fsm::Fault::kQpFailed, false},
  {"wpg_iteration_cap_1", Kind::kSolverCap,      1.0, 1.0,       kParamWpgIterations, nullptr, bit(Phase::kWalk) | bit(Phase::kCarry), Detect::kPlanFailed, fsm::Fault::kNone, false},
};
// clang-format on
inline constexpr std::size_t kFaultTableSize = sizeof(kFaults) / sizeof(kFaults[0]);

/// The fault named `name`, or nullptr.
const FaultSpec* find_fault(const char* name);

}  // namespace cocarry::faults

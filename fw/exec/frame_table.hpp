#pragma once
// The cyclic executive's frame table as data (DESIGN "One 5 ms tick"): which task runs in which
// minor frame of the 100 ms major frame, with which time budget and which overrun policy.
// Tables list tasks in execution order, which is the TaskId order (checked by
// check_frame_table); a table may hold a subset of the tasks.
#include <cstdint>

#include "fw/core/time.hpp"

namespace cocarry::exec {

/// Minor frame period and minor frames per major frame: the core's TickCounter (one source).
inline constexpr core::Nanoseconds kMinorPeriod = core::TickCounter::kMinorPeriod;
inline constexpr std::uint32_t kMinorPerMajor = core::TickCounter::kMinorPerMajor;

/// The controller's tasks, in the fixed execution order of a minor frame.
enum class TaskId : std::uint8_t {
  kBoardRead = 0,  ///< board.read() -> SensorFrame
  kEstimation,     ///< base state, wrist F/T -> h_ext at the CoM (eq. 7)
  kMode,           ///< carrying FSM step (Fig. 2/3)
  kWpg,            ///< MPC solve (eq. 9-16), once per major frame
  kWholeBody,      ///< whole-body QP tick (eq. 25-50) + stabilizer
  kBoardWrite,     ///< board.write(q_cmd)
  kTelemetry,      ///< telemetry record copied into the SPSC ring
  kCount
};
inline constexpr int kTaskCount = static_cast<int>(TaskId::kCount);

constexpr int index_of(TaskId id) { return static_cast<int>(id); }

constexpr const char* to_string(TaskId id) {
  switch (id) {
    case TaskId::kBoardRead: return "board_read";
    case TaskId::kEstimation: return "estimation";
    case TaskId::kMode: return "mode";
    case TaskId::kWpg: return "wpg";
    case TaskId::kWholeBody: return "whole_body";
    case TaskId::kBoardWrite: return "board_write";
    case TaskId::kTelemetry: return "telemetry";
    case TaskId::kCount: break;
  }
  return "unknown";
}

/// The tasks that keep running after a safe stop (the board stays read and commanded, the
/// telemetry keeps flowing); every other task is held.
constexpr bool runs_in_safe_stop(TaskId id) {
  return id == TaskId::kBoardRead || id == TaskId::kBoardWrite || id == TaskId::kTelemetry;
}

enum class OverrunPolicy : std::uint8_t {
  kCount,             ///< counted, nothing else (unless repeated/gross -> safe stop, see ExecSettings)
  kKeepPreviousPlan,  ///< the next run of this task is skipped (WPG: previous plan used one more major frame)
  kSafeStop,          ///< any overrun -> safe stop
};

constexpr const char* to_string(OverrunPolicy p) {
  switch (p) {
    case OverrunPolicy::kCount: return "count";
    case OverrunPolicy::kKeepPreviousPlan: return "keep_previous_plan";
    case OverrunPolicy::kSafeStop: return "safe_stop";
  }
  return "unknown";
}

struct TaskSpec {
  TaskId id;
  const char* name;
  core::Nanoseconds budget;    ///< execution-time budget of one run [ns], > 0
  std::uint32_t period_minor;  ///< 1: every minor frame; 20: once per major frame (divides 20)
  std::uint32_t slot;          ///< minor index (0..period-1) in which it runs
  OverrunPolicy policy;
};

/// True when the task runs in the minor frame with this index (0..kMinorPerMajor-1).
constexpr bool scheduled_in(const TaskSpec& t, std::uint32_t minor_index) {
  return t.period_minor != 0 && minor_index % t.period_minor == t.slot;
}

/// The controller's table, in execution order: board read, estimation, mode/FSM, WPG (slot 0 of
/// 20, i.e. the major tick), whole-body, board write, telemetry. Budgets (docs/exec.md): the
/// host's measured p99 times 8-15 for a slower board; their sum in the major tick is 4.7 ms,
/// leaving 0.3 ms of the 5 ms period to the executive and the clock reads.
inline constexpr TaskSpec kControllerFrameTable[] = {
    {TaskId::kBoardRead, "board_read", core::Nanoseconds::from_micros(500), 1, 0, OverrunPolicy::kCount},
    {TaskId::kEstimation, "estimation", core::Nanoseconds::from_micros(200), 1, 0, OverrunPolicy::kCount},
    {TaskId::kMode, "mode", core::Nanoseconds::from_micros(100), 1, 0, OverrunPolicy::kCount},
    {TaskId::kWpg, "wpg", core::Nanoseconds::from_micros(1500), kMinorPerMajor, 0,
     OverrunPolicy::kKeepPreviousPlan},
    {TaskId::kWholeBody, "whole_body", core::Nanoseconds::from_micros(2000), 1, 0, OverrunPolicy::kCount},
    {TaskId::kBoardWrite, "board_write", core::Nanoseconds::from_micros(300), 1, 0, OverrunPolicy::kCount},
    {TaskId::kTelemetry, "telemetry", core::Nanoseconds::from_micros(100), 1, 0, OverrunPolicy::kCount},
};
inline constexpr int kControllerFrameTableSize =
    static_cast<int>(sizeof(kControllerFrameTable) / sizeof(kControllerFrameTable[0]));

}  // namespace cocarry::exec

#pragma once
// Why the executive entered its safe stop (latched: the first reason is kept).
#include <cstdint>

namespace cocarry::exec {

enum class SafeStopReason : std::uint8_t {
  kNone,
  kRepeatedOverrun,  ///< ExecSettings::max_consecutive_overruns consecutive overruns of one task
  kGrossOverrun,     ///< a minor frame longer than gross_overrun_factor x period
  kWatchdog,         ///< no frame completed within watchdog_timeout
  kTaskFault,        ///< a task with policy kSafeStop returned a non-ok Status
  kCommanded,        ///< request_safe_stop (operator, application)
  kTaskOverrun,      ///< a task with policy kSafeStop overran its budget
};

constexpr const char* to_string(SafeStopReason r) {
  switch (r) {
    case SafeStopReason::kNone: return "none";
    case SafeStopReason::kRepeatedOverrun: return "repeated_overrun";
    case SafeStopReason::kGrossOverrun: return "gross_overrun";
    case SafeStopReason::kWatchdog: return "watchdog";
    case SafeStopReason::kTaskFault: return "task_fault";
    case SafeStopReason::kCommanded: return "commanded";
    case SafeStopReason::kTaskOverrun: return "task_overrun";
  }
  return "unknown";
}

}  // namespace cocarry::exec

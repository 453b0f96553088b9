#pragma once
// Status codes instead of exceptions: every fallible firmware call returns one.
#include <cstdint>

namespace cocarry {

enum class Status : std::uint8_t {
  kOk = 0,
  kInvalidInput,      ///< NaN/Inf, l > u, malformed argument
  kCapacityExceeded,  ///< a runtime size above a compile-time capacity
  kOutOfRange,        ///< a value outside its physical range
  kInfeasible,        ///< an optimisation problem has no solution
  kIterationLimit,    ///< a bounded loop reached its cap
  kNumericalFailure,  ///< factorisation broke down, overflow
  kNotReady,          ///< called before initialisation or before data arrived
  kStale,             ///< data older than its timeout
  kCorrupt,           ///< a frame failed its length / CRC / sequence check
  kTimeout,           ///< a deadline passed
  kFault,             ///< a hardware or servo fault
};

/// Short, static, human-readable name (no allocation).
constexpr const char* to_string(Status s) {
  switch (s) {
    case Status::kOk: return "ok";
    case Status::kInvalidInput: return "invalid_input";
    case Status::kCapacityExceeded: return "capacity_exceeded";
    case Status::kOutOfRange: return "out_of_range";
    case Status::kInfeasible: return "infeasible";
    case Status::kIterationLimit: return "iteration_limit";
    case Status::kNumericalFailure: return "numerical_failure";
    case Status::kNotReady: return "not_ready";
    case Status::kStale: return "stale";
    case Status::kCorrupt: return "corrupt";
    case Status::kTimeout: return "timeout";
    case Status::kFault: return "fault";
  }
  return "unknown";
}

[[nodiscard]] constexpr bool ok(Status s) { return s == Status::kOk; }

}  // namespace cocarry

#pragma once
// What the events topic reports (Event.kind) and why a command was refused (Event.code).
#include <cstdint>

namespace cocarry::comm {

enum class EventKind : std::uint8_t {
  kPhaseChanged = 0,   ///< code: app::Phase entered
  kFsmStateChanged,    ///< code: fsm::State entered
  kFault,              ///< code: wbc::TickStatus (a tick status other than ok)
  kCommandAccepted,    ///< validated, in the command ring
  kCommandRejected,    ///< code: Reject
  kCommandApplied,     ///< the tick applied it; code: cocarry::Status of applying it
  kOverflow,           ///< code: 0 telemetry ring, 1 command ring (counts in Timing)
  kCount
};

enum class Reject : std::uint8_t {
  kNone = 0,
  kUnknownKind,       ///< Command.kind not an app::CommandKind
  kUnknownBehaviour,  ///< kMode: behaviour not an app::Behaviour
  kUnknownRole,       ///< kRole: role not an app::CommandRole
  kNotFinite,         ///< a NaN or infinite velocity or parameter value
  kOutOfRange,        ///< a velocity above app::ModeLimits, a parameter outside its range
  kInvalid,           ///< consistent values the controller cannot take (a velocity for a non-leader)
  kWrongSequence,     ///< seq not above the last accepted one (0 included)
  kTooFrequent,       ///< less than the minimum interval after the last accepted command
  kRingFull,          ///< the command ring is full (the tick is not draining it)
  kUnknownParam,      ///< kParam: param not an app::ParamId
  kCount
};

const char* to_string(EventKind k);
const char* to_string(Reject r);

}  // namespace cocarry::comm

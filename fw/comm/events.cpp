#include "fw/comm/events.hpp"

namespace cocarry::comm {

const char* to_string(EventKind k) {
  switch (k) {
    case EventKind::kPhaseChanged: return "phase";
    case EventKind::kFsmStateChanged: return "fsm_state";
    case EventKind::kFault: return "fault";
    case EventKind::kCommandAccepted: return "command_accepted";
    case EventKind::kCommandRejected: return "command_rejected";
    case EventKind::kCommandApplied: return "command_applied";
    case EventKind::kOverflow: return "overflow";
    case EventKind::kCount: break;
  }
  return "?";
}

const char* to_string(Reject r) {
  switch (r) {
    case Reject::kNone: return "none";
    case Reject::kUnknownKind: return "unknown_kind";
    case Reject::kUnknownBehaviour: return "unknown_behaviour";
    case Reject::kUnknownRole: return "unknown_role";
    case Reject::kNotFinite: return "not_finite";
    case Reject::kOutOfRange: return "out_of_range";
    case Reject::kInvalid: return "invalid";
    case Reject::kWrongSequence: return "wrong_sequence";
    case Reject::kTooFrequent: return "too_frequent";
    case Reject::kRingFull: return "ring_full";
    case Reject::kUnknownParam: return "unknown_param";
    case Reject::kCount: break;
  }
  return "?";
}

}  // namespace cocarry::comm

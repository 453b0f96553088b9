#pragma once
// Operator / planner commands into the tick. A non-real-time thread (the DDS bridge) validates a
// command, copies it into the CommandRing; the controller drains the ring at the start of a tick
// (before board.read()) and applies each record as an ordinary request (request_mode,
// carry_request, enter_safe_stop, set_parameter). Plain data, fixed size, no allocation: firmware.
#include <cstdint>

#include "fw/app/mode.hpp"
#include "fw/app/parameters.hpp"
#include "fw/core/spsc_ring.hpp"

namespace cocarry::app {

/// What a command asks for. The wire value (fw/comm's Command.kind) is this enum's value.
enum class CommandKind : std::uint8_t {
  kStart = 0,  ///< carrying FSM: idle -> walk to the object (CarryRequest::kStart)
  kStop,       ///< stand: ModeCommand{kStand, hold kept} (scripted modes only)
  kAbort,      ///< safe stop now (SafeStopReason::kCommanded): the last command is held
  kMode,       ///< a ModeCommand: behaviour, hold, target velocity (scripted modes only)
  kPlace,      ///< carrying FSM: carry -> place
  kReset,      ///< carrying FSM: leave a safe state
  kRole,       ///< carrying FSM: role change (CommandRecord::role)
  kParam,      ///< a run-time parameter update (CommandRecord::param, value; parameters.hpp)
  kCount
};

constexpr const char* to_string(CommandKind k) {
  switch (k) {
    case CommandKind::kStart: return "start";
    case CommandKind::kStop: return "stop";
    case CommandKind::kAbort: return "abort";
    case CommandKind::kMode: return "mode";
    case CommandKind::kPlace: return "place";
    case CommandKind::kReset: return "reset";
    case CommandKind::kRole: return "role";
    case CommandKind::kParam: return "param";
    case CommandKind::kCount: break;
  }
  return "?";
}

/// The carrying role a kRole command selects.
enum class CommandRole : std::uint8_t { kLeader = 0, kFollower = 1, kCount };

struct CommandRecord {
  std::uint64_t sequence = 0;           ///< strictly increasing per source (checked by the bridge)
  CommandKind kind = CommandKind::kStop;
  CommandRole role = CommandRole::kLeader;  ///< kRole
  ModeCommand mode{};                   ///< kMode
  ParamId param = ParamId::kCount;      ///< kParam
  double value = 0.0;                   ///< kParam, in the parameter's unit
};

inline constexpr std::uint32_t kCommandCapacity = 16;  ///< an operator sends a few per second
using CommandRing = core::SpscRing<CommandRecord, kCommandCapacity>;

}  // namespace cocarry::app

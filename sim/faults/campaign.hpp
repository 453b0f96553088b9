#pragma once
// The fault campaign: one row = one fault of the table injected in one carrying scenario at one
// phase (the FSM state seen in telemetry plus an offset); the run ends a few seconds after the
// fault's window. Each row's outcome is a list of checks, from the plant's truth and the
// firmware's telemetry (docs/faults.md "Checks"); reports as Markdown and JSON.
#include <cstdint>
#include <string>
#include <vector>

#include "sim/faults/fault_table.hpp"

namespace cocarry::faults {

/// The partner's interaction-force limits, quasi-static contact of the hand / palm in the style
/// of ISO/TS 15066:2016 Table A.2 (140 N), transient contact twice that (Annex A.3.2's factor).
struct ForceLimits {
  double quasi_static_N = 140.0;
  double transient_N = 280.0;
  double transient_max_s = 0.5;  ///< [s] longest time above the quasi-static limit
};

struct CampaignOptions {
  double settle_s = 3.0;  ///< [s] the run ends this long after the fault's window (or its start, if open-ended)
  double open_window_s = 2.0;  ///< [s] the window of an open-ended fault (a let-go, a dead driver) for the stop
  std::uint64_t seed = 16;
  ForceLimits force;
  std::string log_dir;  ///< non-empty: each row's run log (docs/sim.md's columns) as LOG_DIR/<scenario>_<fault>_<phase>.csv
};

/// Injection offset after the trigger state's entry [s] (the robot is doing that phase's work).
double phase_offset(Phase p);

struct Check {
  std::string name;
  bool pass = false;
  std::string detail;
};

struct RowResult {
  std::string scenario, fault, phase;
  bool applicable = true;
  std::string not_applicable;  ///< why, when not applicable
  bool reached = false;        ///< the trigger state was seen and the fault injected
  double t_inject = -1, t_end = 0;  ///< [s]
  std::vector<Check> checks;
  // figures
  double force_max_N = 0;
  std::string fault_taken;     ///< first FSM fault transition after the injection ("" none)
  std::string fault_from, fault_to;
  std::uint64_t fault_tick = 0;
  std::string states_after;    ///< FSM states entered after the injection: "lift 14.20, carry 15.01"
  double wall_s = 0;
  std::string log_path;        ///< the row's CSV log ("" none asked)
  // A let-go row (plant truth): the partner's vertical force on the object just before it, and
  // how much the stands' force on the object rose (the last second of the row against the injection).
  double partner_share_N = 0, support_gain_N = 0;
  bool pass() const;
};

/// One row. scenario_path: a carrying scenario (controller.carry). A scenario that cannot be
/// loaded gives a row whose first check fails with the loader's message.
RowResult run_row(const std::string& scenario_path, const FaultSpec& f, Phase p, const CampaignOptions& o);

std::string to_markdown(const std::vector<RowResult>& rows, const CampaignOptions& o);
std::string to_json(const std::vector<RowResult>& rows, const CampaignOptions& o);

}  // namespace cocarry::faults

#pragma once
// The scenario catalogue (cocarry-sil list): every *.yaml of a folder, parsed and validated, each
// with the one-line description it must carry.
#include <string>
#include <vector>

namespace cocarry::sim {

struct ScenarioEntry {
  std::string file;         ///< path of the scenario file
  std::string stem;         ///< file name without .yaml (what sim/scenarios/STEM.yaml names)
  std::string description;  ///< its one-line description
  std::string base;         ///< stem of the base scenario of an overlay, "" if none
};

/// Loads every *.yaml of `dir` (not recursive), sorted by file name. Returns false with every
/// problem in `errors` (one line each: a file that does not parse, a scenario without a
/// description, a folder that cannot be read or holds no scenario); `out` then is incomplete.
bool list_scenarios(const std::string& dir, std::vector<ScenarioEntry>& out, std::vector<std::string>& errors);

/// The catalogue as text, one scenario a line: stem, padded, then the description (and
/// "[variant of BASE]" for an overlay).
std::string format_scenario_list(const std::vector<ScenarioEntry>& entries);

}  // namespace cocarry::sim

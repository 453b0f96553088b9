#pragma once
// cocarry-wcet's outputs: wcet.json (every figure) and wcet.md (the report: machine, recordings,
// per-piece statistics warm and cold, budget table, worst-case input classes, per-state figures,
// one histogram plot per piece, drawn by plot_wcet.py from the JSON).
#include <string>

#include "sim/runner/machine_info.hpp"
#include "toolchain/wcet/wcet_data.hpp"

namespace cocarry::wcet {

using sim::Machine;

std::string to_json(const Measurement& m, const Machine& machine);
std::string to_markdown(const Measurement& m, const Machine& machine);

}  // namespace cocarry::wcet

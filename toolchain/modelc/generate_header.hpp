// RuntimeTables -> C++ header with the same records as constexpr tables.
#pragma once

#include <string>

#include "toolchain/modelc/robot_description.hpp"
#include "toolchain/modelc/runtime_tables.hpp"

namespace cocarry::modelc {

/// `source` is a one-line provenance note written in the header comment.
std::string generate_header(const RobotDescription& d, const RuntimeTables& t, const std::string& source);

/// A C++ identifier from a name ("R_HIP_P" -> "kR_HIP_P", "l-foot" -> "kl_foot").
std::string constant_name(const std::string& name);

}  // namespace cocarry::modelc

#pragma once
// The plain-text QP file of cocarry-qp (docs/solvers.md "cocarry-qp"): whitespace-separated
// tokens, '#' starts a comment; n neq m, then H (n x n, row by row), g (n), A (neq x n), b (neq),
// C (m x n), l (m), u (m), xl (n), xu (n). Host only (shared by the tool and its fuzzer).
// Every number is checked: H, g, A, b, C finite; bounds finite or the infinity of their side
// (l, xl: -inf; u, xu: +inf); sizes whole numbers within the command's capacities.
#include <string>

#include "solvers/qp/dense_qp.hpp"

namespace cocarry::qp::cli {

// Host capacities of the command (the firmware picks its own).
constexpr int kMaxN = 200;
constexpr int kMaxEq = 200;
constexpr int kMaxIneq = 1000;
using CliProblem = Problem<double, kMaxN, kMaxEq, kMaxIneq>;
using CliWorkspace = Workspace<double, kMaxN, kMaxEq, kMaxIneq>;
using CliSolution = Solution<double, kMaxN, kMaxEq, kMaxIneq>;

/// Largest QP file read (a full 200 x 200 / 1000-row problem in text is about 6 MB).
constexpr std::size_t kMaxQpFileBytes = std::size_t{32} << 20;

/// Parses the text of a QP file into `p`. False with a message naming the item ("H[2][1]: ...").
bool parse_qp_text(const std::string& text, CliProblem& p, std::string& error);

}  // namespace cocarry::qp::cli

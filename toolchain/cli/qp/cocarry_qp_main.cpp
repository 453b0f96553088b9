// cocarry-qp: host command around the dense QP solver (docs/solvers.md).
//   cocarry-qp solve FILE     solve the plain-text problem in FILE, print JSON on stdout
// Exit status (docs/solvers.md "cocarry-qp"): 0 optimal, 1 solved with another status (infeasible,
// iteration limit, ...: JSON has status and null results), 2 usage, unreadable or malformed file
// (one message naming the file and the item, nothing on stdout).
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "toolchain/cli/qp/qp_file.hpp"
#include "toolchain/common/host_io.hpp"

namespace {

using namespace cocarry::qp;
using namespace cocarry::qp::cli;
namespace hio = cocarry::hostio;

constexpr int kExitOptimal = 0, kExitNotOptimal = 1, kExitUsage = 2;

std::string num(double v) { return hio::json_number(v, "%.12g"); }

template <typename V>
std::string array(const V& v, int count) {
  std::string s = "[";
  for (int i = 0; i < count; ++i) s += (i ? ", " : "") + num(v(i));
  return s + "]";
}

int usage(const std::string& message) {
  if (!message.empty()) std::fprintf(stderr, "cocarry-qp: %s\n", message.c_str());
  std::fprintf(stderr,
               "usage: cocarry-qp solve FILE\n"
               "  FILE: plain text, '#' comments; n neq m, then H (n x n, row by row), g (n),\n"
               "  A (neq x n), b (neq), C (m x n), l (m), u (m), xl (n), xu (n); 'inf' / '-inf'\n"
               "  mark an absent side. Prints JSON (status, objective, x, iterations, KKT residuals).\n"
               "exit status: 0 optimal, 1 another solver status, 2 bad usage or a malformed / unreadable FILE\n");
  return kExitUsage;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage("missing command (solve)");
  if (std::strcmp(argv[1], "solve") != 0) return usage(std::string("unknown command '") + argv[1] + "' (expected solve)");
  if (argc < 3) return usage("solve needs FILE");
  if (argc > 3) return usage(std::string("unexpected argument '") + argv[3] + "'");
  std::string text, err;
  if (!hio::read_text_file(argv[2], text, err, kMaxQpFileBytes)) {
    std::fprintf(stderr, "cocarry-qp: %s\n", err.c_str());
    return kExitUsage;
  }
  auto p = std::make_unique<CliProblem>();
  auto ws = std::make_unique<CliWorkspace>();
  auto sol = std::make_unique<CliSolution>();
  if (!parse_qp_text(text, *p, err)) {
    std::fprintf(stderr, "cocarry-qp: %s: %s\n", argv[2], err.c_str());
    return kExitUsage;
  }
  Settings settings;
  settings.compute_residuals = true;
  Info info;
  const QpStatus st = solve(*p, settings, *ws, *sol, info);
  const bool optimal = st == QpStatus::kOptimal;
  std::printf("{\n  \"status\": %s,\n", hio::json_string(to_string(st)).c_str());
  std::printf("  \"objective\": %s,\n", optimal ? num(info.objective).c_str() : "null");
  std::printf("  \"x\": %s,\n", optimal ? array(sol->x, p->n).c_str() : "null");
  std::printf("  \"y\": %s,\n", optimal ? array(sol->y, p->neq).c_str() : "null");
  std::printf("  \"z\": %s,\n", optimal ? array(sol->z, p->m).c_str() : "null");
  std::printf("  \"w\": %s,\n", optimal ? array(sol->w, p->n).c_str() : "null");
  std::printf("  \"iterations\": %d,\n  \"active_constraints\": %d,\n", info.iterations, info.active_constraints);
  if (optimal) {
    std::printf("  \"kkt\": {\"stationarity\": %s, \"primal\": %s, \"complementarity\": %s}\n",
                num(info.dual_residual).c_str(), num(info.primal_residual).c_str(),
                num(info.complementarity).c_str());
  } else {
    std::printf("  \"kkt\": null\n");
  }
  std::printf("}\n");
  return optimal ? kExitOptimal : kExitNotOptimal;
}

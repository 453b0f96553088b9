// cocarry-qp: host command around the dense QP solver (docs/solvers.md).
//   cocarry-qp solve FILE     solve the plain-text problem in FILE, print JSON on stdout
// Exit code: 0 optimal, 1 solved with another status, 2 usage / read error.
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

#include "solvers/qp/dense_qp.hpp"

namespace {

using namespace cocarry::qp;

// Host capacities of the command (the firmware picks its own).
constexpr int kMaxN = 200;
constexpr int kMaxEq = 200;
constexpr int kMaxIneq = 1000;
using CliProblem = Problem<double, kMaxN, kMaxEq, kMaxIneq>;
using CliWorkspace = Workspace<double, kMaxN, kMaxEq, kMaxIneq>;
using CliSolution = Solution<double, kMaxN, kMaxEq, kMaxIneq>;

/// Whitespace-separated tokens, '#' starts a comment to the end of the line.
class TokenReader {
 public:
  explicit TokenReader(std::istream& in) {
    std::string line;
    while (std::getline(in, line)) {
      const auto hash = line.find('#');
      if (hash != std::string::npos) line.resize(hash);
      std::istringstream ls(line);
      std::string tok;
      while (ls >> tok) tokens_.push_back(tok);
    }
  }
  bool number(double* v, const char* what) {
    if (pos_ >= tokens_.size()) return fail(what, "end of file");
    const std::string& t = tokens_[pos_++];
    char* end = nullptr;
    errno = 0;
    *v = std::strtod(t.c_str(), &end);  // accepts inf, -inf, infinity
    if (end == t.c_str() || *end != '\0') return fail(what, ("not a number: " + t).c_str());
    return true;
  }
  bool integer(int* v, const char* what) {
    double d = 0;
    if (!number(&d, what)) return false;
    if (d != std::floor(d) || d < 0 || d > 1e6) return fail(what, "not a size");
    *v = static_cast<int>(d);
    return true;
  }
  bool at_end() const { return pos_ == tokens_.size(); }
  const std::string& error() const { return error_; }

 private:
  bool fail(const char* what, const char* why) {
    error_ = std::string("reading ") + what + ": " + why;
    return false;
  }
  std::vector<std::string> tokens_;
  std::size_t pos_ = 0;
  std::string error_;
};

bool read_problem(TokenReader& r, CliProblem& p, std::string* err) {
  int n = 0, neq = 0, m = 0;
  if (!r.integer(&n, "n") || !r.integer(&neq, "neq") || !r.integer(&m, "m")) return *err = r.error(), false;
  const cocarry::Status st = p.resize(n, neq, m);
  if (st != cocarry::Status::kOk) {
    *err = std::string("sizes: ") + cocarry::to_string(st) + " (capacity n <= " + std::to_string(kMaxN) +
           ", neq <= " + std::to_string(kMaxEq) + ", m <= " + std::to_string(kMaxIneq) + ")";
    return false;
  }
  double v = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (!r.number(&v, "H")) return *err = r.error(), false;
      p.H(i, j) = v;
    }
  for (int i = 0; i < n; ++i) {
    if (!r.number(&v, "g")) return *err = r.error(), false;
    p.g(i) = v;
  }
  for (int i = 0; i < neq; ++i)
    for (int j = 0; j < n; ++j) {
      if (!r.number(&v, "A")) return *err = r.error(), false;
      p.A(i, j) = v;
    }
  for (int i = 0; i < neq; ++i) {
    if (!r.number(&v, "b")) return *err = r.error(), false;
    p.b(i) = v;
  }
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) {
      if (!r.number(&v, "C")) return *err = r.error(), false;
      p.C(i, j) = v;
    }
  std::vector<double> lo(static_cast<std::size_t>(m)), hi(static_cast<std::size_t>(m));
  for (auto& x : lo)
    if (!r.number(&x, "l")) return *err = r.error(), false;
  for (auto& x : hi)
    if (!r.number(&x, "u")) return *err = r.error(), false;
  for (int i = 0; i < m; ++i) p.set_row_bounds_inf(i, lo[static_cast<std::size_t>(i)], hi[static_cast<std::size_t>(i)]);
  std::vector<double> xl(static_cast<std::size_t>(n)), xu(static_cast<std::size_t>(n));
  for (auto& x : xl)
    if (!r.number(&x, "xl")) return *err = r.error(), false;
  for (auto& x : xu)
    if (!r.number(&x, "xu")) return *err = r.error(), false;
  for (int i = 0; i < n; ++i) p.set_var_bounds_inf(i, xl[static_cast<std::size_t>(i)], xu[static_cast<std::size_t>(i)]);
  if (!r.at_end()) return *err = "trailing data after xu", false;
  return true;
}

std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

template <typename V>
std::string array(const V& v, int count) {
  std::string s = "[";
  for (int i = 0; i < count; ++i) s += (i ? ", " : "") + num(v(i));
  return s + "]";
}

int usage() {
  std::fprintf(stderr,
               "usage: cocarry-qp solve FILE\n"
               "  FILE: plain text, '#' comments; n neq m, then H (n x n, row by row), g (n),\n"
               "  A (neq x n), b (neq), C (m x n), l (m), u (m), xl (n), xu (n); 'inf' / '-inf'\n"
               "  mark an absent side. Prints JSON (status, objective, x, iterations, KKT residuals).\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 || std::strcmp(argv[1], "solve") != 0) return usage();
  std::ifstream in(argv[2]);
  if (!in) {
    std::fprintf(stderr, "cocarry-qp: cannot open %s\n", argv[2]);
    return 2;
  }
  auto p = std::make_unique<CliProblem>();
  auto ws = std::make_unique<CliWorkspace>();
  auto sol = std::make_unique<CliSolution>();
  TokenReader reader(in);
  std::string err;
  if (!read_problem(reader, *p, &err)) {
    std::fprintf(stderr, "cocarry-qp: %s: %s\n", argv[2], err.c_str());
    return 2;
  }
  Settings settings;
  settings.compute_residuals = true;
  Info info;
  const QpStatus st = solve(*p, settings, *ws, *sol, info);
  const bool optimal = st == QpStatus::kOptimal;
  std::printf("{\n  \"status\": \"%s\",\n", to_string(st));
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
  return optimal ? 0 : 1;
}

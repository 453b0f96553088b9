#include "toolchain/cli/qp/qp_file.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <vector>

#include "toolchain/common/host_io.hpp"

namespace cocarry::qp::cli {
namespace {

enum class Side { kFinite, kLower, kUpper };  // which infinity a value may take

/// Whitespace-separated tokens, '#' starts a comment to the end of the line.
class TokenReader {
 public:
  explicit TokenReader(const std::string& text) : t_(text) {}

  bool number(double* v, const std::string& what, Side side = Side::kFinite) {
    std::string tok;
    if (!next(tok)) return fail(what, "missing (end of file)");
    const double inf = std::numeric_limits<double>::infinity();
    if (side == Side::kLower && (tok == "-inf" || tok == "-infinity")) return *v = -inf, true;
    if (side == Side::kUpper && (tok == "inf" || tok == "+inf" || tok == "infinity")) return *v = inf, true;
    std::string why;
    if (!hostio::parse_number(tok, hostio::Range::any(), *v, why)) {
      if (side == Side::kLower) why += " (a lower bound is a finite number or -inf)";
      if (side == Side::kUpper) why += " (an upper bound is a finite number or inf)";
      return fail(what, why);
    }
    return true;
  }
  bool size(int* v, const std::string& what, int max) {
    std::string tok, why;
    if (!next(tok)) return fail(what, "missing (end of file)");
    long long n = 0;
    if (!hostio::parse_integer(tok, 0, max, n, why)) return fail(what, why + " (capacity of cocarry-qp)");
    *v = static_cast<int>(n);
    return true;
  }
  bool at_end() {
    std::string tok;
    return !next(tok);
  }
  const std::string& error() const { return error_; }

 private:
  bool next(std::string& tok) {
    for (;;) {
      while (pos_ < t_.size() && std::isspace(static_cast<unsigned char>(t_[pos_]))) ++pos_;
      if (pos_ < t_.size() && t_[pos_] == '#') {
        while (pos_ < t_.size() && t_[pos_] != '\n') ++pos_;
        continue;
      }
      break;
    }
    if (pos_ >= t_.size()) return false;
    const std::size_t b = pos_;
    while (pos_ < t_.size() && !std::isspace(static_cast<unsigned char>(t_[pos_])) && t_[pos_] != '#') ++pos_;
    tok = t_.substr(b, pos_ - b);
    return true;
  }
  bool fail(const std::string& what, const std::string& why) {
    error_ = what + ": " + why;
    return false;
  }
  const std::string& t_;
  std::size_t pos_ = 0;
  std::string error_;
};

std::string at(const char* name, int i) { return std::string(name) + "[" + std::to_string(i) + "]"; }
std::string at(const char* name, int i, int j) { return at(name, i) + "[" + std::to_string(j) + "]"; }

}  // namespace

bool parse_qp_text(const std::string& text, CliProblem& p, std::string& err) {
  if (text.find('\0') != std::string::npos) return err = "not a text file (contains NUL bytes)", false;
  TokenReader r(text);
  int n = 0, neq = 0, m = 0;
  if (!r.size(&n, "n", kMaxN) || !r.size(&neq, "neq", kMaxEq) || !r.size(&m, "m", kMaxIneq)) return err = r.error(), false;
  if (n < 1) return err = "n: a problem needs at least one variable", false;
  const cocarry::Status st = p.resize(n, neq, m);
  if (st != cocarry::Status::kOk) return err = std::string("sizes: ") + cocarry::to_string(st), false;
  double v = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (!r.number(&v, at("H", i, j))) return err = r.error(), false;
      p.H(i, j) = v;
    }
  for (int i = 0; i < n; ++i) {
    if (!r.number(&v, at("g", i))) return err = r.error(), false;
    p.g(i) = v;
  }
  for (int i = 0; i < neq; ++i)
    for (int j = 0; j < n; ++j) {
      if (!r.number(&v, at("A", i, j))) return err = r.error(), false;
      p.A(i, j) = v;
    }
  for (int i = 0; i < neq; ++i) {
    if (!r.number(&v, at("b", i))) return err = r.error(), false;
    p.b(i) = v;
  }
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) {
      if (!r.number(&v, at("C", i, j))) return err = r.error(), false;
      p.C(i, j) = v;
    }
  std::vector<double> lo(static_cast<std::size_t>(m)), hi(static_cast<std::size_t>(m));
  for (int i = 0; i < m; ++i)
    if (!r.number(&lo[static_cast<std::size_t>(i)], at("l", i), Side::kLower)) return err = r.error(), false;
  for (int i = 0; i < m; ++i)
    if (!r.number(&hi[static_cast<std::size_t>(i)], at("u", i), Side::kUpper)) return err = r.error(), false;
  for (int i = 0; i < m; ++i) p.set_row_bounds_inf(i, lo[static_cast<std::size_t>(i)], hi[static_cast<std::size_t>(i)]);
  std::vector<double> xl(static_cast<std::size_t>(n)), xu(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    if (!r.number(&xl[static_cast<std::size_t>(i)], at("xl", i), Side::kLower)) return err = r.error(), false;
  for (int i = 0; i < n; ++i)
    if (!r.number(&xu[static_cast<std::size_t>(i)], at("xu", i), Side::kUpper)) return err = r.error(), false;
  for (int i = 0; i < n; ++i) p.set_var_bounds_inf(i, xl[static_cast<std::size_t>(i)], xu[static_cast<std::size_t>(i)]);
  if (!r.at_end()) return err = "trailing data after xu (more numbers than n, neq, m call for)", false;
  return true;
}

}  // namespace cocarry::qp::cli

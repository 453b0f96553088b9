// libFuzzer target for cocarry-qp's file reader (toolchain/cli/qp/qp_file.cpp): any bytes either
// parse into a problem whose data are finite (bounds: finite or the infinity of their side) or
// give an error message. Crashes, sanitizer reports and violated properties abort.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>

#include "toolchain/cli/qp/qp_file.hpp"

using namespace cocarry::qp::cli;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static auto p = std::make_unique<CliProblem>();
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string error;
  if (!parse_qp_text(text, *p, error)) {
    if (error.empty()) std::abort();
    return 0;
  }
  const int n = p->n, neq = p->neq, m = p->m;
  if (n < 1 || n > kMaxN || neq < 0 || neq > kMaxEq || m < 0 || m > kMaxIneq) std::abort();
  if (!p->H.topLeftCorner(n, n).allFinite() || !p->g.head(n).allFinite()) std::abort();
  if (!p->A.topLeftCorner(neq, n).allFinite() || !p->b.head(neq).allFinite()) std::abort();
  if (!p->C.topLeftCorner(m, n).allFinite()) std::abort();
  if (!p->l.head(m).allFinite() || !p->u.head(m).allFinite()) std::abort();    // absent sides are stored as 0
  if (!p->xl.head(n).allFinite() || !p->xu.head(n).allFinite()) std::abort();
  return 0;
}

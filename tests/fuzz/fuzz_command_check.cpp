// libFuzzer target for the bridge's command validator (fw/comm/command_check.cpp): the input is a
// stream of commands as the bridge would take them off DDS, each field from raw bytes (doubles
// from their bit patterns: NaN, inf, subnormals), each with a clock step. Properties, checked on
// every command (a violation aborts):
//  - an accepted command's record holds finite velocities within the limits, a known parameter
//    with a finite value in its range, a known kind, and (not abort) a sequence above every
//    earlier accepted one;
//  - a refused command has a reason and leaves the validator's sequence where it was;
//  - an abort is never refused (a safety stop).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "cocarry.h"
#include "fw/app/parameters.hpp"
#include "fw/comm/command_check.hpp"

using namespace cocarry;

namespace {

struct Bytes {
  const std::uint8_t* p;
  std::size_t n;
  template <class T>
  T take() {
    T v{};
    const std::size_t k = n < sizeof v ? n : sizeof v;
    std::memcpy(&v, p, k);
    p += k;
    n -= k;
    return v;
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const app::ModeLimits limits{};
  comm::CommandCheck check(limits, comm::CommandCheck::kDefaultMinIntervalNs);
  Bytes in{data, size};
  std::int64_t now = 0;
  while (in.n > 0) {
    cocarry_comm_Command c{};
    c.seq = in.take<std::uint64_t>();
    c.kind = in.take<std::uint8_t>();
    c.behaviour = in.take<std::uint8_t>();
    c.hold = (in.take<std::uint8_t>() & 1u) != 0;
    c.vx = in.take<double>();
    c.vy = in.take<double>();
    c.yaw_rate = in.take<double>();
    c.role = in.take<std::uint8_t>();
    c.param = in.take<std::uint8_t>();
    c.value = in.take<double>();
    now += static_cast<std::int64_t>(in.take<std::uint32_t>());  // up to 4.3 s per step
    const std::uint64_t before = check.last_sequence();
    const comm::CheckResult r = check.check(c, now);
    if (r.reject != comm::Reject::kNone) {
      if (r.reason.empty() || check.last_sequence() != before) std::abort();
      if (c.kind == static_cast<std::uint8_t>(app::CommandKind::kAbort)) std::abort();
      continue;
    }
    const app::CommandRecord& rec = r.record;
    if (static_cast<int>(rec.kind) >= static_cast<int>(app::CommandKind::kCount)) std::abort();
    if (rec.kind == app::CommandKind::kMode) {
      const app::ModeCommand& m = rec.mode;
      if (!std::isfinite(m.vx) || !std::isfinite(m.vy) || !std::isfinite(m.yaw_rate)) std::abort();
      if (std::abs(m.vx) > limits.max_speed || std::abs(m.vy) > limits.max_speed ||
          std::abs(m.yaw_rate) > limits.max_yaw_rate) {
        std::abort();
      }
    }
    if (rec.kind == app::CommandKind::kParam) {  // the parameter table's range, read here directly
      if (!app::valid_param(c.param)) std::abort();
      const app::ParamSpec& p = app::param_spec(rec.param);
      if (!std::isfinite(rec.value) || rec.value < p.min || rec.value > p.max || rec.value != c.value) std::abort();
    }
    if (rec.kind != app::CommandKind::kAbort && (rec.sequence <= before || check.last_sequence() != rec.sequence)) {
      std::abort();
    }
  }
  return 0;
}

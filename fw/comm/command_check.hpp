#pragma once
// Validation of a command sample before it may enter the command ring (the bridge thread).
// Checks, in order: the kind, the kind's own fields (enum values, finite, app::ModeLimits, a
// parameter's id and range: app::kParamSpecs), the
// sequence (strictly above the last accepted one), the rate (a minimum interval between accepted
// commands). kAbort skips the sequence and rate checks: a safety stop is never refused.
#include <cstdint>
#include <string>

#include "fw/app/command.hpp"
#include "fw/app/mode.hpp"
#include "fw/comm/events.hpp"

struct cocarry_comm_Command;

namespace cocarry::comm {

struct CheckResult {
  Reject reject = Reject::kNone;
  std::string reason;          ///< for the events topic (empty when accepted)
  app::CommandRecord record{};  ///< valid when reject == kNone
};

class CommandCheck {
 public:
  static constexpr std::int64_t kDefaultMinIntervalNs = 20'000'000;  ///< [ns] at most 50 commands/s

  explicit CommandCheck(app::ModeLimits limits = {}, std::int64_t min_interval_ns = kDefaultMinIntervalNs)
      : limits_(limits), min_interval_ns_(min_interval_ns) {}

  /// now_ns: the bridge's monotonic clock. An accepted command updates the sequence and the rate
  /// state; a rejected one changes nothing.
  CheckResult check(const cocarry_comm_Command& c, std::int64_t now_ns);

  std::uint64_t last_sequence() const { return last_seq_; }

 private:
  app::ModeLimits limits_;
  std::int64_t min_interval_ns_;
  std::uint64_t last_seq_ = 0;
  std::int64_t last_accept_ns_ = 0;
  bool any_accepted_ = false;
};

}  // namespace cocarry::comm

#include "fw/comm/command_check.hpp"

#include <cmath>
#include <cstdio>

#include "cocarry.h"

namespace cocarry::comm {
namespace {

CheckResult refuse(Reject r, std::string why) {
  CheckResult out;
  out.reject = r;
  out.reason = std::string(to_string(r)) + ": " + why;
  return out;
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

}  // namespace

CheckResult CommandCheck::check(const cocarry_comm_Command& c, std::int64_t now_ns) {
  if (c.kind >= static_cast<std::uint8_t>(app::CommandKind::kCount)) {
    return refuse(Reject::kUnknownKind, "kind " + std::to_string(c.kind));
  }
  CheckResult out;
  app::CommandRecord& r = out.record;
  r.sequence = c.seq;
  r.kind = static_cast<app::CommandKind>(c.kind);
  if (r.kind == app::CommandKind::kMode) {
    if (c.behaviour >= static_cast<std::uint8_t>(app::Behaviour::kCount)) {
      return refuse(Reject::kUnknownBehaviour, "behaviour " + std::to_string(c.behaviour));
    }
    r.mode = app::ModeCommand{static_cast<app::Behaviour>(c.behaviour), c.hold, c.vx, c.vy, c.yaw_rate};
    if (!std::isfinite(c.vx) || !std::isfinite(c.vy) || !std::isfinite(c.yaw_rate)) {
      return refuse(Reject::kNotFinite, "vx " + num(c.vx) + " vy " + num(c.vy) + " yaw_rate " + num(c.yaw_rate));
    }
    const Status s = limits_.check(r.mode);
    if (s == Status::kOutOfRange) {
      return refuse(Reject::kOutOfRange, "vx " + num(c.vx) + " vy " + num(c.vy) + " yaw_rate " + num(c.yaw_rate) +
                                             " (limits " + num(limits_.max_speed) + " m/s, " +
                                             num(limits_.max_yaw_rate) + " rad/s)");
    }
    if (!ok(s)) return refuse(Reject::kInvalid, "a velocity is for the leader only");
  } else if (r.kind == app::CommandKind::kRole) {
    if (c.role >= static_cast<std::uint8_t>(app::CommandRole::kCount)) {
      return refuse(Reject::kUnknownRole, "role " + std::to_string(c.role));
    }
    r.role = static_cast<app::CommandRole>(c.role);
  } else if (r.kind == app::CommandKind::kParam) {
    if (!app::valid_param(c.param)) return refuse(Reject::kUnknownParam, "param " + std::to_string(c.param));
    r.param = static_cast<app::ParamId>(c.param);
    r.value = c.value;
    const app::ParamSpec& p = app::param_spec(r.param);
    const Status s = app::check_param(r.param, c.value);
    if (s == Status::kInvalidInput && !std::isfinite(c.value)) {
      return refuse(Reject::kNotFinite, std::string(p.name) + " " + num(c.value));
    }
    if (s == Status::kInvalidInput) return refuse(Reject::kInvalid, std::string(p.name) + " " + num(c.value) + " (a whole number)");
    if (!ok(s)) {
      return refuse(Reject::kOutOfRange, std::string(p.name) + " " + num(c.value) + " (range " + num(p.min) + " .. " +
                                             num(p.max) + " " + p.unit + ")");
    }
  }
  if (r.kind != app::CommandKind::kAbort) {
    if (c.seq == 0 || c.seq <= last_seq_) {
      return refuse(Reject::kWrongSequence, "seq " + std::to_string(c.seq) + " after " + std::to_string(last_seq_));
    }
    if (any_accepted_ && now_ns - last_accept_ns_ < min_interval_ns_) {
      return refuse(Reject::kTooFrequent, std::to_string((now_ns - last_accept_ns_) / 1000) + " us after the last, minimum " +
                                              std::to_string(min_interval_ns_ / 1000) + " us");
    }
    last_seq_ = c.seq;
    last_accept_ns_ = now_ns;
    any_accepted_ = true;
  }
  return out;
}

}  // namespace cocarry::comm

#include "fw/comm/ctl/args.hpp"

#include <cstdlib>

#include "fw/app/command.hpp"

namespace cocarry::ctl {
namespace {

bool number(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);  // nan / inf are numbers here: the bridge judges them
  return end != nullptr && *end == '\0';
}

bool integer(const std::string& s, unsigned long long& out) {
  if (s.empty() || s[0] == '-') return false;
  char* end = nullptr;
  out = std::strtoull(s.c_str(), &end, 10);
  return end != nullptr && *end == '\0';
}

std::uint8_t kind(app::CommandKind k) { return static_cast<std::uint8_t>(k); }

}  // namespace

const char* usage() {
  return "usage: cocarry-ctl [--domain N] [--interface NAME|ADDR] [--peer ADDR]... VERB ...\n"
         "  echo TOPIC [--count N] [--seconds S]   TOPIC: robot_state controller_state timing events\n"
         "  send start|stop|abort|place|reset [--seq N]\n"
         "  send role leader|follower [--seq N]\n"
         "  send mode stand|lead|follow [--hold] [--vx V] [--vy V] [--yaw-rate W] [--seq N]\n"
         "  send param NAME VALUE [--seq N]        NAME: follow_damping_x|y follow_stiffness_x|y\n"
         "                                         zmp_margin_x|y max_speed max_yaw_rate dcm_gain zmp_gain\n"
         "  stats [--seconds S]                     rates, latency, lost samples, task timing\n"
         "defaults: domain 0 (or COCARRY_DDS_DOMAIN), interface lo, peer 127.0.0.1, no multicast\n"
         "DDS Security: COCARRY_DDS_SECURITY=<folder> COCARRY_DDS_IDENTITY=<name> (docs/comm.md)\n";
}

bool parse(const std::vector<std::string>& a, Args& out, std::string& error) {
  std::string why;
  if (!ok(comm::config_from_env(out.domain, &why))) {
    error = why;
    return false;
  }
  bool peers_given = false;
  std::size_t i = 0;
  const auto value = [&](const char* flag, std::string& v) {
    if (i + 1 >= a.size()) {
      error = std::string(flag) + " needs a value";
      return false;
    }
    v = a[++i];
    return true;
  };
  std::string v;
  for (; i < a.size() && a[i].rfind("--", 0) == 0; ++i) {
    if (a[i] == "--domain") {
      unsigned long long d = 0;
      if (!value("--domain", v) || !integer(v, d) || d > 232) {
        if (error.empty()) error = "--domain: '" + v + "' is not 0..232";
        return false;
      }
      out.domain.domain = static_cast<std::uint32_t>(d);
    } else if (a[i] == "--interface") {
      if (!value("--interface", v)) return false;
      out.domain.interface = v;
    } else if (a[i] == "--peer") {
      if (!value("--peer", v)) return false;
      if (!peers_given) out.domain.peers.clear();
      peers_given = true;
      out.domain.peers.push_back(v);
    } else if (a[i] == "--help") {
      out.verb = Verb::kHelp;
      return true;
    } else {
      error = "unknown option " + a[i];
      return false;
    }
  }
  if (!ok(out.domain.validate(&why))) {
    error = why;
    return false;
  }
  if (i >= a.size()) {
    error = "no verb";
    return false;
  }
  const std::string verb = a[i++];
  cocarry_comm_Command& c = out.command;
  if (verb == "echo") {
    out.verb = Verb::kEcho;
    if (i >= a.size()) {
      error = "echo needs a topic";
      return false;
    }
    out.topic = a[i++];
    if (out.topic != "robot_state" && out.topic != "controller_state" && out.topic != "timing" && out.topic != "events") {
      error = "unknown topic " + out.topic;
      return false;
    }
  } else if (verb == "send") {
    out.verb = Verb::kSend;
    if (i >= a.size()) {
      error = "send needs a command";
      return false;
    }
    const std::string what = a[i++];
    if (what == "start") c.kind = kind(app::CommandKind::kStart);
    else if (what == "stop") c.kind = kind(app::CommandKind::kStop);
    else if (what == "abort") c.kind = kind(app::CommandKind::kAbort);
    else if (what == "place") c.kind = kind(app::CommandKind::kPlace);
    else if (what == "reset") c.kind = kind(app::CommandKind::kReset);
    else if (what == "param") {
      if (i + 1 >= a.size()) {
        error = "param needs a name and a value";
        return false;
      }
      app::ParamId id{};
      if (!app::param_from_name(a[i].c_str(), id)) {
        error = "unknown param " + a[i];
        return false;
      }
      double x = 0;
      if (!number(a[i + 1], x)) {
        error = "param " + a[i] + ": '" + a[i + 1] + "' is not a number";
        return false;
      }
      i += 2;
      c.kind = kind(app::CommandKind::kParam);
      c.param = static_cast<std::uint8_t>(id);
      c.value = x;
    } else if (what == "role" || what == "mode") {
      if (i >= a.size()) {
        error = what + " needs a value";
        return false;
      }
      const std::string x = a[i++];
      if (what == "role") {
        c.kind = kind(app::CommandKind::kRole);
        if (x == "leader") c.role = static_cast<std::uint8_t>(app::CommandRole::kLeader);
        else if (x == "follower") c.role = static_cast<std::uint8_t>(app::CommandRole::kFollower);
        else {
          error = "role: leader or follower, not " + x;
          return false;
        }
      } else {
        c.kind = kind(app::CommandKind::kMode);
        if (x == "stand") c.behaviour = static_cast<std::uint8_t>(app::Behaviour::kStand);
        else if (x == "lead") c.behaviour = static_cast<std::uint8_t>(app::Behaviour::kLead);
        else if (x == "follow") c.behaviour = static_cast<std::uint8_t>(app::Behaviour::kFollow);
        else {
          error = "mode: stand, lead or follow, not " + x;
          return false;
        }
      }
    } else {
      error = "unknown command " + what;
      return false;
    }
  } else if (verb == "stats") {
    out.verb = Verb::kStats;
  } else {
    error = "unknown verb " + verb;
    return false;
  }
  // The verb's options.
  for (; i < a.size(); ++i) {
    const std::string& f = a[i];
    double d = 0;
    unsigned long long n = 0;
    const bool is_mode = out.verb == Verb::kSend && c.kind == kind(app::CommandKind::kMode);
    if (f == "--seconds" && out.verb != Verb::kSend) {
      if (!value("--seconds", v) || !number(v, d) || !(d > 0 && d <= 3600)) {
        if (error.empty()) error = "--seconds: '" + v + "' is not in (0, 3600]";
        return false;
      }
      out.seconds = d;
    } else if (f == "--count" && out.verb == Verb::kEcho) {
      if (!value("--count", v) || !integer(v, n) || n > 1000000) {
        if (error.empty()) error = "--count: '" + v + "' is not 0..1000000";
        return false;
      }
      out.count = static_cast<int>(n);
    } else if (f == "--seq" && out.verb == Verb::kSend) {
      if (!value("--seq", v) || !integer(v, n)) {
        if (error.empty()) error = "--seq: '" + v + "' is not an unsigned integer";
        return false;
      }
      c.seq = n;
      out.seq_given = true;
    } else if (f == "--hold" && is_mode) {
      c.hold = true;
    } else if ((f == "--vx" || f == "--vy" || f == "--yaw-rate") && is_mode) {
      if (!value(f.c_str(), v) || !number(v, d)) {
        if (error.empty()) error = f + ": '" + v + "' is not a number";
        return false;
      }
      (f == "--vx" ? c.vx : f == "--vy" ? c.vy : c.yaw_rate) = d;
    } else {
      error = "unexpected argument " + f;
      return false;
    }
  }
  return true;
}

}  // namespace cocarry::ctl

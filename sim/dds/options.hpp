#pragma once
// Command-line options shared by cocarry-plant and cocarry-fw: --domain / --interface / --peer
// (as cocarry-ctl; COCARRY_DDS_* in the environment), --seconds, and the tool's own flags.
#include <cstdlib>
#include <string>
#include <vector>

#include "fw/comm/domain.hpp"

namespace cocarry::silrun {

struct Options {
  comm::DomainConfig domain{};
  double seconds = 3.0;          ///< simulated time to run
  double ramp = 1.0;             ///< cocarry-fw: the start-up ramp [s]
  std::string out;               ///< cocarry-fw: per-tick CSV of the telemetry
  bool bridge = false;           ///< cocarry-fw: publish the telemetry (fw/comm bridge) instead of --out
  double peer_timeout = 10.0;    ///< [s] waiting for the other process
  std::string scenario;          ///< a scenario file (sim/scenarios): both sides read it
  bool seconds_given = false;    ///< else a scenario's duration
  bool ramp_given = false;       ///< else a scenario's controller.ramp_time
};

/// false with `error` on an unknown or malformed argument. `fw`: the firmware's flags allowed.
inline bool parse_options(int argc, char** argv, bool fw, Options& o, std::string& error) {
  if (!ok(comm::config_from_env(o.domain, &error))) return false;
  bool peers = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    const auto number = [&](double lo, double hi, double& v) {
      if (!has_value) return false;
      char* end = nullptr;
      v = std::strtod(argv[++i], &end);
      return end != nullptr && *end == '\0' && v >= lo && v <= hi;
    };
    double v = 0;
    if (a == "--domain" && number(0, 232, v) && v == static_cast<double>(static_cast<unsigned>(v))) {
      o.domain.domain = static_cast<std::uint32_t>(v);
    } else if (a == "--interface" && has_value) {
      o.domain.interface = argv[++i];
    } else if (a == "--peer" && has_value) {
      if (!peers) o.domain.peers.clear();
      peers = true;
      o.domain.peers.push_back(argv[++i]);
    } else if (a == "--seconds" && number(0.005, 3600, v)) {
      o.seconds = v;
      o.seconds_given = true;
    } else if (a == "--scenario" && has_value) {
      o.scenario = argv[++i];
    } else if (a == "--peer-timeout" && number(0.1, 600, v)) {
      o.peer_timeout = v;
    } else if (fw && a == "--ramp" && number(0, 60, v)) {
      o.ramp = v;
      o.ramp_given = true;
    } else if (fw && a == "--out" && has_value) {
      o.out = argv[++i];
    } else if (fw && a == "--bridge") {
      o.bridge = true;
    } else {
      error = "bad argument '" + a + "'";
      return false;
    }
  }
  return ok(o.domain.validate(&error));
}

}  // namespace cocarry::silrun

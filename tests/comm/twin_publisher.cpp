// Test helper process: a bridge publishing a known telemetry pattern (test_ros2_twin reads it
// with its own ROS 2 types). Domain from COCARRY_DDS_DOMAIN; runs argv[1] seconds (default 5).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "fw/comm/bridge.hpp"
#include "tests/comm/twin_pattern.hpp"

using namespace cocarry;

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 5.0;
  comm::DomainConfig cfg;
  std::string why;
  if (!ok(comm::config_from_env(cfg, &why))) {
    std::fprintf(stderr, "twin_publisher: %s\n", why.c_str());
    return 2;
  }
  static app::TelemetryRing telemetry;
  static app::CommandRing commands;
  comm::BridgeSettings s;
  s.twin_decimation = 1;
  comm::Bridge bridge(telemetry, commands, nullptr, s);
  if (!ok(bridge.open(cfg, &why))) {
    std::fprintf(stderr, "twin_publisher: %s\n", why.c_str());
    return 1;
  }
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  for (std::uint64_t t = 1; std::chrono::steady_clock::now() < end; ++t) {
    app::TelemetryRecord r;
    cocarry::testing::fill_twin_pattern(r, t);
    (void)telemetry.push(r);
    bridge.poll_once();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return 0;
}

// Test helper: a Runner for a shipped scenario (sim/scenarios/), optionally with a perturbed
// object mass (each statics check also runs with a heavier object, so it cannot hold by a tuned constant). Failures are reported as test failures.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "sim/runner/runner.hpp"

namespace cocarry::sim {

/// `mass` > 0 replaces the scenario's object mass [kg].
inline std::unique_ptr<Runner> load_scenario_runner(const std::string& file, double mass) {
  Scenario sc;
  std::string err;
  EXPECT_TRUE(load_scenario(std::string(COCARRY_SIM_SCENARIO_DIR) + "/" + file, sc, err)) << err;
  if (mass > 0) sc.object.mass = mass;
  auto r = Runner::create(sc, err);
  EXPECT_TRUE(r) << err;
  return r;
}

}  // namespace cocarry::sim

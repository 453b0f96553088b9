// Scenario files: every shipped scenario parses; malformed files name the key and the line.
#include <gtest/gtest.h>

#include <filesystem>

#include "sim/runner/scenario.hpp"

using namespace cocarry::sim;

TEST(SimScenario, ShippedScenariosParse) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(COCARRY_SIM_SCENARIO_DIR)) {
    if (e.path().extension() != ".yaml") continue;
    Scenario s;
    std::string err;
    EXPECT_TRUE(load_scenario(e.path().string(), s, err)) << err;
    EXPECT_GT(s.duration, 0.0);
    ++n;
  }
  EXPECT_GE(n, 4);
}

TEST(SimScenario, ReadsValues) {
  Scenario s;
  std::string err;
  ASSERT_TRUE(parse_scenario("duration: 20\nobject:\n  kind: stretcher\n  mass: 12\n  grasp: {type: hands}\n"
                             "human:\n  behaviour: leader\n  speed: 0.1\n  pauses: [[13, 15]]\n",
                             "t.yaml", s, err))
      << err;
  EXPECT_EQ(s.duration, 20.0);
  EXPECT_EQ(s.object.kind, ObjectKind::kStretcher);
  EXPECT_EQ(s.object.mass, 12.0);
  EXPECT_EQ(s.grasp, GraspType::kHands);
  EXPECT_EQ(s.human.behaviour, HumanBehaviour::kLeader);
  ASSERT_EQ(s.human.pauses.size(), 1u);
  EXPECT_EQ(s.human.pauses[0].t1, 15.0);
  EXPECT_DOUBLE_EQ(s.object.size.x(), 2.0);  // SCENARIOS.md default kept
}

namespace {
std::string error_of(const std::string& yaml) {
  Scenario s;
  std::string err;
  EXPECT_FALSE(parse_scenario(yaml, "bad.yaml", s, err)) << yaml;
  return err;
}
}  // namespace

TEST(SimScenario, ErrorsNameKeyAndLine) {
  EXPECT_EQ(error_of("duration: 5\nrobot:\n  postur: {}\n"), "bad.yaml:3: unknown key 'robot.postur'");
  EXPECT_EQ(error_of("duration: 5\nobject:\n  kind: box\n  mass: heavy\n"),
            "bad.yaml:4: key 'object.mass': expected a number, got 'heavy'");
  EXPECT_EQ(error_of("name: x\n"), "bad.yaml:1: missing key 'duration'");
  EXPECT_EQ(error_of("duration: 5\nobject:\n  kind: sofa\n"),
            "bad.yaml:3: key 'object.kind': unknown object 'sofa' (box, stretcher, bucket, pipe, table)");
  EXPECT_EQ(error_of("duration: -1\n"), "bad.yaml:1: key 'duration': must be in (0, 3600], got -1");
  EXPECT_EQ(error_of("duration: 5\nhuman:\n  behaviour: leader\n"), "bad.yaml:3: 'human' needs an 'object' to hold");
  EXPECT_EQ(error_of("duration: 5\nplant:\n  noise:\n    seed: 1.5\n"), "bad.yaml:4: key 'plant.noise.seed': expected an integer");
  EXPECT_NE(error_of("duration: [1, 2\n").find("YAML syntax error"), std::string::npos);
}

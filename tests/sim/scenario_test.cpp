// Scenario files: every shipped scenario parses; malformed files name the key and the line.
#include <gtest/gtest.h>

#include <filesystem>

#include <cmath>
#include <cstdio>
#include <unistd.h>

#include "sim/runner/runner.hpp"
#include "sim/runner/scenario.hpp"
#include "sim/runner/scenario_list.hpp"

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

// cocarry-sil list: every shipped scenario carries its one-line description (a scenario without
// one is an error here, not a blank line in the catalogue).
TEST(SimScenario, EveryShippedScenarioDescribesItself) {
  std::vector<ScenarioEntry> entries;
  std::vector<std::string> errors;
  EXPECT_TRUE(list_scenarios(COCARRY_SIM_SCENARIO_DIR, entries, errors));
  for (const auto& e : errors) ADD_FAILURE() << e;
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(COCARRY_SIM_SCENARIO_DIR))
    files += e.path().extension() == ".yaml";
  EXPECT_EQ(entries.size(), files);
  const std::string text = format_scenario_list(entries);
  std::size_t lines = 0;
  for (char c : text) lines += c == '\n';
  EXPECT_EQ(lines, files);
  for (const auto& e : entries) {
    EXPECT_FALSE(e.description.empty()) << e.file;
    EXPECT_NE(text.find(e.stem), std::string::npos) << e.stem;
  }
}

namespace {
struct TempDir {
  std::filesystem::path path;
  TempDir() : path(std::filesystem::temp_directory_path() / ("cocarry_overlay_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  std::string write(const std::string& name, const std::string& text) const {
    const std::string p = (path / name).string();
    std::FILE* f = std::fopen(p.c_str(), "w");
    if (f) {
      std::fputs(text.c_str(), f);
      std::fclose(f);
    }
    return p;
  }
};
}  // namespace

// base: FILE: the overlay's mappings merge key by key into the base's, its other values (numbers,
// lists) replace the base's whole; the base's name and description are not inherited.
TEST(SimScenario, OverlayMergesMappingsAndReplacesValuesAndLists) {
  TempDir d;
  d.write("base.yaml",
          "name: base\ndescription: the base\nduration: 20\nobject:\n  kind: stretcher\n  mass: 8\n"
          "  grasp: {type: hands}\nhuman:\n  behaviour: leader\n  speed: 0.1\n  pauses: [[8, 10], [26, 1000]]\n");
  const std::string over = d.write("heavy.yaml", "description: heavier\nbase: base.yaml\nobject: {mass: 12}\n"
                                                 "human: {pauses: [[4, 7]]}\n");
  Scenario s;
  std::string err;
  ASSERT_TRUE(load_scenario(over, s, err)) << err;
  EXPECT_EQ(s.object.mass, 12.0);
  EXPECT_EQ(s.object.kind, ObjectKind::kStretcher);  // kept from the base
  EXPECT_EQ(s.grasp, GraspType::kHands);
  EXPECT_EQ(s.duration, 20.0);
  EXPECT_EQ(s.human.speed, 0.1);
  ASSERT_EQ(s.human.pauses.size(), 1u);  // the list replaced, not appended to
  EXPECT_EQ(s.human.pauses[0].t0, 4.0);
  EXPECT_EQ(s.human.pauses[0].t1, 7.0);
  EXPECT_EQ(s.description, "heavier");
  EXPECT_EQ(s.name, "heavy.yaml");  // the file's, not the base's
  EXPECT_EQ(s.base, (d.path / "base.yaml").string());
  // An overlay of an overlay: the chain applies in order.
  const std::string fast = d.write("fast.yaml", "description: faster\nbase: heavy.yaml\nhuman: {speed: 0.12}\n");
  ASSERT_TRUE(load_scenario(fast, s, err)) << err;
  EXPECT_EQ(s.object.mass, 12.0);
  EXPECT_EQ(s.human.speed, 0.12);
  EXPECT_EQ(s.human.pauses.size(), 1u);
  // The overlay's own errors name its file and line; a base's, the base's.
  const std::string bad = d.write("bad.yaml", "description: x\nbase: base.yaml\nobject: {mass: -1}\n");
  EXPECT_FALSE(load_scenario(bad, s, err));
  EXPECT_EQ(err, bad + ":3: key 'object.mass': must be in (0, 1000], got -1");
  d.write("broken.yaml", "duration: 5\nrobot:\n  postur: {}\n");
  const std::string on_broken = d.write("on_broken.yaml", "base: broken.yaml\n");
  EXPECT_FALSE(load_scenario(on_broken, s, err));
  EXPECT_EQ(err, on_broken + ":1: key 'base': " + (d.path / "broken.yaml").string() + ":3: unknown key 'robot.postur'");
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
  EXPECT_DOUBLE_EQ(s.object.size.x(), 2.0);  // the stretcher's default length kept (docs/sim.md)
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

// Issue #15: the loader refuses what used to run as nonsense (each line names key and line).
TEST(SimScenario, RefusesNonFiniteOutOfRangeDuplicateAndIgnoredKeys) {
  EXPECT_EQ(error_of("duration: 2\ncontroller:\n  kind: posture_hold\n  target: {R_KNEE: .nan}\n"),
            "bad.yaml:4: key 'controller.target.R_KNEE': expected a finite number, got '.nan'");
  EXPECT_EQ(error_of("duration: .inf\n"), "bad.yaml:1: key 'duration': expected a finite number, got '.inf'");
  EXPECT_EQ(error_of("duration: 1e300\n"), "bad.yaml:1: key 'duration': must be in (0, 3600], got 1e300");
  EXPECT_EQ(error_of("duration: 2\nobject:\n  kind: box\n  size: [0.3, -0.4, 0.3]\n"),
            "bad.yaml:4: key 'object.size': must be in (0, 10], got -0.4");
  EXPECT_EQ(error_of("duration: 2\nplant:\n  collision_shapes: spheres\n"),
            "bad.yaml:3: key 'plant.collision_shapes': expected one of boxes, hulls, got 'spheres'");
  EXPECT_EQ(error_of("duration: 2\nduration: 3\n"), "bad.yaml:2: duplicate key 'duration' (first on line 1)");
  EXPECT_EQ(error_of("duration: 2\ncontroller:\n  kind: posture_hold\n  tuning: {dcm_gain: 1}\n"),
            "bad.yaml:4: key 'controller.tuning': only read with controller.kind firmware (this scenario runs posture_hold)");
  EXPECT_EQ(error_of("duration: 2\ncontroller:\n  kind: firmware\n  tuning: {dcm_gain: .nan}\n"),
            "bad.yaml:4: key 'controller.tuning.dcm_gain': expected a finite number, got '.nan'");
  EXPECT_EQ(error_of("duration: 2\ncontroller: {kind: posture_hold}\nguard: {cop_margin: .nan}\n"),
            "bad.yaml:3: key 'guard.cop_margin': expected a finite number, got '.nan'");
  EXPECT_EQ(error_of("duration: 2\nlog: {every_ticks: 1e300}\n"),
            "bad.yaml:2: key 'log.every_ticks': must be in [1, 1000000], got 1e300");
  EXPECT_EQ(error_of(""), "bad.yaml:1: empty scenario (no keys; 'duration' is required)");
  // A carrying case the firmware cannot do is refused with the firmware's reason.
  EXPECT_EQ(error_of("duration: 2\ncontroller:\n  kind: firmware\n  carry:\n    case: pipe_side\n"),
            std::string("bad.yaml:5: controller.carry: the firmware refuses this carry (invalid_input: ") +
                cocarry::app::refusal(cocarry::fsm::default_task(cocarry::fsm::CaseId::kPipeSide)) + ")");
}

TEST(SimScenario, DirectoryIsNamedAsSuch) {
  Scenario s;
  std::string err;
  EXPECT_FALSE(load_scenario(COCARRY_SIM_SCENARIO_DIR, s, err));
  EXPECT_EQ(err, std::string(COCARRY_SIM_SCENARIO_DIR) + ": is a directory, expected a file");
}

// Whatever the scenario's name or the run's figures, summary.json is valid JSON.
TEST(SimScenario, SummaryJsonEscapesStringsAndWritesNonFiniteAsNull) {
  Scenario sc;
  std::string err;
  ASSERT_TRUE(parse_scenario("name: 'say \"hi\"\\\\ now'\nduration: 1\n", "q.yaml", sc, err)) << err;
  RunSummary s;
  s.scenario = sc.name + "\n\x01";
  s.controller = "posture_hold";
  s.duration = NAN;
  s.cop_edge_margin_min = INFINITY;
  s.human_force_mean[1] = -INFINITY;
  s.stop_reason = "tab\there";
  const std::string j = s.to_json();
  EXPECT_NE(j.find("\"scenario\": \"say \\\"hi\\\"\\\\\\\\ now\\n\\u0001\""), std::string::npos) << j;
  EXPECT_NE(j.find("\"duration_s\": null"), std::string::npos) << j;
  EXPECT_NE(j.find("\"cop_edge_margin_min_m\": null"), std::string::npos) << j;
  EXPECT_NE(j.find("\"human_force_mean_N\": [0, null, 0]"), std::string::npos) << j;
  EXPECT_NE(j.find("\"stop_reason\": \"tab\\there\""), std::string::npos) << j;
  EXPECT_NE(j.find("\"diverged\": false"), std::string::npos) << j;
  EXPECT_EQ(j.find("nan"), std::string::npos) << j;
  EXPECT_EQ(j.find("inf"), std::string::npos) << j;
}

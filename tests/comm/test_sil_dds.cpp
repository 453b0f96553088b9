// SIL in two processes over DDS (cocarry-plant + cocarry-fw, lockstep on loopback) repeats the
// in-process run (the same plant and firmware over sil::LockstepLink): every tick's telemetry
// (phase, tick status, estimated CoM, measured ZMP, QP iterations, 32 encoders) and the plant's
// final CoM agree within 1e-9 (the same computation on the same bytes: the transport is the
// only difference). 3 s: the 1 s ramp, then 2 s standing under the whole-body controller.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "boards/sil/lockstep_link.hpp"
#include "sim/runner/firmware_loop.hpp"
#include "tests/comm/dds_test_env.hpp"
#include "sim/dds/standing_plant.hpp"
#include "sim/dds/telemetry_csv.hpp"
#include "sim/runner/runner.hpp"

extern char** environ;

using namespace cocarry;

namespace {

constexpr long kTicks = 600;
constexpr double kTolerance = 1e-9;

std::vector<std::vector<double>> read_csv(const std::string& path) {
  std::vector<std::vector<double>> rows;
  std::ifstream f(path);
  std::string line;
  std::getline(f, line);  // header
  while (std::getline(f, line)) {
    std::vector<double> row;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) row.push_back(std::strtod(cell.c_str(), nullptr));
    rows.push_back(row);
  }
  return rows;
}

/// Compares two telemetry CSVs row by row and cell by cell (kTolerance): the in-process run `a`
/// and the two-process run `b` must both have `rows` rows; the largest difference goes to worst.
void expect_same_telemetry(const std::vector<std::vector<double>>& a, const std::vector<std::vector<double>>& b,
                           std::size_t rows, double& worst) {
  worst = 0;
  ASSERT_EQ(a.size(), rows);
  ASSERT_EQ(b.size(), a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].size(), b[i].size()) << "tick " << i;
    for (std::size_t c = 0; c < a[i].size(); ++c) {
      const double d = std::abs(a[i][c] - b[i][c]);
      worst = std::max(worst, d);
      ASSERT_LE(d, kTolerance) << "tick " << i << " column " << c;
    }
  }
}

struct Reference {
  sil::LockstepLink link;
  std::unique_ptr<silrun::StandingPlant> plant;
  std::unique_ptr<sil::PlantPort> port;
  static void step(void* self) {
    auto* r = static_cast<Reference*>(self);
    r->plant->frame(*r->port);
  }
};

/// Runs cocarry-plant and cocarry-fw (extra arguments each) to the end; the firmware writes its
/// telemetry to csv, each prints its JSON summary to *_out. Exit statuses in rc_plant, rc_fw.
void run_two_processes(const std::vector<std::string>& plant_args, const std::vector<std::string>& fw_args,
                       const std::string& csv, const std::string& plant_out, const std::string& fw_out, int& rc_plant,
                       int& rc_fw, double& wall) {
  const comm::DomainConfig cfg = cocarry::testing::test_domain();
  setenv("COCARRY_DDS_DOMAIN", std::to_string(cfg.domain).c_str(), 1);
  const auto spawn = [](const char* exe, std::vector<std::string> args, const std::string& out, pid_t& pid) {
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int rc = posix_spawn(&pid, exe, &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    return rc == 0;
  };
  std::vector<std::string> pa{"cocarry-plant"}, fa{"cocarry-fw"};
  pa.insert(pa.end(), plant_args.begin(), plant_args.end());
  fa.insert(fa.end(), fw_args.begin(), fw_args.end());
  fa.push_back("--out");
  fa.push_back(csv);
  pid_t plant = -1, firmware = -1;
  rc_plant = rc_fw = -1;
  if (!spawn(COCARRY_PLANT, pa, plant_out, plant)) return;
  const auto t1 = std::chrono::steady_clock::now();
  if (!spawn(COCARRY_FW, fa, fw_out, firmware)) {
    kill(plant, SIGTERM);
    waitpid(plant, nullptr, 0);
    return;
  }
  int st_fw = 0, st_plant = 0;
  waitpid(firmware, &st_fw, 0);
  wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  waitpid(plant, &st_plant, 0);
  rc_fw = WIFEXITED(st_fw) ? WEXITSTATUS(st_fw) : -1;
  rc_plant = WIFEXITED(st_plant) ? WEXITSTATUS(st_plant) : -1;
}

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

/// The text from a key's value on ("com": [x, y, z] -> "[x, y, z]}...").
std::string json_value(const std::string& s, const std::string& key) {
  const std::size_t k = s.find("\"" + key + "\": ");
  return k == std::string::npos ? "" : s.substr(k + key.size() + 4);
}

}  // namespace

TEST(CommSilDds, TwoProcessRunMatchesTheInProcessRun) {
  const std::string dir = ::testing::TempDir();
  const std::string ref_csv = dir + "/sil_ref.csv", dds_csv = dir + "/sil_dds.csv", plant_out = dir + "/sil_plant.json";
  // 1. In-process reference.
  auto ref = std::make_unique<Reference>();
  std::string error;
  ref->plant = silrun::StandingPlant::create(error);
  ASSERT_TRUE(ref->plant) << error;
  ref->port = std::make_unique<sil::PlantPort>(ref->link.plant_end());
  ref->link.set_plant_step(&Reference::step, ref.get());
  auto board = std::make_unique<sil::SilBoard>(ref->link.controller_end());
  auto fw = sim::FirmwareLoop::create(*board, app::ModeCommand{}, 1.0, {}, [](app::AppSettings<double>&) {}, error);
  ASSERT_TRUE(fw) << error;
  std::FILE* f = std::fopen(ref_csv.c_str(), "w");
  ASSERT_NE(f, nullptr);
  silrun::write_csv_header(f);
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<double> tick_us;
  for (long k = 0; k < kTicks; ++k) {
    const auto a0 = std::chrono::steady_clock::now();
    ASSERT_EQ(fw->step(0.005 * static_cast<double>(k)).status, Status::kOk);
    tick_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - a0).count());
    app::TelemetryRecord r;
    while (ok(fw->app().telemetry().pop(r))) silrun::write_csv_row(f, r);
  }
  const double ref_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::fclose(f);
  const Eigen::Vector3d ref_com = ref->plant->plant().com();
  EXPECT_EQ(fw->app().phase(), app::Phase::kActive);
  fw.reset();
  ref.reset();

  // 2. The same over DDS, two processes.
  const comm::DomainConfig cfg = cocarry::testing::test_domain();
  setenv("COCARRY_DDS_DOMAIN", std::to_string(cfg.domain).c_str(), 1);
  pid_t plant = -1, firmware = -1;
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, plant_out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::string secs = std::to_string(0.005 * kTicks);
  char p0[] = "cocarry-plant", s_flag[] = "--seconds";
  char* pargv[] = {p0, s_flag, secs.data(), nullptr};
  ASSERT_EQ(posix_spawn(&plant, COCARRY_PLANT, &fa, nullptr, pargv, environ), 0);
  posix_spawn_file_actions_destroy(&fa);
  char f0[] = "cocarry-fw", ramp[] = "--ramp", one[] = "1.0", out[] = "--out";
  std::string csv = dds_csv;
  char* fargv[] = {f0, s_flag, secs.data(), ramp, one, out, csv.data(), nullptr};
  const auto t1 = std::chrono::steady_clock::now();
  const std::string fw_out = dir + "/sil_fw.json";
  posix_spawn_file_actions_t fb;
  posix_spawn_file_actions_init(&fb);
  posix_spawn_file_actions_addopen(&fb, 1, fw_out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ASSERT_EQ(posix_spawn(&firmware, COCARRY_FW, &fb, nullptr, fargv, environ), 0);
  posix_spawn_file_actions_destroy(&fb);
  int st_fw = 0, st_plant = 0;
  waitpid(firmware, &st_fw, 0);
  const double dds_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  waitpid(plant, &st_plant, 0);
  ASSERT_TRUE(WIFEXITED(st_fw) && WEXITSTATUS(st_fw) == 0) << "cocarry-fw status " << st_fw;
  ASSERT_TRUE(WIFEXITED(st_plant) && WEXITSTATUS(st_plant) == 0) << "cocarry-plant status " << st_plant;

  // 3. Compare.
  const auto a = read_csv(ref_csv), b = read_csv(dds_csv);
  double worst = 0;
  ASSERT_NO_FATAL_FAILURE(expect_same_telemetry(a, b, static_cast<std::size_t>(kTicks), worst));
  EXPECT_EQ(a.back()[1], static_cast<double>(app::Phase::kActive));
  std::ifstream pj(plant_out);
  const std::string plant_json((std::istreambuf_iterator<char>(pj)), std::istreambuf_iterator<char>());
  const std::string com = json_value(plant_json, "com");
  double cx = 0, cy = 0, cz = 0;
  ASSERT_EQ(std::sscanf(com.c_str(), "[%lf, %lf, %lf", &cx, &cy, &cz), 3) << plant_json;
  EXPECT_NEAR(cx, ref_com.x(), kTolerance);
  EXPECT_NEAR(cy, ref_com.y(), kTolerance);
  EXPECT_NEAR(cz, ref_com.z(), kTolerance);
  // Figures (not asserted): wall time per tick in process and over DDS (the firmware's step,
  // which waits for the plant's 5 ms), their difference is the lockstep transport's cost.
  std::sort(tick_us.begin(), tick_us.end());
  std::ifstream fj(fw_out);
  const std::string fw_json((std::istreambuf_iterator<char>(fj)), std::istreambuf_iterator<char>());
  double dds_median = 0, dds_p99 = 0;
  std::sscanf(json_value(fw_json, "median").c_str(), "%lf", &dds_median);
  std::sscanf(json_value(fw_json, "p99").c_str(), "%lf", &dds_p99);
  std::printf("per tick: in process median %.0f us p99 %.0f us; two processes over DDS median %.0f us p99 %.0f us; "
              "lockstep overhead (median) %.0f us per tick. Whole runs %.2f s / %.2f s (start-up included). "
              "Largest telemetry difference %.3g\n",
              tick_us[tick_us.size() / 2], tick_us[tick_us.size() * 99 / 100], dds_median, dds_p99,
              dds_median - tick_us[tick_us.size() / 2], ref_wall, dds_wall, worst);
}

TEST(CommSilDds, AScenarioRunsInTwoProcessesAsInOne) {
  // follow_partner's first 4 s: the 1 s ramp, the box grasped at its handles (the plant's scripted
  // grasp), the partner pulling from 2 s on and the follower WPG (B = 100 N s/m from the
  // scenario's tuning) walking after it. The plant side is the scenario runner's own
  // (Runner::create_plant), the firmware side the runner's modes and tuning.
  constexpr long kScenarioTicks = 800;
  const std::string file = std::string(COCARRY_SCENARIOS) + "/follow_partner.yaml";
  const std::string dir = ::testing::TempDir();
  const std::string ref_csv = dir + "/sc_ref.csv", dds_csv = dir + "/sc_dds.csv";
  sim::Scenario sc;
  std::string error;
  ASSERT_TRUE(sim::load_scenario(file, sc, error)) << error;
  ASSERT_FALSE(sc.carry);
  Eigen::Vector3d ref_com, ref_object;
  {
    std::unique_ptr<sim::Runner> r = sim::Runner::create(sc, error);
    ASSERT_TRUE(r) << error;
    ASSERT_NE(r->firmware(), nullptr);
    std::FILE* f = std::fopen(ref_csv.c_str(), "w");
    ASSERT_NE(f, nullptr);
    silrun::write_csv_header(f);
    for (long k = 0; k < kScenarioTicks; ++k) {
      r->tick();
      app::TelemetryRecord rec;
      while (ok(r->firmware()->app().telemetry().pop(rec))) silrun::write_csv_row(f, rec);
    }
    std::fclose(f);
    ref_com = r->plant().com();
    ASSERT_NE(r->object(), nullptr);
    ref_object = r->object()->pose().translation();
    EXPECT_EQ(r->firmware()->app().phase(), app::Phase::kActive);
  }
  const std::string secs = std::to_string(0.005 * kScenarioTicks);
  int rc_plant = -1, rc_fw = -1;
  double wall = 0;
  run_two_processes({"--scenario", file, "--seconds", secs}, {"--scenario", file, "--seconds", secs}, dds_csv,
                    dir + "/sc_plant.json", dir + "/sc_fw.json", rc_plant, rc_fw, wall);
  ASSERT_EQ(rc_fw, 0) << slurp(dir + "/sc_fw.json");
  ASSERT_EQ(rc_plant, 0) << slurp(dir + "/sc_plant.json");
  const auto a = read_csv(ref_csv), b = read_csv(dds_csv);
  double worst = 0;
  ASSERT_NO_FATAL_FAILURE(expect_same_telemetry(a, b, static_cast<std::size_t>(kScenarioTicks), worst));
  const std::string plant_json = slurp(dir + "/sc_plant.json");
  double cx = 0, cy = 0, cz = 0, ox = 0, oy = 0, oz = 0;
  ASSERT_EQ(std::sscanf(json_value(plant_json, "com").c_str(), "[%lf, %lf, %lf", &cx, &cy, &cz), 3) << plant_json;
  ASSERT_EQ(std::sscanf(json_value(plant_json, "object").c_str(), "[%lf, %lf, %lf", &ox, &oy, &oz), 3) << plant_json;
  EXPECT_NEAR(cx, ref_com.x(), kTolerance);
  EXPECT_NEAR(cz, ref_com.z(), kTolerance);
  EXPECT_NEAR(ox, ref_object.x(), kTolerance);
  EXPECT_NEAR(oy, ref_object.y(), kTolerance);
  EXPECT_NEAR(oz, ref_object.z(), kTolerance);
  std::printf("follow_partner 4 s in two processes: %.2f s wall, largest telemetry difference %.3g, object at "
              "[%.4f %.4f %.4f] m\n", wall, worst, ox, oy, oz);
}

TEST(CommSilDds, ACarryingFsmScenarioRunsInTwoProcessesUpToTheLift) {
  // carry_stretcher: the operator's start at 2 s, the walk to the stretcher's rear handles, the
  // pregrasp, the squeeze (the plant's gripper model closes on the firmware's gripper command)
  // and 0.5 s of the lift with the partner: the carrying FSM's side channel (gripper, FSM state
  // to the plant; the object's perception to the firmware) crosses with the bus frames.
  const std::string file = std::string(COCARRY_SCENARIOS) + "/carry_stretcher.yaml";
  const std::string dir = ::testing::TempDir();
  const std::string ref_csv = dir + "/fsm_ref.csv", dds_csv = dir + "/fsm_dds.csv";
  sim::Scenario sc;
  std::string error;
  ASSERT_TRUE(sim::load_scenario(file, sc, error)) << error;
  ASSERT_TRUE(sc.carry);
  long ticks = 0;
  Eigen::Vector3d ref_object;
  {
    std::unique_ptr<sim::Runner> r = sim::Runner::create(sc, error);
    ASSERT_TRUE(r) << error;
    std::FILE* f = std::fopen(ref_csv.c_str(), "w");
    ASSERT_NE(f, nullptr);
    silrun::write_csv_header(f);
    long lift_tick = -1;
    for (long k = 0; k < 6000 && (lift_tick < 0 || k < lift_tick + 100); ++k, ++ticks) {
      r->tick();
      app::TelemetryRecord rec;
      while (ok(r->firmware()->app().telemetry().pop(rec))) {
        silrun::write_csv_row(f, rec);
        r->firmware_output(rec, r->firmware()->app().gripper_command());  // as Runner::run()
        if (lift_tick < 0 && rec.fsm_state == static_cast<std::uint8_t>(fsm::State::kLift)) lift_tick = k;
      }
    }
    std::fclose(f);
    ASSERT_GT(lift_tick, 0) << "the in-process run never lifted";
    ref_object = r->object()->pose().translation();
    std::printf("carry_stretcher: lift at %.3f s, compared up to %.3f s\n", 0.005 * static_cast<double>(lift_tick),
                0.005 * static_cast<double>(ticks));
  }
  const std::string secs = std::to_string(0.005 * static_cast<double>(ticks));
  int rc_plant = -1, rc_fw = -1;
  double wall = 0;
  run_two_processes({"--scenario", file, "--seconds", secs}, {"--scenario", file, "--seconds", secs}, dds_csv,
                    dir + "/fsm_plant.json", dir + "/fsm_fw.json", rc_plant, rc_fw, wall);
  ASSERT_EQ(rc_fw, 0) << slurp(dir + "/fsm_fw.json");
  ASSERT_EQ(rc_plant, 0) << slurp(dir + "/fsm_plant.json");
  const auto a = read_csv(ref_csv), b = read_csv(dds_csv);
  double worst = 0;
  ASSERT_NO_FATAL_FAILURE(expect_same_telemetry(a, b, static_cast<std::size_t>(ticks), worst));
  EXPECT_EQ(b.back()[9], static_cast<double>(fsm::State::kLift));  // fsm_state column
  EXPECT_EQ(b.back()[10], static_cast<double>(app::kGripRight | app::kGripLeft));
  const std::string plant_json = slurp(dir + "/fsm_plant.json");
  double ox = 0, oy = 0, oz = 0;
  ASSERT_EQ(std::sscanf(json_value(plant_json, "object").c_str(), "[%lf, %lf, %lf", &ox, &oy, &oz), 3) << plant_json;
  EXPECT_NEAR(ox, ref_object.x(), kTolerance);
  EXPECT_NEAR(oy, ref_object.y(), kTolerance);
  EXPECT_NEAR(oz, ref_object.z(), kTolerance);
  std::printf("carry_stretcher %.2f s in two processes: %.2f s wall, largest telemetry difference %.3g, stretcher at "
              "[%.4f %.4f %.4f] m\n", 0.005 * static_cast<double>(ticks), wall, worst, ox, oy, oz);
}

TEST(CommSilDds, BadScenariosAreRefusedByBothSides) {
  const std::string dir = ::testing::TempDir();
  int rc_plant = -1, rc_fw = -1;
  double wall = 0;
  run_two_processes({"--scenario", dir + "/no_such.yaml", "--peer-timeout", "1"},
                    {"--scenario", std::string(COCARRY_SCENARIOS) + "/stand.yaml", "--peer-timeout", "1"},
                    dir + "/bad.csv", dir + "/bad_plant.json", dir + "/bad_fw.json", rc_plant, rc_fw, wall);
  EXPECT_EQ(rc_plant, 1);  // cannot load the file
  EXPECT_EQ(rc_fw, 2);     // not a firmware scenario (posture hold)
}

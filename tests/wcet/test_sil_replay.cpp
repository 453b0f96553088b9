// A SIL recording replayed without the plant reproduces the firmware: the command frames it
// sends equal the recorded ones byte for byte, the schedule equals the recorded one, and the final
// state equals the SIL run's own (the oracle is the closed-loop run, not the replay).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "sim/runner/runner.hpp"
#include "sim/runner/sil_replay.hpp"
#include "toolchain/alloc_guard/alloc_guard.hpp"

using namespace cocarry;
using namespace cocarry::sim;

namespace {

// Per process: two runs of this test on one machine (two checkouts) must not share recordings.
// Every path handed out is removed when the test program ends (RemoveRecordings).
std::vector<std::string>& temp_paths() {
  static std::vector<std::string> paths;
  return paths;
}
std::string temp_path(const char* name) {
  temp_paths().push_back(std::string(::testing::TempDir()) + "/sil_replay_" + std::to_string(getpid()) + "_" + name);
  return temp_paths().back();
}
class RemoveRecordings : public ::testing::Environment {
 public:
  void TearDown() override {
    for (const std::string& p : temp_paths()) std::remove(p.c_str());
  }
};
const ::testing::Environment* const kRemoveRecordings = ::testing::AddGlobalTestEnvironment(new RemoveRecordings);

struct Recorded {
  std::unique_ptr<Runner> runner;
  RunSummary summary;
};

Recorded record_run(const std::string& scenario, double duration, const std::string& path) {
  Scenario sc;
  std::string err;
  EXPECT_TRUE(load_scenario(std::string(COCARRY_SIM_SCENARIO_DIR) + "/" + scenario, sc, err)) << err;
  sc.duration = duration;
  // Heap allocations inside the firmware's tasks are counted, as cocarry-sil does.
  set_allocation_probe(+[]() -> std::uint64_t { return cocarry::testing::allocation_totals().allocations; });
  Recorded r;
  r.runner = Runner::create(sc, err);
  EXPECT_TRUE(r.runner) << err;
  if (!r.runner) return r;
  EXPECT_TRUE(r.runner->record_to(path, err)) << err;
  r.summary = r.runner->run(RunOptions{}, nullptr);
  EXPECT_TRUE(r.runner->finish_recording(err)) << err;
  return r;
}

// Task runs the recorded run's executive skipped (kKeepPreviousPlan after an overrun). The runner
// times its lockstep tasks on the thread's CPU clock, which a VM stall on a loaded machine
// inflates; the replay's simulated clock never overruns, so such a recording is not reproducible
// by design (sil_replay.hpp): the replay must then report the schedule difference, and the
// bit-exact comparison does not apply.
unsigned long skipped_runs(const RunSummary& s) {
  unsigned long n = 0;
  for (const TaskTiming& t : s.tasks) n += t.skipped;
  return n;
}

std::unique_ptr<SilReplay> replay_all(const std::string& path) {
  std::string err;
  auto rp = SilReplay::open(path, err);
  EXPECT_TRUE(rp) << err;
  if (rp)
    while (rp->step()) {
    }
  return rp;
}

void expect_same_final_state(Runner& run, SilReplay& rp) {
  const auto& a = run.firmware()->app();
  const auto& b = rp.app();
  EXPECT_EQ(run.firmware()->executive().ticks(), rp.executive().ticks());
  EXPECT_EQ(a.phase(), b.phase());
  ASSERT_EQ(a.command().n_joints, b.command().n_joints);
  for (int j = 0; j < a.command().n_joints; ++j) {
    EXPECT_EQ(a.command().joints[j].q_ref, b.command().joints[j].q_ref) << "joint " << j;
    EXPECT_EQ(a.command().joints[j].tau_ff, b.command().joints[j].tau_ff) << "joint " << j;
  }
  for (int i = 0; i < 3; ++i) EXPECT_EQ(a.estimate().com(i), b.estimate().com(i));
}

std::vector<char> read_bytes(const std::string& p) {
  std::ifstream f(p, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}
void write_bytes(const std::string& p, const std::vector<char>& b) {
  std::ofstream f(p, std::ios::binary);
  f.write(b.data(), static_cast<std::streamsize>(b.size()));
}

/// Offsets of the payloads of the recorded command frames (walks the format of
/// sil_record_format.hpp) and the tick each belongs to.
struct SendAt {
  std::size_t payload;
  std::uint64_t tick;
};
std::vector<SendAt> send_offsets(const std::string& path) {
  RecordReader r;
  std::string err;
  EXPECT_TRUE(r.load(path, err)) << err;
  std::vector<char> b = read_bytes(path);
  std::size_t p = r.offset();
  std::uint64_t tick = 0;
  std::vector<SendAt> out;
  auto u16 = [&](std::size_t at) {
    std::uint16_t v;
    std::memcpy(&v, b.data() + at, 2);
    return v;
  };
  while (p < b.size()) {
    const char t = b[p++];
    switch (t) {
      case 'T': std::memcpy(&tick, b.data() + p, 8); p += 16; break;
      case 'C': p += 1; break;
      case 'P': p += 1 + 8 + 24 + 32; break;
      case 'W': p += 16; break;
      case 'R': p += 2 + u16(p); break;
      case 'N': p += 8; break;
      case 'S': out.push_back({p + 2, tick}); p += 2 + u16(p) + 4; break;
      case 'F': p += 4; break;
      case 'O': p += 13; break;
      case 'E': return out;
      default: ADD_FAILURE() << "unknown tag at " << p - 1; return out;
    }
  }
  return out;
}

}  // namespace

TEST(SilReplay, StandPushReplaysBitExact) {
  const std::string path = temp_path("stand_push.rec");
  Recorded r = record_run("stand_push.yaml", 3.0, path);
  ASSERT_TRUE(r.runner);
  EXPECT_EQ(r.summary.allocations_after_init, 0) << "recording must not allocate inside the firmware's tasks";
  auto rp = replay_all(path);
  ASSERT_TRUE(rp);
  if (const unsigned long n = skipped_runs(r.summary); n > 0) {
    EXPECT_GT(rp->check().schedule_mismatches, 0u) << "the replay did not see the recorded run's skipped tasks";
    GTEST_SKIP() << "the recorded run skipped " << n << " task runs after CPU-time overruns (a VM stall)";
  }
  EXPECT_TRUE(rp->check().exact()) << rp->check().message << " mismatches " << rp->check().frame_mismatches;
  EXPECT_EQ(rp->ticks(), 600u);
  // Every tick with a command wrote one frame per bus joint (32 controlled + held fingers).
  EXPECT_GE(rp->check().frames_compared, 32u * 500u);
  EXPECT_EQ(rp->app().phase(), app::Phase::kActive);
  expect_same_final_state(*r.runner, *rp);
}

TEST(SilReplay, CarryTableWithPerceptionAndOperatorRequestsReplaysBitExact) {
  const std::string path = temp_path("carry_table.rec");
  Recorded r = record_run("carry_table.yaml", 4.0, path);
  ASSERT_TRUE(r.runner);
  auto rp = replay_all(path);
  ASSERT_TRUE(rp);
  if (const unsigned long n = skipped_runs(r.summary); n > 0) {
    EXPECT_GT(rp->check().schedule_mismatches, 0u) << "the replay did not see the recorded run's skipped tasks";
    GTEST_SKIP() << "the recorded run skipped " << n << " task runs after CPU-time overruns (a VM stall)";
  }
  EXPECT_TRUE(rp->check().exact()) << rp->check().message << " frame mismatches " << rp->check().frame_mismatches
                                   << " schedule mismatches " << rp->check().schedule_mismatches << " from tick "
                                   << rp->check().first_mismatch_tick;
  EXPECT_EQ(rp->ticks(), 800u);
  EXPECT_EQ(r.runner->firmware()->app().carry().output().state, rp->app().carry().output().state);
  EXPECT_TRUE(rp->app().carry().enabled());
  expect_same_final_state(*r.runner, *rp);
}

TEST(SilReplay, AlteredCommandByteIsOneMismatchAtItsTick) {
  const std::string path = temp_path("altered.rec"), bad = temp_path("altered_bad.rec");
  Recorded r = record_run("stand_push.yaml", 1.5, path);
  ASSERT_TRUE(r.runner);
  const std::vector<SendAt> sends = send_offsets(path);
  ASSERT_GT(sends.size(), 1000u);
  const SendAt target = sends[sends.size() / 2];
  std::vector<char> b = read_bytes(path);
  b[target.payload + 3] = static_cast<char>(b[target.payload + 3] ^ 0x40);
  write_bytes(bad, b);
  auto rp = replay_all(bad);
  ASSERT_TRUE(rp);
  EXPECT_FALSE(rp->check().exact());
  EXPECT_EQ(rp->check().frame_mismatches, 1u);
  EXPECT_EQ(rp->check().first_mismatch_tick, static_cast<std::int64_t>(target.tick));
  EXPECT_FALSE(rp->check().diverged);
  EXPECT_EQ(rp->ticks(), 300u);  // the rest replays normally
}

TEST(SilReplay, BadFilesAreRefusedOrReportedNeverExact) {
  std::string err;
  EXPECT_FALSE(SilReplay::open(temp_path("does_not_exist.rec"), err));
  EXPECT_NE(err.find("cannot open"), std::string::npos) << err;

  const std::string text = temp_path("text.rec");
  write_bytes(text, std::vector<char>{'h', 'e', 'l', 'l', 'o'});
  EXPECT_FALSE(SilReplay::open(text, err));
  EXPECT_NE(err.find("bad magic"), std::string::npos) << err;

  const std::string path = temp_path("good.rec");
  Recorded r = record_run("stand_push.yaml", 1.0, path);
  ASSERT_TRUE(r.runner);
  std::vector<char> b = read_bytes(path);

  std::vector<char> version = b;
  version[8] = 99;
  write_bytes(temp_path("version.rec"), version);
  EXPECT_FALSE(SilReplay::open(temp_path("version.rec"), err));
  EXPECT_NE(err.find("version 99"), std::string::npos) << err;

  std::vector<char> layout = b;
  layout[12] = static_cast<char>(layout[12] ^ 1);  // the recorded settings size
  write_bytes(temp_path("layout.rec"), layout);
  EXPECT_FALSE(SilReplay::open(temp_path("layout.rec"), err));
  EXPECT_NE(err.find("another settings layout"), std::string::npos) << err;

  std::vector<char> header(b.begin(), b.begin() + 40);
  write_bytes(temp_path("header.rec"), header);
  EXPECT_FALSE(SilReplay::open(temp_path("header.rec"), err));
  EXPECT_NE(err.find("truncated"), std::string::npos) << err;

  // Cut in the middle of the ticks: the replay stops there and says so.
  std::vector<char> cut(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(b.size() / 2));
  write_bytes(temp_path("cut.rec"), cut);
  auto rp = replay_all(temp_path("cut.rec"));
  ASSERT_TRUE(rp);
  EXPECT_TRUE(rp->check().diverged);
  EXPECT_FALSE(rp->check().exact());
  EXPECT_FALSE(rp->check().message.empty());
  EXPECT_LT(rp->ticks(), 200u);
  EXPECT_GT(rp->ticks(), 50u);
}

// cocarry-ctl against a bridge in another process (twin_publisher): exit codes and answers of
// send (accepted / rejected with the bridge's reason), echo, stats; usage errors.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "tests/comm/dds_test_env.hpp"
#include "tests/comm/shell_run.hpp"

extern char** environ;

namespace {

using CtlRun = cocarry::testing::ShellRun;

CtlRun ctl(const std::string& args) { return cocarry::testing::shell_run(std::string(COCARRY_CTL) + " " + args); }

class CommCtl : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const cocarry::comm::DomainConfig c = cocarry::testing::test_domain();
    setenv("COCARRY_DDS_DOMAIN", std::to_string(c.domain).c_str(), 1);
    char a0[] = "twin_publisher", a1[] = "30";
    char* argv[] = {a0, a1, nullptr};
    ASSERT_EQ(posix_spawn(&pid_, COCARRY_TWIN_PUBLISHER, nullptr, nullptr, argv, environ), 0);
  }
  static void TearDownTestSuite() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      int st = 0;
      waitpid(pid_, &st, 0);
    }
  }
  static pid_t pid_;
};
pid_t CommCtl::pid_ = -1;

}  // namespace

TEST_F(CommCtl, SendIsAnsweredByTheBridge) {
  CtlRun r = ctl("send mode lead --vx 0.1 --seq 100");
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("seq 100 accepted: mode"), std::string::npos) << r.out;
  r = ctl("send mode lead --vx 0.5 --seq 101");
  EXPECT_EQ(r.rc, 4) << r.out;
  EXPECT_NE(r.out.find("rejected: out_of_range: vx 0.5"), std::string::npos) << r.out;
  r = ctl("send mode follow --vx nan --seq 102");
  EXPECT_EQ(r.rc, 4) << r.out;
  EXPECT_NE(r.out.find("not_finite"), std::string::npos) << r.out;
  r = ctl("send stop --seq 100");  // not above 100
  EXPECT_EQ(r.rc, 4) << r.out;
  EXPECT_NE(r.out.find("wrong_sequence: seq 100 after 100"), std::string::npos) << r.out;
  r = ctl("send param follow_damping_x 400 --seq 103");
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("seq 103 accepted: param"), std::string::npos) << r.out;
  r = ctl("send param zmp_margin_x 0.5 --seq 104");
  EXPECT_EQ(r.rc, 4) << r.out;
  EXPECT_NE(r.out.find("rejected: out_of_range: zmp_margin_x 0.5 (range 0 .. 0.06 m)"), std::string::npos) << r.out;
  r = ctl("send param max_speed -inf --seq 105");
  EXPECT_EQ(r.rc, 4) << r.out;
  EXPECT_NE(r.out.find("rejected: not_finite: max_speed -inf"), std::string::npos) << r.out;
  r = ctl("send role follower");  // default seq: wall-clock microseconds, above 100
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("accepted: role"), std::string::npos) << r.out;
}

TEST_F(CommCtl, EchoPrintsSamples) {
  const CtlRun r = ctl("echo robot_state --count 2");
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("joints 32"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("base [0.2500 0.0000 0.8000]"), std::string::npos) << r.out;  // twin_pattern's base
}

TEST_F(CommCtl, StatsReportsRateAndLatency) {
  const CtlRun r = ctl("stats --seconds 1");
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("robot_state"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("latency median"), std::string::npos) << r.out;
}

TEST(CommCtlUsage, BadArgumentsAreUsageErrors) {
  const char* bad[] = {"", "bogus", "send", "send jump", "send mode run", "send role boss", "send mode lead --vx",
                       "send mode lead --vx fast", "send stop --vx 0.1", "send param", "send param follow_damping_x",
                       "send param damping 400", "send param follow_damping_x soft", "send param dcm_gain 1 --hold", "echo", "echo nothing", "echo events --count -1",
                       "stats --seconds 0", "--domain 233 stats", "--interface 'a b' stats", "--peer '' stats"};
  for (const char* b : bad) {
    const CtlRun r = ctl(b);
    EXPECT_EQ(r.rc, 2) << b << ": " << r.out;
    EXPECT_NE(r.out.find("usage: cocarry-ctl"), std::string::npos) << b;
  }
}

TEST(CommCtlUsage, NoBridgeIsReportedNotHung) {
  cocarry::testing::test_domain();
  const CtlRun r = ctl("--domain 231 send stop --seq 5");
  EXPECT_EQ(r.rc, 3) << r.out;
  EXPECT_NE(r.out.find("no bridge on domain 231"), std::string::npos) << r.out;
}

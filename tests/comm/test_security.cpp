// DDS Security on the bridge's domain (authentication + access control + encryption): the robot's
// bridge (twin_publisher, identity "robot") in one process, cocarry-ctl in others. An operator of
// the trusted CA commands and reads; a viewer reads but cannot command; a participant without
// security, or with a consistent PKI of its own (another CA), sees no bridge and its command never
// reaches the validator (a later, lower sequence number is still accepted).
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

using Proc = cocarry::testing::ShellRun;

Proc shell(const std::string& cmd) { return cocarry::testing::shell_run(cmd); }

std::string tmp_dir() {
  char t[] = "/tmp/cocarry-pki-XXXXXX";
  return mkdtemp(t) != nullptr ? std::string(t) : std::string();
}

class CommSecurity : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const cocarry::comm::DomainConfig c = cocarry::testing::test_domain();
    setenv("COCARRY_DDS_DOMAIN", std::to_string(c.domain).c_str(), 1);
    root_ = tmp_dir();
    ASSERT_FALSE(root_.empty());
    // Two independent PKIs: the robot's, and a rogue one that is self-consistent but untrusted.
    for (const char* which : {"trusted", "rogue"}) {
      const Proc r = shell(std::string(COCARRY_PKI_SCRIPT) + " " + root_ + "/" + which);
      ASSERT_EQ(r.rc, 0) << r.out;
    }
    setenv("COCARRY_DDS_SECURITY", (root_ + "/trusted").c_str(), 1);
    setenv("COCARRY_DDS_IDENTITY", "robot", 1);
    char a0[] = "twin_publisher", a1[] = "60";
    char* argv[] = {a0, a1, nullptr};
    ASSERT_EQ(posix_spawn(&pid_, COCARRY_TWIN_PUBLISHER, nullptr, nullptr, argv, environ), 0);
    unsetenv("COCARRY_DDS_SECURITY");
    unsetenv("COCARRY_DDS_IDENTITY");
  }
  static void TearDownTestSuite() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      int st = 0;
      waitpid(pid_, &st, 0);
    }
    if (!root_.empty()) (void)shell("rm -rf " + root_);
  }
  /// cocarry-ctl as `identity` of PKI `pki` ("" for no security).
  static Proc ctl(const std::string& pki, const std::string& identity, const std::string& args) {
    std::string env;
    if (!pki.empty()) env = "COCARRY_DDS_SECURITY=" + root_ + "/" + pki + " COCARRY_DDS_IDENTITY=" + identity + " ";
    return shell(env + COCARRY_CTL + " " + args);
  }
  static pid_t pid_;
  static std::string root_;
};
pid_t CommSecurity::pid_ = -1;
std::string CommSecurity::root_;

}  // namespace

TEST_F(CommSecurity, OnlyAnAuthorisedOperatorCommands) {
  // Untrusted first, with high sequence numbers: had any reached the validator, the operator's
  // lower sequence below would be refused (wrong_sequence).
  Proc r = ctl("", "", "send stop --seq 900");
  EXPECT_EQ(r.rc, 3) << r.out;
  EXPECT_NE(r.out.find("no bridge"), std::string::npos) << r.out;
  r = ctl("rogue", "operator", "send stop --seq 901");
  EXPECT_EQ(r.rc, 3) << r.out;
  r = ctl("trusted", "viewer", "send stop --seq 902");  // authenticated, but no grant to publish
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_NE(r.out.find("cannot create the command writer"), std::string::npos) << r.out;
  r = ctl("trusted", "operator", "send stop --seq 100");
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("seq 100 accepted"), std::string::npos) << r.out;
}

TEST_F(CommSecurity, TelemetryOnlyToAuthenticatedReaders) {
  Proc r = ctl("trusted", "viewer", "echo robot_state --count 1");
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("joints 32"), std::string::npos) << r.out;
  r = ctl("", "", "echo robot_state --count 1 --seconds 3");
  EXPECT_NE(r.rc, 0) << r.out;
  EXPECT_EQ(r.out.find("joints 32"), std::string::npos) << r.out;
}

TEST_F(CommSecurity, ABadSecurityFolderIsAClearError) {
  const Proc r = ctl("missing", "operator", "send stop");
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("DDS security: cannot read"), std::string::npos) << r.out;
}

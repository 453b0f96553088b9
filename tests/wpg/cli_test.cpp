// cocarry-wpg: bad arguments are refused with a message and exit 2; a run whose plans were not
// all ok exits 3 and still writes valid JSON (no nan); a clean run exits 0.
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace {

struct CliResult {
  int code{-1};
  std::string err;
};

CliResult run(const std::string& args) {
  const std::string err_file = ::testing::TempDir() + "wpg_cli_err.txt";
  const std::string cmd = std::string(COCARRY_WPG_CLI) + " " + args + " >/dev/null 2>" + err_file;
  const int st = std::system(cmd.c_str());
  CliResult r;
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  std::ifstream f(err_file);
  std::stringstream ss;
  ss << f.rdbuf();
  r.err = ss.str();
  return r;
}

std::string read(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

const std::string kOut = ::testing::TempDir() + "wpg_cli_out";

}  // namespace

TEST(WpgCli, BadValuesAreRefusedWithExit2AndAMessage) {
  const char* bad[] = {
      "--force nan,0,0",  "--force inf,0,0",   "--force 1,2,3x",  "--force 1,2",     "--force 1,,2",
      "--velocity abc",   "--velocity 0.1x",   "--velocity nan",  "--velocity 5",    "--duration inf",
      "--duration 1e12",  "--duration -1",     "--duration 0",    "--duration 2s",   "--ramp nan",
      "--ramp -1",        "--stiffness -1",    "--stiffness x",   "--force 3000,0,0", "--bogus",
      "--velocity",
  };
  for (const char* a : bad) {
    const CliResult r = run(std::string("--mode leader ") + a + " --out " + kOut);
    EXPECT_EQ(r.code, 2) << a;
    EXPECT_NE(r.err.find("cocarry-wpg:"), std::string::npos) << a << ": no message: " << r.err;
  }
  EXPECT_EQ(run("--mode walker --out " + kOut).code, 2);
  EXPECT_EQ(run("--mode leader").code, 2);  // no --out
}

TEST(WpgCli, CleanRunExitsZero) {
  const CliResult r = run("--mode leader --duration 2 --out " + kOut);
  EXPECT_EQ(r.code, 0) << r.err;
  const std::string js = read(kOut + "/summary.json");
  EXPECT_NE(js.find("\"plans_not_ok\": 0"), std::string::npos) << js;
}

TEST(WpgCli, FailedPlansExitNonZeroAndTheJsonStaysValid) {
  // A sudden 150 N pull while standing cannot be held inside the sole (robustness test): the
  // generator publishes recovery plans; the command says so.
  const CliResult r = run("--mode leader --stand --force 150,0,0 --ramp 0 --velocity 0 --duration 2 --out " + kOut);
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("not ok"), std::string::npos) << r.err;
  const std::string js = read(kOut + "/summary.json");
  EXPECT_EQ(js.find("nan"), std::string::npos) << js;
  EXPECT_EQ(js.find("inf"), std::string::npos) << js;
  EXPECT_NE(js.find("recovery_relaxed"), std::string::npos) << js;
  EXPECT_EQ(js.back(), '\n');
  EXPECT_NE(js.find("}\n"), std::string::npos);
}

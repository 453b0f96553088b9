// Malformed-input suite (docs/build.md "Bad input"): runs a host tool once per case of a case file and checks
// that it exits with the documented status, says why on stderr, writes nothing on stdout, and
// neither crashes (signal) nor hangs (killed after kTimeoutS).
//
//   test_badinput TOOL CASES IN_DIR WORK_DIR
// CASES: one case a line, '#' comments:   name | exit status | stderr substring | arguments
// Arguments are split at blanks ('' is an empty argument); placeholders:
//   @IN@   the folder of the tool's bad inputs (tests/badinput/<tool>/)
//   @OUT@  a fresh, not yet existing output folder for this case
//   @FILE@ an existing regular file (e.g. where a folder is expected)
//   @BIG@  a regular file of kBigBytes (sparse), larger than any tool's input bound
// Every case is one GoogleTest test (BadInput.<name>), so a failure names the input.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

constexpr int kTimeoutS = 30;
constexpr off_t kBigBytes = off_t{64} << 20;

struct Case {
  std::string name;
  int exit_status = 0;
  std::string expect;
  std::vector<std::string> args;
  int line = 0;
};

struct Config {
  std::string tool, cases, in_dir, work_dir;
} g_config;

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
  return s;
}

struct Result {
  int status = -1;  // exit status, or -1
  int signal = 0;   // the signal that killed it, or 0
  bool timed_out = false;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

Result run(const std::vector<std::string>& args, const std::string& scratch) {
  Result r;
  const std::string out_file = scratch + ".stdout", err_file = scratch + ".stderr";
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int o = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int in = ::open("/dev/null", O_RDONLY);
    ::dup2(o, 1);
    ::dup2(e, 2);
    ::dup2(in, 0);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    std::perror("execv");
    ::_exit(127);
  }
  int wstatus = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (;;) {
    const pid_t w = ::waitpid(pid, &wstatus, WNOHANG);
    if (w == pid) break;
    if (std::chrono::steady_clock::now() - t0 > std::chrono::seconds(kTimeoutS)) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &wstatus, 0);
      r.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (!r.timed_out) {
    if (WIFEXITED(wstatus)) r.status = WEXITSTATUS(wstatus);
    if (WIFSIGNALED(wstatus)) r.signal = WTERMSIG(wstatus);
  }
  r.out = slurp(out_file);
  r.err = slurp(err_file);
  return r;
}

class BadInputTest : public testing::Test {
 public:
  explicit BadInputTest(Case c) : c_(std::move(c)) {}
  void TestBody() override {
    const std::string scratch = g_config.work_dir + "/" + c_.name;
    const std::string out_dir = scratch + ".out";
    const std::string file = scratch + ".file";
    std::system(("rm -rf '" + out_dir + "'").c_str());
    std::ofstream(file) << "a regular file\n";
    const std::string big = g_config.work_dir + "/big.file";
    std::ofstream(big).close();
    ASSERT_EQ(::truncate(big.c_str(), kBigBytes), 0);
    std::vector<std::string> argv{g_config.tool};
    for (std::string a : c_.args) {
      a = replace_all(a, "@IN@", g_config.in_dir);
      a = replace_all(a, "@OUT@", out_dir);
      a = replace_all(a, "@FILE@", file);
      a = replace_all(a, "@BIG@", big);
      argv.push_back(a == "''" ? "" : a);
    }
    const std::string expect =
        replace_all(replace_all(replace_all(c_.expect, "@IN@", g_config.in_dir), "@OUT@", out_dir), "@FILE@", file);
    std::string cmd;
    for (const auto& a : argv) cmd += (cmd.empty() ? "" : " ") + a;
    const Result r = run(argv, scratch);
    SCOPED_TRACE(g_config.cases + ":" + std::to_string(c_.line) + ": " + cmd + "\nstderr: " + r.err.substr(0, 2000));
    ASSERT_FALSE(r.timed_out) << "hung: killed after " << kTimeoutS << " s";
    ASSERT_EQ(r.signal, 0) << "crashed: killed by signal " << r.signal << " (" << strsignal(r.signal) << ")";
    EXPECT_EQ(r.status, c_.exit_status) << "wrong exit status";
    EXPECT_NE(r.err.find(expect), std::string::npos) << "stderr does not say '" << expect << "'";
    if (c_.exit_status != 0) {
      EXPECT_EQ(r.out, "") << "a failed run printed a result on stdout";
    }
  }

 private:
  Case c_;
};

std::vector<Case> read_cases(const std::string& path) {
  std::ifstream f(path);
  if (!f) {
    std::fprintf(stderr, "test_badinput: cannot read %s\n", path.c_str());
    std::exit(2);
  }
  std::vector<Case> cases;
  std::string line;
  int n = 0;
  while (std::getline(f, line)) {
    ++n;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    std::vector<std::string> f4;
    std::size_t p = 0;
    for (int i = 0; i < 3; ++i) {
      const std::size_t q = t.find('|', p);
      if (q == std::string::npos) break;
      f4.push_back(trim(t.substr(p, q - p)));
      p = q + 1;
    }
    f4.push_back(trim(t.substr(p)));
    if (f4.size() != 4) {
      std::fprintf(stderr, "%s:%d: expected 'name | exit | message | arguments'\n", path.c_str(), n);
      std::exit(2);
    }
    Case c;
    c.name = f4[0];
    c.exit_status = std::atoi(f4[1].c_str());
    c.expect = f4[2];
    c.line = n;
    std::istringstream as(f4[3]);
    std::string a;
    while (as >> a) c.args.push_back(a);
    for (const auto& prev : cases)
      if (prev.name == c.name) {
        std::fprintf(stderr, "%s:%d: case '%s' defined twice\n", path.c_str(), n, c.name.c_str());
        std::exit(2);
      }
    cases.push_back(c);
  }
  return cases;
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  if (argc != 5) {
    std::fprintf(stderr, "usage: test_badinput TOOL CASES IN_DIR WORK_DIR\n");
    return 2;
  }
  g_config = {argv[1], argv[2], argv[3], argv[4]};
  ::mkdir(g_config.work_dir.c_str(), 0755);
  const std::vector<Case> cases = read_cases(g_config.cases);
  if (cases.empty()) {
    std::fprintf(stderr, "test_badinput: no cases in %s\n", g_config.cases.c_str());
    return 2;
  }
  for (const Case& c : cases)
    testing::RegisterTest("BadInput", c.name.c_str(), nullptr, nullptr, g_config.cases.c_str(), c.line,
                          [c]() -> testing::Test* { return new BadInputTest(c); });
  return RUN_ALL_TESTS();
}

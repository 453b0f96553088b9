#pragma once
// Runs a shell command line, capturing stdout and stderr together, for the tests that drive
// cocarry-ctl and other tools as a user would.
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace cocarry::testing {

struct ShellRun {
  int rc = -1;  ///< exit status (-1: not started or killed by a signal)
  std::string out;
};

inline ShellRun shell_run(const std::string& cmd) {
  ShellRun r;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (p == nullptr) return r;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p) != nullptr) r.out += buf;
  const int st = pclose(p);
  r.rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

}  // namespace cocarry::testing

#pragma once
// The machine a timing figure was measured on (CPU, clock, caches, kernel, load): every timing
// report states it, since host figures transfer to a board only through these (docs/timing.md).
#include <string>

namespace cocarry::sim {

struct Machine {
  std::string cpu, kernel;
  double mhz = 0;
  long l1d = 0, l1i = 0, l2 = 0, l3 = 0;  ///< [bytes] as the system reports them
  int cpus = 0;
  double load1 = 0;  ///< load average when the measurement started
  std::string scheduling = "SCHED_OTHER";  ///< the measuring thread's policy
};

Machine describe_machine();

/// One line: "AMD EPYC, 2096 MHz, 2 CPUs, L1d 48 KiB, ..., load average 5.1, SCHED_FIFO".
std::string to_text(const Machine& m);
/// A JSON object with the same fields.
std::string to_json(const Machine& m);

}  // namespace cocarry::sim

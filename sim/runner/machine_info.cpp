#include "sim/runner/machine_info.hpp"

#include <sys/utsname.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "toolchain/common/host_io.hpp"

namespace cocarry::sim {

namespace {
long sysconf_or0(int name) {
  const long v = sysconf(name);
  return v > 0 ? v : 0;
}
}  // namespace

Machine describe_machine() {
  Machine mc;
  std::ifstream f("/proc/cpuinfo");
  std::string line;
  while (std::getline(f, line)) {
    if (mc.cpu.empty() && line.rfind("model name", 0) == 0) mc.cpu = line.substr(line.find(':') + 2);
    if (mc.mhz == 0 && line.rfind("cpu MHz", 0) == 0) mc.mhz = std::atof(line.substr(line.find(':') + 1).c_str());
  }
  utsname u{};
  if (uname(&u) == 0) mc.kernel = std::string(u.sysname) + " " + u.release;
  mc.l1d = sysconf_or0(_SC_LEVEL1_DCACHE_SIZE);
  mc.l1i = sysconf_or0(_SC_LEVEL1_ICACHE_SIZE);
  mc.l2 = sysconf_or0(_SC_LEVEL2_CACHE_SIZE);
  mc.l3 = sysconf_or0(_SC_LEVEL3_CACHE_SIZE);
  mc.cpus = static_cast<int>(sysconf_or0(_SC_NPROCESSORS_ONLN));
  double l[3] = {0, 0, 0};
  if (getloadavg(l, 3) > 0) mc.load1 = l[0];
  return mc;
}

std::string to_text(const Machine& mc) {
  char b[512];
  std::snprintf(b, sizeof b,
                "%s, %.0f MHz, %d CPUs, L1d %ld KiB, L1i %ld KiB, L2 %ld KiB, L3 %ld MiB (as reported), %s, load average "
                "%.2f at the start, %s",
                mc.cpu.c_str(), mc.mhz, mc.cpus, mc.l1d / 1024, mc.l1i / 1024, mc.l2 / 1024, mc.l3 / (1024 * 1024),
                mc.kernel.c_str(), mc.load1, mc.scheduling.c_str());
  return b;
}

std::string to_json(const Machine& mc) {
  char b[256];
  std::snprintf(b, sizeof b, ", \"mhz\": %.1f, \"cpus\": %d, \"l1d\": %ld, \"l1i\": %ld, \"l2\": %ld, \"l3\": %ld, \"load1\": %.2f",
                mc.mhz, mc.cpus, mc.l1d, mc.l1i, mc.l2, mc.l3, mc.load1);
  return "{\"cpu\": " + hostio::json_string(mc.cpu) + ", \"kernel\": " + hostio::json_string(mc.kernel) +
         ", \"scheduling\": " + hostio::json_string(mc.scheduling) + b + "}";
}

}  // namespace cocarry::sim

// Telemetry latency on loopback, tick to subscriber: a producer thread stands in for the tick
// (one record every 5 ms into the telemetry ring, stamped with CLOCK_REALTIME when pushed), the
// bridge thread drains and publishes, a subscriber in another process (forked before any DDS
// call) takes cocarry/controller_state and computes reception - stamp. Prints median / p99 /
// max over argv[1] records (default 2000, 10 s). A figure for docs/comm.md, not a test.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <thread>
#include <vector>

#include "cocarry.h"
#include "fw/comm/bridge.hpp"
#include "tests/comm/dds_test_env.hpp"

using namespace cocarry;

namespace {
std::int64_t realtime_ns() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

int subscriber(const comm::DomainConfig& cfg, int n) {
  std::string why;
  const dds_entity_t pp = comm::create_participant(cfg, &why);
  dds_qos_t* q = comm::topic_qos(comm::Topic::kControllerState);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 64);
  const dds_entity_t t = dds_create_topic(pp, &cocarry_comm_ControllerState_desc,
                                          comm::topic_name(comm::Topic::kControllerState), q, nullptr);
  const dds_entity_t r = dds_create_reader(pp, t, q, nullptr);
  dds_delete_qos(q);
  const dds_entity_t ws = dds_create_waitset(pp);
  dds_waitset_attach(ws, dds_create_readcondition(r, DDS_ANY_STATE), r);
  std::vector<double> us;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(5 + n / 100);
  while (static_cast<int>(us.size()) < n && std::chrono::steady_clock::now() < end) {
    dds_waitset_wait(ws, nullptr, 0, DDS_MSECS(100));
    void* s[16] = {nullptr};
    dds_sample_info_t info[16];
    const dds_return_t k = dds_take(r, s, info, 16, 16);
    const std::int64_t now = realtime_ns();
    for (int i = 0; i < k; ++i)
      if (info[i].valid_data) us.push_back(double(now - static_cast<const cocarry_comm_ControllerState*>(s[i])->stamp_ns) * 1e-3);
    if (k > 0) dds_return_loan(r, s, k);
  }
  if (us.empty()) return std::printf("no samples\n"), 1;
  std::sort(us.begin(), us.end());
  std::printf("telemetry latency tick -> other process, %zu records: median %.0f us, p99 %.0f us, max %.0f us\n",
              us.size(), us[us.size() / 2], us[us.size() * 99 / 100], us.back());
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 2000;
  const comm::DomainConfig cfg = cocarry::testing::test_domain();
  const pid_t child = fork();
  if (child == 0) {
    const int rc = subscriber(cfg, n);
    std::fflush(stdout);  // _exit does not flush
    _exit(rc);
  }
  static app::TelemetryRing telemetry;
  static app::CommandRing commands;
  comm::Bridge bridge(telemetry, commands);
  std::string why;
  if (!ok(bridge.open(cfg, &why)) || !ok(bridge.start())) return std::fprintf(stderr, "%s\n", why.c_str()), 1;
  std::this_thread::sleep_for(std::chrono::seconds(1));  // discovery
  for (int k = 0; k < n + 200; ++k) {
    app::TelemetryRecord r;
    r.tick = static_cast<std::uint64_t>(k);
    r.stamp_ns = realtime_ns();
    (void)telemetry.push(r);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    int st = 0;
    if (waitpid(child, &st, WNOHANG) == child) return WIFEXITED(st) ? WEXITSTATUS(st) : 1;
  }
  int st = 0;
  waitpid(child, &st, 0);
  return WIFEXITED(st) ? WEXITSTATUS(st) : 1;
}

// cocarry-ctl: the operator's DDS tool (docs/comm.md). echo a topic, send a command and wait for
// the bridge's answer, measure rates and latency.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "cocarry.h"
#include "fw/app/command.hpp"
#include "fw/app/telemetry.hpp"
#include "fw/comm/events.hpp"
#include "fw/comm/topics.hpp"
#include "fw/comm/ctl/args.hpp"

using namespace cocarry;
using Clock = std::chrono::steady_clock;

namespace {

enum class Use { kWriter, kReader, kLiveReader, kDeepReader };

/// The topic's QoS (topics.hpp), with two reader-side variants: kLiveReader ignores the events'
/// history (send waits for the answer to its own command), kDeepReader keeps 256 samples (stats
/// counts every sample, not only the newest one at each take).
dds_entity_t endpoint(dds_entity_t pp, const dds_topic_descriptor_t* d, comm::Topic t, Use use) {
  dds_qos_t* q = comm::topic_qos(t);
  const dds_entity_t topic = dds_create_topic(pp, d, comm::topic_name(t), q, nullptr);
  if (use == Use::kLiveReader) dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
  if (use == Use::kDeepReader) dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 256);
  const dds_entity_t e = topic < 0                 ? topic
                         : use == Use::kWriter ? dds_create_writer(pp, topic, q, nullptr)
                                               : dds_create_reader(pp, topic, q, nullptr);
  dds_delete_qos(q);
  return e;
}

/// Takes every available sample of a flat type; f(sample, info) each.
template <typename T, typename F>
int drain(dds_entity_t r, F f) {
  void* s[32] = {nullptr};
  dds_sample_info_t info[32];
  const dds_return_t n = dds_take(r, s, info, 32, 32);
  for (int i = 0; i < n; ++i)
    if (info[i].valid_data) f(*static_cast<const T*>(s[i]), info[i]);
  if (n > 0) dds_return_loan(r, s, n);
  return n > 0 ? n : 0;
}

void print(const cocarry_comm_RobotState& m) {
  std::printf("tick %llu stamp %.3f s joints %u base [%.4f %.4f %.4f] q[0..2] [%.4f %.4f %.4f] lankle fz %.1f N\n",
              static_cast<unsigned long long>(m.tick), static_cast<double>(m.stamp_ns) * 1e-9, m.n_joints,
              m.base_position[0], m.base_position[1], m.base_position[2], m.q[0], m.q[1], m.q[2], m.wrench[0][2]);
}
void print(const cocarry_comm_ControllerState& m) {
  std::printf("tick %llu phase %s behaviour %u hold %d support %u qp_it %u com_ref [%.4f %.4f %.4f] com_est [%.4f %.4f %.4f] "
              "fsm %u last_cmd %llu (%u) steps %u params rev %u",
              static_cast<unsigned long long>(m.tick), app::to_string(static_cast<app::Phase>(m.phase)), m.behaviour,
              int(m.hold), m.support, m.qp_iterations, m.com_ref[0], m.com_ref[1], m.com_ref[2], m.com_est[0],
              m.com_est[1], m.com_est[2], m.fsm_state, static_cast<unsigned long long>(m.command_sequence), m.command_status,
              m.n_footsteps, m.param_revision);
  for (int i = 0; i < app::kParamCount; ++i) std::printf(" %s %g", app::kParamSpecs[i].name, m.params[i]);
  std::printf("\n");
}
void print(const cocarry_comm_Timing& m) {
  std::printf("tick %llu frame mean %.1f us max %.1f us p99<= %.1f us; published %llu, commands %llu ok / %llu refused, "
              "overflows telemetry %u command %u\n",
              static_cast<unsigned long long>(m.tick), double(m.frame.mean_ns) * 1e-3, double(m.frame.max_ns) * 1e-3,
              double(m.frame.p99_upper_ns) * 1e-3, static_cast<unsigned long long>(m.published),
              static_cast<unsigned long long>(m.commands_accepted), static_cast<unsigned long long>(m.commands_rejected),
              m.telemetry_overflows, m.command_overflows);
}
void print(const cocarry_comm_Event& m) {
  std::printf("tick %llu %s code %u seq %llu: %s\n", static_cast<unsigned long long>(m.tick),
              comm::to_string(static_cast<comm::EventKind>(m.kind)), m.code, static_cast<unsigned long long>(m.seq),
              m.reason);
}

template <typename T>
int echo(dds_entity_t pp, const dds_topic_descriptor_t* d, comm::Topic t, const ctl::Args& a) {
  const dds_entity_t r = endpoint(pp, d, t, Use::kReader);
  if (r < 0) return std::fprintf(stderr, "cocarry-ctl: reader: %s\n", dds_strretcode(r)), 1;
  int printed = 0;
  const auto end = Clock::now() + std::chrono::duration<double>(a.seconds);
  while (Clock::now() < end && (a.count == 0 || printed < a.count)) {
    drain<T>(r, [&](const T& m, const dds_sample_info_t&) {
      if (a.count == 0 || printed < a.count) {
        print(m);
        ++printed;
      }
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  std::fflush(stdout);
  if (printed == 0) return std::fprintf(stderr, "cocarry-ctl: no %s sample in %.1f s (domain %u)\n", comm::topic_name(t), a.seconds, a.domain.domain), 3;
  return 0;
}

int send(dds_entity_t pp, ctl::Args a) {
  const dds_entity_t w = endpoint(pp, &cocarry_comm_Command_desc, comm::Topic::kCommand, Use::kWriter);
  const dds_entity_t ev = endpoint(pp, &cocarry_comm_Event_desc, comm::Topic::kEvents, Use::kLiveReader);
  if (w < 0 || ev < 0) {  // with DDS Security: this identity's grant does not allow it
    return std::fprintf(stderr, "cocarry-ctl: cannot create the %s endpoint: %s\n", w < 0 ? "command writer" : "events reader",
                        dds_strretcode(w < 0 ? w : ev)), 1;
  }
  if (!a.seq_given) {  // strictly increasing across invocations: wall-clock microseconds
    a.command.seq = static_cast<std::uint64_t>(
        std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
  }
  const auto deadline = Clock::now() + std::chrono::seconds(3);
  // Both ends matched before writing: the answer comes on a reader without history.
  dds_publication_matched_status_t st{};
  dds_subscription_matched_status_t sr{};
  const auto matched = [&] {
    return dds_get_publication_matched_status(w, &st) == DDS_RETCODE_OK && st.current_count > 0 &&
           dds_get_subscription_matched_status(ev, &sr) == DDS_RETCODE_OK && sr.current_count > 0;
  };
  while (!matched() && Clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  if (st.current_count == 0 || sr.current_count == 0) {
    return std::fprintf(stderr, "cocarry-ctl: no bridge on domain %u\n", a.domain.domain), 3;
  }
  if (dds_write(w, &a.command) < 0) return std::fprintf(stderr, "cocarry-ctl: write failed\n"), 1;
  int result = -1;
  while (result < 0 && Clock::now() < deadline + std::chrono::seconds(2)) {
    drain<cocarry_comm_Event>(ev, [&](const cocarry_comm_Event& e, const dds_sample_info_t&) {
      if (e.seq != a.command.seq) return;
      if (e.kind == static_cast<std::uint8_t>(comm::EventKind::kCommandAccepted)) result = 0;
      else if (e.kind == static_cast<std::uint8_t>(comm::EventKind::kCommandRejected)) result = 4;
      else return;
      std::printf("seq %llu %s: %s\n", static_cast<unsigned long long>(e.seq),
                  result == 0 ? "accepted" : "rejected", e.reason);
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  std::fflush(stdout);
  if (result < 0) return std::fprintf(stderr, "cocarry-ctl: no answer from the bridge for seq %llu\n", static_cast<unsigned long long>(a.command.seq)), 3;
  return result;
}

struct Series {
  std::vector<double> latency_us;
  std::uint64_t first = 0, last = 0, n = 0;
  void add(std::uint64_t tick, const dds_sample_info_t& info) {
    // Writer's source timestamp -> now, both CLOCK_REALTIME: the DDS transit (same machine,
    // or two machines with synchronised clocks).
    latency_us.push_back(static_cast<double>(dds_time() - info.source_timestamp) * 1e-3);
    if (n == 0) first = tick;
    last = tick;
    ++n;
  }
  void report(const char* name, double seconds) {
    if (n == 0) {
      std::printf("%-18s no samples\n", name);
      return;
    }
    std::sort(latency_us.begin(), latency_us.end());
    const auto q = [&](double p) { return latency_us[std::min(latency_us.size() - 1, static_cast<std::size_t>(p * double(latency_us.size())))]; };
    const std::uint64_t span = last - first + 1;
    std::printf("%-18s %7.1f Hz  latency median %.0f us p99 %.0f us max %.0f us  lost %llu of %llu\n", name,
                double(n) / seconds, q(0.5), q(0.99), latency_us.back(), static_cast<unsigned long long>(span > n ? span - n : 0),
                static_cast<unsigned long long>(span));
  }
};

int stats(dds_entity_t pp, const ctl::Args& a) {
  const dds_entity_t rs = endpoint(pp, &cocarry_comm_RobotState_desc, comm::Topic::kRobotState, Use::kDeepReader);
  const dds_entity_t cs = endpoint(pp, &cocarry_comm_ControllerState_desc, comm::Topic::kControllerState, Use::kDeepReader);
  const dds_entity_t tm = endpoint(pp, &cocarry_comm_Timing_desc, comm::Topic::kTiming, Use::kReader);
  Series r, c;
  cocarry_comm_Timing timing{};
  bool have_timing = false;
  const auto end = Clock::now() + std::chrono::duration<double>(a.seconds);
  while (Clock::now() < end) {
    drain<cocarry_comm_RobotState>(rs, [&](const cocarry_comm_RobotState& m, const dds_sample_info_t& i) { r.add(m.tick, i); });
    drain<cocarry_comm_ControllerState>(cs, [&](const cocarry_comm_ControllerState& m, const dds_sample_info_t& i) { c.add(m.tick, i); });
    drain<cocarry_comm_Timing>(tm, [&](const cocarry_comm_Timing& m, const dds_sample_info_t&) { timing = m; have_timing = true; });
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  r.report("robot_state", a.seconds);
  c.report("controller_state", a.seconds);
  if (have_timing) print(timing);
  std::fflush(stdout);
  return r.n + c.n > 0 ? 0 : 3;
}

}  // namespace

int main(int argc, char** argv) {
  ctl::Args a;
  std::string error;
  if (!ctl::parse(std::vector<std::string>(argv + 1, argv + argc), a, error)) {
    std::fprintf(stderr, "cocarry-ctl: %s\n%s", error.c_str(), ctl::usage());
    return 2;
  }
  if (a.verb == ctl::Verb::kHelp) return std::printf("%s", ctl::usage()), 0;
  std::string why;
  const dds_entity_t pp = comm::create_participant(a.domain, &why);
  if (pp < 0) return std::fprintf(stderr, "cocarry-ctl: %s\n", why.c_str()), 1;
  int rc = 0;
  switch (a.verb) {
    case ctl::Verb::kEcho:
      if (a.topic == "robot_state") rc = echo<cocarry_comm_RobotState>(pp, &cocarry_comm_RobotState_desc, comm::Topic::kRobotState, a);
      else if (a.topic == "controller_state") rc = echo<cocarry_comm_ControllerState>(pp, &cocarry_comm_ControllerState_desc, comm::Topic::kControllerState, a);
      else if (a.topic == "timing") rc = echo<cocarry_comm_Timing>(pp, &cocarry_comm_Timing_desc, comm::Topic::kTiming, a);
      else rc = echo<cocarry_comm_Event>(pp, &cocarry_comm_Event_desc, comm::Topic::kEvents, a);
      break;
    case ctl::Verb::kSend: rc = send(pp, a); break;
    case ctl::Verb::kStats: rc = stats(pp, a); break;
    case ctl::Verb::kHelp: break;
  }
  dds_delete(pp);
  return rc;
}

#include "fw/comm/bridge.hpp"

#include <cstring>
#include <ctime>

#include "fw/comm/topics.hpp"

namespace cocarry::comm {
namespace {

dds_entity_t make_topic(dds_entity_t pp, const dds_topic_descriptor_t* d, const char* name, Topic t) {
  dds_qos_t* q = topic_qos(t);
  const dds_entity_t topic = dds_create_topic(pp, d, name, q, nullptr);
  dds_delete_qos(q);
  return topic;
}

dds_entity_t make_writer(dds_entity_t pp, const dds_topic_descriptor_t* d, const char* name, Topic t) {
  const dds_entity_t topic = make_topic(pp, d, name, t);
  if (topic < 0) return topic;
  dds_qos_t* q = topic_qos(t);
  const dds_entity_t w = dds_create_writer(pp, topic, q, nullptr);
  dds_delete_qos(q);
  return w;
}

}  // namespace

Bridge::Bridge(app::TelemetryRing& telemetry, app::CommandRing& commands, app::TimingRing* timing,
               BridgeSettings settings)
    : telemetry_(telemetry),
      commands_(commands),
      timing_(timing),
      settings_(settings),
      check_(settings.limits, settings.min_command_interval_ns) {
  if (settings_.twin_decimation <= 0) settings_.twin_decimation = kTwinDecimation;
}

Bridge::~Bridge() {
  stop();
  if (participant_ > 0) dds_delete(participant_);
}

std::int64_t Bridge::now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

Status Bridge::open(const DomainConfig& config, std::string* reason) {
  if (participant_ > 0) return Status::kOk;
  participant_ = create_participant(config, reason);
  if (participant_ < 0) return Status::kFault;
  struct W {
    dds_entity_t* out;
    const dds_topic_descriptor_t* d;
    const char* name;
    Topic t;
  };
  const W writers[] = {
      {&w_robot_, &cocarry_comm_RobotState_desc, topic_name(Topic::kRobotState), Topic::kRobotState},
      {&w_controller_, &cocarry_comm_ControllerState_desc, topic_name(Topic::kControllerState), Topic::kControllerState},
      {&w_timing_, &cocarry_comm_Timing_desc, topic_name(Topic::kTiming), Topic::kTiming},
      {&w_events_, &cocarry_comm_Event_desc, topic_name(Topic::kEvents), Topic::kEvents},
      {&w_joints_, &sensor_msgs_msg_dds__JointState__desc, topic_name(Topic::kJointStates), Topic::kJointStates},
      {&w_odom_, &nav_msgs_msg_dds__Odometry__desc, topic_name(Topic::kOdometry), Topic::kOdometry},
      {&w_wrench_[0], &geometry_msgs_msg_dds__WrenchStamped__desc, wrench_topic_name(0), Topic::kWrench},
      {&w_wrench_[1], &geometry_msgs_msg_dds__WrenchStamped__desc, wrench_topic_name(1), Topic::kWrench},
      {&w_wrench_[2], &geometry_msgs_msg_dds__WrenchStamped__desc, wrench_topic_name(2), Topic::kWrench},
      {&w_wrench_[3], &geometry_msgs_msg_dds__WrenchStamped__desc, wrench_topic_name(3), Topic::kWrench},
  };
  for (const W& w : writers) {
    *w.out = make_writer(participant_, w.d, w.name, w.t);
    if (*w.out < 0) {
      if (reason != nullptr) *reason = std::string("writer ") + w.name + ": " + dds_strretcode(*w.out);
      return Status::kFault;
    }
  }
  const dds_entity_t topic = make_topic(participant_, &cocarry_comm_Command_desc, topic_name(Topic::kCommand), Topic::kCommand);
  dds_qos_t* q = topic_qos(Topic::kCommand);
  r_command_ = topic < 0 ? topic : dds_create_reader(participant_, topic, q, nullptr);
  dds_delete_qos(q);
  if (r_command_ < 0) {
    if (reason != nullptr) *reason = std::string("command reader: ") + dds_strretcode(r_command_);
    return Status::kFault;
  }
  waitset_ = dds_create_waitset(participant_);
  const dds_entity_t cond = dds_create_readcondition(r_command_, DDS_ANY_STATE);
  if (waitset_ < 0 || cond < 0 || dds_waitset_attach(waitset_, cond, r_command_) < 0) {
    if (reason != nullptr) *reason = "command waitset";
    return Status::kFault;
  }
  return Status::kOk;
}

Status Bridge::start() {
  if (participant_ <= 0) return Status::kNotReady;
  if (running_.exchange(true)) return Status::kOk;
  thread_ = std::thread([this] {
    while (running_.load(std::memory_order_relaxed)) {
      if (poll_once() == 0) dds_waitset_wait(waitset_, nullptr, 0, settings_.idle_wait_ns);
    }
  });
  return Status::kOk;
}

void Bridge::stop() {
  if (!running_.exchange(false)) return;
  if (thread_.joinable()) thread_.join();
}

std::uint32_t Bridge::poll_once() {
  if (participant_ <= 0) return 0;
  take_commands();
  std::uint32_t n = 0;
  app::TelemetryRecord r;
  // Bounded: at most one ring's worth per pass, the rest waits for the next one.
  while (n < app::kTelemetryCapacity && ok(telemetry_.pop(r))) {
    watch(r);
    publish(r);
    ++n;
    if (r.tick >= last_timing_tick_ + kTimingPeriodTicks) publish_timing(r.tick);
  }
  const std::uint32_t tele = telemetry_.overflows();
  if (tele != reported_tele_overflows_) {
    event(EventKind::kOverflow, 0, 0, "telemetry ring: " + std::to_string(tele - reported_tele_overflows_) + " records lost");
    reported_tele_overflows_ = tele;
  }
  const std::uint64_t cmd = cmd_overflows_.load();
  if (cmd != reported_cmd_overflows_) {
    event(EventKind::kOverflow, 1, 0, "command ring: " + std::to_string(cmd - reported_cmd_overflows_) + " commands lost");
    reported_cmd_overflows_ = cmd;
  }
  return n;
}

void Bridge::write(dds_entity_t w, const void* sample) {
  if (dds_write(w, sample) < 0) write_errors_.fetch_add(1);
}

void Bridge::publish(const app::TelemetryRecord& r) {
  cocarry_comm_RobotState rs{};
  to_robot_state(r, rs);
  write(w_robot_, &rs);
  cocarry_comm_ControllerState cs{};
  to_controller_state(r, cs);
  write(w_controller_, &cs);
  published_.fetch_add(1);
  if (settings_.ros2_twins && decimation_++ % static_cast<std::uint64_t>(settings_.twin_decimation) == 0) {
    twins_.fill(r);
    write(w_joints_, &twins_.joints());
    write(w_odom_, &twins_.odometry());
    for (int k = 0; k < hal::kNumForceSensors; ++k) write(w_wrench_[k], &twins_.wrench(k));
    twins_count_.fetch_add(1);
  }
}

void Bridge::watch(const app::TelemetryRecord& r) {
  tick_ = r.tick;
  if (!seen_ || r.phase != last_.phase) {
    event(EventKind::kPhaseChanged, static_cast<std::uint8_t>(r.phase), 0, std::string("phase ") + app::to_string(r.phase));
  }
  if (seen_ && r.fsm_state != last_.fsm_state) {
    event(EventKind::kFsmStateChanged, r.fsm_state, 0, "fsm state " + std::to_string(r.fsm_state));
  }
  if (seen_ && r.tick_status != last_.tick_status && r.tick_status != 0) {
    event(EventKind::kFault, r.tick_status, 0, "tick status " + std::to_string(r.tick_status));
  }
  if (r.commands_applied != (seen_ ? last_.commands_applied : 0u)) {
    event(EventKind::kCommandApplied, r.command_status, r.command_sequence,
          std::string(app::to_string(static_cast<app::CommandKind>(r.command_kind))) + ": " +
              to_string(static_cast<Status>(r.command_status)));
  }
  last_ = r;
  seen_ = true;
}

void Bridge::take_commands() {
  constexpr int kMax = 16;
  void* samples[kMax] = {nullptr};
  dds_sample_info_t infos[kMax];
  const dds_return_t n = dds_take(r_command_, samples, infos, kMax, kMax);
  if (n <= 0) return;
  for (int i = 0; i < n; ++i) {
    if (!infos[i].valid_data) continue;
    const auto& c = *static_cast<const cocarry_comm_Command*>(samples[i]);
    CheckResult res = check_.check(c, now_ns());
    if (res.reject == Reject::kNone && !ok(commands_.push(res.record))) {
      cmd_overflows_.fetch_add(1);
      res.reject = Reject::kRingFull;
      res.reason = std::string(to_string(Reject::kRingFull)) + ": the tick is not draining commands";
    }
    if (res.reject == Reject::kNone) {
      accepted_.fetch_add(1);
      event(EventKind::kCommandAccepted, 0, c.seq, app::to_string(res.record.kind));
    } else {
      rejected_.fetch_add(1);
      event(EventKind::kCommandRejected, static_cast<std::uint8_t>(res.reject), c.seq, res.reason);
    }
  }
  dds_return_loan(r_command_, samples, n);
}

void Bridge::publish_timing(std::uint64_t tick) {
  last_timing_tick_ = tick;
  if (timing_ != nullptr) {
    app::TimingRecord t;
    while (ok(timing_->pop(t))) timing_record_ = t;  // the newest
  }
  cocarry_comm_Timing s{};
  s.tick = tick;
  const auto put = [](const app::TaskTimingRecord& a, cocarry_comm_TaskTiming& b) {
    b.count = a.count;
    b.overruns = a.overruns;
    b.mean_ns = a.mean_ns;
    b.max_ns = a.max_ns;
    b.p99_upper_ns = a.p99_upper_ns;
  };
  for (int k = 0; k < exec::kTaskCount; ++k) put(timing_record_.task[k], s.task[k]);
  put(timing_record_.frame, s.frame);
  s.telemetry_overflows = telemetry_.overflows();
  s.command_overflows = static_cast<std::uint32_t>(cmd_overflows_.load());
  s.published = published_.load();
  s.commands_accepted = accepted_.load();
  s.commands_rejected = rejected_.load();
  write(w_timing_, &s);
}

void Bridge::event(EventKind k, std::uint8_t code, std::uint64_t seq, const std::string& reason) {
  cocarry_comm_Event e{};
  e.tick = tick_;
  e.kind = static_cast<std::uint8_t>(k);
  e.code = code;
  e.seq = seq;
  std::strncpy(e.reason, reason.c_str(), sizeof e.reason - 1);
  write(w_events_, &e);
  events_.fetch_add(1);
}

BridgeStats Bridge::stats() const {
  BridgeStats s;
  s.published = published_.load();
  s.twins_published = twins_count_.load();
  s.commands_accepted = accepted_.load();
  s.commands_rejected = rejected_.load();
  s.command_overflows = cmd_overflows_.load();
  s.events = events_.load();
  s.write_errors = write_errors_.load();
  s.telemetry_overflows = telemetry_.overflows();
  return s;
}

}  // namespace cocarry::comm

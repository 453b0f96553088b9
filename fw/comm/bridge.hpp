#pragma once
// The DDS bridge: the only thread that talks DDS on the robot side. It drains the controller's
// telemetry ring (publishing cocarry/robot_state, cocarry/controller_state and the ROS 2 twins),
// takes cocarry/command samples, validates them (CommandCheck) and copies the accepted ones into
// the command ring, and reports on cocarry/events (state changes, faults, accepted / rejected /
// applied commands, overflows) and cocarry/timing. The real-time tick only touches the rings.
#include <atomic>
#include <cstdint>
#include <string>
#include <thread>

#include <dds/dds.h>

#include "fw/app/command.hpp"
#include "fw/app/telemetry.hpp"
#include "fw/app/timing.hpp"
#include "fw/comm/command_check.hpp"
#include "fw/comm/convert.hpp"
#include "fw/comm/domain.hpp"

namespace cocarry::comm {

struct BridgeSettings {
  app::ModeLimits limits{};  ///< the controller's (AppSettings::mode_limits): one set of limits
  std::int64_t min_command_interval_ns = CommandCheck::kDefaultMinIntervalNs;
  bool ros2_twins = true;
  int twin_decimation = 0;   ///< 0: kTwinDecimation
  std::int64_t idle_wait_ns = 1'000'000;  ///< [ns] wait for a command when the ring was empty
};

struct BridgeStats {
  std::uint64_t published = 0;          ///< telemetry records published
  std::uint64_t twins_published = 0;    ///< records published as ROS 2 twins
  std::uint64_t commands_accepted = 0;
  std::uint64_t commands_rejected = 0;
  std::uint64_t command_overflows = 0;  ///< accepted commands the command ring refused
  std::uint64_t events = 0;
  std::uint64_t write_errors = 0;       ///< dds_write failures
  std::uint32_t telemetry_overflows = 0;  ///< records the telemetry ring refused (tick side)
};

class Bridge {
 public:
  Bridge(app::TelemetryRing& telemetry, app::CommandRing& commands, app::TimingRing* timing = nullptr,
         BridgeSettings settings = {});
  ~Bridge();
  Bridge(const Bridge&) = delete;
  Bridge& operator=(const Bridge&) = delete;

  /// Participant, topics, writers, the command reader. kInvalidInput / kFault with a reason.
  Status open(const DomainConfig& config, std::string* reason = nullptr);
  /// Runs poll_once() on a thread of its own until stop().
  Status start();
  void stop();
  /// One pass (tests call it directly instead of start()): drains the telemetry ring, takes and
  /// validates commands, publishes events and, every kTimingPeriodTicks, the timing sample.
  /// Returns the number of telemetry records drained.
  std::uint32_t poll_once();

  BridgeStats stats() const;
  dds_entity_t participant() const { return participant_; }

 private:
  void publish(const app::TelemetryRecord& r);
  void watch(const app::TelemetryRecord& r);
  void take_commands();
  void publish_timing(std::uint64_t tick);
  void event(EventKind k, std::uint8_t code, std::uint64_t seq, const std::string& reason);
  void write(dds_entity_t w, const void* sample);
  static std::int64_t now_ns();

  app::TelemetryRing& telemetry_;
  app::CommandRing& commands_;
  app::TimingRing* timing_;
  BridgeSettings settings_;
  CommandCheck check_;
  Ros2Twins twins_;

  dds_entity_t participant_ = 0, waitset_ = 0;
  dds_entity_t w_robot_ = 0, w_controller_ = 0, w_timing_ = 0, w_events_ = 0;
  dds_entity_t w_joints_ = 0, w_odom_ = 0, w_wrench_[hal::kNumForceSensors] = {};
  dds_entity_t r_command_ = 0;

  std::thread thread_;
  std::atomic<bool> running_{false};

  // Bridge-thread state.
  bool seen_ = false;
  std::uint64_t tick_ = 0;  ///< the newest record's tick (events carry it)
  app::TelemetryRecord last_{};
  app::TimingRecord timing_record_{};
  std::uint64_t last_timing_tick_ = 0;
  std::uint32_t reported_tele_overflows_ = 0;
  std::uint64_t reported_cmd_overflows_ = 0;
  std::uint64_t decimation_ = 0;

  // Counters read from any thread.
  std::atomic<std::uint64_t> published_{0}, twins_count_{0}, accepted_{0}, rejected_{0}, cmd_overflows_{0}, events_{0},
      write_errors_{0};
};

}  // namespace cocarry::comm

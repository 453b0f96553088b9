// cocarry-fw: the firmware (fw/app on the SIL board, scheduled by the executive) of a two-process
// SIL run; the plant is cocarry-plant, the bus frames travel over DDS in lockstep. Writes the
// telemetry per tick (--out CSV) or publishes it (--bridge: the fw/comm bridge, cocarry-ctl
// sees the robot), and prints the wall time per tick. --scenario: the scenario's firmware side
// (modes, tuning, ramp) against cocarry-plant --scenario with the same file.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <vector>

#include "fw/comm/bridge.hpp"
#include "fw/comm/sil_link.hpp"
#include "sim/runner/firmware_loop.hpp"
#include "sim/runner/runner.hpp"
#include "sim/dds/options.hpp"
#include "sim/dds/telemetry_csv.hpp"

using namespace cocarry;

int main(int argc, char** argv) {
  silrun::Options o;
  std::string error;
  if (!silrun::parse_options(argc, argv, true, o, error) || (o.bridge && !o.out.empty())) {
    if (error.empty()) error = "--out and --bridge both read the telemetry ring: choose one";
    std::fprintf(stderr, "cocarry-fw: %s\nusage: cocarry-fw [--domain N] [--interface I] [--peer A]... [--seconds S] "
                         "[--scenario FILE.yaml] [--ramp S] [--out FILE.csv | --bridge] [--peer-timeout S]\n", error.c_str());
    return 2;
  }
  std::FILE* csv = nullptr;
  if (!o.out.empty() && (csv = std::fopen(o.out.c_str(), "w")) == nullptr) {
    return std::fprintf(stderr, "cocarry-fw: cannot write %s\n", o.out.c_str()), 3;
  }
  // The firmware is initialised (model, solvers: not real-time) before the plant is waited for:
  // the plant's first frame then gets its answer at once.
  // A scenario gives the firmware its initial mode, timed mode requests, tuning and ramp (as the
  // in-process runner does: sim::scenario_modes, sim::apply_scenario_tuning).
  sim::Scenario sc;
  app::ModeCommand initial{};
  std::vector<sim::ModeEvent> events;
  if (!o.scenario.empty()) {
    if (!sim::load_scenario(o.scenario, sc, error)) return std::fprintf(stderr, "cocarry-fw: %s\n", error.c_str()), 2;
    if (sc.controller != sim::ControllerKind::kFirmware) {
      std::fprintf(stderr, "cocarry-fw: %s: needs controller.kind firmware\n", o.scenario.c_str());
      return 2;
    }
    sim::scenario_modes(sc, initial, events);
    if (!o.ramp_given) o.ramp = sc.ramp_time;
    if (!o.seconds_given) o.seconds = sc.duration;
  }
  auto port = std::make_unique<comm::DdsBusPort>();
  auto board = std::make_unique<sil::SilBoard>(*port);
  const bool tuned = !o.scenario.empty();
  std::unique_ptr<sim::FirmwareLoop> fw = sim::FirmwareLoop::create(
      *board, initial, o.ramp, std::move(events),
      [&](app::AppSettings<double>& s) {
        if (tuned) sim::apply_scenario_tuning(sc, s);
      },
      error);
  if (!fw) return std::fprintf(stderr, "cocarry-fw: %s\n", error.c_str()), 1;
  if (!ok(port->open(o.domain, hal::Nanoseconds(2'000'000'000), hal::Nanoseconds(static_cast<std::int64_t>(o.peer_timeout * 1e9)), &error))) {
    return std::fprintf(stderr, "cocarry-fw: %s\n", error.c_str()), 3;
  }
  // A carrying-FSM scenario: the operator's timed requests and the plant's perception of the
  // object reach the FSM after the board's wait (the perception came with the plant's frame),
  // in the in-process runner's order (requests, then perception).
  double t_frame = 0.0;
  std::size_t next_request = 0;
  if (!o.scenario.empty() && sc.carry) {
    fw->set_before_read([&] {
      while (next_request < sc.carry_events.size() && sc.carry_events[next_request].t <= t_frame + 1e-9) {
        fw->app().carry_request(sc.carry_events[next_request++].request);
      }
      if (!sc.has_object) return;
      const cocarry_comm_BusCycle& c = port->received();
      app::PerceivedObject seen;
      seen.valid = c.perceived;
      seen.stamp_us = c.perceived_stamp_us;
      seen.position = Eigen::Vector3d(c.perceived_position[0], c.perceived_position[1], c.perceived_position[2]);
      seen.orientation = Eigen::Quaterniond(c.perceived_orientation[3], c.perceived_orientation[0],
                                            c.perceived_orientation[1], c.perceived_orientation[2]);
      fw->app().perceive_object(seen);
    });
  }
  static app::TimingRing timing;
  std::unique_ptr<comm::Bridge> bridge;
  if (o.bridge) {
    comm::BridgeSettings bs;
    bs.limits = fw->app().settings().mode_limits;
    bridge = std::make_unique<comm::Bridge>(fw->app().telemetry(), fw->app().commands(), &timing, bs);
    if (!ok(bridge->open(o.domain, &error)) || !ok(bridge->start())) return std::fprintf(stderr, "cocarry-fw: %s\n", error.c_str()), 3;
  }
  if (csv != nullptr) silrun::write_csv_header(csv);
  const long ticks = static_cast<long>(o.seconds / 0.005 + 0.5);
  std::vector<double> wall_us;
  wall_us.reserve(static_cast<std::size_t>(ticks));
  long done = 0;
  int rc = 0;
  for (; done < ticks; ++done) {
    const auto t0 = std::chrono::steady_clock::now();
    t_frame = 0.005 * static_cast<double>(done);
    const exec::FrameOutcome out = fw->step(t_frame);
    // The gripper command and FSM state go to the plant with this frame's answer.
    port->set_firmware_state(fw->app().gripper_command(), fw->app().last_record().fsm_state);
    wall_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    if (out.status != Status::kOk || port->cycle() != static_cast<std::uint64_t>(done + 1)) {
      std::fprintf(stderr, "cocarry-fw: frame %ld: %s (plant cycle %llu)\n", done, to_string(out.status),
                   static_cast<unsigned long long>(port->cycle()));
      rc = 4;
      break;
    }
    if (csv != nullptr) {
      app::TelemetryRecord r;
      while (ok(fw->app().telemetry().pop(r))) silrun::write_csv_row(csv, r);
    }
    if (bridge && done % 200 == 199) (void)timing.push(app::timing_of(fw->measured(), static_cast<std::uint64_t>(done)));
  }
  // The last commands answer the plant's last frame (it waits for them before it stops).
  hal::Nanoseconds start{};
  std::uint32_t missed = 0;
  (void)port->wait_next_frame(start, missed);
  if (bridge) bridge->stop();
  if (csv != nullptr) std::fclose(csv);
  std::sort(wall_us.begin(), wall_us.end());
  const auto q = [&](double p) { return wall_us.empty() ? 0.0 : wall_us[std::min(wall_us.size() - 1, static_cast<std::size_t>(p * double(wall_us.size())))]; };
  std::printf("{\"ticks\": %ld, \"phase\": \"%s\", \"wall_us_per_tick\": {\"median\": %.1f, \"p99\": %.1f, \"max\": %.1f}, "
              "\"missed_frames\": %u}\n",
              done, app::to_string(fw->app().phase()), q(0.5), q(0.99), wall_us.empty() ? 0.0 : wall_us.back(),
              board->missed_frames());
  return rc;
}

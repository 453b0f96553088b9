// cocarry-plant: the Bullet plant of a two-process SIL run; the firmware is cocarry-fw, the bus
// frames travel over DDS in lockstep (fw/comm/sil_link.hpp, docs/comm.md). Without --scenario
// the standing robot (standing_plant.hpp); with one, the scenario runner's plant side (object,
// stands, partner, pushes, scripted grasps: sim::Runner::create_plant).
#include <chrono>
#include <cstdio>
#include <memory>

#include "fw/comm/sil_link.hpp"
#include "sim/dds/options.hpp"
#include "sim/dds/standing_plant.hpp"
#include "sim/runner/runner.hpp"

using namespace cocarry;

int main(int argc, char** argv) {
  silrun::Options o;
  std::string error;
  if (!silrun::parse_options(argc, argv, false, o, error)) {
    std::fprintf(stderr, "cocarry-plant: %s\nusage: cocarry-plant [--domain N] [--interface I] [--peer A]... "
                         "[--scenario FILE.yaml] [--seconds S] [--peer-timeout S]\n", error.c_str());
    return 2;
  }
  std::unique_ptr<silrun::StandingPlant> standing;
  std::unique_ptr<sim::Runner> scenario;
  if (o.scenario.empty()) {
    standing = silrun::StandingPlant::create(error);
  } else {
    sim::Scenario sc;
    if (sim::load_scenario(o.scenario, sc, error)) scenario = sim::Runner::create_plant(sc, error);
    if (scenario && !o.seconds_given) o.seconds = sc.duration;
  }
  if (!standing && !scenario) return std::fprintf(stderr, "cocarry-plant: %s\n", error.c_str()), 1;
  auto link = std::make_unique<comm::DdsPlantLink>();
  if (!ok(link->open(o.domain, hal::Nanoseconds(static_cast<std::int64_t>(o.peer_timeout * 1e9)), &error))) {
    return std::fprintf(stderr, "cocarry-plant: %s\n", error.c_str()), 3;
  }
  auto port = std::make_unique<sil::PlantPort>(*link);
  const long frames = static_cast<long>(o.seconds / 0.005 + 0.5);
  long done = 0;
  auto t0 = std::chrono::steady_clock::now();
  for (; done < frames; ++done) {
    if (done == 1) t0 = std::chrono::steady_clock::now();  // wall time of frames 2..N: lockstep only
    // The firmware's answer to the last frame (none before the first), then the next 5 ms.
    // The first answer may wait for the firmware's start-up; later ones come within a frame.
    const double wait_s = done == 1 ? o.peer_timeout : 2.0;
    if (done > 0 && !link->wait_commands(hal::Nanoseconds(static_cast<std::int64_t>(wait_s * 1e9)))) break;
    if (standing) {
      standing->frame(*port);
      continue;
    }
    // The side channel (sil.idl), in the in-process runner's order: the firmware's last outputs,
    // then the perception at this frame's start, then the frame.
    if (done > 0) {
      app::TelemetryRecord r;
      r.fsm_state = link->received().fsm_state;
      scenario->firmware_output(r, link->received().gripper);
    }
    const app::PerceivedObject seen = scenario->perception();
    cocarry_comm_BusCycle& out = link->outgoing();
    out.perceived = seen.valid;
    out.perceived_stamp_us = seen.stamp_us;
    for (int i = 0; i < 3; ++i) out.perceived_position[i] = seen.position(i);
    const Eigen::Quaterniond& q = seen.orientation;
    out.perceived_orientation[0] = q.x();
    out.perceived_orientation[1] = q.y();
    out.perceived_orientation[2] = q.z();
    out.perceived_orientation[3] = q.w();
    scenario->plant_frame(*port);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const sim::Plant& p = standing ? standing->plant() : scenario->plant();
  const Eigen::Vector3d com = p.com();
  std::printf("{\"frames\": %ld, \"sim_time_s\": %.3f, \"wall_s\": %.3f, \"com\": [%.17g, %.17g, %.17g]", done, p.time(),
              wall, com.x(), com.y(), com.z());
  if (scenario && scenario->object() != nullptr) {
    const Eigen::Vector3d x = scenario->object()->pose().translation();
    std::printf(", \"object\": [%.17g, %.17g, %.17g]", x.x(), x.y(), x.z());
  }
  std::printf("}\n");
  return done == frames ? 0 : 4;
}

// cocarry-plant: the Bullet plant of a two-process SIL run; the firmware is cocarry-fw, the bus
// frames travel over DDS in lockstep (fw/comm/sil_link.hpp, docs/comm.md).
#include <chrono>
#include <cstdio>
#include <memory>

#include "fw/comm/sil_link.hpp"
#include "sim/dds/options.hpp"
#include "sim/dds/standing_plant.hpp"

using namespace cocarry;

int main(int argc, char** argv) {
  silrun::Options o;
  std::string error;
  if (!silrun::parse_options(argc, argv, false, o, error)) {
    std::fprintf(stderr, "cocarry-plant: %s\nusage: cocarry-plant [--domain N] [--interface I] [--peer A]... "
                         "[--seconds S] [--peer-timeout S]\n", error.c_str());
    return 2;
  }
  std::unique_ptr<silrun::StandingPlant> plant = silrun::StandingPlant::create(error);
  if (!plant) return std::fprintf(stderr, "cocarry-plant: %s\n", error.c_str()), 1;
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
    plant->frame(*port);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const Eigen::Vector3d com = plant->plant().com();
  std::printf("{\"frames\": %ld, \"sim_time_s\": %.3f, \"wall_s\": %.3f, \"com\": [%.17g, %.17g, %.17g]}\n", done,
              plant->plant().time(), wall, com.x(), com.y(), com.z());
  return done == frames ? 0 : 4;
}

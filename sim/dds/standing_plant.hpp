#pragma once
// The plant side of a SIL run without a scenario: the Bullet plant (JVRC-1, default settings)
// set down in the firmware's standing posture, no object, no partner. One frame() per 5 ms:
// the bus commands received -> servos, five 1 ms steps, the sensors -> bus frames. Used by
// cocarry-plant (over DDS) and by the in-process reference run it is compared with.
#include <memory>
#include <string>
#include <vector>

#include "boards/sil/plant_port.hpp"
#include "sim/plant/plant.hpp"
#include "sim/runner/plant_bus.hpp"

namespace cocarry::silrun {

class StandingPlant {
 public:
  static constexpr int kStepsPerFrame = 5;  ///< 1 ms plant steps per 5 ms bus frame

  /// nullptr and a message when the robot cannot be loaded.
  static std::unique_ptr<StandingPlant> create(std::string& error);

  /// One bus frame: commands in, 5 ms simulated, sensors out.
  void frame(sil::PlantPort& port);

  const sim::Plant& plant() const { return *plant_; }

 private:
  StandingPlant() = default;
  std::unique_ptr<sim::Plant> plant_;
  sim::PlantBus bus_;  ///< bus commands -> servos, sensors -> bus frames
  sil::PlantCommands cmds_{};
  sil::PlantSensors sens_{};
};

/// The firmware's standing posture as the plant's joint vector (plant order), from the model
/// (the posture the firmware ramps to; the runner sets the robot down in it too).
std::vector<double> firmware_standing_posture(const sim::Plant& p, std::string& error);

}  // namespace cocarry::silrun

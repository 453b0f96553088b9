#pragma once
// The plant side of the SIL bus (the JVRC-1 bus table): received joint commands -> the plant's
// servos, the plant's sensors -> the bus's sensor frame. Shared by the scenario runner and by
// cocarry-plant (sim/dds).
#include <string>
#include <vector>

#include "boards/sil/plant_port.hpp"
#include "sim/plant/plant.hpp"

namespace cocarry::sim {

class PlantBus {
 public:
  /// Maps every plant joint to its bus index and sizes the servo command; false and a message
  /// when a joint is not on the bus.
  bool init(const Plant& p, std::string& error);
  /// The received joints' commands into the servos; a joint without a new command keeps its last
  /// one (the drivers' rule); fingers are not plant joints, their commands are ignored.
  void apply(const sil::PlantCommands& cmds, Plant& p);
  /// The plant's sensors as bus sensors; fingers (not in the plant) read their hold angle.
  void sense(const Plant& p, sil::PlantSensors& out) const;

 private:
  std::vector<int> bus_of_model_;  ///< bus index of each plant joint
  JointCommand servo_;
};

}  // namespace cocarry::sim

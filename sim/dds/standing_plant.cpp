#include "sim/dds/standing_plant.hpp"

#include <map>

#include "sim/runner/runner.hpp"
#include "sim/plant/robot_description.hpp"

namespace cocarry::silrun {

std::vector<double> firmware_standing_posture(const sim::Plant& p, std::string& error) {
  std::map<std::string, double> by_name;
  if (!sim::firmware_standing_posture(by_name, error)) return {};
  std::vector<double> q(static_cast<std::size_t>(p.num_joints()), 0.0);
  for (const auto& [joint, v] : by_name) {
    const int b = p.description().body_of_joint(joint);
    if (b < 1) {
      error = "plant has no joint " + joint;
      return {};
    }
    q[static_cast<std::size_t>(b - 1)] = v;
  }
  return q;
}

std::unique_ptr<StandingPlant> StandingPlant::create(std::string& error) {
  std::unique_ptr<StandingPlant> s(new StandingPlant());
  sim::RobotDescription desc;
  if (!sim::load_robot_description(sim::default_urdf_path(), sim::LoadOptions{}, desc, error)) return nullptr;
  s->plant_ = sim::Plant::create(desc, sim::PlantSettings{}, error);
  if (!s->plant_) return nullptr;
  sim::Plant& p = *s->plant_;
  const std::vector<double> q0 = firmware_standing_posture(p, error);
  if (q0.empty()) return nullptr;
  p.stand(q0);
  if (!s->bus_.init(p, error)) return nullptr;
  return s;
}

void StandingPlant::frame(sil::PlantPort& port) {
  sim::Plant& p = *plant_;
  (void)port.receive_commands(cmds_);  // a stale joint keeps its last command (the drivers' rule)
  bus_.apply(cmds_, p);
  for (int k = 0; k < kStepsPerFrame; ++k) p.step();
  bus_.sense(p, sens_);
  (void)port.send_sensors(sens_);
}

}  // namespace cocarry::silrun

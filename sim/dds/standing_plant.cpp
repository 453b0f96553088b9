#include "sim/dds/standing_plant.hpp"

#include "fw/model/robot.hpp"
#include "fw/wbc/robot_wbc.hpp"
#include "sim/plant/robot_description.hpp"

namespace cocarry::silrun {

std::vector<double> firmware_standing_posture(const sim::Plant& p, std::string& error) {
  static model::RobotModel<double> m;
  static model::RobotData<double> d;
  model::RobotModel<double>::ConfigVector q0;
  if (!ok(model::build_robot_model(m)) || !ok(wbc::robot_standing_configuration(m, d, q0))) {
    error = "firmware model / standing configuration failed";
    return {};
  }
  std::vector<double> q(static_cast<std::size_t>(p.num_joints()), 0.0);
  for (int j = 0; j < model::kNjoints; ++j) {
    const int b = p.description().body_of_joint(model::robot::kTables.bodies[j + 1].joint);
    if (b < 1) {
      error = std::string("plant has no joint ") + model::robot::kTables.bodies[j + 1].joint;
      return {};
    }
    q[static_cast<std::size_t>(b - 1)] = q0(7 + j);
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

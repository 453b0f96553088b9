#include "sim/dds/standing_plant.hpp"

#include "boards/sil/jvrc1_table.hpp"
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
  for (const std::string& name : p.joint_names()) {
    const int bus = sil::jvrc_bus_index(name.c_str());
    if (bus < 0) {
      error = "joint '" + name + "' is not on the JVRC-1 SIL bus";
      return nullptr;
    }
    s->bus_of_model_.push_back(bus);
  }
  const std::size_t n = s->bus_of_model_.size();
  s->servo_.q_ref.assign(n, 0.0);
  s->servo_.qd_ref.assign(n, 0.0);
  s->servo_.tau_ff.assign(n, 0.0);
  s->servo_.kp.assign(n, 0.0);
  s->servo_.kd.assign(n, 0.0);
  s->servo_.servo_on.assign(n, 0);
  return s;
}

void StandingPlant::frame(sil::PlantPort& port) {
  sim::Plant& p = *plant_;
  (void)port.receive_commands(cmds_);  // a stale joint keeps its last command (the drivers' rule)
  bool any = false;
  for (std::size_t j = 0; j < bus_of_model_.size(); ++j) {
    const sil::PlantJointCommand& c = cmds_.joints[bus_of_model_[j]];
    if (!c.received) continue;
    any = true;
    const bool position = c.mode == hal::ControlMode::kPosition;
    servo_.q_ref[j] = c.q_ref;
    servo_.qd_ref[j] = c.qdot_ref;
    servo_.tau_ff[j] = c.tau_ff;
    servo_.kp[j] = position ? c.kp : 0.0;
    servo_.kd[j] = position ? c.kd : 0.0;
    servo_.servo_on[j] = (c.power_on && c.servo_on && c.mode != hal::ControlMode::kFree) ? 1 : 0;
  }
  if (any) p.command(servo_);
  for (int k = 0; k < kStepsPerFrame; ++k) p.step();
  const sim::SensorState& s = p.sensors();
  for (int b = 0; b < sil::kJvrcBusJoints; ++b) {  // fingers: held by the board at their hold angle
    sens_.joints[b] = sil::PlantJointState{};
    sens_.joints[b].q = sil::kJvrcJointTable[b].hold_position;
  }
  for (std::size_t j = 0; j < bus_of_model_.size(); ++j) {
    sil::PlantJointState& js = sens_.joints[bus_of_model_[j]];
    js.q = s.q[j];
    js.qdot = s.qd[j];
    js.tau = s.tau[j];
  }
  for (int k = 0; k < hal::kNumForceSensors; ++k)
    for (int i = 0; i < 3; ++i) {
      sens_.ft[k][i] = s.ft[static_cast<std::size_t>(k)].f(i);
      sens_.ft[k][3 + i] = s.ft[static_cast<std::size_t>(k)].n(i);
    }
  for (int i = 0; i < 3; ++i) {
    sens_.gyro[i] = s.gyro(i);
    sens_.accel[i] = s.accel(i);
  }
  (void)port.send_sensors(sens_);
}

}  // namespace cocarry::silrun

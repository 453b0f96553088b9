#include "sim/runner/plant_bus.hpp"

#include "boards/sil/jvrc1_table.hpp"

namespace cocarry::sim {

bool PlantBus::init(const Plant& p, std::string& error) {
  bus_of_model_.clear();
  for (const std::string& name : p.joint_names()) {
    const int bus = sil::jvrc_bus_index(name.c_str());
    if (bus < 0) {
      error = "joint '" + name + "' is not on the JVRC-1 SIL bus";
      return false;
    }
    bus_of_model_.push_back(bus);
  }
  const std::size_t n = bus_of_model_.size();
  servo_.q_ref.assign(n, 0.0);
  servo_.qd_ref.assign(n, 0.0);
  servo_.tau_ff.assign(n, 0.0);
  servo_.kp.assign(n, 0.0);
  servo_.kd.assign(n, 0.0);
  servo_.servo_on.assign(n, 0);
  return true;
}

void PlantBus::apply(const sil::PlantCommands& cmds, Plant& p) {
  bool any = false;
  for (std::size_t j = 0; j < bus_of_model_.size(); ++j) {
    const sil::PlantJointCommand& c = cmds.joints[bus_of_model_[j]];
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
}

void PlantBus::sense(const Plant& p, sil::PlantSensors& out) const {
  const SensorState& s = p.sensors();
  for (int b = 0; b < sil::kJvrcBusJoints; ++b) {
    out.joints[b] = sil::PlantJointState{};
    out.joints[b].q = sil::kJvrcJointTable[b].hold_position;
  }
  for (std::size_t j = 0; j < bus_of_model_.size(); ++j) {
    sil::PlantJointState& js = out.joints[bus_of_model_[j]];
    js.q = s.q[j];
    js.qdot = s.qd[j];
    js.tau = s.tau[j];
  }
  for (int k = 0; k < hal::kNumForceSensors; ++k)
    for (int i = 0; i < 3; ++i) {
      out.ft[k][i] = s.ft[static_cast<std::size_t>(k)].f(i);
      out.ft[k][3 + i] = s.ft[static_cast<std::size_t>(k)].n(i);
    }
  for (int i = 0; i < 3; ++i) {
    out.gyro[i] = s.gyro(i);
    out.accel[i] = s.accel(i);
  }
}

}  // namespace cocarry::sim

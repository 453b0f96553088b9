#include "fake_iob.hpp"

#include <cstring>

namespace cocarry::testing::fake_iob {

State& state() {
  static State s;
  return s;
}

void reset(int joints) {
  State& s = state();
  s = State{};
  s.joints = joints;
  for (int i = 0; i < kMax; ++i) {
    s.servo[i] = 1;
    s.power[i] = 1;
    s.temperature[i] = 35;
  }
}

}  // namespace cocarry::testing::fake_iob

namespace {
using cocarry::testing::fake_iob::state;
namespace iob = cocarry::hrp4::iob;
bool joint_ok(int id) { return id >= 0 && id < state().joints; }
int copy_out(double* dst, const double* src, int n) {
  std::memcpy(dst, src, sizeof(double) * static_cast<std::size_t>(n));
  return iob::kTrue;
}
}  // namespace

extern "C" {
int open_iob(void) {
  ++state().opens;
  return state().open_ok ? iob::kTrue : iob::kFalse;
}
int close_iob(void) { return iob::kTrue; }
int number_of_joints() { return state().joints; }
int number_of_force_sensors() { return state().force_sensors; }
int number_of_gyro_sensors() { return state().gyros; }
int number_of_accelerometers() { return state().accels; }
int wait_for_iob_signal() {
  if (!state().signal_ok) return iob::kFalse;
  if (state().auto_advance) ++state().frame;
  return iob::kTrue;
}
unsigned long long read_iob_frame() { return state().frame; }

int read_actual_angles(double* a) { return copy_out(a, state().q, state().joints); }
int read_actual_velocities(double* v) {
  return state().velocities_supported ? copy_out(v, state().dq, state().joints) : iob::kFalse;
}
int read_actual_torques(double* t) {
  return state().torques_supported ? copy_out(t, state().tau, state().joints) : iob::kFalse;
}
int read_power_state(int id, int* s) {
  if (!joint_ok(id)) return iob::kEId;
  *s = state().power[id];
  return iob::kTrue;
}
int read_servo_state(int id, int* s) {
  if (!joint_ok(id)) return iob::kEId;
  *s = state().servo[id];
  return iob::kTrue;
}
int read_servo_alarm(int id, int* a) {
  if (!joint_ok(id)) return iob::kEId;
  *a = state().alarm[id];
  return iob::kTrue;
}
int read_driver_temperature(int id, unsigned char* v) {
  if (!joint_ok(id)) return iob::kEId;
  *v = state().temperature[id];
  return iob::kTrue;
}
int read_force_sensor(int id, double* f) {
  if (id < 0 || id >= state().force_sensors) return iob::kEId;
  return copy_out(f, state().force[id], 6);
}
int read_gyro_sensor(int id, double* r) {
  if (id < 0 || id >= state().gyros) return iob::kEId;
  return copy_out(r, state().gyro, 3);
}
int read_accelerometer(int id, double* a) {
  if (id < 0 || id >= state().accels) return iob::kEId;
  return copy_out(a, state().accel, 3);
}

int write_command_angles(const double* a) {
  ++state().angle_writes;
  if (!state().command_angles_ok) return iob::kFalse;
  std::memcpy(state().cmd_q, a, sizeof(double) * static_cast<std::size_t>(state().joints));
  return iob::kTrue;
}
int write_command_velocities(const double* v) {
  ++state().velocity_writes;
  if (!state().velocities_supported) return iob::kFalse;
  std::memcpy(state().cmd_dq, v, sizeof(double) * static_cast<std::size_t>(state().joints));
  return iob::kTrue;
}
int write_command_torques(const double* t) {
  ++state().torque_writes;
  if (!state().torques_supported) return iob::kFalse;
  std::memcpy(state().cmd_tau, t, sizeof(double) * static_cast<std::size_t>(state().joints));
  return iob::kTrue;
}
int write_pgain(int id, double g) {
  if (!joint_ok(id)) return iob::kEId;
  ++state().gain_writes;
  state().pgain[id] = g;
  return iob::kTrue;
}
int write_dgain(int id, double g) {
  if (!joint_ok(id)) return iob::kEId;
  ++state().gain_writes;
  state().dgain[id] = g;
  return iob::kTrue;
}
int write_control_mode(int id, joint_control_mode m) {
  if (!joint_ok(id)) return iob::kEId;
  ++state().mode_writes;
  state().mode[id] = m;
  return iob::kTrue;
}
int write_servo(int id, int com) {
  if (!joint_ok(id)) return iob::kEId;
  ++state().servo_writes;
  state().servo_cmd[id] = com;
  return iob::kTrue;
}
int write_power_command(int id, int com) {
  if (!joint_ok(id)) return iob::kEId;
  ++state().power_writes;
  state().power_cmd[id] = com;
  return iob::kTrue;
}
}

// A loopback stand-in for the robot's iob library, linked into the bare-metal image so that it
// links and runs without the robot: the actual angles are the commanded ones, servo and power
// follow their commands, no alarm, the feet carry the robot's weight evenly, the IMU is level.
// A real board replaces this file with its drivers (COCARRY_BOARD_SOURCES in board.cmake).
#include <cstring>

#include "boards/hrp4/iob.hpp"

namespace {
constexpr int kJoints = 44;          // JVRC-1's table (board_config.hpp)
constexpr int kForceSensors = 4;
constexpr double kFootLoad = 300.0;  // [N] half of a ~61 kg robot
double g_angles[kJoints];
int g_servo[kJoints], g_power[kJoints];
unsigned long long g_frame = 0;
namespace iob = cocarry::hrp4::iob;
bool joint_ok(int id) { return id >= 0 && id < kJoints; }
}  // namespace

extern "C" {
int open_iob(void) { return iob::kTrue; }
int close_iob(void) { return iob::kTrue; }
int number_of_joints() { return kJoints; }
int number_of_force_sensors() { return kForceSensors; }
int number_of_gyro_sensors() { return 1; }
int number_of_accelerometers() { return 1; }
int wait_for_iob_signal() {
  ++g_frame;
  return iob::kTrue;
}
unsigned long long read_iob_frame() { return g_frame; }
int read_actual_angles(double* a) {
  std::memcpy(a, g_angles, sizeof(g_angles));
  return iob::kTrue;
}
int read_actual_velocities(double*) { return iob::kFalse; }  // the board differentiates
int read_actual_torques(double*) { return iob::kFalse; }
int read_power_state(int id, int* s) {
  if (!joint_ok(id)) return iob::kEId;
  *s = g_power[id];
  return iob::kTrue;
}
int read_servo_state(int id, int* s) {
  if (!joint_ok(id)) return iob::kEId;
  *s = g_servo[id];
  return iob::kTrue;
}
int read_servo_alarm(int id, int* a) {
  if (!joint_ok(id)) return iob::kEId;
  *a = 0;
  return iob::kTrue;
}
int read_driver_temperature(int id, unsigned char* v) {
  if (!joint_ok(id)) return iob::kEId;
  *v = 40;
  return iob::kTrue;
}
int read_force_sensor(int id, double* f) {
  if (id < 0 || id >= kForceSensors) return iob::kEId;
  for (int c = 0; c < 6; ++c) f[c] = 0.0;
  if (id < 2) f[2] = kFootLoad;  // ankles
  return iob::kTrue;
}
int read_gyro_sensor(int id, double* r) {
  if (id != 0) return iob::kEId;
  r[0] = r[1] = r[2] = 0.0;
  return iob::kTrue;
}
int read_accelerometer(int id, double* a) {
  if (id != 0) return iob::kEId;
  a[0] = a[1] = 0.0;
  a[2] = 9.81;
  return iob::kTrue;
}
int write_command_angles(const double* a) {
  std::memcpy(g_angles, a, sizeof(g_angles));
  return iob::kTrue;
}
int write_command_velocities(const double*) { return iob::kFalse; }
int write_command_torques(const double*) { return iob::kTrue; }
int write_pgain(int id, double) { return joint_ok(id) ? iob::kTrue : iob::kEId; }
int write_dgain(int id, double) { return joint_ok(id) ? iob::kTrue : iob::kEId; }
int write_control_mode(int id, joint_control_mode) { return joint_ok(id) ? iob::kTrue : iob::kEId; }
int write_servo(int id, int com) {
  if (!joint_ok(id)) return iob::kEId;
  g_servo[id] = com;
  return iob::kTrue;
}
int write_power_command(int id, int com) {
  if (!joint_ok(id)) return iob::kEId;
  g_power[id] = com;
  return iob::kTrue;
}
}

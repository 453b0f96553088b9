#pragma once
// The part of hrpsys-base's `iob` C interface (lib/io/iob.h) that IobBoard calls. On the robot the
// user links the controller with the robot's iob library (the one hrpsys's RobotHardware loads);
// tests link a fake (tests/boards/fake_iob.cpp). Declarations follow iob.h's documented
// signatures; the constants carry iob.h's values under C++ names (iob.h's macros would clash).

namespace cocarry::hrp4::iob {

constexpr int kTrue = 1;    ///< TRUE: the call is supported and succeeded
constexpr int kFalse = 0;   ///< FALSE: not supported / failed
constexpr int kEId = -1;    ///< E_ID: invalid joint or sensor id
constexpr int kOn = 1;      ///< ON  (power, servo)
constexpr int kOff = 0;     ///< OFF

/// Servo alarm bits of read_servo_alarm() (iob.h "servo alarm", SS_*).
namespace ss {
constexpr int kOverVoltage = 0x001;
constexpr int kOverLoad = 0x002;
constexpr int kOverVelocity = 0x004;
constexpr int kOverCurrent = 0x008;
constexpr int kOverHeat = 0x010;
constexpr int kTorqueLimit = 0x020;
constexpr int kVelocityLimit = 0x040;
constexpr int kForwardLimit = 0x080;
constexpr int kReverseLimit = 0x100;
constexpr int kPositionError = 0x200;
constexpr int kEncoderError = 0x400;
constexpr int kOther = 0x800;
constexpr int kReserved1 = 0x1000;
constexpr int kReserved2 = 0x2000;
constexpr int kReserved3 = 0x4000;
constexpr int kEmergency = 0x8000;
}  // namespace ss

}  // namespace cocarry::hrp4::iob

extern "C" {
/// iob.h's joint_control_mode (a C enum: int-sized, same enumerators in the same order).
typedef enum {
  JCM_FREE,
  JCM_POSITION,
  JCM_TORQUE,
  JCM_VELOCITY,
  JCM_POSITION_TORQUE,
  JCM_NUM
} joint_control_mode;

int open_iob(void);
int close_iob(void);
int number_of_joints();
int number_of_force_sensors();
int number_of_gyro_sensors();
int number_of_accelerometers();
int wait_for_iob_signal();
unsigned long long read_iob_frame();

int read_actual_angles(double* angles);
int read_actual_velocities(double* vels);
int read_actual_torques(double* torques);
int read_power_state(int id, int* s);
int read_servo_state(int id, int* s);
int read_servo_alarm(int id, int* a);
int read_driver_temperature(int id, unsigned char* v);
int read_force_sensor(int id, double* forces);
int read_gyro_sensor(int id, double* rates);
int read_accelerometer(int id, double* accels);

int write_command_angles(const double* angles);
int write_command_velocities(const double* vels);
int write_command_torques(const double* torques);
int write_pgain(int id, double gain);
int write_dgain(int id, double gain);
int write_control_mode(int id, joint_control_mode s);
int write_servo(int id, int com);
int write_power_command(int id, int com);
}

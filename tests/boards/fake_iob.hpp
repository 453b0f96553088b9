#pragma once
// A fake hrpsys-base iob library for the iob board's tests: fake_iob.cpp defines every iob
// function boards/hrp4/iob.hpp declares, over the State below (what the "robot" reports and what
// the board wrote). Semantics follow iob.h: TRUE / FALSE / E_ID returns, ids checked.
#include <cstdint>

#include "boards/hrp4/iob.hpp"

namespace cocarry::testing::fake_iob {

constexpr int kMax = 64;

struct State {
  // Configuration of the fake robot.
  bool open_ok = true;
  int joints = 0, force_sensors = 4, gyros = 1, accels = 1;
  bool velocities_supported = true;
  bool torques_supported = true;
  bool signal_ok = true;
  bool command_angles_ok = true;
  unsigned long long frame = 0;
  bool auto_advance = true;  ///< wait_for_iob_signal() advances the frame by one
  // What the robot reports (by iob id).
  double q[kMax]{}, dq[kMax]{}, tau[kMax]{};
  int servo[kMax]{}, power[kMax]{}, alarm[kMax]{};
  unsigned char temperature[kMax]{};
  double force[8][6]{};
  double gyro[3] = {0.001, -0.002, 0.003};
  double accel[3] = {0.05, -0.04, 9.81};
  // What the board wrote (by iob id).
  double cmd_q[kMax]{}, cmd_dq[kMax]{}, cmd_tau[kMax]{}, pgain[kMax]{}, dgain[kMax]{};
  joint_control_mode mode[kMax]{};
  int servo_cmd[kMax]{}, power_cmd[kMax]{};
  // Call counters.
  int opens = 0, angle_writes = 0, velocity_writes = 0, torque_writes = 0, gain_writes = 0, mode_writes = 0,
      servo_writes = 0, power_writes = 0;
};

/// The fake's one state (reset between tests).
State& state();
/// Resets to `joints` joints, every servo and power on, no alarm, frame 0.
void reset(int joints);

}  // namespace cocarry::testing::fake_iob

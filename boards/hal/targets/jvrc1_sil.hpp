#pragma once
// Target: JVRC-1 on the SIL board (the firmware's default robot, fw/model/robot.hpp).
// The SIL sensors are rated generously: the plant must never look implausible in a normal
// scenario (a 500 N load held in both hands plus a 150 N pull stays below the wrist range).
// boards/sil/jvrc1_table.hpp takes its counts and ranges from here; boards/sil/target_config.hpp
// checks them against the generated JVRC-1 model.
#include "boards/hal/target.hpp"

namespace cocarry::hal::targets {

inline constexpr TargetConfig kJvrc1Sil{
    "jvrc1-sil",
    32,  // body joints in the model (URDF order without the fingers)
    44,  // + 12 finger joints the board holds
    {/* L ankle */ {3000.0, 300.0}, /* R ankle */ {3000.0, 300.0},
     /* L wrist */ {1000.0, 200.0}, /* R wrist */ {1000.0, 200.0}},
    {"LeftFootForceSensor", "RightFootForceSensor", "LeftWristForceSensor", "RightWristForceSensor"},
    35.0,   // [rad/s]
    160.0,  // [m/s^2]
};
static_assert(check_target(kJvrc1Sil), "JVRC-1 SIL target is inconsistent");

}  // namespace cocarry::hal::targets

#pragma once
// Target: HRP-4 on its own board (boards/hrp4). Ranges are the plausible engineering values of
// boards/hrp4/hrp4_table.hpp (HRP-4's real data is proprietary): ankles 1500 N / 150 N m,
// wrists 580 N / 20 N m. The model frame names are the ones the owner's model YAML must give
// (the same names as JVRC-1's, toolchain/robots/jvrc1.yaml).
#include "boards/hal/target.hpp"

namespace cocarry::hal::targets {

inline constexpr TargetConfig kHrp4{
    "hrp4",
    30,  // legs 2x6, arms 2x7, chest 2, neck 2
    34,  // + 4 hand joints the board holds
    {/* L ankle */ {1500.0, 150.0}, /* R ankle */ {1500.0, 150.0},
     /* L wrist */ {580.0, 20.0}, /* R wrist */ {580.0, 20.0}},
    {"LeftFootForceSensor", "RightFootForceSensor", "LeftWristForceSensor", "RightWristForceSensor"},
    35.0,   // [rad/s]
    160.0,  // [m/s^2]
};
static_assert(check_target(kHrp4), "HRP-4 target is inconsistent");

}  // namespace cocarry::hal::targets

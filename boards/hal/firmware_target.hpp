#pragma once
// The target the firmware is built for: the defaults of fw/ (sensor ranges of fw/estim, the
// sensor frames) come from here and nowhere else. It follows the firmware robot
// (fw/model/robot.hpp, COCARRY_ROBOT): JVRC-1 -> the JVRC-1 SIL target. A build for HRP-4 (with
// the owner's model) points kFirmwareTarget at targets::kHrp4 (boards/hal/targets/hrp4.hpp).
#include "boards/hal/targets/jvrc1_sil.hpp"

namespace cocarry::hal {

inline constexpr const TargetConfig& kFirmwareTarget = targets::kJvrc1Sil;

}  // namespace cocarry::hal

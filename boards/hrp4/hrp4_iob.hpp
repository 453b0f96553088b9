#pragma once
// HRP-4 behind hrpsys-base's iob: the iob ids of HRP-4's joints and sensors (hrp4_table.hpp holds
// names, model order, limits and ranges). hrpsys numbers joints by the robot model's jointId;
// the ids below follow the model order (legs, chest, neck, arms) with the hands last, PLAUSIBLE
// values like the rest of the table: replace them with the owner's model file's jointId order.
#include <cstdint>

#include "boards/hrp4/hrp4_table.hpp"
#include "boards/hrp4/iob_board.hpp"
#include "boards/hrp4/iob_spec.hpp"

namespace cocarry::hrp4 {

/// iob joint id of each joint of kHrp4Joints (table order: chest/neck, R arm + hand, L arm + hand,
/// R leg, L leg): the model index, and 30-33 for the 4 hand joints.
inline constexpr std::int16_t kHrp4IobJointIds[kHrp4BusJoints] = {
    12, 13, 14, 15,                  // CHEST_P CHEST_Y NECK_Y NECK_P
    16, 17, 18, 19, 20, 21, 22, 30, 31,  // R arm, R_HAND_J0/J1
    23, 24, 25, 26, 27, 28, 29, 32, 33,  // L arm, L_HAND_J0/J1
    0, 1, 2, 3, 4, 5,                // R leg
    6, 7, 8, 9, 10, 11,              // L leg
};

/// Force sensor ids in hrpsys's usual order (rfsensor, lfsensor, rhsensor, lhsensor), by slot.
inline constexpr IobSpec kHrp4Iob{
    &kHrp4Board,
    kHrp4IobJointIds,
    {/* L ankle */ 1, /* R ankle */ 0, /* L wrist */ 3, /* R wrist */ 2},
    0,      // gyrometer
    0,      // accelerometer
    4,      // F/T or IMU bit-identical for 4 frames (20 ms): frozen
    false,  // HRP-4's drivers are position servos: tau_ff is not sent
};
static_assert(check_iob_spec(kHrp4Iob), "HRP-4 iob table is inconsistent");

/// HRP-4's board: the iob board over HRP-4's tables.
class Hrp4Board : public IobBoard {
 public:
  explicit Hrp4Board(const hal::CommandLimits& limits = {}) : IobBoard(kHrp4Iob, limits) {}
};
static_assert(hal::is_board_v<Hrp4Board>, "Hrp4Board must satisfy the hal Board concept");

}  // namespace cocarry::hrp4

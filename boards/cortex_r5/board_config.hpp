#pragma once
// What the bare-metal image (toolchain/baremetal/main.cpp) runs on this board: the hal Board type
// and its configuration. The firmware robot is JVRC-1 (hal::kFirmwareTarget), so the image's
// board is the iob board over JVRC-1's joint and sensor table, with iob ids in the model file's
// joint order (= the table's URDF order), as hrpsys numbers a JVRC-1. A build for HRP-4 (with
// the owner's model) uses hrp4::Hrp4Board (boards/hrp4/hrp4_iob.hpp) instead.
#include <cstdint>

#include "boards/hrp4/iob_board.hpp"
#include "boards/sil/jvrc1_table.hpp"

namespace cocarry::board {

struct JointIds {
  std::int16_t id[sil::kJvrcBusJoints];
};
constexpr JointIds table_order_ids() {
  JointIds r{};
  for (std::uint16_t i = 0; i < sil::kJvrcBusJoints; ++i) r.id[i] = static_cast<std::int16_t>(i);
  return r;
}
inline constexpr JointIds kJointIds = table_order_ids();

inline constexpr hrp4::IobSpec kIob{
    &sil::kJvrc1Board,
    kJointIds.id,
    {/* L ankle */ 1, /* R ankle */ 0, /* L wrist */ 3, /* R wrist */ 2},
    0,     // gyrometer
    0,     // accelerometer
    0,     // the loopback iob's sensors are noiseless: no frozen-sensor check (the robot: 4)
    true,  // send tau_ff (the controller's eq. 33 feed-forward)
};
static_assert(hrp4::check_iob_spec(kIob), "the image's iob table is inconsistent");

using Board = hrp4::IobBoard;
constexpr const char* kName = "cortex-r5-2m";

}  // namespace cocarry::board

#pragma once
// The SIL board: the same bus board as HRP-4's, over JVRC-1's table and any transport
// (LockstepLink::controller_end() or UdpBusPort). The firmware sees a hal Board.
#include "boards/hal/board.hpp"
#include "boards/bus/bus_board.hpp"
#include "boards/sil/jvrc1_table.hpp"

namespace cocarry::sil {

class SilBoard : public bus::BusBoard {
 public:
  explicit SilBoard(bus::BusPort& port, const hal::CommandLimits& limits = {})
      : bus::BusBoard(kJvrc1Board, port, limits) {}
};

static_assert(hal::is_board_v<SilBoard>, "SilBoard must satisfy the hal Board concept");

}  // namespace cocarry::sil

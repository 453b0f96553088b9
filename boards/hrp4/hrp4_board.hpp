#pragma once
// HRP-4's board: the generic bus board over HRP-4's tables. The BusPort is the controller
// board's bus driver (platform code, not in this repository); SIL uses sil::SilBoard instead.
#include "boards/hal/board.hpp"
#include "boards/hrp4/bus/bus_board.hpp"
#include "boards/hrp4/hrp4_table.hpp"

namespace cocarry::hrp4 {

class Hrp4Board : public BusBoard {
 public:
  explicit Hrp4Board(BusPort& port, const hal::CommandLimits& limits = {}) : BusBoard(kHrp4Board, port, limits) {}
};

static_assert(hal::is_board_v<Hrp4Board>, "Hrp4Board must satisfy the hal Board concept");

}  // namespace cocarry::hrp4

// The bare-metal controller image: the real controller (fw/app Controller<Board, double>) on the
// board chosen by the board file (board_config.hpp from boards/<board>/), driven frame by frame by
// the cyclic executive. Every static is placed by the board's memory map (cocarry_memory.ld): the
// controller with its WPG plan slots, the board and the executive are statics here, so their size
// is what the link checks against RAM. Every firmware library is also linked in whole
// (--whole-archive, no section GC): a heap, exception or OS dependency anywhere is a link error.
#include "board_config.hpp"
#include "fw/app/controller.hpp"
#include "fw/exec/executive.hpp"
#include "fw/exec/lockstep_driver.hpp"
#include "fw/exec/simulated_clock.hpp"

extern "C" [[noreturn]] void cocarry_trap();

namespace {
using Board = cocarry::board::Board;
using Controller = cocarry::app::Controller<Board, double>;
using Clock = cocarry::exec::SimulatedClock;

Board g_board(cocarry::board::kIob);
Controller g_controller;
// The executive's time base is the board's frame signal (the frame count x 5 ms); a board with a
// hardware timer gives the executive a Clock whose now() reads it.
Clock g_clock;
cocarry::exec::Executive<Clock> g_exec;
volatile cocarry::Status g_last_status = cocarry::Status::kNotReady;
}  // namespace

int main() {
  using cocarry::ok;
  g_last_status = g_board.open();
  if (!ok(g_last_status)) cocarry_trap();
  g_last_status = g_controller.init(g_board);
  if (!ok(g_last_status)) cocarry_trap();
  g_last_status = g_exec.configure(cocarry::exec::kControllerFrameTable, cocarry::exec::kControllerFrameTableSize,
                                   cocarry::exec::ExecSettings{}, g_clock);
  if (!ok(g_last_status)) cocarry_trap();
  cocarry::exec::LockstepDriver<Board, Clock> driver(g_board, g_exec, g_clock);
  for (;;) g_last_status = driver.step(g_controller).status;
}

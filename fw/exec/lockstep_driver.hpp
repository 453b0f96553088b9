#pragma once
// LockstepDriver: drives an Executive from a board's frame signal, deterministically. Each step
// is board.wait_next_frame() (the SIL board steps the Bullet plant there), then
// run_frame(app, tick x 5 ms). A Clock with set(Nanoseconds) (SimulatedClock) is set to that
// frame start first, so the frame's timing decisions depend on nothing but the frame count.
#include <cstdint>
#include <type_traits>
#include <utility>

#include "boards/hal/board.hpp"
#include "fw/core/status.hpp"
#include "fw/core/time.hpp"
#include "fw/exec/executive.hpp"

namespace cocarry::exec {

namespace detail {
template <class C, class = void>
struct has_set_time : std::false_type {};
template <class C>
struct has_set_time<C, std::void_t<decltype(std::declval<C&>().set(core::Nanoseconds{}))>> : std::true_type {};
}  // namespace detail

template <class Board, class Clock>
class LockstepDriver {
  static_assert(hal::is_board_v<Board>, "LockstepDriver needs a hal Board (boards/hal/board.hpp)");

 public:
  LockstepDriver(Board& board, Executive<Clock>& executive, Clock& clock)
      : board_(board), executive_(executive), clock_(clock) {}

  /// One frame. When the board's wait fails, no task runs, the tick does not advance, the
  /// failure is counted, the watchdog is checked, and the outcome carries the board's status.
  template <class App>
  FrameOutcome step(App& app) {
    const Status wait = board_.wait_next_frame();
    if (!ok(wait)) {
      ++wait_failures_;
      executive_.check_watchdog();
      FrameOutcome failed;
      failed.status = wait;
      failed.tick = executive_.ticks();
      failed.safe_stop_reason = executive_.safe_stop_reason();
      return failed;
    }
    const core::Nanoseconds start = core::TickCounter(executive_.ticks()).start();
    if constexpr (detail::has_set_time<Clock>::value) clock_.set(start);
    return executive_.run_frame(app, start);
  }

  /// `frames` steps; stops early at the first failing wait or executive status (returned).
  template <class App>
  Status run(App& app, std::uint64_t frames) {
    for (std::uint64_t i = 0; i < frames; ++i) {
      const FrameOutcome o = step(app);
      if (!ok(o.status)) return o.status;
    }
    return Status::kOk;
  }

  std::uint32_t wait_failures() const { return wait_failures_; }

 private:
  Board& board_;
  Executive<Clock>& executive_;
  Clock& clock_;
  std::uint32_t wait_failures_ = 0;
};

}  // namespace cocarry::exec

#pragma once
// In-process lockstep transport between SilBoard (controller end) and the plant (plant end).
// Deterministic: time advances exactly 5 ms per wait_next_frame(), which first runs the plant's
// registered step function (receive commands, simulate 5 ms, send sensors). No threads, no heap.
//
//   sil::LockstepLink link;                      // static storage (about 18.5 KB)
//   sil::SilBoard board(link.controller_end());
//   sil::PlantPort plant(link.plant_end());
//   link.set_plant_step(&my_step, &my_plant);    // my_step(void*) uses `plant`
//   for (;;) { board.wait_next_frame(); board.read(s); ...; board.write(c); }
//
// Tests may reach into the two queues (to_plant(), to_controller()) to drop, corrupt, duplicate
// or delay frames.
// Header-only on purpose: with no out-of-line virtual function, the vtables (and, in RTTI builds
// such as the sanitizer tests, the typeinfo) are emitted where the link is constructed.
#include <cstddef>
#include <cstdint>

#include "boards/hal/time.hpp"
#include "boards/bus/link.hpp"
#include "boards/sil/frame_queue.hpp"

namespace cocarry::sil {

class LockstepLink {
 public:
  using PlantStep = void (*)(void* ctx);

  LockstepLink() : controller_(*this), plant_(*this) {}
  LockstepLink(const LockstepLink&) = delete;
  LockstepLink& operator=(const LockstepLink&) = delete;

  void set_plant_step(PlantStep fn, void* ctx) {
    step_ = fn;
    step_ctx_ = ctx;
  }

  bus::BusPort& controller_end() { return controller_; }
  bus::FrameLink& plant_end() { return plant_; }

  FrameQueue& to_plant() { return to_plant_; }
  FrameQueue& to_controller() { return to_controller_; }
  hal::Nanoseconds now() const { return now_; }
  /// Let time pass without a frame (tests: a stalled plant / late controller).
  void advance(hal::Nanoseconds dt) { now_ += dt; }

 private:
  class ControllerEnd final : public bus::BusPort {
   public:
    explicit ControllerEnd(LockstepLink& l) : l_(l) {}
    Status send(const std::uint8_t* f, std::size_t n) override { return l_.to_plant_.push(f, n); }
    Status flush() override { return Status::kOk; }
    std::size_t receive(std::uint8_t* buf, std::size_t cap) override { return l_.to_controller_.pop(buf, cap); }
    Status wait_next_frame(hal::Nanoseconds& start, std::uint32_t& missed) override {
      // Frames whose start already passed (advance() moved time on) count as missed.
      while (l_.now_ > l_.next_frame_) {
        l_.next_frame_ += hal::kFramePeriod;
        ++l_.missed_;
      }
      l_.now_ = l_.next_frame_;
      l_.next_frame_ += hal::kFramePeriod;
      if (l_.step_ != nullptr) l_.step_(l_.step_ctx_);
      start = l_.now_;
      missed = l_.missed_;
      return Status::kOk;
    }
    hal::Nanoseconds now() const override { return l_.now_; }

   private:
    LockstepLink& l_;
  };
  class PlantEnd final : public bus::FrameLink {
   public:
    explicit PlantEnd(LockstepLink& l) : l_(l) {}
    Status send(const std::uint8_t* f, std::size_t n) override { return l_.to_controller_.push(f, n); }
    Status flush() override { return Status::kOk; }
    std::size_t receive(std::uint8_t* buf, std::size_t cap) override { return l_.to_plant_.pop(buf, cap); }

   private:
    LockstepLink& l_;
  };

  ControllerEnd controller_;
  PlantEnd plant_;
  FrameQueue to_plant_;
  FrameQueue to_controller_;
  PlantStep step_ = nullptr;
  void* step_ctx_ = nullptr;
  hal::Nanoseconds now_{};
  hal::Nanoseconds next_frame_ = hal::kFramePeriod;
  std::uint32_t missed_ = 0;
};

}  // namespace cocarry::sil

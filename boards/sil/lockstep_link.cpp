#include "boards/sil/lockstep_link.hpp"

namespace cocarry::sil {

Status LockstepLink::ControllerEnd::wait_next_frame(hal::Nanoseconds& start, std::uint32_t& missed) {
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

}  // namespace cocarry::sil

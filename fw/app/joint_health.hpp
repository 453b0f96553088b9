#pragma once
// Joints the firmware has lost, as opposed to samples it merely rejected. A driver that latched an
// alarm, or whose samples have stayed invalid for longer than kLostAfter, is lost: the carrying
// FSM must see it (a sensor fault: stop, keep or drop the grasp by its table). A sample rejected
// now and then (in SIL the unloaded swing ankle's servo rings above its rated speed for most of
// a single-support phase, docs/app.md "Known limits") only degrades the feedback, which is why
// the time is longer than a step's single support (0.7 s in the shipped gaits).
#include <cstdint>

#include "boards/hal/frames.hpp"

namespace cocarry::app {

class JointHealth {
 public:
  static constexpr std::uint16_t kLostAfterTicks = 200;  ///< 1 s of 5 ms ticks

  /// One board frame (model order, the first n joints).
  void update(const hal::SensorFrame& f, int n) {
    lost_ = 0;
    alarmed_ = 0;
    for (int j = 0; j < n && j < hal::kMaxJoints; ++j) {
      const hal::JointSample& s = f.joints[j];
      if (s.valid) {
        invalid_ticks_[j] = 0;
        if (s.alarms != 0 || s.servo == hal::ServoState::kFault) ++alarmed_;
      } else if (invalid_ticks_[j] < kLostAfterTicks) {
        ++invalid_ticks_[j];
      }
      if (invalid_ticks_[j] >= kLostAfterTicks) ++lost_;
    }
  }
  bool ok() const { return lost_ == 0 && alarmed_ == 0; }
  std::uint16_t lost() const { return lost_; }
  std::uint16_t alarmed() const { return alarmed_; }

 private:
  std::uint16_t invalid_ticks_[hal::kMaxJoints] = {};
  std::uint16_t lost_ = 0, alarmed_ = 0;
};

}  // namespace cocarry::app

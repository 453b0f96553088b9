#pragma once
// The outcome every closed-loop firmware run must have, whatever it shows: the firmware ran the
// whole scenario (no fall, no safe stop, still active), never allocated inside its tasks after
// initialisation, never fell back on the whole-body failure policy and refused no mode request.
#include <gtest/gtest.h>

#include "sim/runner/runner.hpp"

namespace cocarry::sim {

inline void expect_firmware_ran_clean(const RunSummary& s) {
  EXPECT_EQ(s.controller, "firmware");
  EXPECT_FALSE(s.fell);
  EXPECT_FALSE(s.safe_stopped) << s.safe_stop_reason;
  EXPECT_EQ(s.final_phase, "active");
  EXPECT_EQ(s.allocations_after_init, 0);
  EXPECT_EQ(s.fw.controller_fault_ticks, 0);
  EXPECT_EQ(s.mode_rejections, 0);
}

}  // namespace cocarry::sim

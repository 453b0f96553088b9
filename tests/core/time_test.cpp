#include "fw/core/time.hpp"

#include <gtest/gtest.h>

namespace {

using cocarry::core::Nanoseconds;
using cocarry::core::TickCounter;

TEST(Nanoseconds, ConversionsAndArithmetic) {
  EXPECT_EQ(Nanoseconds::from_millis(5).count(), 5000000);
  EXPECT_EQ(Nanoseconds::from_micros(-3).count(), -3000);
  EXPECT_EQ((Nanoseconds::from_millis(5) + Nanoseconds::from_micros(250)).count(), 5250000);
  EXPECT_EQ((Nanoseconds(10) - Nanoseconds(25)).count(), -15);
  EXPECT_EQ((Nanoseconds(7) * 3).count(), 21);
  EXPECT_DOUBLE_EQ(Nanoseconds::from_millis(1500).seconds(), 1.5);
  EXPECT_FLOAT_EQ(Nanoseconds::from_micros(250).seconds<float>(), 0.00025f);
  EXPECT_LT(Nanoseconds(1), Nanoseconds(2));
  Nanoseconds t;
  t += Nanoseconds(4);
  t -= Nanoseconds(1);
  EXPECT_EQ(t, Nanoseconds(3));
}

TEST(Nanoseconds, SaturatesInsteadOfWrapping) {
  EXPECT_EQ(Nanoseconds::max() + Nanoseconds(1), Nanoseconds::max());
  EXPECT_EQ(Nanoseconds::min() - Nanoseconds(1), Nanoseconds::min());
  EXPECT_EQ(Nanoseconds::min() + Nanoseconds(-1), Nanoseconds::min());
  EXPECT_EQ(Nanoseconds::max() - Nanoseconds(-1), Nanoseconds::max());
  EXPECT_EQ(Nanoseconds::max() * 2, Nanoseconds::max());
  EXPECT_EQ(Nanoseconds::max() * -2, Nanoseconds::min());
  EXPECT_EQ(Nanoseconds::from_millis(std::int64_t{1} << 50), Nanoseconds::max());
}

TEST(TickCounter, MinorAndMajorFrames) {
  static_assert(TickCounter::kMinorPeriod == Nanoseconds::from_millis(5), "5 ms minor frame");
  static_assert(TickCounter::kMajorPeriod == Nanoseconds::from_millis(100), "100 ms major frame");
  TickCounter c;
  EXPECT_TRUE(c.is_major_tick());
  EXPECT_EQ(c.deadline(), Nanoseconds::from_millis(5));
  int majors = 0;
  for (int i = 0; i < 45; ++i) {
    if (c.is_major_tick()) ++majors;
    c.advance();
  }
  EXPECT_EQ(majors, 3);  // ticks 0, 20, 40
  EXPECT_EQ(c.tick(), 45u);
  EXPECT_EQ(c.major_index(), 2u);
  EXPECT_EQ(c.minor_index(), 5u);
  EXPECT_EQ(c.start(), Nanoseconds::from_millis(225));
  EXPECT_EQ(c.major_start(), Nanoseconds::from_millis(200));
  EXPECT_EQ(c.ticks_to_next_major(), 15u);
  EXPECT_EQ(TickCounter(19).ticks_to_next_major(), 1u);
  EXPECT_EQ(TickCounter(20).ticks_to_next_major(), 0u);
}

TEST(ControlPeriod, IsTheSpecsFiveMillisecondTickInTwentyPerMajorFrame) {
  // The spec, Sect. 5 (docs/core.md "Time"): 5 ms whole-body tick, 100 ms WPG sample = 20 ticks.
  static_assert(cocarry::core::kControlPeriod == Nanoseconds(5'000'000), "5 ms");
  static_assert(cocarry::core::kMinorPerMajor == 20u, "20 minor frames per major frame");
  static_assert(cocarry::core::kMajorPeriod == Nanoseconds(100'000'000), "100 ms");
  static_assert(TickCounter::kMinorPeriod == cocarry::core::kControlPeriod, "the counter uses the one period");
  static_assert(TickCounter::kMajorPeriod == cocarry::core::kMajorPeriod, "and the one major frame");
  EXPECT_EQ(cocarry::core::control_period_seconds<double>(), 0.005);
  EXPECT_EQ(cocarry::core::control_period_seconds<float>(), 0.005f);
}

TEST(Nanoseconds, MicrosecondConversionTruncatesTowardZero) {
  using cocarry::core::to_micros;
  EXPECT_EQ(to_micros(Nanoseconds(5'000'000)), 5000);
  EXPECT_EQ(to_micros(Nanoseconds(1999)), 1);    // 1.999 us -> 1 us
  EXPECT_EQ(to_micros(Nanoseconds(-1999)), -1);  // toward zero, not down
  EXPECT_EQ(to_micros(Nanoseconds(999)), 0);
  for (std::int64_t us : {std::int64_t{0}, std::int64_t{7}, std::int64_t{-123456}, std::int64_t{1} << 40}) {
    EXPECT_EQ(to_micros(Nanoseconds::from_micros(us)), us) << us;  // round trip on whole microseconds
  }
}

TEST(TickCounter, TickAtTime) {
  EXPECT_EQ(TickCounter::at(Nanoseconds(0)).tick(), 0u);
  EXPECT_EQ(TickCounter::at(Nanoseconds::from_millis(5) - Nanoseconds(1)).tick(), 0u);
  EXPECT_EQ(TickCounter::at(Nanoseconds::from_millis(5)).tick(), 1u);
  EXPECT_EQ(TickCounter::at(Nanoseconds::from_millis(100)).tick(), 20u);
  EXPECT_TRUE(TickCounter::at(Nanoseconds::from_millis(100)).is_major_tick());
  EXPECT_EQ(TickCounter::at(Nanoseconds(-7)).tick(), 0u);
}

}  // namespace

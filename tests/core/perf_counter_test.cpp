#include "fw/core/perf_counter.hpp"

#include <gtest/gtest.h>

#include "toolchain/alloc_guard/alloc_guard.hpp"

namespace {

using cocarry::core::Nanoseconds;
using cocarry::core::PerfCounter;

TEST(PerfCounter, EmptyCounterReportsZeros) {
  const PerfCounter c("wbc", Nanoseconds::from_millis(5));
  EXPECT_STREQ(c.name(), "wbc");
  EXPECT_EQ(c.count(), 0u);
  EXPECT_EQ(c.min(), Nanoseconds(0));
  EXPECT_EQ(c.max(), Nanoseconds(0));
  EXPECT_EQ(c.mean(), Nanoseconds(0));
  EXPECT_EQ(c.quantile_upper_bound(0.99), Nanoseconds(0));
}

TEST(PerfCounter, StatisticsOfHandPickedDurations) {
  PerfCounter c("tick", Nanoseconds(1000));
  for (std::int64_t d : {300, 700, 1000, 1001, 5000}) c.record(Nanoseconds(d));
  EXPECT_EQ(c.count(), 5u);
  EXPECT_EQ(c.min(), Nanoseconds(300));
  EXPECT_EQ(c.max(), Nanoseconds(5000));
  EXPECT_EQ(c.mean(), Nanoseconds((300 + 700 + 1000 + 1001 + 5000) / 5));
  EXPECT_EQ(c.overruns(), 2u) << "1001 and 5000 exceed the 1000 ns budget; 1000 does not";
  // log2 bins: 300 -> 8 (256..511), 700 -> 9, 1000 and 1001 -> 9 (512..1023), 5000 -> 12
  EXPECT_EQ(c.bin(8), 1u);
  EXPECT_EQ(c.bin(9), 3u);
  EXPECT_EQ(c.bin(12), 1u);
  EXPECT_EQ(c.bin(10), 0u);
  EXPECT_EQ(c.quantile_upper_bound(0.5), Nanoseconds(1024));
  EXPECT_EQ(c.quantile_upper_bound(1.0), Nanoseconds(8192));
}

TEST(PerfCounter, BinEdgesAndExtremes) {
  EXPECT_EQ(PerfCounter::bin_of(0), 0);
  EXPECT_EQ(PerfCounter::bin_of(1), 0);
  EXPECT_EQ(PerfCounter::bin_of(2), 1);
  EXPECT_EQ(PerfCounter::bin_of(3), 1);
  EXPECT_EQ(PerfCounter::bin_of(4), 2);
  EXPECT_EQ(PerfCounter::bin_of(5000000), 22);  // 5 ms: 2^22 = 4.19e6 <= 5e6 < 2^23
  EXPECT_EQ(PerfCounter::bin_of(~std::uint64_t{0}), PerfCounter::kBins - 1);
  PerfCounter c;
  c.record(Nanoseconds(-5));  // clock stepped back: counted as 0, not as a huge unsigned value
  EXPECT_EQ(c.max(), Nanoseconds(0));
  EXPECT_EQ(c.bin(0), 1u);
  EXPECT_EQ(c.overruns(), 0u) << "no budget set: no overruns";
}

TEST(PerfCounter, ResetKeepsNameAndBudget) {
  PerfCounter c("wpg", Nanoseconds(10));
  c.record(Nanoseconds(50));
  c.reset();
  EXPECT_EQ(c.count(), 0u);
  EXPECT_EQ(c.overruns(), 0u);
  EXPECT_STREQ(c.name(), "wpg");
  EXPECT_EQ(c.budget(), Nanoseconds(10));
  c.record(Nanoseconds(7));
  EXPECT_EQ(c.min(), Nanoseconds(7));
}

TEST(PerfCounter, RecordDoesNotAllocate) {
  PerfCounter c("x", Nanoseconds(100));
  cocarry::testing::NoAllocScope strict;
  for (std::int64_t i = 0; i < 1000; ++i) c.record(Nanoseconds(i));
  EXPECT_EQ(strict.allocations(), 0u);
  EXPECT_EQ(c.count(), 1000u);
  EXPECT_EQ(c.overruns(), 899u);  // 101..999
}

}  // namespace

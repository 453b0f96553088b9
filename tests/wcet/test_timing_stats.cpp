// Order statistics of cocarry-wcet and the SIL timing test against values worked out by hand
// from the nearest-rank definition (the smallest sample with at least q of the samples <= it).
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "sim/runner/timing_stats.hpp"

using namespace cocarry::sim;

TEST(TimingStats, NearestRankOnOneToHundred) {
  std::vector<std::int64_t> v;
  for (int i = 100; i >= 1; --i) v.push_back(i * 1000);  // 1..100 us, unsorted on purpose
  const Summary s = summarize(v);
  EXPECT_EQ(s.n, 100u);
  EXPECT_DOUBLE_EQ(s.min_us, 1.0);
  EXPECT_DOUBLE_EQ(s.median_us, 50.0);  // ceil(0.5 * 100) = 50th
  EXPECT_DOUBLE_EQ(s.p99_us, 99.0);     // 99th
  EXPECT_DOUBLE_EQ(s.p999_us, 100.0);   // ceil(99.9) = 100th: with n < 1000 it is the maximum
  EXPECT_DOUBLE_EQ(s.max_us, 100.0);
  EXPECT_DOUBLE_EQ(s.mean_us, 50.5);
}

TEST(TimingStats, P999NeedsAThousandSamplesToDifferFromTheMax) {
  // Sorted: 1997 x 10 ns, then 5000, 7000, 9000 ns (ranks 1998, 1999, 2000).
  std::vector<std::int64_t> v(2000, 10);
  v[7] = 5000;
  v[9] = 9000;
  v[11] = 7000;
  const Summary s = summarize(v);
  EXPECT_DOUBLE_EQ(s.p999_us, 5.0);   // rank ceil(0.999 * 2000) = 1998
  EXPECT_DOUBLE_EQ(s.p99_us, 0.01);   // rank 1980
  EXPECT_DOUBLE_EQ(s.max_us, 9.0);
  v[7] = 10;                          // two outliers left: rank 1998 is an ordinary sample
  EXPECT_DOUBLE_EQ(summarize(v).p999_us, 0.01);
}

TEST(TimingStats, Log2BucketsAndEmptyInput) {
  EXPECT_EQ(log2_bucket(0), 0);
  EXPECT_EQ(log2_bucket(1), 0);
  EXPECT_EQ(log2_bucket(2), 1);
  EXPECT_EQ(log2_bucket(1023), 9);
  EXPECT_EQ(log2_bucket(1024), 10);
  EXPECT_EQ(log2_bucket(-5), 0);
  const Summary s = summarize({1000, 1500, 2047, 2048, 100000});
  ASSERT_EQ(s.log2_counts.size(), 17u);  // 100000 ns: 2^16 <= 100000 < 2^17
  EXPECT_EQ(s.log2_counts[9], 1u);       // 1000
  EXPECT_EQ(s.log2_counts[10], 2u);      // 1500, 2047
  EXPECT_EQ(s.log2_counts[11], 1u);      // 2048
  EXPECT_EQ(s.log2_counts[16], 1u);
  const Summary e = summarize({});
  EXPECT_EQ(e.n, 0u);
  EXPECT_TRUE(e.log2_counts.empty());
  EXPECT_EQ(nearest_rank({}, 0.5), 0);
}

#pragma once
// Order statistics and the log2 histogram of a set of execution times (cocarry-wcet, the SIL timing test).
#include <cstdint>
#include <vector>

namespace cocarry::sim {

struct Summary {
  std::size_t n = 0;
  double min_us = 0, median_us = 0, p99_us = 0, p999_us = 0, max_us = 0, mean_us = 0;
  /// counts[b]: samples with 2^b <= ns < 2^(b+1) (b = 0 also holds 0 ns)
  std::vector<std::uint64_t> log2_counts;
};

/// Nearest-rank percentiles (the value below which at least q of the samples lie: with n < 1000
/// the p99.9 is the maximum, never an interpolation between samples).
Summary summarize(std::vector<std::int64_t> ns);

/// The nearest-rank q-quantile of sorted samples (0 < q <= 1).
std::int64_t nearest_rank(const std::vector<std::int64_t>& sorted, double q);

/// Index of the log2 bucket of a duration [ns].
int log2_bucket(std::int64_t ns);

}  // namespace cocarry::sim

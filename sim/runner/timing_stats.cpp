#include "sim/runner/timing_stats.hpp"

#include <algorithm>
#include <cmath>

namespace cocarry::sim {

int log2_bucket(std::int64_t ns) {
  int b = 0;
  for (std::uint64_t v = ns > 1 ? static_cast<std::uint64_t>(ns) : 1u; v > 1; v >>= 1) ++b;
  return b;
}

std::int64_t nearest_rank(const std::vector<std::int64_t>& sorted, double q) {
  if (sorted.empty()) return 0;
  // The rank ceil(q n), with q n rounded first: 0.999 * 2000 must give rank 1998, not 1999.
  const double r = std::ceil(q * static_cast<double>(sorted.size()) - 1e-9);
  std::size_t i = r < 1 ? 0 : static_cast<std::size_t>(r) - 1;
  if (i >= sorted.size()) i = sorted.size() - 1;
  return sorted[i];
}

Summary summarize(std::vector<std::int64_t> ns) {
  Summary s;
  s.n = ns.size();
  if (ns.empty()) return s;
  std::sort(ns.begin(), ns.end());
  const double us = 1e-3;
  s.min_us = us * static_cast<double>(ns.front());
  s.max_us = us * static_cast<double>(ns.back());
  s.median_us = us * static_cast<double>(nearest_rank(ns, 0.5));
  s.p99_us = us * static_cast<double>(nearest_rank(ns, 0.99));
  s.p999_us = us * static_cast<double>(nearest_rank(ns, 0.999));
  double sum = 0;
  for (std::int64_t v : ns) {
    sum += static_cast<double>(v);
    const int b = log2_bucket(v);
    if (static_cast<std::size_t>(b) >= s.log2_counts.size()) s.log2_counts.resize(static_cast<std::size_t>(b) + 1, 0);
    ++s.log2_counts[static_cast<std::size_t>(b)];
  }
  s.mean_us = us * sum / static_cast<double>(ns.size());
  return s;
}

}  // namespace cocarry::sim

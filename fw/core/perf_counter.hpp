#pragma once
// PerfCounter: execution-time statistics of one periodic task (PX4 / ros2_control style):
// count, min, max, mean, a log2 histogram and the number of overruns of its time budget.
// O(1), no allocation, no clock access (the caller measures, e.g. with the board's cycle timer).
// Single writer: record() from the task's own thread; readers elsewhere take a snapshot copy
// (e.g. through an SpscRing) rather than reading it live.
#include <cstdint>

#include "fw/core/time.hpp"

namespace cocarry::core {

class PerfCounter {
 public:
  /// Histogram bin k counts durations d with floor(log2(d)) == k (d in ns, d = 0 goes to bin 0);
  /// 40 bins reach 2^40 ns (18 minutes); anything longer lands in the last bin.
  static constexpr int kBins = 40;

  constexpr PerfCounter() = default;
  constexpr PerfCounter(const char* name, Nanoseconds budget) : name_(name), budget_(budget) {}

  /// Records one execution time. Negative durations (a clock stepping backwards) count as 0.
  void record(Nanoseconds duration) {
    const std::uint64_t d = duration.count() > 0 ? static_cast<std::uint64_t>(duration.count()) : 0u;
    if (count_ == 0 || d < min_) min_ = d;
    if (d > max_) max_ = d;
    ++count_;
    sum_ += d;
    ++histogram_[bin_of(d)];
    if (budget_.count() > 0 && d > static_cast<std::uint64_t>(budget_.count())) ++overruns_;
  }

  void reset() { *this = PerfCounter(name_, budget_); }

  const char* name() const { return name_; }
  Nanoseconds budget() const { return budget_; }
  std::uint64_t count() const { return count_; }
  std::uint64_t overruns() const { return overruns_; }
  /// 0 when nothing was recorded.
  Nanoseconds min() const { return Nanoseconds(static_cast<std::int64_t>(min_)); }
  Nanoseconds max() const { return Nanoseconds(static_cast<std::int64_t>(max_)); }
  /// Mean, rounded down; 0 when nothing was recorded.
  Nanoseconds mean() const { return Nanoseconds(count_ == 0 ? 0 : static_cast<std::int64_t>(sum_ / count_)); }
  std::uint64_t bin(int k) const { return (k >= 0 && k < kBins) ? histogram_[k] : 0u; }
  /// Upper edge of the histogram bin that contains the q-quantile (0 < q <= 1), in ns:
  /// an upper bound within a factor 2, e.g. for a p99 in a report. 0 when empty.
  Nanoseconds quantile_upper_bound(double q) const {
    if (count_ == 0) return Nanoseconds(0);
    const double target = q * static_cast<double>(count_);
    std::uint64_t seen = 0;
    for (int k = 0; k < kBins; ++k) {
      seen += histogram_[k];
      if (static_cast<double>(seen) >= target) return Nanoseconds(bin_upper_edge(k));
    }
    return max();
  }

  static constexpr int bin_of(std::uint64_t d) {
    if (d < 2) return 0;
    const int k = 63 - __builtin_clzll(d);
    return k < kBins ? k : kBins - 1;
  }
  /// Smallest duration above bin k (2^(k+1) ns).
  static constexpr std::int64_t bin_upper_edge(int k) { return std::int64_t{1} << (k + 1); }

 private:
  const char* name_ = "";
  Nanoseconds budget_{0};
  std::uint64_t count_ = 0;
  std::uint64_t overruns_ = 0;
  std::uint64_t min_ = 0;
  std::uint64_t max_ = 0;
  std::uint64_t sum_ = 0;
  std::uint64_t histogram_[kBins] = {};
};

}  // namespace cocarry::core

#pragma once
// The median of the last three samples of a scalar: drops a single frame's spike and delays a
// real step by one frame. A non-finite sample passes through and restarts the window (no stale
// value mixes in after a gap). Bounded, allocation-free, for any scalar with min / max.
#include <algorithm>
#include <cmath>

namespace cocarry::core {

template <typename S>
class Median3 {
 public:
  /// Adds x and returns the median of the last three samples (fewer at start: x itself).
  S update(S x) {
    using std::isfinite;
    if (!isfinite(x)) {
      n_ = 0;
      return x;
    }
    h_[2] = h_[1];
    h_[1] = h_[0];
    h_[0] = x;
    if (n_ < 3) ++n_;
    if (n_ < 3) return x;
    using std::max;
    using std::min;
    return max(min(h_[0], h_[1]), min(max(h_[0], h_[1]), h_[2]));
  }
  void reset() { n_ = 0; }

 private:
  S h_[3] = {S(0), S(0), S(0)};
  int n_ = 0;
};

}  // namespace cocarry::core

#pragma once
// A three-sample median per component: the wrist F/T samples before every consumer (controller.hpp).
// One frame's spike (an impact, a valid but wrong sample: the fault campaign's +/-500 N for 5 ms)
// vanishes entirely: on its own it latched the whole-body controller's guarded squeeze (15 N)
// with the hand short of its handle, and the robot fell; a step is delayed by one frame. A
// non-finite sample (one the board did not validate) passes as it is, for the estimator's checks.
#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace cocarry::app {

class Median3 {
 public:
  /// Adds x and returns the component-wise median of the last three samples (fewer at start:
  /// the latest sample).
  Eigen::Vector3d update(const Eigen::Vector3d& x) {
    if (!x.allFinite()) {
      n_ = 0;  // restart after the gap: no stale value mixes in
      return x;
    }
    h_[2] = h_[1];
    h_[1] = h_[0];
    h_[0] = x;
    if (n_ < 3) ++n_;
    if (n_ < 3) return x;
    Eigen::Vector3d m;
    for (int i = 0; i < 3; ++i) {
      const double a = h_[0](i), b = h_[1](i), c = h_[2](i);
      m(i) = std::max(std::min(a, b), std::min(std::max(a, b), c));
    }
    return m;
  }
  void reset() { n_ = 0; }

 private:
  Eigen::Vector3d h_[3] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  int n_ = 0;
};

}  // namespace cocarry::app

#pragma once
// Prediction of the external wrench over the horizon (Sect. 3.2.1: "a model is needed to do a
// prediction"). The spec uses a constant prediction f_N = ... = f_1 = f_0; a linear
// extrapolation of the last two MPC samples is the second predictor. Both are re-evaluated at
// every MPC sample from the latest measurement, which is the feedback.
#include <algorithm>

#include "fw/wpg/condensing.hpp"

namespace cocarry::wpg {

template <typename S>
class ForcePredictor {
 public:
  virtual ~ForcePredictor() = default;
  /// Forget the history (after init or a mode change).
  virtual void reset() = 0;
  /// Fills the prediction for samples 1..N from the wrench measured now. Called once per MPC sample.
  virtual void predict(const Vec3<S>& force, const Vec3<S>& torque, WrenchPrediction<S>& out) = 0;
};

template <typename S>
class ConstantPredictor final : public ForcePredictor<S> {
 public:
  void reset() override {}
  void predict(const Vec3<S>& force, const Vec3<S>& torque, WrenchPrediction<S>& out) override {
    for (int k = 0; k < kHorizon; ++k) {
      out.force[k] = force;
      out.torque[k] = torque;
    }
  }
};

/// f_k = f_0 + min(k, k_max) (f_0 - f_-1), each component clamped to +-limit: the slope of the
/// last MPC period is carried over a few samples only (humans change their mind).
template <typename S>
class LinearPredictor final : public ForcePredictor<S> {
 public:
  LinearPredictor(int k_max = 5, S force_limit = S(2000), S torque_limit = S(500))
      : k_max_(k_max), force_limit_(force_limit), torque_limit_(torque_limit) {}
  void set_limits(int k_max, S force_limit, S torque_limit) {
    k_max_ = k_max;
    force_limit_ = force_limit;
    torque_limit_ = torque_limit;
  }
  void reset() override { have_prev_ = false; }
  void predict(const Vec3<S>& force, const Vec3<S>& torque, WrenchPrediction<S>& out) override {
    const Vec3<S> df = have_prev_ ? Vec3<S>(force - prev_force_) : Vec3<S>(Vec3<S>::Zero());
    const Vec3<S> dn = have_prev_ ? Vec3<S>(torque - prev_torque_) : Vec3<S>(Vec3<S>::Zero());
    for (int k = 0; k < kHorizon; ++k) {
      const S steps = S(std::min(k + 1, k_max_));
      out.force[k] = (force + steps * df).cwiseMax(-force_limit_).cwiseMin(force_limit_);
      out.torque[k] = (torque + steps * dn).cwiseMax(-torque_limit_).cwiseMin(torque_limit_);
    }
    prev_force_ = force;
    prev_torque_ = torque;
    have_prev_ = true;
  }

 private:
  int k_max_;
  S force_limit_;
  S torque_limit_;
  bool have_prev_{false};
  Vec3<S> prev_force_{Vec3<S>::Zero()};
  Vec3<S> prev_torque_{Vec3<S>::Zero()};
};

/// f_1 = ... = f_N = the mean of the last `window` measurements (MPC samples), fewer until the
/// window has filled. With a window of one gait cycle (two steps: 16 samples of 100 ms with the
/// default timing) the mean cancels the wrench the robot's own gait makes at the hands (the
/// lateral sway at the cycle frequency, the vertical bob at the step frequency, and their
/// harmonics), and keeps what persists over a cycle: the partner's intention and the share of
/// the load. Fixed capacity kMaxWindow; no allocation.
template <typename S>
class MeanPredictor final : public ForcePredictor<S> {
 public:
  static constexpr int kMaxWindow = 32;
  explicit MeanPredictor(int window = 16) { set_window(window); }
  void set_window(int window) {
    window_ = std::clamp(window, 1, kMaxWindow);
    reset();
  }
  int window() const { return window_; }
  void reset() override {
    count_ = 0;
    head_ = 0;
  }
  void predict(const Vec3<S>& force, const Vec3<S>& torque, WrenchPrediction<S>& out) override {
    f_[head_] = force;
    n_[head_] = torque;
    head_ = (head_ + 1) % window_;
    if (count_ < window_) ++count_;
    // Summed afresh every sample (at most kMaxWindow additions): no drift of a running sum.
    Vec3<S> fs = Vec3<S>::Zero(), ns = Vec3<S>::Zero();
    for (int i = 0; i < count_; ++i) {
      fs += f_[i];
      ns += n_[i];
    }
    const S inv = S(1) / static_cast<S>(count_);
    for (int k = 0; k < kHorizon; ++k) {
      out.force[k] = fs * inv;
      out.torque[k] = ns * inv;
    }
  }

 private:
  int window_{16};
  int count_{0};
  int head_{0};
  Vec3<S> f_[kMaxWindow]{};
  Vec3<S> n_[kMaxWindow]{};
};

}  // namespace cocarry::wpg

#pragma once
// The WPG stage of the tick: the walking pattern generator (fw/wpg) fed with the estimated
// external wrench and the mode's velocity reference.
//   plan()   major tick (100 ms): the MPC with h_ext averaged over the last major frame (the
//            mean of the 20 estimates is the anti-aliasing filter of the 100 ms sampling), the
//            leader's heading integrated from the yaw-rate reference.
//   sample() every tick: the reference between two MPC samples (CoM integrated from the planned
//            jerk, Sect. 5; swing foot eq. 23-24). Plans are double-buffered inside the WPG.
#include <cstdint>

#include <Eigen/Core>

#include "fw/app/mode.hpp"
#include "fw/wpg/generator.hpp"

namespace cocarry::app {

template <typename S>
class WalkingStage {
 public:
  using Vec6 = Eigen::Matrix<S, 6, 1>;
  using Generator = wpg::Wpg<S>;

  /// base: the generator's settings (robot, feet, timing); the behaviour picks mode and walking.
  wpg::WpgStatus init(const wpg::Settings<S>& base, const wpg::FootPose<S>& left, const wpg::FootPose<S>& right,
                      std::int64_t now_us, const ModeCommand& mode) {
    base_ = base;
    mode_ = mode;
    heading_ = (left.yaw + right.yaw) * S(0.5);
    wrench_sum_.setZero();
    wrench_count_ = 0;
    last_wrench_.setZero();
    return wpg_.init(settings_for(mode), left, right, now_us);
  }

  /// Every estimation tick: one more h_ext sample for the next plan's mean.
  void add_wrench(const Vec6& h_ext) {
    if (!h_ext.allFinite()) return;  // a rejected estimate does not enter the mean
    wrench_sum_ += h_ext;
    ++wrench_count_;
  }

  /// The mode at a double-support point (the caller guarantees the phase).
  wpg::WpgStatus apply(const ModeCommand& mode) {
    const bool same_generator = mode.behaviour == mode_.behaviour;
    mode_ = mode;
    if (same_generator) return wpg::WpgStatus::kOk;  // velocity / hold changes need no new mode
    return wpg::WpgStatus::kInvalidReference;  // PENDING: Wpg::request (wpg branch)
  }

  wpg::WpgStatus plan(std::int64_t now_us) {
    if (wrench_count_ > 0) {
      last_wrench_ = wrench_sum_ / static_cast<S>(wrench_count_);
      wrench_sum_.setZero();
      wrench_count_ = 0;
    }
    wpg::WpgInput<S> in;
    in.now_us = now_us;
    in.force = last_wrench_.template head<3>();
    in.torque = last_wrench_.template tail<3>();
    if (mode_.behaviour == Behaviour::kLead) {
      heading_ += static_cast<S>(mode_.yaw_rate) * S(wpg::kSamplePeriodUs) * S(1e-6);
      const S c = std::cos(heading_), s = std::sin(heading_);
      const S vx = static_cast<S>(mode_.vx), vy = static_cast<S>(mode_.vy);
      in.velocity_ref = wpg::Vec2<S>(c * vx - s * vy, s * vx + c * vy);
    }
    in.heading_ref = heading_;
    return wpg_.plan(in);
  }

  wpg::WpgStatus sample(std::int64_t t_us, wpg::WpgReference<S>& out) { return wpg_.sample(t_us, out); }

  const Generator& generator() const { return wpg_; }
  Generator& generator() { return wpg_; }
  const ModeCommand& mode() const { return mode_; }
  const Vec6& wrench_used() const { return last_wrench_; }

  /// The generator settings of a behaviour: stand = a leader that does not walk, its CoM free to
  /// lean against a sustained wrench (K = 0: eq. 7's static offset, Fig. 6).
  wpg::Settings<S> settings_for(const ModeCommand& m) const {
    wpg::Settings<S> s = base_;
    const wpg::Settings<S> tuned = wpg::Settings<S>::for_mode(generator_mode(m.behaviour));
    s.mode = tuned.mode;
    s.w_track = tuned.w_track;
    s.w_zmp = tuned.w_zmp;
    s.w_track_lateral = tuned.w_track_lateral;
    s.walk = m.behaviour != Behaviour::kStand;
    if (m.behaviour == Behaviour::kStand) s.lead_stiffness[0] = s.lead_stiffness[1] = S(0);
    return s;
  }

  static wpg::Mode generator_mode(Behaviour b) {
    return b == Behaviour::kFollow ? wpg::Mode::kFollower : wpg::Mode::kLeader;
  }

 private:
  Generator wpg_{};
  wpg::Settings<S> base_{};
  ModeCommand mode_{};
  S heading_ = S(0);
  Vec6 wrench_sum_ = Vec6::Zero();
  int wrench_count_ = 0;
  Vec6 last_wrench_ = Vec6::Zero();
};

}  // namespace cocarry::app

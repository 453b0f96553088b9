#pragma once
// The WPG stage of the tick: the walking pattern generator (fw/wpg) fed with the estimated
// external wrench and the mode's velocity reference.
//   plan()   major tick (100 ms): the MPC with h_ext averaged over the last major frame (the
//            mean of the 20 estimates is the anti-aliasing filter of the 100 ms sampling); the
//            follower's predictor then averages those over a gait cycle (settings_for()).
//   apply()  a mode change: Wpg::request() (mode, walk/stop, velocity and yaw rate in the heading
//            frame; the generator switches at its next double-support plan).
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

  /// base: the generator's settings (robot, feet, timing); the mode picks the generator's mode
  /// and whether it walks (then a runtime command: velocity and yaw rate in the heading frame).
  wpg::WpgStatus init(const wpg::Settings<S>& base, const wpg::FootPose<S>& left, const wpg::FootPose<S>& right,
                      std::int64_t now_us, const ModeCommand& mode) {
    base_ = base;
    mode_ = mode;
    wrench_sum_.setZero();
    wrench_count_ = 0;
    last_wrench_.setZero();
    wpg_.set_predictor(nullptr);  // the initial mode's predictor: settings_for()
    const wpg::WpgStatus s = wpg_.init(settings_for(mode), left, right, now_us);
    if (s != wpg::WpgStatus::kOk) return s;
    follow_mean_.set_window(settings_for(ModeCommand{Behaviour::kFollow}).predictor_window);
    return wpg_.request(command_for(mode));
  }

  /// Every estimation tick: one more h_ext sample for the next plan's mean.
  void add_wrench(const Vec6& h_ext) {
    if (!h_ext.allFinite()) return;  // a rejected estimate does not enter the mean
    wrench_sum_ += h_ext;
    ++wrench_count_;
  }

  /// A new mode (the caller applies it in double support; the generator switches its own mode,
  /// walking and stopping at its next double-support plan).
  wpg::WpgStatus apply(const ModeCommand& mode) {
    const wpg::WpgStatus s = wpg_.request(command_for(mode));
    if (s != wpg::WpgStatus::kOk) return s;
    mode_ = mode;
    // The follower plans with the gait-cycle mean also when it starts at run time (the generator's
    // own predictor is the initial mode's): the carrying FSM switches stand -> follow after the
    // lift. The generator resets the predictor when it switches mode (at its next DS plan).
    wpg_.set_predictor(mode.behaviour == Behaviour::kFollow ? &follow_mean_ : nullptr);
    return s;
  }

  /// Run-time parameters (the follower impedance, the ZMP margins: Wpg::retune()); the caller
  /// applies them in double support. The settings of a later mode switch keep them.
  wpg::WpgStatus retune(const wpg::Settings<S>& s) {
    const wpg::WpgStatus st = wpg_.retune(s);
    if (st != wpg::WpgStatus::kOk) return st;
    wpg::copy_tunables(base_, s);
    return st;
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
    return wpg_.plan(in);
  }

  wpg::WpgStatus sample(std::int64_t t_us, wpg::WpgReference<S>& out) { return wpg_.sample(t_us, out); }

  const Generator& generator() const { return wpg_; }
  Generator& generator() { return wpg_; }
  const ModeCommand& mode() const { return mode_; }
  const Vec6& wrench_used() const { return last_wrench_; }

  /// The generator settings the first mode starts with: stand = a leader that does not walk, its
  /// CoM free to lean against a sustained wrench (K = 0: eq. 7's static offset, Fig. 6); a robot
  /// that starts walking keeps the leader's stiffness (K = 0 let a partner's drag slow it to 60 %).
  wpg::Settings<S> settings_for(const ModeCommand& m) const {
    wpg::Settings<S> s = base_;
    s.mode = generator_mode(m.behaviour);
    s.set_weights(wpg::Settings<S>::mode_weights(s.mode));
    s.walk = m.behaviour != Behaviour::kStand;
    if (m.behaviour == Behaviour::kStand) s.lead_stiffness[0] = s.lead_stiffness[1] = S(0);
    if (m.behaviour == Behaviour::kFollow) {
      // The follower plans with the mean wrench of the last gait cycle (docs/wpg.md, "Follower
      // in closed loop"): the wrench the robot's own gait makes at the hands (lateral sway at
      // the cycle frequency, vertical bob at the step frequency) cancels in that mean; the
      // partner's pull and the load share persist.
      s.predictor = wpg::Predictor::kMean;
      const std::int64_t cycle = 2 * (s.single_support_us + s.double_support_us) / wpg::kSamplePeriodUs;
      s.predictor_window = static_cast<int>(cycle < 1 ? 1 : (cycle > 32 ? 32 : cycle));
    }
    return s;
  }

  static wpg::WpgCommand<S> command_for(const ModeCommand& m) {
    wpg::WpgCommand<S> c;
    c.mode = generator_mode(m.behaviour);
    c.walk = m.behaviour != Behaviour::kStand && (m.behaviour != Behaviour::kFollow || m.walk);
    c.velocity = wpg::Vec2<S>(static_cast<S>(m.vx), static_cast<S>(m.vy));
    c.yaw_rate = static_cast<S>(m.yaw_rate);
    return c;
  }

  static wpg::Mode generator_mode(Behaviour b) {
    return b == Behaviour::kFollow ? wpg::Mode::kFollower : wpg::Mode::kLeader;
  }

 private:
  Generator wpg_{};
  wpg::Settings<S> base_{};
  ModeCommand mode_{};
  Vec6 wrench_sum_ = Vec6::Zero();
  int wrench_count_ = 0;
  Vec6 last_wrench_ = Vec6::Zero();
  wpg::MeanPredictor<S> follow_mean_{};  ///< the follower's predictor after a run-time switch
};

}  // namespace cocarry::app

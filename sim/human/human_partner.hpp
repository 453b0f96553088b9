#pragma once
// The simulated human partner: its hand holds its end of the object through a 6D spring-damper
// to the hand's own trajectory. Behaviours:
//  - hold:     the hand stays where it grasped;
//  - leader:   the hand walks a velocity profile (e.g. 0.1 m/s, pause 13-15 s as in Fig. 12);
//  - follower: the hand is compliant: horizontal admittance, b * v_hand = force felt from the object;
//  - scripted: prescribed forces (the 150 N pull of Fig. 6, a vertical load) added on top of
//              hold / leader / follower, or alone ("grip: false").
// Pure: update() returns the wrench on the object; the caller applies it and logs it.
#include <string>
#include <vector>

#include "sim/plant/ft_sensors.hpp"

namespace cocarry::sim {

enum class HumanBehaviour { kHold, kLeader, kFollower, kScripted };
const char* to_string(HumanBehaviour b);
bool parse_human_behaviour(const std::string& s, HumanBehaviour& out);

struct ForceSegment {
  double t0 = 0, t1 = 1e9;                    ///< [s] active interval
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< [N] world
  double ramp = 0.2;                          ///< [s] linear ramp in and out
};

struct Pause {
  double t0 = 0, t1 = 0;  ///< [s]
};

struct HumanSettings {
  HumanBehaviour behaviour = HumanBehaviour::kHold;
  bool grip = true;                   ///< holds through the spring (false: scripted forces only)
  double k_lin = 3000, d_lin = 150;   ///< [N/m], [N s/m] arm stiffness/damping
  /// [N/m], [N s/m] the arm's horizontal stiffness/damping where they differ from the vertical
  /// ones (k_lin, d_lin); negative: the same. A person's arm gives way sideways far more than it
  /// sags under a load it carries.
  double k_horizontal = -1, d_horizontal = -1;
  Eigen::Vector3d stiffness() const {
    const double kh = k_horizontal >= 0 ? k_horizontal : k_lin;
    return Eigen::Vector3d(kh, kh, k_lin);
  }
  Eigen::Vector3d damping() const {
    const double dh = d_horizontal >= 0 ? d_horizontal : d_lin;
    return Eigen::Vector3d(dh, dh, d_lin);
  }
  double k_ang = 60, d_ang = 3;       ///< [N m/rad], [N m s/rad]
  // leader
  double speed = 0.1;                 ///< [m/s]
  Eigen::Vector3d heading = Eigen::Vector3d::UnitX();
  double accel = 0.5;                 ///< [m/s^2] speed changes are rate limited
  double start = 1.0;                 ///< [s] walking starts
  std::vector<Pause> pauses;
  // follower
  double follower_damping = 60;       ///< [N s/m] b in b * v = F_felt (horizontal)
  // scripted
  std::vector<ForceSegment> forces;
};

class HumanPartner {
 public:
  explicit HumanPartner(const HumanSettings& s) : s_(s) {}
  /// The hand grasps at `handle` (zero spring force at the start).
  void reset(const Eigen::Isometry3d& handle);
  /// One step of dt at time t: advances the hand and returns the wrench it applies to the object
  /// at the handle origin (world frame).
  Wrench update(double t, double dt, const Eigen::Isometry3d& handle, const Eigen::Vector3d& v_handle,
                const Eigen::Vector3d& w_handle);

  /// Raises (dz > 0) or lowers its hand to dz above where it gripped, at `speed` [m/s] (lifting
  /// and placing its end together with the robot).
  void set_lift(double dz, double speed) {
    lift_target_ = dz;
    lift_speed_ = speed;
  }
  double lift() const { return lift_now_; }
  /// Fault campaign (sim/faults): the hand drifts at `v` [m/s, world] on top of its behaviour
  /// (a pull or a sideways push through the arm's spring); zero ends it, the hand stays where it went.
  void set_drift(const Eigen::Vector3d& v) { drift_ = v; }
  /// Fault campaign: a leader walks at `speed` [m/s] whatever its profile says (0: stops without
  /// warning; faster than the robot); negative: its profile again.
  void override_speed(double speed) { speed_override_ = speed; }

  const Eigen::Isometry3d& hand() const { return hand_; }
  const Eigen::Vector3d& hand_velocity() const { return hand_vel_; }
  const Wrench& last_wrench() const { return last_; }
  double commanded_speed() const { return speed_; }
  /// The leader's target speed at time t (before rate limiting).
  double target_speed(double t) const;
  Eigen::Vector3d scripted_force(double t) const;
  const HumanSettings& settings() const { return s_; }

 private:
  HumanSettings s_;
  Eigen::Isometry3d hand_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d hand_vel_ = Eigen::Vector3d::Zero();
  double speed_ = 0;
  double lift_target_ = 0, lift_now_ = 0, lift_speed_ = 0.1;
  Eigen::Vector3d drift_ = Eigen::Vector3d::Zero();
  double speed_override_ = -1;
  Wrench last_;
};

}  // namespace cocarry::sim

#pragma once
// HRP-4-like joint servos: a PD position servo evaluated every plant step (1 ms) with a
// velocity-limited reference, torque saturation, an optional command latency (in controller
// ticks) and quantised encoders. Pure: it computes torques; the plant applies them.
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

namespace cocarry::sim {

struct ServoGains {
  double kp = 0;          ///< [N m/rad]
  double kd = 0;          ///< [N m s/rad]; keep dt*kd/inertia < ~1 (a larger ratio diverges at 1 ms)
  double torque_limit = 0;  ///< [N m]
};

/// Gains by joint-name substring; the first matching group wins.
struct ServoGroup {
  std::string pattern;
  ServoGains gains;
};

/// JVRC-1 defaults (legs, ankles, waist, neck, shoulders, elbows, wrists).
std::vector<ServoGroup> default_servo_groups();

struct ServoSettings {
  std::vector<ServoGroup> groups = default_servo_groups();
  int latency_ticks = 0;            ///< commands applied this many controller ticks late
  double encoder_resolution = 0;    ///< [rad] per count; 0 = exact (e.g. 2*pi/2^18)
};

/// One controller command to the servos (what the bus carries to the motor drivers).
struct JointCommand {
  std::vector<double> q_ref;          ///< [rad] target positions, model order
  std::vector<double> tau_ff;         ///< [N m] feed-forward torque (may be empty)
  std::vector<double> gain_scale;     ///< multiplies kp and kd per joint (may be empty)
  std::vector<std::uint8_t> servo_on; ///< 0 = servo off (zero torque); empty = all on
  std::vector<double> kp, kd;         ///< per-joint gains from the bus (empty = group defaults)
  std::vector<double> qd_ref;         ///< [rad/s] velocity reference (empty = slew rate of q_ref)
};

class ServoBank {
 public:
  /// `names`, `velocity_limit` in model order.
  ServoBank(const std::vector<std::string>& names, const std::vector<double>& velocity_limit,
            const ServoSettings& settings);

  /// Queues the command of one controller tick (applied after `latency_ticks` ticks).
  void command(const JointCommand& cmd);
  /// Torques for one plant step of `dt` seconds given the measured joint state.
  void compute(const std::vector<double>& q, const std::vector<double>& qd, double dt,
               std::vector<double>& tau);
  /// Encoder reading of a joint position.
  double encoder(double q) const;
  const ServoGains& gains(int j) const { return gains_[static_cast<std::size_t>(j)]; }
  void set_reference(const std::vector<double>& q);  ///< initial reference (no slew)
  const std::vector<double>& reference() const { return ref_; }

 private:
  std::vector<ServoGains> gains_;
  std::vector<double> vmax_;
  ServoSettings settings_;
  std::deque<JointCommand> queue_;
  JointCommand active_;
  std::vector<double> ref_;
  std::vector<double> ref_vel_;
};

}  // namespace cocarry::sim

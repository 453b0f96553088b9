#include "sim/plant/servo_bank.hpp"

#include <algorithm>
#include <cmath>

namespace cocarry::sim {

std::vector<ServoGroup> default_servo_groups() {
  // Stiff position servos (the plant's "posture hold" has no gravity model), damping chosen so
  // dt*kd/I stays below 1 for the lightest link each group moves when unloaded, with one known
  // exception: an unloaded foot's ankle roll (I about 4.3e-3 kg m^2) has dt*kd/I = 2.3, above the
  // explicit PD's limit of 2, and rings at the torque limit during each swing. Kept: the walking's
  // tuning depends on it (docs/app.md "Known limits").
  return {
      {"ANKLE", {2000.0, 10.0, 300.0}},
      {"HIP", {3000.0, 30.0, 400.0}},
      {"KNEE", {3000.0, 30.0, 400.0}},
      {"WAIST", {3000.0, 30.0, 400.0}},
      {"NECK", {200.0, 2.0, 50.0}},
      {"SHOULDER", {800.0, 8.0, 200.0}},
      {"ELBOW_P", {500.0, 5.0, 150.0}},
      {"ELBOW_Y", {200.0, 1.0, 80.0}},
      {"WRIST", {100.0, 0.5, 50.0}},
      {"", {300.0, 3.0, 100.0}},
  };
}

ServoBank::ServoBank(const std::vector<std::string>& names, const std::vector<double>& velocity_limit,
                     const ServoSettings& settings)
    : vmax_(velocity_limit), settings_(settings) {
  for (const auto& n : names) {
    ServoGains g;
    for (const auto& grp : settings.groups)
      if (n.find(grp.pattern) != std::string::npos) {
        g = grp.gains;
        break;
      }
    gains_.push_back(g);
  }
  ref_.assign(names.size(), 0.0);
  ref_vel_.assign(names.size(), 0.0);
  active_.q_ref = ref_;
}

void ServoBank::set_reference(const std::vector<double>& q) {
  ref_ = q;
  std::fill(ref_vel_.begin(), ref_vel_.end(), 0.0);
  active_ = JointCommand{};
  active_.q_ref = q;
  queue_.clear();
}

void ServoBank::command(const JointCommand& cmd) {
  queue_.push_back(cmd);
  while (static_cast<int>(queue_.size()) > settings_.latency_ticks) {
    active_ = queue_.front();
    queue_.pop_front();
  }
}

double ServoBank::encoder(double q) const {
  const double r = settings_.encoder_resolution;
  return r > 0 ? std::round(q / r) * r : q;
}

void ServoBank::compute(const std::vector<double>& q, const std::vector<double>& qd, double dt,
                        std::vector<double>& tau) {
  const std::size_t n = gains_.size();
  tau.assign(n, 0.0);
  for (std::size_t j = 0; j < n; ++j) {
    // Velocity limit: the servo's reference slews toward the command at most vmax.
    const double target = j < active_.q_ref.size() ? active_.q_ref[j] : ref_[j];
    const double step = std::clamp(target - ref_[j], -vmax_[j] * dt, vmax_[j] * dt);
    ref_[j] += step;
    ref_vel_[j] = step / dt;
    if (!active_.servo_on.empty() && !active_.servo_on[j]) continue;
    const double s = active_.gain_scale.empty() ? 1.0 : active_.gain_scale[j];
    const ServoGains& g = gains_[j];
    const double kp = active_.kp.empty() ? g.kp : active_.kp[j];
    const double kd = active_.kd.empty() ? g.kd : active_.kd[j];
    const double vref = active_.qd_ref.empty() ? ref_vel_[j] : active_.qd_ref[j];
    double t = s * (kp * (ref_[j] - encoder(q[j])) + kd * (vref - qd[j]));
    if (!active_.tau_ff.empty()) t += active_.tau_ff[j];
    tau[j] = std::clamp(t, -g.torque_limit, g.torque_limit);
  }
}

}  // namespace cocarry::sim

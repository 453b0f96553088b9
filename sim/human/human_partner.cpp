#include "sim/human/human_partner.hpp"

#include <algorithm>

namespace cocarry::sim {

void HumanPartner::reset(const Eigen::Isometry3d& handle) {
  hand_ = handle;
  hand_vel_.setZero();
  speed_ = 0;
  lift_target_ = lift_now_ = 0;
  last_ = Wrench{};
}

double HumanPartner::target_speed(double t) const {
  if (s_.behaviour != HumanBehaviour::kLeader) return 0;
  if (speed_override_ >= 0) return speed_override_;
  if (t < s_.start) return 0;
  for (const auto& p : s_.pauses)
    if (t >= p.t0 && t < p.t1) return 0;
  return s_.speed;
}

Eigen::Vector3d HumanPartner::scripted_force(double t) const {
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (const auto& seg : s_.forces) {
    if (t < seg.t0 || t > seg.t1) continue;
    double a = 1.0;
    if (seg.ramp > 0) a = std::min({1.0, (t - seg.t0) / seg.ramp, (seg.t1 - t) / seg.ramp});
    f += std::max(0.0, a) * seg.force;
  }
  return f;
}

Wrench HumanPartner::update(double t, double dt, const Eigen::Isometry3d& handle, const Eigen::Vector3d& v_handle,
                            const Eigen::Vector3d& w_handle) {
  const Eigen::Vector3d heading = s_.heading.normalized();
  const double dz = std::clamp(lift_target_ - lift_now_, -lift_speed_ * dt, lift_speed_ * dt);
  lift_now_ += dz;
  hand_.translation().z() += dz;
  const Eigen::Vector3d K = s_.stiffness(), D = s_.damping();  // per world axis: x, y horizontal
  Wrench w;
  if (s_.behaviour == HumanBehaviour::kFollower && s_.grip) {
    // Compliant follower: hand admittance b v_h = F_felt = -f (horizontal), solved implicitly with
    // the spring-damper f = K e + D (v_h - v) so the loop is stable for any D / b.
    const Eigen::Vector3d e = hand_.translation() - handle.translation();
    w.f = K.cwiseProduct(e) - D.cwiseProduct(v_handle);
    const double k = 1.0 / (1.0 + D.x() / s_.follower_damping);
    w.f.x() *= k;
    w.f.y() *= k;
    hand_vel_ = Eigen::Vector3d(-w.f.x(), -w.f.y(), 0.0) / s_.follower_damping;
    hand_.translation() += (hand_vel_ + drift_) * dt;
  } else {
    if (s_.behaviour == HumanBehaviour::kLeader) {
      const double target = target_speed(t);
      speed_ += std::clamp(target - speed_, -s_.accel * dt, s_.accel * dt);
      hand_vel_ = speed_ * heading;
    } else {
      hand_vel_.setZero();
    }
    hand_.translation() += (hand_vel_ + drift_) * dt;
    if (s_.grip)  // 6D spring-damper from the hand to the handle: f = K (x_h - x) + D (v_h - v)
      w.f = K.cwiseProduct(hand_.translation() - handle.translation()) + D.cwiseProduct(hand_vel_ - v_handle);
  }
  if (s_.grip) {
    const Eigen::AngleAxisd e(hand_.linear() * handle.linear().transpose());
    w.n = s_.k_ang * e.angle() * e.axis() - s_.d_ang * w_handle;
  }
  w.f += scripted_force(t);
  last_ = w;
  return w;
}

}  // namespace cocarry::sim

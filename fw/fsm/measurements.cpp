#include "fw/fsm/measurements.hpp"

#include <cmath>
#include <limits>

namespace cocarry::fsm {

std::uint8_t wrist_mask(const GraspTarget* targets, int count) noexcept {
  std::uint8_t m = 0;
  for (int i = 0; i < count; ++i) {
    const int w = wrist_sensor_index(targets[i].frame);
    if (w >= 0) m = static_cast<std::uint8_t>(m | (1u << static_cast<unsigned>(w)));
  }
  return m;
}

double normal_force(const FsmInputs& in, const GraspTarget* targets, int count) noexcept {
  double n = 0.0;
  for (int i = 0; i < count; ++i) {
    const int w = wrist_sensor_index(targets[i].frame);
    if (w >= 0) n += -in.wrist_force[w].dot(targets[i].approach);
  }
  return n;
}

double vertical_load(const FsmInputs& in, std::uint8_t wrists) noexcept {
  double fz = 0.0;
  for (int w = 0; w < kWrists; ++w) {
    if (wrists & (1u << static_cast<unsigned>(w))) fz += in.wrist_force[w].z();
  }
  return -fz;
}

double max_wrist_force(const FsmInputs& in) noexcept {
  double m = 0.0;
  for (const Eigen::Vector3d& f : in.wrist_force) m = std::fmax(m, f.norm());
  return m;
}

double max_frame_error(const FsmInputs& in, const GraspTarget* targets, int count) noexcept {
  double e = 0.0;
  for (int i = 0; i < count; ++i) {
    const double d = (in.frame_position[static_cast<int>(targets[i].frame)] - targets[i].position).norm();
    if (!std::isfinite(d)) return std::numeric_limits<double>::infinity();
    e = std::fmax(e, d);
  }
  return e;
}

double stance_distance(const Stance& a, const Stance& b) noexcept { return std::hypot(a.x - b.x, a.y - b.y); }

double stance_yaw_error(const Stance& a, const Stance& b) noexcept { return std::fabs(wrap_angle(a.yaw - b.yaw)); }

bool inputs_finite(const FsmInputs& in) noexcept {
  bool ok = in.com_vel.allFinite() &&
            (!in.object_valid || (in.object.position.allFinite() && in.object.orientation.coeffs().allFinite()));
  ok = ok && std::isfinite(in.stance.x) && std::isfinite(in.stance.y) && std::isfinite(in.stance.yaw);
  for (const Eigen::Vector3d& f : in.wrist_force) ok = ok && f.allFinite();
  for (const Eigen::Vector3d& p : in.frame_position) ok = ok && p.allFinite();
  ok = ok && std::isfinite(in.command.lead_vx) && std::isfinite(in.command.lead_vy) &&
       std::isfinite(in.command.lead_yaw_rate);
  return ok;
}

}  // namespace cocarry::fsm

#include "fw/fsm/targets.hpp"

#include <cmath>

namespace cocarry::fsm {

Eigen::Vector3d scaled_point(const ScaledPoint& p, const Eigen::Vector3d& h) noexcept {
  return Eigen::Vector3d(p.scale[0] * h.x() + p.offset[0], p.scale[1] * h.y() + p.offset[1],
                         p.scale[2] * h.z() + p.offset[2]);
}

Stance stance_target(const StanceSpec& spec, const Eigen::Vector3d& h, const ObjectPose& object) noexcept {
  const double yaw = yaw_of(object.orientation);
  const Eigen::Vector3d p = scaled_point(spec.position, h);
  const Eigen::Vector2d xy = object.position.head<2>() + core::rotation_2d(yaw) * p.head<2>();
  Stance out;
  out.x = xy.x();
  out.y = xy.y();
  out.yaw = wrap_angle(yaw + spec.yaw);
  return out;
}

int grasp_targets(const CarryCase& c, HandVariant variant, const Eigen::Vector3d& h, const ObjectPose& object,
                  GraspPose which, GraspTarget (&out)[kMaxGraspPoints]) noexcept {
  const double heading = yaw_of(object.orientation) + c.robot_stance.yaw;
  const Eigen::Quaterniond heading_rot(Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()));
  int n = 0;
  for (int i = 0; i < c.point_count && i < kMaxGraspPoints; ++i) {
    const GraspPointSpec& g = c.points[i];
    if (!uses(g, variant)) continue;
    const Eigen::Vector3d retreat(g.retreat[0], g.retreat[1], g.retreat[2]);
    Eigen::Vector3d p = scaled_point(g.contact, h);
    if (which == GraspPose::kPregrasp) p += retreat;
    GraspTarget& t = out[n++];
    t.frame = g.frame;
    t.position = object.position + object.orientation * p;
    const Eigen::Quaterniond local = Eigen::AngleAxisd(g.rpy[2], Eigen::Vector3d::UnitZ()) *
                                     Eigen::AngleAxisd(g.rpy[1], Eigen::Vector3d::UnitY()) *
                                     Eigen::AngleAxisd(g.rpy[0], Eigen::Vector3d::UnitX());
    t.orientation = (heading_rot * local).normalized();
    const double r = retreat.norm();
    t.approach = r > 0.0 ? Eigen::Vector3d(object.orientation * (-retreat / r)) : Eigen::Vector3d::UnitZ();
  }
  return n;
}

ObjectPose shifted_up(const ObjectPose& object, double dz) noexcept {
  ObjectPose out = object;
  out.position.z() += dz;
  return out;
}

}  // namespace cocarry::fsm

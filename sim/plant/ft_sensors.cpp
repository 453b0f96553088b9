#include "sim/plant/ft_sensors.hpp"

namespace cocarry::sim {

Wrench contact_wrench_on(btCollisionWorld& world, const btMultiBodyLinkCollider* collider,
                         const Eigen::Vector3d& point, double dt) {
  Wrench w;
  btDispatcher* d = world.getDispatcher();
  for (int i = 0; i < d->getNumManifolds(); ++i) {
    const btPersistentManifold* m = d->getManifoldByIndexInternal(i);
    const bool is_a = m->getBody0() == collider;
    const bool is_b = m->getBody1() == collider;
    if (!is_a && !is_b) continue;
    for (int k = 0; k < m->getNumContacts(); ++k) {
      const btManifoldPoint& p = m->getContactPoint(k);
      // Impulses act on body A along the normal (on B) and the two friction directions.
      const btVector3 imp = p.m_normalWorldOnB * p.m_appliedImpulse + p.m_lateralFrictionDir1 * p.m_appliedImpulseLateral1 +
                            p.m_lateralFrictionDir2 * p.m_appliedImpulseLateral2;
      Eigen::Vector3d f = to_eigen(imp) / dt;
      Eigen::Vector3d at = to_eigen(is_a ? p.getPositionWorldOnA() : p.getPositionWorldOnB());
      if (is_b) f = -f;
      w.f += f;
      w.n += (at - point).cross(f);
    }
  }
  return w;
}

Wrench fixed_constraint_wrench_on_a(btMultiBodyFixedConstraint& c, const Eigen::Vector3d& pivot_a,
                                    const Eigen::Matrix3d& frame_a_world, const Eigen::Vector3d& point,
                                    double dt) {
  Wrench w;
  for (int i = 0; i < 3; ++i) {
    w.f(i) += c.getAppliedImpulse(i) / dt;
    w.n += frame_a_world.col(i) * (c.getAppliedImpulse(3 + i) / dt);
  }
  w.n += (pivot_a - point).cross(w.f);
  return w;
}

Wrench point_constraint_wrench_on_a(btMultiBodyPoint2Point& c, const Eigen::Vector3d& pivot_a, const Eigen::Vector3d& point,
                                    double dt) {
  Wrench w;
  // Bullet's point-to-point rows use the normal -e_i (btMultiBodyPoint2Point.cpp): the force on
  // A is minus the row impulse (validated by the wrist-load test).
  for (int i = 0; i < 3; ++i) w.f(i) = -c.getAppliedImpulse(i) / dt;
  w.n = (pivot_a - point).cross(w.f);
  return w;
}

Wrench to_sensor_frame(const Wrench& world, const Eigen::Isometry3d& sensor) {
  Wrench s;
  s.f = sensor.linear().transpose() * world.f;
  s.n = sensor.linear().transpose() * world.n;
  return s;
}

}  // namespace cocarry::sim

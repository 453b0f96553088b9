#pragma once
// 6-axis force/torque emulation from the plant's contact and constraint impulses.
// A sensor reports the wrench the environment (ground, carried object, grasp constraints) applies
// to the body it sits on, about the sensor origin, in the sensor frame [f; n]. The body's own
// weight and inertia are not included (an ideal sensor at the contact side; see docs/sim.md).
#include <BulletDynamics/Featherstone/btMultiBodyFixedConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyPoint2Point.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "sim/plant/multibody_builder.hpp"

namespace cocarry::sim {

struct Wrench {
  Eigen::Vector3d f = Eigen::Vector3d::Zero();  ///< [N]
  Eigen::Vector3d n = Eigen::Vector3d::Zero();  ///< [N m]
};

/// World wrench about `point` applied to `robot` link `link` (-1 = base) by every contact point of
/// the last step (impulse / dt).
Wrench contact_wrench_on(btCollisionWorld& world, const btMultiBodyLinkCollider* collider,
                         const Eigen::Vector3d& point, double dt);

/// World wrench about `point` that a btMultiBodyFixedConstraint applied to its body A (robot side)
/// in the last step: linear rows along world axes at pivot A, angular rows about frame A's axes.
Wrench fixed_constraint_wrench_on_a(btMultiBodyFixedConstraint& c, const Eigen::Vector3d& pivot_a,
                                    const Eigen::Matrix3d& frame_a_world, const Eigen::Vector3d& point,
                                    double dt);

/// Same for a btMultiBodyPoint2Point (three linear rows along minus the world axes at pivot A).
Wrench point_constraint_wrench_on_a(btMultiBodyPoint2Point& c, const Eigen::Vector3d& pivot_a, const Eigen::Vector3d& point,
                                    double dt);

/// Expresses a world wrench about `point` in a frame at `sensor` (same origin).
Wrench to_sensor_frame(const Wrench& world, const Eigen::Isometry3d& sensor);

}  // namespace cocarry::sim

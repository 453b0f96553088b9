#pragma once
// Removes what an F/T sensor reads that is not an external contact: its offset (bias) and the
// weight of the body between the sensor and the contact (hand, or foot sole).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "fw/estim/samples.hpp"

namespace cocarry::estim {

template <typename S>
struct SensorCompensation {
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  S distal_mass = S(0);              ///< [kg] mass between the sensor and the contact
  Vec3 distal_com = Vec3::Zero();    ///< [m] its centre of mass, sensor frame
  Vec3 force_bias = Vec3::Zero();    ///< [N] reading at zero load, sensor frame
  Vec3 torque_bias = Vec3::Zero();   ///< [N m] reading at zero load, sensor frame
};

/// Contact wrench in the sensor frame at the sensor origin: reading - bias - distal weight.
/// The distal body's weight m g (world -z) acts at its CoM, so the sensor reads it as a force
/// R^T m g_w and a moment c x R^T m g_w (R: sensor -> world).
template <typename S>
void compensate(const WrenchSample<S>& raw, const SensorCompensation<S>& comp, const Eigen::Matrix<S, 3, 3>& rotation,
                S gravity, Eigen::Matrix<S, 3, 1>& force, Eigen::Matrix<S, 3, 1>& torque) {
  const Eigen::Matrix<S, 3, 1> weight_world(S(0), S(0), -comp.distal_mass * gravity);
  const Eigen::Matrix<S, 3, 1> weight_sensor = rotation.transpose() * weight_world;
  force = raw.force - comp.force_bias - weight_sensor;
  torque = raw.torque - comp.torque_bias - comp.distal_com.cross(weight_sensor);
}

}  // namespace cocarry::estim

#pragma once
// Sensor samples the estimators consume: plain structs, stamped, units in comments.
#include <cstdint>

#include <Eigen/Core>

namespace cocarry::estim {

/// One 6-axis F/T reading: the wrench the distal side (hand/object, foot/ground) exerts on the
/// robot, expressed in the sensor frame at the sensor origin.
template <typename S>
struct WrenchSample {
  Eigen::Matrix<S, 3, 1> force = Eigen::Matrix<S, 3, 1>::Zero();   ///< [N], sensor frame
  Eigen::Matrix<S, 3, 1> torque = Eigen::Matrix<S, 3, 1>::Zero();  ///< [N m], sensor frame, at sensor origin
  std::uint64_t stamp_us = 0;                                       ///< [us] when sampled
};

/// One IMU reading in the base (pelvis) frame.
template <typename S>
struct ImuSample {
  Eigen::Matrix<S, 3, 1> gyro = Eigen::Matrix<S, 3, 1>::Zero();   ///< [rad/s], base frame
  Eigen::Matrix<S, 3, 1> accel = Eigen::Matrix<S, 3, 1>::Zero();  ///< [m/s^2] specific force, base frame
  std::uint64_t stamp_us = 0;                                      ///< [us] when sampled
};

/// Pose of a sensor frame in the world, from forward kinematics of the current model state.
template <typename S>
struct FramePose {
  Eigen::Matrix<S, 3, 3> rotation = Eigen::Matrix<S, 3, 3>::Identity();  ///< sensor -> world
  Eigen::Matrix<S, 3, 1> position = Eigen::Matrix<S, 3, 1>::Zero();      ///< [m], world
};

}  // namespace cocarry::estim

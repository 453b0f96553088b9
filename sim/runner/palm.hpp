#pragma once
// The SIL gripper's palm in the wrist F/T sensor frame (rsdf/jvrc1/{r,l}_wrist.rsdf gripper
// surface origin): where the grasp model closes a hand and where the animation draws it.
#include <Eigen/Geometry>

namespace cocarry::sim {

inline Eigen::Isometry3d palm_offset(bool right) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(0.0, right ? 0.0085 : -0.0085, -0.095);
  return t;
}

}  // namespace cocarry::sim

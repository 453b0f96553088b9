#pragma once
// Spatial algebra for the firmware: rotations (rotation.hpp, yaw.hpp), motion/force vectors
// (motion_force.hpp), SE(3) transforms (transform.hpp), spatial inertia (inertia.hpp).
// Fixed-size Eigen, scalar-generic; explicitly instantiated for double and float in
// fw/core/spatial.cpp.
#include "fw/core/spatial/inertia.hpp"
#include "fw/core/spatial/motion_force.hpp"
#include "fw/core/spatial/rotation.hpp"
#include "fw/core/spatial/transform.hpp"

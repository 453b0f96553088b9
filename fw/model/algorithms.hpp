// Rigid-body algorithms over (const Model&, Data&), floating base on SE(3), Featherstone's
// body-coordinate spatial algebra with [linear; angular] ordering.
//
// Configuration convention (Pinocchio's):
//   q = [base position (3, world); base quaternion x y z w (4); joint positions (model order)]
//   v = [base linear velocity (3); base angular velocity (3), both in the base frame; joint velocities]
//   a = dv/dt (base part: body-frame spatial acceleration).
// Jacobians come in two flavours (ReferenceFrame): kWorldAligned = velocity of the frame origin and
// angular velocity, both in world coordinates (Pinocchio's LOCAL_WORLD_ALIGNED); kLocal = the same
// in the frame's own axes (Pinocchio's LOCAL).
//
// The functions are total: they never fail, allocate or throw. Inputs must be finite with a unit
// base quaternion: check untrusted inputs once with check_state() (returns a Status).
//
// One algorithm per header under fw/model/algorithm/; this header includes them all.
#pragma once

#include "fw/model/algorithm/center_of_mass.hpp"
#include "fw/model/algorithm/check_state.hpp"
#include "fw/model/algorithm/crba.hpp"
#include "fw/model/algorithm/frames.hpp"
#include "fw/model/algorithm/integrate.hpp"
#include "fw/model/algorithm/jacobian.hpp"
#include "fw/model/algorithm/kinematics.hpp"
#include "fw/model/algorithm/rnea.hpp"

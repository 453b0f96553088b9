#pragma once
// The firmware robot's whole-body controller (default JVRC-1): the controller type with exact
// capacities, default settings from the generated tables (sole frames and their corners, torso,
// grasp frames) and a standing (half-sitting) configuration.
#include "fw/model/robot.hpp"
#include "fw/wbc/whole_body_controller.hpp"

namespace cocarry::wbc {

template <typename S>
using RobotController = WholeBodyController<S, model::kNbodies, model::kNframes>;

/// Frames and contact points of the firmware robot: "LeftFoot"/"RightFoot" sole frames with the
/// corners of their contact surfaces (eq. 26: four points per foot), "WAIST_R_S" as the torso,
/// "RightGrasp"/"LeftGrasp" as grasp points 1 and 2 (object frame midway between them).
/// kInvalidInput when a frame or surface is missing from the tables.
template <typename S>
[[nodiscard]] Status robot_default_settings(WbcSettings<S>& s);

/// Half-sitting posture with the arms forward for carrying; base height so that the soles are at z = 0.
template <typename S>
[[nodiscard]] Status robot_standing_configuration(const model::RobotModel<S>& m, model::RobotData<S>& d,
                                    typename model::RobotModel<S>::ConfigVector& q);

extern template class WholeBodyController<double, model::kNbodies, model::kNframes>;
extern template class WholeBodyController<float, model::kNbodies, model::kNframes>;
extern template Status robot_default_settings<double>(WbcSettings<double>&);
extern template Status robot_default_settings<float>(WbcSettings<float>&);
extern template Status robot_standing_configuration<double>(const model::RobotModel<double>&, model::RobotData<double>&,
                                                            model::RobotModel<double>::ConfigVector&);
extern template Status robot_standing_configuration<float>(const model::RobotModel<float>&, model::RobotData<float>&,
                                                           model::RobotModel<float>::ConfigVector&);

}  // namespace cocarry::wbc

#pragma once
// FsmInputs: what the FSM reads each tick. The application fills it from the estimator
// (estim::RobotStateEstimate: com_vel, hand_force_world, all_ok()), the model (forward kinematics
// of the grasp frames), the WPG reference of the last tick (support phase, feet), the whole-body
// controller's last status and the operator / mission commands. Plain data, world frame.
#include <cstdint>

#include <Eigen/Core>

#include "fw/fsm/targets.hpp"
#include "fw/wpg/types.hpp"

namespace cocarry::fsm {

inline constexpr int kWrists = 2;  ///< wrist F/T sensors: [right, left] (estimator grasp points 1, 2)

/// Operator / mission commands (edge or level: a request holds until its guard fires or is dropped).
struct FsmCommands {
  bool start = false;                ///< idle -> walk to the object
  bool place = false;                ///< carry -> place
  bool reset = false;                ///< leave a safe state
  bool role_change = false;          ///< ask for requested_role (honoured in carry, double support)
  Role requested_role = Role::kFollower;
  double lead_vx = 0.0;              ///< [m/s] leader's carrying velocity, heading frame
  double lead_vy = 0.0;              ///< [m/s]
  double lead_yaw_rate = 0.0;        ///< [rad/s]
};

struct FsmInputs {
  std::uint64_t tick = 0;  ///< the executive's minor-frame count
  FsmCommands command{};

  // WPG reference of the last tick.
  wpg::SupportPhase support = wpg::SupportPhase::kDoubleSupport;
  Stance stance{};  ///< [m, rad] current sole midpoint and mean foot yaw (WpgReference left/right_foot)

  // Estimator.
  Eigen::Vector3d com_vel = Eigen::Vector3d::Zero();  ///< [m/s] RobotStateEstimate::com_vel
  Eigen::Vector3d wrist_force[kWrists] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  ///< [N] world, on the robot: hand_force_world
  bool sensors_ok = true;  ///< RobotStateEstimate::all_ok() (and the board's bus health)

  // Model forward kinematics of the grasp frames (only the frames the case uses are read).
  Eigen::Vector3d frame_position[kBodyFrameCount] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                                     Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                                     Eigen::Vector3d::Zero()};  ///< [m] world

  // Object pose: perception before the grasp; while held, the app may derive it from the grasp
  // frames (the object moves with the cage, Sect. 4.3.5).
  ObjectPose object{};
  bool object_valid = false;

  // Whole-body controller, last tick.
  bool qp_ok = true;  ///< WbcStatus::kOk
};

}  // namespace cocarry::fsm

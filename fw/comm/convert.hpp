#pragma once
// TelemetryRecord -> the DDS samples (cocarry's own types and the ROS 2 twins). Pure functions of
// the record; the twins' variable-length fields point into storage owned by Ros2Twins.
#include <string>
#include <vector>

#include "cocarry.h"
#include "fw/app/telemetry.hpp"
#include "ros2_twins.h"

namespace cocarry::comm {

void to_robot_state(const app::TelemetryRecord& r, cocarry_comm_RobotState& out);
void to_controller_state(const app::TelemetryRecord& r, cocarry_comm_ControllerState& out);

/// ROS 2 time from the executive's nanoseconds (negative clamps to 0).
builtin_interfaces_msg_dds__Time_ ros_time(std::int64_t ns);

/// The ROS 2 twin samples of one record. Joint names are the model's URDF joint names.
class Ros2Twins {
 public:
  Ros2Twins();
  Ros2Twins(const Ros2Twins&) = delete;
  Ros2Twins& operator=(const Ros2Twins&) = delete;

  /// Fills joints(), odometry(), wrench(k); valid until the next fill.
  void fill(const app::TelemetryRecord& r);
  const sensor_msgs_msg_dds__JointState_& joints() const { return joints_; }
  const nav_msgs_msg_dds__Odometry_& odometry() const { return odom_; }
  const geometry_msgs_msg_dds__WrenchStamped_& wrench(int k) const { return wrench_[k]; }

 private:
  std::vector<std::string> names_;
  std::vector<char*> name_ptrs_;
  std::vector<double> position_, velocity_, effort_;
  std::string joints_frame_ = "", odom_frame_ = "odom", base_frame_ = "base_link";
  std::string wrench_frames_[hal::kNumForceSensors];
  sensor_msgs_msg_dds__JointState_ joints_{};
  nav_msgs_msg_dds__Odometry_ odom_{};
  geometry_msgs_msg_dds__WrenchStamped_ wrench_[hal::kNumForceSensors]{};
};

}  // namespace cocarry::comm

#pragma once
// The topics and their QoS: the one place they are defined (docs/comm.md has the table).
#include <dds/dds.h>

namespace cocarry::comm {

enum class Topic {
  kRobotState,       ///< cocarry/robot_state       RobotState       every tick (200 Hz)
  kControllerState,  ///< cocarry/controller_state  ControllerState  every tick (200 Hz)
  kTiming,           ///< cocarry/timing            Timing           1 Hz
  kEvents,           ///< cocarry/events            Event            on change
  kCommand,          ///< cocarry/command           Command          operator
  kJointStates,      ///< rt/joint_states           sensor_msgs/JointState    ROS 2 twin, 50 Hz
  kOdometry,         ///< rt/odom                   nav_msgs/Odometry         ROS 2 twin, 50 Hz
  kWrench,           ///< rt/wrench/<sensor> x 4    geometry_msgs/WrenchStamped ROS 2 twin, 50 Hz
  kSilToPlant,       ///< cocarry/sil/to_plant      BusCycle         SIL in two processes, 200 Hz lockstep
  kSilToController,  ///< cocarry/sil/to_controller BusCycle
};

const char* topic_name(Topic t);
/// The ROS 2 twin topic of force sensor k (hal::ForceSensor order).
const char* wrench_topic_name(int sensor);
/// The sensor's frame_id in the twin's header.
const char* wrench_frame_id(int sensor);

/// QoS of a topic, the same for its writers and readers (dds_delete_qos after use).
dds_qos_t* topic_qos(Topic t);

inline constexpr int kTwinDecimation = 4;   ///< ROS 2 twins: every 4th tick (50 Hz)
inline constexpr int kTimingPeriodTicks = 200;  ///< timing sample every 200 ticks (1 s)

}  // namespace cocarry::comm

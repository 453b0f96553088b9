#include "fw/comm/topics.hpp"

namespace cocarry::comm {

const char* topic_name(Topic t) {
  switch (t) {
    case Topic::kRobotState: return "cocarry/robot_state";
    case Topic::kControllerState: return "cocarry/controller_state";
    case Topic::kTiming: return "cocarry/timing";
    case Topic::kEvents: return "cocarry/events";
    case Topic::kCommand: return "cocarry/command";
    case Topic::kJointStates: return "rt/joint_states";
    case Topic::kOdometry: return "rt/odom";
    case Topic::kWrench: return "rt/wrench";
    case Topic::kSilToPlant: return "cocarry/sil/to_plant";
    case Topic::kSilToController: return "cocarry/sil/to_controller";
  }
  return "";
}

const char* wrench_topic_name(int sensor) {
  static const char* const kNames[] = {"rt/wrench/left_ankle", "rt/wrench/right_ankle", "rt/wrench/left_wrist",
                                       "rt/wrench/right_wrist"};
  return sensor >= 0 && sensor < 4 ? kNames[sensor] : "";
}

const char* wrench_frame_id(int sensor) {
  static const char* const kFrames[] = {"left_ankle_ft", "right_ankle_ft", "left_wrist_ft", "right_wrist_ft"};
  return sensor >= 0 && sensor < 4 ? kFrames[sensor] : "";
}

dds_qos_t* topic_qos(Topic t) {
  dds_qos_t* q = dds_create_qos();
  switch (t) {
    case Topic::kRobotState:
    case Topic::kControllerState:
      // Telemetry: the newest sample matters, a lost one is replaced 5 ms later; a writer never
      // blocks. The 10 ms deadline lets a subscriber notice a stalled robot.
      dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
      dds_qset_deadline(q, DDS_MSECS(10));
      break;
    case Topic::kTiming:
      dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
      dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
      break;
    case Topic::kEvents:
      // Events are rare and each one matters; a late subscriber (cocarry-ctl) gets the last 64.
      dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 64);
      dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
      break;
    case Topic::kCommand:
      dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 16);
      break;
    case Topic::kJointStates:
    case Topic::kOdometry:
    case Topic::kWrench:
      // ROS 2's default profile (reliable, keep last 10): default ROS 2 subscribers match.
      dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 10);
      break;
    case Topic::kSilToPlant:
    case Topic::kSilToController:
      // Lockstep: every cycle's frames must arrive, in order; at most one cycle is in flight.
      dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
      dds_qset_history(q, DDS_HISTORY_KEEP_ALL, 0);
      break;
  }
  return q;
}

}  // namespace cocarry::comm

#pragma once
// A SIL scenario, read from a YAML file in sim/scenarios/ (format: docs/sim.md).
// Malformed files are rejected with a message naming the key and its line.
#include <cmath>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "fw/app/carry_stage.hpp"
#include "fw/app/mode.hpp"
#include "sim/human/human_partner.hpp"
#include "sim/objects/carried_object.hpp"
#include "sim/plant/plant.hpp"

namespace cocarry::sim {

enum class GraspType { kNone, kHands, kBody };

/// Who drives the SIL robot: the firmware application (fw/app under fw/exec, over the SIL
/// board's bus frames) or the SIL board's posture-holding PD (plant tests).
enum class ControllerKind { kPostureHold, kFirmware };

/// A mode request to the firmware at a scenario time (validated by the firmware itself).
struct ScheduledMode {
  double t = 0;  ///< [s]
  app::ModeCommand mode{};
};

/// Firmware parameters a scenario may set (the rest are the firmware's defaults); NaN / -1: keep.
struct FirmwareTuning {
  int stabilizer = -1;                  ///< 0 off, 1 on
  double dcm_gain = NAN, zmp_gain = NAN, attitude_gain = NAN, step_gain = NAN, offset_leak_time = NAN;
  int torque_feedforward = -1;          ///< 0 off, 1 on
  int external_forces = -1;             ///< measured hand forces in the WBC dynamics: 0 off, 1 on
  double com_stiffness = NAN;           ///< WBC CoM task K [1/s^2]
  double follower_damping = NAN;        ///< WPG follower impedance B (eq. 17), both axes [N s/m]
  double follower_lateral_damping = NAN;  ///< WPG follower B across its heading (imp_damping_across) [N s/m]
  double grasp_weight = NAN;            ///< WBC grasp set-point task weight w_grasp
  double grasp_stiffness = NAN;         ///< WBC grasp task K [1/s^2]
  double posture_weight = NAN;          ///< WBC posture task weight w_posture (eq. 28)
  double posture_stiffness = NAN;       ///< WBC posture task K [1/s^2]
};

/// An operator command to the firmware's carrying FSM at a scenario time.
struct CarryEvent {
  double t = 0;  ///< [s]
  app::CarryRequest request = app::CarryRequest::kStart;
};

/// The simulated partner's part in a carrying-FSM run (human.cooperate): it grips its handle when
/// the robot's grasp has closed (or at a scripted time), lifts and lowers its end with the robot,
/// lets go when the robot releases. A leader partner's start and pauses count from the robot's
/// carry (the moment the lifted object is ready to go).
struct PartnerScript {
  bool enabled = false;
  double grip_time = -1;       ///< [s] scripted grip time; < 0: when every robot hand grasp has closed
  double grip_delay = 0.0;     ///< [s] after the robot's grasp closed
  double lift = 0.10;          ///< [m] its hand rises by this much when the robot lifts (lowered at the place)
  double lift_speed = 0.15;    ///< [m/s]
  double release_delay = 0.3;  ///< [s] lets go this long after the robot's release started
};

/// A static stand the object rests on before and after the carry (a trestle, a bench). It
/// touches the carried object only: the robot and the partner walk through it (it stands for a
/// support placed out of their way).
struct Stand {
  Eigen::Vector3d size = Eigen::Vector3d(0.4, 0.4, 0.7);  ///< [m] box
  Eigen::Vector3d position = Eigen::Vector3d::Zero();     ///< [m] world, box centre
};

/// A horizontal (or any) force on the pelvis for a while: a push.
struct Push {
  double t = 0, duration = 0.1;            ///< [s]
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< [N] world
};

struct Scenario {
  std::string name;
  std::string description;            ///< one line: what the scenario shows (cocarry-sil list)
  std::string source;                 ///< file it was read from
  std::string base;                   ///< the base scenario's path if this one is an overlay ("base:")
  double duration = 10.0;             ///< [s]
  // robot
  std::string urdf;                   ///< "" = JVRC-1
  std::map<std::string, double> posture;  ///< initial joint angles [rad] over the default standing posture
  double x = 0, y = 0, yaw = 0;       ///< initial placement [m], [rad]
  PlantSettings plant;
  ControllerKind controller = ControllerKind::kFirmware;
  // firmware controller
  std::vector<ScheduledMode> modes;  ///< in time order; the first one at t <= 0 is the initial mode
  /// controller.carry: the firmware's carrying FSM drives the robot (no modes then).
  bool carry = false;
  app::CarrySettings carry_settings{};
  bool carry_half_extents_given = false;  ///< else derived from the object
  std::vector<CarryEvent> carry_events;
  double ramp_time = 1.0;            ///< [s] the firmware's start-up ramp to its standing posture
  FirmwareTuning tuning;
  /// [s] window of the summary's com_rel_feet_start (default: 0.5 .. 1.0 s after activation).
  double baseline_t0 = NAN, baseline_t1 = NAN;
  std::vector<Push> pushes;
  // posture-hold controller
  std::map<std::string, double> target_posture;  ///< joint targets reached by a ramp
  double posture_start = 0.5, posture_ramp = 2.0;  ///< [s]
  /// Adds the static torques (gravity + loads the F/T sensors measure) as feedforward to the PD.
  bool gravity_compensation = false;
  // object
  bool has_object = false;
  ObjectSpec object;
  GraspType grasp = GraspType::kNone;
  std::vector<std::string> grasp_hands;  ///< "right", "left"
  double grasp_time = 0.0;               ///< [s] the squeeze completes (object held still before)
  bool point_second_hand = true;        ///< second hand: point grasp (true) or a second weld
  bool point_first_hand = false;        ///< first hand: weld (false) or point grasp (force only: statically determinate loads)
  double grasp_capture = 0.06;           ///< [m] a hand farther than this from its handle fails to grasp
  /// object.grasp.by: gripper: the firmware's gripper command makes and breaks the grasp at run
  /// time (a hand closes when within grasp_capture of its handle); time: at grasp_time (plant tests).
  bool grasp_by_gripper = false;
  std::vector<Stand> stands;
  bool object_pose_given = false;
  Eigen::Vector3d object_position = Eigen::Vector3d::Zero();
  Eigen::Vector3d object_rpy = Eigen::Vector3d::Zero();
  // human partner
  bool has_human = false;
  HumanSettings human;
  std::string human_handle = "human";
  PartnerScript partner;
  // tip-over guard: stop the run cleanly (status "dragged") before a posture-holding robot is
  // pulled over, instead of letting it fall (docs/sim.md)
  bool guard = true;
  double guard_cop_margin = 0.005;   ///< [m] stop when the feet's centre of pressure is this close to the support edge
  double guard_max_foot_slip = 0.02; ///< [m] stop when a foot has slid this far
  double guard_after = 0.2;          ///< [s] armed after this time (the contacts settle first)
  // logging
  int log_every_ticks = 1;
};

/// The standing posture used when a scenario does not override it (knees bent, arms down).
std::map<std::string, double> default_standing_posture();

/// Largest scenario file read (shipped ones are a few kB; /dev/urandom or a huge file is refused).
inline constexpr std::size_t kMaxScenarioBytes = std::size_t{1} << 20;

/// Parses a scenario. Returns false with "file:line: message" on any error: every number is
/// finite and inside its documented range, every enum one of its names, no key unknown or
/// given twice, no key the scenario's controller kind would ignore (docs/sim.md "Validation").
/// A path that is not a regular file of at most kMaxScenarioBytes is an error ("file: ...").
bool load_scenario(const std::string& path, Scenario& out, std::string& error);
bool parse_scenario(const std::string& yaml_text, const std::string& source, Scenario& out, std::string& error);
/// Cross-field checks after a command-line override (cocarry-sil --duration): false with a message.
bool check_scenario(const Scenario& sc, std::string& error);

}  // namespace cocarry::sim

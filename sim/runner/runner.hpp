#pragma once
// The lockstep scenario runner. Every 5 ms tick:
//   1. SilBoard::wait_next_frame() runs the plant's step function through sil::LockstepLink:
//      decode the command frames (sil::PlantPort), apply them to the servos, step Bullet 5 x 1 ms
//      (human partner and grasp logic before each step), encode the sensor frames;
//   2. SilBoard::read() -> hal::SensorFrame, the controller callback -> hal::CommandFrame,
//      SilBoard::write();
//   3. a log row.
// Deterministic: no clocks or threads touch the simulation; the same scenario gives the same log.
// The controller is pluggable; the default is a posture-holding PD (target posture by a ramp).
#include <chrono>
#include <functional>
#include <iosfwd>
#include <map>
#include <memory>
#include <string>

#include "boards/sil/lockstep_link.hpp"
#include "boards/sil/plant_port.hpp"
#include "boards/sil/sil_board.hpp"
#include "sim/human/human_partner.hpp"
#include "sim/objects/carried_object.hpp"
#include "sim/plant/plant.hpp"
#include "sim/runner/firmware_loop.hpp"
#include "sim/runner/firmware_metrics.hpp"
#include "sim/runner/plant_bus.hpp"
#include "sim/runner/run_log.hpp"
#include "sim/runner/scenario.hpp"
#include "sim/runner/realtime_firmware.hpp"
#include "sim/runner/sil_recorder.hpp"
#include "sim/runner/static_compensation.hpp"

namespace cocarry::sim {

/// One controller tick: sensor frame in, command frame out (firmware model joint order).
using Controller = std::function<void(const hal::SensorFrame& in, double t, hal::CommandFrame& out)>;

/// Hooks into the plant's side of the bus (the fault campaign, sim/faults): called inside the
/// plant's 5 ms frame, so whatever they do reaches the firmware only as bus frames. Plain
/// virtuals with empty defaults; the runner owns none of them.
class PlantFrameHooks {
 public:
  virtual ~PlantFrameHooks() = default;
  /// The command frames the firmware sent, before the drivers decode them.
  virtual void command_frames(sil::FrameQueue&) {}
  /// The drivers' decoded commands, before they reach the servos.
  virtual void commands(sil::PlantCommands&) {}
  /// The plant's sensors, before the devices encode them.
  virtual void sensors(sil::PlantSensors&) {}
  /// The devices' frames, before the firmware's board reads them.
  virtual void sensor_frames(sil::FrameQueue&) {}
};

struct RunOptions {
  bool realtime = false;          ///< free-running: pace ticks to the wall clock (timing tests)
  /// Called after every tick with the simulated time; true ends the run there (the fault
  /// campaign's stop-after). Empty: the scenario's duration.
  std::function<bool(double t)> stop_when;
  std::ostream* progress = nullptr;  ///< progress lines (sim time, real-time factor); nullptr = quiet
  double progress_every = 1.0;    ///< [s] of simulated time between progress lines
  /// The animation's frames (runner_frames.cpp: link origins, palms, soles, object pose, the
  /// partner's hand), one row every `frames_every_ticks` ticks; nullptr = none.
  RunLog* frames = nullptr;
  int frames_every_ticks = 20;    ///< 20 x 5 ms: 10 frames per second
};

/// Per-task execution times of the firmware's executive (its perf counters) [us].
struct TaskTiming {
  std::string name;
  unsigned long count = 0, overruns = 0, skipped = 0;
  double min_us = 0, mean_us = 0, max_us = 0, p99_upper_us = 0, budget_us = 0;
};

/// A run of the firmware's carrying FSM (controller.carry): what it did, from its telemetry and
/// the plant's ground truth.
struct CarryStateVisit {
  std::string state;
  double t = 0;  ///< [s] entry (simulated time)
};
struct GraspEvent {
  std::string hand;          ///< "right", "left"
  double t_closed = -1;      ///< [s] the weld was made (-1: never)
  double alignment_error_m = 0;  ///< palm origin to handle at closing [m]
  double t_opened = -1;      ///< [s] the gripper opened (-1: still closed)
};
struct CarryFigures {
  bool enabled = false;
  std::string case_name, role;
  std::vector<CarryStateVisit> states;  ///< every state entered, in order
  std::vector<GraspEvent> grasps;
  std::string grasp_failures;  ///< gripper closed on nothing: the hand was out of capture
  double partner_grip_t = -1, partner_release_t = -1;  ///< [s]
  double object_rest_z = 0;      ///< [m] object height (body frame) at the start
  double object_lift_max = 0;    ///< [m] highest object height above the rest height
  double object_tilt_max = 0;    ///< [rad] largest tilt of the object's z axis
  double object_final_height_error = 0;  ///< [m] final height - rest height
  double object_final_speed = 0;  ///< [m/s]
  double object_height_at_release = 0;  ///< [m] object height above its rest height when the release began (the drop)
  double carry_travel = 0;       ///< [m] object xy displacement from the carry's entry to the place's entry
  double object_travel = 0;      ///< [m] object xy displacement over the run
  double force_max = 0;          ///< [N] partner |f| on the object while carrying (lift .. place)
  double force_mean = 0;         ///< [N] mean partner |f| over the carry state
  double force_horizontal_mean = 0;  ///< [N] mean partner |f_xy| over the carry state
  bool dropped = false;          ///< the object fell below its rest height or tipped over
  unsigned fsm_faults = 0;       ///< fault transitions taken
  std::string last_fault, last_fault_from;  ///< the last fault taken and the state it left
  std::string final_state;
};

struct RunSummary {
  std::string scenario;
  std::string controller;         ///< "firmware" (fw/app under fw/exec) or "posture_hold"
  double duration = 0;            ///< [s] simulated
  long ticks = 0, plant_steps = 0;
  double wall_time = 0;           ///< [s]
  double real_time_factor = 0;    ///< simulated / wall
  double us_per_plant_step = 0;   ///< wall [us] per 1 ms plant step (incl. runner and board)
  double cpu_time = 0;            ///< [s] CPU time of the simulating thread (robust on a loaded machine)
  double cpu_real_time_factor = 0;  ///< simulated / CPU time
  double cpu_us_per_plant_step = 0;
  bool fell = false;
  /// The plant state (base pose) became non-finite: the run ended there and none of its figures
  /// can be trusted (cocarry-sil exit status 6). A NaN pose would otherwise pass the fall test.
  bool diverged = false;
  double diverged_time = 0;       ///< [s] simulated time the state was first non-finite
  bool stopped = false;           ///< the tip-over guard ended the run early ("dragged"): see stop_reason
  double stop_time = 0;           ///< [s] simulated time the guard fired
  std::string stop_reason;
  double cop_edge_margin_min = 0; ///< [m] smallest distance of the feet's centre of pressure to the support edge
  double max_foot_drift_mm = 0;   ///< max over both feet of |p(t) - p(0)|
  double weight = 0;              ///< robot weight m g [N]
  double ankle_fz_sum = 0;        ///< mean over the last second, world z [N]
  double ankle_error_pct = 0;     ///< |ankle sum - (robot + carried load) weight| / that weight [%]
  double object_weight = 0;       ///< [N]
  double wrist_fz_sum = 0;        ///< mean over the last second, world z [N] (negative: load pulls down)
  bool grasped = false;           ///< every requested hand grasp was made
  std::string grasp_message;
  double human_force_mean[3] = {0, 0, 0};  ///< last second, world [N]
  double human_force_max = 0;     ///< max |f| over the run [N]
  double object_travel = 0;       ///< object displacement in x,y over the run [m]
  unsigned board_frames_ok = 0, board_errors = 0;
  unsigned board_range_error_count = 0;  ///< of board_errors: decoded values out of their physical range
  std::string board_range_errors;  ///< devices whose decoded values left their physical range: "name: count, ..."
  // Firmware runs only:
  long long allocations_after_init = -1;  ///< heap allocations inside the executive's frames (-1: not counted)
  bool safe_stopped = false;
  std::string safe_stop_reason;
  std::string final_phase;
  long mode_rejections = 0;
  FirmwareFigures fw;
  CarryFigures carry;
  std::vector<TaskTiming> tasks;
  TaskTiming frame;
  std::string to_json() const;
};

/// The firmware's initial mode and its timed mode requests from the scenario's modes.
void scenario_modes(const Scenario& sc, app::ModeCommand& initial, std::vector<ModeEvent>& events);
/// The scenario's firmware settings (controller.tuning, controller.carry) onto the defaults.
void apply_scenario_tuning(const Scenario& sc, app::AppSettings<double>& s);
/// The firmware's standing posture (the posture its ramp goes to), by joint name; false and a
/// message when the model cannot be built.
bool firmware_standing_posture(std::map<std::string, double>& posture, std::string& error);

class Runner {
 public:
  static std::unique_ptr<Runner> create(const Scenario& sc, std::string& error);
  /// The plant side only (plant, object, stands, partner, pushes, scripted grasps), its bus
  /// frames through plant_frame(port): the firmware of a firmware scenario runs in another
  /// process (cocarry-fw). Refused (nullptr, message) for a carrying-FSM scenario: its gripper
  /// command, FSM state and perception then cross through firmware_output() / perception().
  static std::unique_ptr<Runner> create_plant(const Scenario& sc, std::string& error);
  ~Runner();

  void set_controller(Controller c) { controller_ = std::move(c); }
  /// The firmware in the loop (nullptr for a posture-hold scenario).
  FirmwareLoop* firmware() { return firmware_.get(); }
  /// The default posture-hold controller's command for time t.
  void posture_hold(const hal::SensorFrame& in, double t, hal::CommandFrame& out) const;
  /// Runs the whole scenario; fills `log` when given.
  RunSummary run(const RunOptions& options, RunLog* log);
  /// One 5 ms tick (exposed for tests).
  void tick();
  /// One 5 ms plant frame on `port`: the received commands to the servos, five 1 ms steps (with
  /// the partner, pushes and grasps), the sensors sent. A create_plant() runner's whole loop.
  void plant_frame(sil::PlantPort& port);
  /// The firmware's record of the tick just run (in process: every record; create_plant(): the
  /// gripper command and FSM state from the other process): the carrying figures and the
  /// partner's script follow the FSM, the gripper model the command.
  void firmware_output(const app::TelemetryRecord& rec, std::uint8_t gripper);
  /// This frame's perception of the object (carrying-FSM scenarios with an object; else invalid).
  app::PerceivedObject perception() const;

  Plant& plant() { return *plant_; }
  CarriedObject* object() { return object_.get(); }
  HumanPartner* human() { return human_.get(); }
  const Scenario& scenario() const { return sc_; }
  const hal::SensorFrame& last_frame() const { return frame_; }
  const std::vector<double>& initial_posture() const { return q0_; }
  /// Plant attachment ids of the hand grasps made, in the order of the scenario's hands.
  const std::vector<int>& grasp_ids() const { return grasp_ids_; }
  double time() const { return plant_->time(); }
  /// Fault campaign (sim/faults): hooks inside the plant's frame (nullptr: none).
  void set_plant_hooks(PlantFrameHooks* h) { hooks_ = h; }
  /// The carrying FSM's state in the last telemetry record (-1: none yet / no FSM).
  int fsm_state() const { return fsm_state_; }
  /// The partner lets go of its end now (carrying-FSM runs with a scripted partner).
  void partner_let_go();
  bool partner_gripping() const { return partner_gripping_ && !partner_done_; }
  /// [N] the stands' normal force on the object in the last plant step (0: none touches it).
  double object_support_force();
  const RobotDescription& description() const { return desc_; }
  /// Firmware runs: record the firmware's inputs of every tick to `path` (sil_recorder.hpp)
  /// from now on; the file is completed by run(). false with a message when it cannot be created.
  bool record_to(const std::string& path, std::string& error);
  /// Completes the recording (the end mark): false with a message when a write failed.
  bool finish_recording(std::string& error);
  /// Firmware runs: the SIL timing test (realtime_firmware.hpp): run() drives the firmware with
  /// the executive's real-time driver instead of the lockstep one. false with a message.
  bool use_realtime_driver(std::string& error);
  const RealtimeFirmware* realtime_firmware() const { return realtime_.get(); }
  /// What the animation needs besides frames.csv: body names and parents (the stick figure's
  /// bones), the object's kind and size, the stands, the frame period.
  std::string skeleton_json(int frames_every_ticks) const;

 private:
  Runner() : rec_port_(link_.controller_end()), board_(rec_port_), port_(link_.plant_end()) {}
  static std::unique_ptr<Runner> create(const Scenario& sc, bool with_firmware, std::string& error);
  static void plant_step(void* self);
  void plant_frame();
  void before_step();
  void try_grasp();
  /// Carrying FSM runs: the gripper-driven grasp model and the partner's script (before each step).
  void gripper_grasps();
  void partner_script(double t);
  /// The object frame O relative to the robot's stance (sole midpoint, mean foot yaw): perception.
  app::PerceivedObject perceive() const;
  void track_carry(double t, const app::TelemetryRecord& rec);
  void finish_carry(RunSummary& sum) const;
  void log_columns(RunLog& log) const;
  void log_row(RunLog& log) const;
  void frame_columns(RunLog& log) const;
  void frame_row(RunLog& log) const;
  void log_firmware_columns(std::vector<std::string>& c) const;
  void log_firmware_row(std::vector<double>& r) const;
  void fill_firmware_summary(RunSummary& sum) const;
  /// Distance [m] of the feet's centre of pressure (from the ankle F/T) inside the support
  /// rectangle of both soles (negative: outside); +inf when the feet carry nothing.
  double cop_edge_margin() const;

  Scenario sc_;
  RobotDescription desc_;
  std::unique_ptr<Plant> plant_;
  std::unique_ptr<CarriedObject> object_;
  std::vector<std::unique_ptr<btCollisionShape>> stand_shapes_;
  std::vector<std::unique_ptr<btRigidBody>> stands_;
  std::unique_ptr<HumanPartner> human_;
  Eigen::Isometry3d object_start_ = Eigen::Isometry3d::Identity();
  std::vector<int> grasp_ids_;
  bool grasp_done_ = false;
  // carrying FSM runs
  std::vector<int> hand_grasp_;          ///< per sc_.grasp_hands: attachment id or -1
  std::uint8_t gripper_ = 0;             ///< create_plant(): the firmware's gripper command (firmware_output())
  std::size_t next_carry_event_ = 0;
  int fsm_state_ = -1;                   ///< last telemetry fsm_state
  double t_robot_closed_ = -1, t_release_ = -1, t_carry_ = -1;
  bool partner_gripping_ = false, partner_done_ = false;
  Eigen::Vector3d carry_start_obj_ = Eigen::Vector3d::Zero();
  double force_sum_ = 0, force_h_sum_ = 0;
  long force_n_ = 0;
  CarryFigures carry_;
  std::string grasp_message_;
  std::vector<double> q0_, q_target_;
  Controller controller_;
  std::unique_ptr<FirmwareLoop> firmware_;
  std::vector<ModeEvent> mode_events_;  ///< the firmware's timed mode requests (recorded in the header)
  std::unique_ptr<SilRecorder> recorder_;
  std::unique_ptr<RealtimeFirmware> realtime_;
  FirmwareMetrics metrics_;
  std::unique_ptr<StaticCompensation> compensation_;
  mutable std::vector<double> tau_comp_;

  sil::LockstepLink link_;
  RecordingPort rec_port_;  ///< between the board and the link: logs the bus calls when recording
  sil::SilBoard board_;
  sil::PlantPort port_;
  sil::PlantCommands cmds_;
  sil::PlantSensors sens_;
  hal::SensorFrame frame_;
  hal::CommandFrame cmd_;
  PlantBus plant_bus_;  ///< bus commands -> servos, sensors -> bus frames
  PlantFrameHooks* hooks_ = nullptr;
};

}  // namespace cocarry::sim

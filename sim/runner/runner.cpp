#include "sim/runner/runner.hpp"

#include <cmath>
#include <cstdio>
#include <ostream>
#include <sstream>
#include <thread>
#include <ctime>
#include <limits>
#include <map>

#include "fw/model/robot.hpp"
#include "fw/wbc/robot_wbc.hpp"
#include "sim/runner/object_support.hpp"
#include "sim/runner/palm.hpp"
#include "toolchain/common/host_io.hpp"

namespace cocarry::sim {
namespace {

constexpr double kTickSeconds = hal::kFramePeriod.seconds();  // the controller tick (fw/core/time.hpp)
constexpr int kStepsPerTick = 5;  // controller tick / 1 ms plant step
static_assert(hal::kFramePeriod == hal::Nanoseconds::from_millis(kStepsPerTick), "1 ms plant steps per tick");

Eigen::Vector3d rpy_of(const Eigen::Matrix3d& R) {
  return Eigen::Vector3d(std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)),
                         std::atan2(R(1, 0), R(0, 0)));
}

// Non-finite values are written as null (valid JSON, and never a plausible 0).
void json_num(std::ostringstream& o, const char* key, double v, bool comma = true) {
  o << "  \"" << key << "\": " << hostio::json_number(v, "%.9g") << (comma ? ",\n" : "\n");
}

std::string jstr(const std::string& s) { return hostio::json_string(s); }

void json_timing(std::ostringstream& o, const TaskTiming& t) {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "{\"name\": %s, \"count\": %lu, \"overruns\": %lu, \"skipped\": %lu, \"min_us\": %.3f, "
                "\"mean_us\": %.3f, \"max_us\": %.3f, \"p99_upper_us\": %.3f, \"budget_us\": %.1f}",
                jstr(t.name).c_str(), t.count, t.overruns, t.skipped, t.min_us, t.mean_us, t.max_us, t.p99_upper_us, t.budget_us);
  o << buf;
}

}  // namespace

std::string RunSummary::to_json() const {
  std::ostringstream o;
  o << "{\n  \"scenario\": " << jstr(scenario) << ",\n";
  o << "  \"controller\": " << jstr(controller) << ",\n";
  if (controller == "firmware") {
    o << "  \"firmware\": {\n";
    o << "    \"allocations_after_init\": " << allocations_after_init << ",\n";
    o << "    \"safe_stopped\": " << (safe_stopped ? "true" : "false") << ", \"safe_stop_reason\": " << jstr(safe_stop_reason)
      << ", \"final_phase\": " << jstr(final_phase) << ",\n";
    o << "    \"mode_rejections\": " << mode_rejections << ",\n";
    // Non-finite figures (e.g. no support polygon) are written as null: the file stays valid JSON.
    auto num = [](double v, const char* fmt = "%.4f") {
      char b[64];
      if (!std::isfinite(v)) return std::string("null");
      std::snprintf(b, sizeof b, fmt, v);
      return std::string(b);
    };
    o << "    \"activation_time_s\": " << num(fw.activation_time, "%.3f") << ", \"ticks_active\": " << fw.ticks_active
      << ", \"plan_failures\": " << fw.plan_failures << ", \"sensor_fault_ticks\": " << fw.sensor_fault_ticks
      << ", \"controller_fault_ticks\": " << fw.controller_fault_ticks << ", \"steps\": " << fw.steps << ",\n";
    o << "    \"com_tracking_rms_mm\": " << num(fw.com_rms_mm, "%.3f") << ", \"com_tracking_max_mm\": "
      << num(fw.com_max_mm, "%.3f") << ",\n";
    o << "    \"com_tracking_stance_rms_mm\": " << num(fw.com_stance_rms_mm, "%.3f")
      << ", \"com_tracking_stance_max_mm\": " << num(fw.com_stance_max_mm, "%.3f") << ",\n";
    o << "    \"zmp_margin_min_m\": " << num(fw.zmp_margin_min_m) << ", \"zmp_outside_ticks\": " << fw.zmp_outside_ticks
      << ",\n";
    o << "    \"com_rel_feet_start_m\": [" << num(fw.com_rel_start[0], "%.5f") << ", " << num(fw.com_rel_start[1], "%.5f")
      << "], \"com_rel_feet_end_m\": [" << num(fw.com_rel_end[0], "%.5f") << ", " << num(fw.com_rel_end[1], "%.5f")
      << "],\n";
    o << "    \"travel_m\": " << num(fw.travel_m) << ", \"yaw_change_rad\": " << num(fw.final_yaw) << ",\n";
    o << "    \"partner_force_mean_N\": " << num(fw.partner_force_mean, "%.3f") << ", \"partner_distance_m\": {\"mean\": "
      << num(fw.partner_distance_mean) << ", \"min\": " << num(fw.partner_distance_min) << ", \"max\": "
      << num(fw.partner_distance_max) << "},\n";
    o << "    \"tick_us\": {\"median\": " << num(fw.tick_us_median, "%.2f") << ", \"p99\": " << num(fw.tick_us_p99, "%.2f")
      << ", \"max\": " << num(fw.tick_us_max, "%.2f") << "},\n";
    o << "    \"frame\": ";
    json_timing(o, frame);
    o << ",\n    \"tasks\": [";
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      o << (i ? ",\n      " : "\n      ");
      json_timing(o, tasks[i]);
    }
    o << "]\n  },\n";
  }
  if (carry.enabled) {
    const CarryFigures& c = carry;
    char b[256];
    o << "  \"carry\": {\n    \"case\": \"" << c.case_name << "\", \"role\": \"" << c.role << "\", \"final_state\": \""
      << c.final_state << "\", \"fsm_faults\": " << c.fsm_faults << ", \"last_fault\": \"" << c.last_fault
      << "\", \"last_fault_from\": \"" << c.last_fault_from << "\",\n    \"states\": [";
    for (std::size_t i = 0; i < c.states.size(); ++i) {
      std::snprintf(b, sizeof b, "%s{\"state\": \"%s\", \"t\": %.3f}", i ? ", " : "", c.states[i].state.c_str(), c.states[i].t);
      o << b;
    }
    o << "],\n    \"grasps\": [";
    for (std::size_t i = 0; i < c.grasps.size(); ++i) {
      std::snprintf(b, sizeof b, "%s{\"hand\": \"%s\", \"t_closed\": %.3f, \"alignment_error_m\": %.4f, \"t_opened\": %.3f}",
                    i ? ", " : "", c.grasps[i].hand.c_str(), c.grasps[i].t_closed, c.grasps[i].alignment_error_m, c.grasps[i].t_opened);
      o << b;
    }
    o << "],\n";
    std::snprintf(b, sizeof b, "    \"partner_grip_t\": %.3f, \"partner_release_t\": %.3f,\n", c.partner_grip_t, c.partner_release_t);
    o << b;
    std::snprintf(b, sizeof b,
                  "    \"object_rest_z_m\": %.4f, \"object_lift_max_m\": %.4f, \"object_tilt_max_rad\": %.4f, "
                  "\"object_final_height_error_m\": %.4f, \"object_final_speed\": %.4f, \"object_height_at_release_m\": %.4f,\n",
                  c.object_rest_z, c.object_lift_max, c.object_tilt_max, c.object_final_height_error, c.object_final_speed,
                  c.object_height_at_release);
    o << b;
    std::snprintf(b, sizeof b,
                  "    \"carry_travel_m\": %.4f, \"object_travel_m\": %.4f, \"partner_force_max_N\": %.2f, "
                  "\"partner_force_mean_N\": %.2f, \"partner_force_horizontal_mean_N\": %.2f,\n",
                  c.carry_travel, c.object_travel, c.force_max, c.force_mean, c.force_horizontal_mean);
    o << b;
    o << "    \"dropped\": " << (c.dropped ? "true" : "false") << "\n  },\n";
  }
  json_num(o, "duration_s", duration);
  json_num(o, "ticks", static_cast<double>(ticks));
  json_num(o, "plant_steps", static_cast<double>(plant_steps));
  json_num(o, "wall_time_s", wall_time);
  json_num(o, "real_time_factor", real_time_factor);
  json_num(o, "us_per_plant_step", us_per_plant_step);
  json_num(o, "cpu_time_s", cpu_time);
  json_num(o, "cpu_real_time_factor", cpu_real_time_factor);
  json_num(o, "cpu_us_per_plant_step", cpu_us_per_plant_step);
  o << "  \"fell\": " << (fell ? "true" : "false") << ",\n";
  o << "  \"diverged\": " << (diverged ? "true" : "false") << ",\n";
  json_num(o, "diverged_time_s", diverged ? diverged_time : NAN);
  o << "  \"stopped\": " << (stopped ? "true" : "false") << ",\n";
  json_num(o, "stop_time_s", stop_time);
  o << "  \"stop_reason\": " << jstr(stop_reason) << ",\n";
  json_num(o, "cop_edge_margin_min_m", cop_edge_margin_min);
  json_num(o, "max_foot_drift_mm", max_foot_drift_mm);
  json_num(o, "robot_weight_N", weight);
  json_num(o, "ankle_fz_sum_N", ankle_fz_sum);
  json_num(o, "ankle_error_pct", ankle_error_pct);
  json_num(o, "object_weight_N", object_weight);
  json_num(o, "wrist_fz_sum_N", wrist_fz_sum);
  o << "  \"grasped\": " << (grasped ? "true" : "false") << ",\n";
  o << "  \"grasp_message\": " << jstr(grasp_message) << ",\n";
  o << "  \"human_force_mean_N\": [" << hostio::json_number(human_force_mean[0], "%.9g") << ", "
    << hostio::json_number(human_force_mean[1], "%.9g") << ", " << hostio::json_number(human_force_mean[2], "%.9g") << "],\n";
  json_num(o, "human_force_max_N", human_force_max);
  json_num(o, "object_travel_m", object_travel);
  json_num(o, "board_frames_ok", board_frames_ok);
  json_num(o, "board_errors", board_errors);
  o << "  \"board_range_errors\": " << jstr(board_range_errors) << "\n";
  o << "}\n";
  return o.str();
}

void scenario_modes(const Scenario& sc, app::ModeCommand& initial, std::vector<ModeEvent>& events) {
  initial = app::ModeCommand{};
  events.clear();
  for (const auto& m : sc.modes) {
    if (m.t <= 0.0) initial = m.mode;
    else events.push_back({m.t, m.mode});
  }
}

void apply_scenario_tuning(const Scenario& sc, app::AppSettings<double>& s) {
  const FirmwareTuning& tu = sc.tuning;
  if (sc.carry) {
    s.carry = sc.carry_settings;
    if (!sc.carry_half_extents_given && sc.has_object) s.carry.task.half_extents = bounding_half_extents(sc.object);
  }
  if (tu.stabilizer >= 0) s.tick.stabilizer.enabled = tu.stabilizer == 1;
  if (tu.torque_feedforward >= 0) s.torque_feedforward = tu.torque_feedforward == 1;
  if (tu.external_forces >= 0) s.tick.wbc.external_forces = tu.external_forces == 1;
  if (!std::isnan(tu.dcm_gain)) s.tick.stabilizer.dcm_gain = tu.dcm_gain;
  if (!std::isnan(tu.zmp_gain)) s.tick.stabilizer.zmp_gain = tu.zmp_gain;
  if (!std::isnan(tu.attitude_gain)) s.tick.stabilizer.attitude_gain = tu.attitude_gain;
  if (!std::isnan(tu.step_gain)) s.tick.stabilizer.step_gain = tu.step_gain;
  if (!std::isnan(tu.offset_leak_time)) s.tick.stabilizer.offset_leak_time = tu.offset_leak_time;
  if (!std::isnan(tu.com_stiffness)) s.tick.wbc.com.stiffness = tu.com_stiffness;
  if (!std::isnan(tu.grasp_weight)) s.tick.wbc.w_grasp = tu.grasp_weight;
  if (!std::isnan(tu.grasp_stiffness)) s.tick.wbc.grasp.stiffness = tu.grasp_stiffness;
  if (!std::isnan(tu.posture_weight)) s.tick.wbc.w_posture = tu.posture_weight;
  if (!std::isnan(tu.posture_stiffness)) s.tick.wbc.posture.stiffness = tu.posture_stiffness;
  if (!std::isnan(tu.follower_damping)) s.wpg.imp_damping[0] = s.wpg.imp_damping[1] = tu.follower_damping;
  if (!std::isnan(tu.follower_lateral_damping)) s.wpg.imp_damping_across = tu.follower_lateral_damping;
}

bool firmware_standing_posture(std::map<std::string, double>& posture, std::string& error) {
  static model::RobotModel<double> m;
  static model::RobotData<double> d;
  model::RobotModel<double>::ConfigVector q0;
  if (!ok(model::build_robot_model(m)) || !ok(wbc::robot_standing_configuration(m, d, q0))) {
    error = "firmware model / standing configuration failed";
    return false;
  }
  const model::RobotTables& t = model::robot::kTables;
  for (int j = 0; j < model::kNjoints; ++j) posture[t.bodies[j + 1].joint] = q0(7 + j);
  return true;
}

std::unique_ptr<Runner> Runner::create(const Scenario& sc, std::string& error) { return create(sc, true, error); }

std::unique_ptr<Runner> Runner::create_plant(const Scenario& sc, std::string& error) {
  return create(sc, false, error);
}

std::unique_ptr<Runner> Runner::create(const Scenario& sc, bool with_firmware, std::string& error) {
  std::unique_ptr<Runner> r(new Runner());
  r->sc_ = sc;
  const std::string urdf = sc.urdf.empty() ? default_urdf_path() : sc.urdf;
  if (!load_robot_description(urdf, LoadOptions{}, r->desc_, error)) return nullptr;
  r->plant_ = Plant::create(r->desc_, sc.plant, error);
  if (!r->plant_) return nullptr;
  Plant& p = *r->plant_;
  const int n = p.num_joints();

  // Postures: default standing posture, overridden by the scenario; the controller's target.
  std::map<std::string, double> posture = default_standing_posture();
  if (sc.controller == ControllerKind::kFirmware && with_firmware) {
    // The firmware in the loop; the robot is set down in its standing posture (as an operator
    // would before power-on; the start-up ramp covers the rest, scenario postures included).
    app::ModeCommand initial;
    std::vector<ModeEvent> events;
    scenario_modes(sc, initial, events);
    auto tune = [&sc](app::AppSettings<double>& s) { apply_scenario_tuning(sc, s); };
    r->mode_events_ = events;
    r->firmware_ = FirmwareLoop::create(r->board_, initial, sc.ramp_time, std::move(events), tune, error);
    if (!r->firmware_) return nullptr;
    if (!std::isnan(sc.baseline_t0)) r->metrics_.set_baseline(sc.baseline_t0, sc.baseline_t1);
    const model::RobotTables& t = model::robot::kTables;
    for (int j = 0; j < model::kNjoints; ++j) posture[t.bodies[j + 1].joint] = r->firmware_->app().standing_posture(j);
  } else if (sc.controller == ControllerKind::kFirmware) {
    // The plant of a firmware run in another process: set down in the same posture, from the model.
    if (!firmware_standing_posture(posture, error)) return nullptr;
  }
  for (const auto& [k, v] : sc.posture) posture[k] = v;
  r->q0_.assign(static_cast<std::size_t>(n), 0.0);
  for (const auto& [k, v] : posture) {
    const int b = r->desc_.body_of_joint(k);
    if (b < 1) {
      error = sc.source + ": robot.posture: unknown joint '" + k + "'";
      return nullptr;
    }
    r->q0_[static_cast<std::size_t>(b - 1)] = v;
  }
  r->q_target_ = r->q0_;
  for (const auto& [k, v] : sc.target_posture) {
    const int b = r->desc_.body_of_joint(k);
    if (b < 1) {
      error = sc.source + ": controller.target: unknown joint '" + k + "'";
      return nullptr;
    }
    r->q_target_[static_cast<std::size_t>(b - 1)] = v;
  }
  p.stand(r->q0_, sc.x, sc.y, sc.yaw);
  if (sc.gravity_compensation) r->compensation_ = std::make_unique<StaticCompensation>(p);

  if (!r->plant_bus_.init(p, error)) return nullptr;

  if (sc.has_object) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = (Eigen::AngleAxisd(sc.yaw + sc.object_rpy.z(), Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(sc.object_rpy.y(), Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(sc.object_rpy.x(), Eigen::Vector3d::UnitX())).toRotationMatrix();
    if (sc.grasp_by_gripper && !sc.object_pose_given) {
      error = sc.source + ": object.grasp.by: gripper needs object.position (the object starts resting)";
      return nullptr;
    }
    if (sc.object_pose_given) {
      pose.translation() = sc.object_position;
    } else if (sc.grasp == GraspType::kHands && !sc.grasp_hands.empty()) {
      // Handles meet the palms: the midpoint of the used handles at the midpoint of the palms.
      Eigen::Vector3d palms = Eigen::Vector3d::Zero(), handles = Eigen::Vector3d::Zero();
      for (const auto& h : sc.grasp_hands) {
        const bool right = h == "right";
        palms += (p.frame_pose(right ? "rhsensor" : "lhsensor") * palm_offset(right)).translation();
        handles += sc.object.handles.at("robot_" + h).translation();
      }
      const double k = 1.0 / static_cast<double>(sc.grasp_hands.size());
      pose.translation() = palms * k - pose.linear() * handles * k;
    } else {
      pose.translation() = Eigen::Vector3d(sc.x + 0.6, sc.y, 0.5);
    }
    for (const Stand& sd : sc.stands) {
      auto shape = std::make_unique<btBoxShape>(btVector3(sd.size.x() / 2, sd.size.y() / 2, sd.size.z() / 2));
      shape->setMargin(0.001);
      btRigidBody::btRigidBodyConstructionInfo ci(0, nullptr, shape.get());
      ci.m_startWorldTransform.setOrigin(btVector3(sd.position.x(), sd.position.y(), sd.position.z()));
      auto body = std::make_unique<btRigidBody>(ci);
      body->setFriction(sc.object.friction);
      p.world().addRigidBody(body.get(), kGroupFixture, kGroupObject);
      r->stand_shapes_.push_back(std::move(shape));
      r->stands_.push_back(std::move(body));
    }
    const int mask = kGroupGround | kGroupFixture | (sc.grasp == GraspType::kBody ? kGroupBodyContact : 0);
    r->object_ = std::make_unique<CarriedObject>(p.world(), sc.object, pose, mask);
    r->object_start_ = pose;
    r->hand_grasp_.assign(sc.grasp_hands.size(), -1);
    r->carry_.object_rest_z = pose.translation().z();
    if (sc.has_human) {
      r->human_ = std::make_unique<HumanPartner>(sc.human);
      // A cooperating partner grips later (partner_script); the others hold from the start.
      if (!sc.partner.enabled) r->human_->reset(r->object_->handle_pose(sc.human_handle));
    }
  }
  Runner* self = r.get();
  p.add_pre_step([self](Plant&) { self->before_step(); });
  r->link_.set_plant_step(&Runner::plant_step, self);
  r->controller_ = [self](const hal::SensorFrame& in, double t, hal::CommandFrame& out) { self->posture_hold(in, t, out); };

  return r;
}

Runner::~Runner() {
  for (int id : grasp_ids_) plant_->detach(id);
  for (int id : hand_grasp_)
    if (id >= 0) plant_->detach(id);
  human_.reset();
  object_.reset();
  for (auto& b : stands_) plant_->world().removeRigidBody(b.get());
}

void Runner::posture_hold(const hal::SensorFrame&, double t, hal::CommandFrame& out) const {
  const double s = std::clamp((t - sc_.posture_start) / sc_.posture_ramp, 0.0, 1.0);
  const double a = s * s * (3 - 2 * s);  // smooth ramp, zero velocity at both ends
  const int n = static_cast<int>(q0_.size());
  // Feedforward from the model at the current state and the last F/T readings (the board has both).
  if (compensation_) compensation_->compute(*plant_, tau_comp_);
  out.n_joints = static_cast<std::uint16_t>(n);
  out.power_on = true;
  out.clear_alarms = false;
  for (int j = 0; j < n; ++j) {
    hal::JointCommand& c = out.joints[j];
    const std::size_t jj = static_cast<std::size_t>(j);
    c.q_ref = q0_[jj] + a * (q_target_[jj] - q0_[jj]);
    c.qdot_ref = 0;
    c.tau_ff = compensation_ ? tau_comp_[jj] : 0.0;
    c.kp = plant_->servos().gains(j).kp;
    c.kd = plant_->servos().gains(j).kd;
    c.mode = hal::ControlMode::kPosition;
    c.servo_on = true;
  }
}

void Runner::plant_step(void* self) { static_cast<Runner*>(self)->plant_frame(); }

void Runner::plant_frame() { plant_frame(port_); }

void Runner::plant_frame(sil::PlantPort& port) {
  Plant& p = *plant_;
  // 1. Commands from the bus -> servos, 2. five 1 ms plant steps, 3. sensors -> bus frames.
  // Fault hooks (sim/faults) act on the in-process link's frames; a plant on another transport
  // (cocarry-plant over DDS) has none.
  const bool frame_hooks = hooks_ != nullptr && &port == &port_;
  if (frame_hooks) hooks_->command_frames(link_.to_plant());
  port.receive_commands(cmds_);
  if (hooks_) hooks_->commands(cmds_);
  plant_bus_.apply(cmds_, p);
  for (int k = 0; k < kStepsPerTick; ++k) p.step();
  plant_bus_.sense(p, sens_);
  if (hooks_) hooks_->sensors(sens_);
  port.send_sensors(sens_);
  if (frame_hooks) hooks_->sensor_frames(link_.to_controller());
}

double Runner::object_support_force() {
  if (!object_) return 0.0;
  return fixture_support_force(plant_->world(), object_->body(), stands_, plant_->settings().dt);
}

void Runner::partner_let_go() {
  if (!partner_gripping_ || partner_done_) return;
  partner_gripping_ = false;
  partner_done_ = true;
  carry_.partner_release_t = plant_->time();
}

void Runner::try_grasp() {
  grasp_done_ = true;
  if (!object_ || sc_.grasp == GraspType::kNone) return;
  Plant& p = *plant_;
  for (const auto& h : sc_.grasp_hands) {
    const bool right = h == "right";
    const Eigen::Isometry3d palm = p.frame_pose(right ? "rhsensor" : "lhsensor") * palm_offset(right);
    const Eigen::Isometry3d handle = object_->handle_pose("robot_" + h);
    const double d = (palm.translation() - handle.translation()).norm();
    if (d > sc_.grasp_capture) {
      char buf[128];
      std::snprintf(buf, sizeof buf, "%s hand %.3f m from its handle (capture %.3f m): not grasped; ", h.c_str(), d,
                    sc_.grasp_capture);
      grasp_message_ += buf;
      continue;
    }
    // The first hand welds; a second hand on the same rigid object holds by a point grasp (the weld
    // already fixes the object's orientation: a second weld only over-constrains the loop).
    const bool weld = grasp_ids_.empty() ? !sc_.point_first_hand : !sc_.point_second_hand;
    grasp_ids_.push_back(p.attach(p.ft_body(right ? kFtRightHand : kFtLeftHand), object_->body(), -1, palm, weld));
  }
}

void Runner::before_step() {
  const double t = plant_->time();
  for (const Push& push : sc_.pushes) {
    if (t >= push.t && t < push.t + push.duration) {
      plant_->robot().body->addBaseForce(btVector3(push.force.x(), push.force.y(), push.force.z()));
    }
  }
  if (!object_) return;
  const double dt = plant_->settings().dt;
  if (sc_.grasp_by_gripper) {
    if (firmware_ || sc_.controller == ControllerKind::kFirmware) gripper_grasps();
  } else if (!grasp_done_ && t >= sc_.grasp_time) {
    try_grasp();
  }
  if (sc_.partner.enabled) {
    partner_script(t);
    return;
  }
  if (!sc_.grasp_by_gripper && t < sc_.grasp_time) {
    // Before the squeeze completes the object is held still where it was placed.
    btMultiBody* b = object_->body();
    b->setBaseWorldTransform(to_bt(object_start_));
    b->setBaseVel(btVector3(0, 0, 0));
    b->setBaseOmega(btVector3(0, 0, 0));
    b->addBaseForce(btVector3(0, 0, object_->spec().mass * plant_->settings().gravity));
  }
  if (human_) {
    const Eigen::Isometry3d h = object_->handle_pose(sc_.human_handle);
    const Wrench w = human_->update(t, dt, h, object_->point_velocity(h.translation()), object_->angular_velocity());
    object_->apply(w, h.translation());
  }
}

void Runner::gripper_grasps() {
  Plant& p = *plant_;
  const double t = p.time();
  // In process the firmware's own; a plant-only runner's from firmware_output().
  const std::uint8_t cmd = firmware_ ? firmware_->app().gripper_command() : gripper_;
  bool all = !sc_.grasp_hands.empty();
  int attached = 0;
  for (int id : hand_grasp_) attached += id >= 0 ? 1 : 0;
  for (std::size_t i = 0; i < sc_.grasp_hands.size(); ++i) {
    const std::string& h = sc_.grasp_hands[i];
    const bool right = h == "right";
    const bool closed = (cmd & (right ? app::kGripRight : app::kGripLeft)) != 0;
    if (closed && hand_grasp_[i] < 0) {
      const Eigen::Isometry3d palm = p.frame_pose(right ? "rhsensor" : "lhsensor") * palm_offset(right);
      const double d = (palm.translation() - object_->handle_pose("robot_" + h).translation()).norm();
      if (d <= sc_.grasp_capture) {
        // The gripper closes on its handle: a weld for the first hand, a point grasp for the second
        // (a second weld over-constrains the loop through the rigid object, see try_grasp).
        const bool weld = attached == 0 ? !sc_.point_first_hand : !sc_.point_second_hand;
        hand_grasp_[i] = p.attach(p.ft_body(right ? kFtRightHand : kFtLeftHand), object_->body(), -1, palm, weld);
        ++attached;
        GraspEvent e;
        e.hand = h;
        e.t_closed = t;
        e.alignment_error_m = d;
        carry_.grasps.push_back(e);
      }
    } else if (!closed && hand_grasp_[i] >= 0) {
      p.detach(hand_grasp_[i]);
      hand_grasp_[i] = -1;
      --attached;
      for (auto it = carry_.grasps.rbegin(); it != carry_.grasps.rend(); ++it)
        if (it->hand == h && it->t_opened < 0) {
          it->t_opened = t;
          break;
        }
    }
    all = all && hand_grasp_[i] >= 0;
  }
  if (all && t_robot_closed_ < 0) {
    t_robot_closed_ = t;
    grasp_done_ = true;
  }
}

void Runner::partner_script(double t) {
  if (!human_ || partner_done_) return;
  const PartnerScript& ps = sc_.partner;
  const double dt = plant_->settings().dt;
  const Eigen::Isometry3d h = object_->handle_pose(sc_.human_handle);
  if (!partner_gripping_) {
    const bool go = ps.grip_time >= 0 ? t >= ps.grip_time : (t_robot_closed_ >= 0 && t >= t_robot_closed_ + ps.grip_delay);
    if (!go) return;
    human_->reset(h);
    partner_gripping_ = true;
    carry_.partner_grip_t = t;
  }
  using fsm::State;
  const State s = static_cast<State>(fsm_state_ < 0 ? 0 : fsm_state_);
  if (s == State::kLift || s == State::kCarry) human_->set_lift(ps.lift, ps.lift_speed);
  if (s == State::kPlace || s == State::kRelease) human_->set_lift(0.0, ps.lift_speed);
  if (t_release_ >= 0 && t >= t_release_ + ps.release_delay) {
    partner_gripping_ = false;
    partner_done_ = true;
    carry_.partner_release_t = t;
    return;
  }
  // A leader partner's walking profile counts from the robot's carry.
  const double t_rel = t_carry_ >= 0 ? t - t_carry_ : -1.0;
  const Wrench w = human_->update(t_rel, dt, h, object_->point_velocity(h.translation()), object_->angular_velocity());
  object_->apply(w, h.translation());
}

app::PerceivedObject Runner::perceive() const {
  const Plant& p = *plant_;
  Eigen::Vector3d mid = Eigen::Vector3d::Zero();
  double cs = 0, sn = 0;
  int n = 0;
  for (const auto& foot : p.settings().build.feet) {
    const FrameDesc* fr = p.description().frame(foot.body);
    if (!fr) continue;
    const Eigen::Isometry3d T = p.robot().body_pose(fr->body) * fr->pose;
    mid += T * foot.sole_center;
    const Eigen::Vector3d x = T.linear().col(0);
    const double yaw = std::atan2(x.y(), x.x());
    cs += std::cos(yaw);
    sn += std::sin(yaw);
    ++n;
  }
  app::PerceivedObject o;
  if (n == 0) return o;
  mid /= n;
  Eigen::Isometry3d S = Eigen::Isometry3d::Identity();
  S.linear() = Eigen::AngleAxisd(std::atan2(sn, cs), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  S.translation() = Eigen::Vector3d(mid.x(), mid.y(), 0.0);
  Eigen::Isometry3d O = object_->pose();
  O.translation() += O.linear() * bounding_center(object_->spec());
  const Eigen::Isometry3d rel = S.inverse() * O;
  o.valid = true;
  o.stamp_us = static_cast<std::uint64_t>(std::llround(p.time() * 1e6));
  o.position = rel.translation();
  o.orientation = Eigen::Quaterniond(rel.linear()).normalized();
  return o;
}

void Runner::firmware_output(const app::TelemetryRecord& rec, std::uint8_t gripper) {
  gripper_ = gripper;
  if (sc_.carry) track_carry(plant_->time(), rec);
}

app::PerceivedObject Runner::perception() const {
  return sc_.carry && object_ ? perceive() : app::PerceivedObject{};
}

void Runner::track_carry(double t, const app::TelemetryRecord& rec) {
  if (rec.fsm_state == 255) return;
  using fsm::State;
  if (rec.fsm_state != fsm_state_) {
    fsm_state_ = rec.fsm_state;
    const State s = static_cast<State>(fsm_state_);
    carry_.states.push_back({fsm::to_string(s), t});
    const Eigen::Vector3d o = object_ ? Eigen::Vector3d(object_->pose().translation()) : Eigen::Vector3d::Zero();
    if (s == State::kCarry && t_carry_ < 0) {
      t_carry_ = t;
      carry_start_obj_ = o;
    }
    if (s == State::kPlace && t_carry_ >= 0) carry_.carry_travel = (o - carry_start_obj_).head<2>().norm();
    if (s == State::kRelease) {
      t_release_ = t;
      carry_.object_height_at_release = o.z() - carry_.object_rest_z;
    }
  }
  const State s = static_cast<State>(fsm_state_);
  if (human_ && partner_gripping_ && (s == State::kLift || s == State::kCarry || s == State::kPlace)) {
    const Eigen::Vector3d f = human_->last_wrench().f;
    carry_.force_max = std::max(carry_.force_max, f.norm());
    if (s == State::kCarry) {
      force_sum_ += f.norm();
      force_h_sum_ += f.head<2>().norm();
      ++force_n_;
    }
  }
  if (object_) {
    const Eigen::Isometry3d op = object_->pose();
    carry_.object_lift_max = std::max(carry_.object_lift_max, op.translation().z() - carry_.object_rest_z);
    const double tilt = std::acos(std::clamp(op.linear()(2, 2), -1.0, 1.0));
    carry_.object_tilt_max = std::max(carry_.object_tilt_max, tilt);
    if (op.translation().z() < carry_.object_rest_z - 0.05 || tilt > 0.35) carry_.dropped = true;
  }
}

void Runner::finish_carry(RunSummary& sum) const {
  CarryFigures c = carry_;
  c.enabled = true;
  const auto& stage = firmware_->app().carry();
  c.case_name = fsm::to_string(stage.settings().task.case_id);
  c.role = fsm::to_string(stage.settings().task.role);
  c.fsm_faults = stage.output().faults.total();
  if (c.fsm_faults > 0) {
    c.last_fault = fsm::to_string(stage.output().faults.last);
    c.last_fault_from = fsm::to_string(stage.output().faults.last_from);
  }
  c.final_state = fsm::to_string(stage.output().state);
  if (object_) {
    c.object_final_height_error = object_->pose().translation().z() - c.object_rest_z;
    c.object_final_speed = object_->velocity().norm();
    c.object_travel = (object_->pose().translation() - object_start_.translation()).head<2>().norm();
  }
  if (force_n_ > 0) {
    c.force_mean = force_sum_ / static_cast<double>(force_n_);
    c.force_horizontal_mean = force_h_sum_ / static_cast<double>(force_n_);
  }
  sum.carry = c;
  if (sc_.grasp_by_gripper) {
    int closed = 0;
    for (const auto& e : c.grasps) closed += e.t_closed >= 0 ? 1 : 0;
    sum.grasped = closed >= static_cast<int>(sc_.grasp_hands.size());
  }
}

void Runner::tick() {
  if (firmware_ && sc_.carry) {
    // Operator commands due, and this frame's perception (the object relative to the robot).
    const double t = plant_->time();
    if (recorder_) recorder_->tick(t);
    while (next_carry_event_ < sc_.carry_events.size() && sc_.carry_events[next_carry_event_].t <= t + 1e-9) {
      if (recorder_) recorder_->carry(sc_.carry_events[next_carry_event_].request);
      firmware_->app().carry_request(sc_.carry_events[next_carry_event_++].request);
    }
    if (object_) {
      const app::PerceivedObject seen = perceive();
      if (recorder_) recorder_->perceive(seen);
      firmware_->app().perceive_object(seen);
    }
  } else if (firmware_ && recorder_) {
    recorder_->tick(plant_->time());
  }
  if (firmware_) {
    // Lockstep: the board's wait steps the plant, then one minor frame of the executive.
    const exec::FrameOutcome o = realtime_ ? realtime_->step(plant_->time()) : firmware_->step(plant_->time());
    if (recorder_) recorder_->outcome(o);
    frame_ = firmware_->app().frame();
    return;
  }
  board_.wait_next_frame();
  board_.read(frame_);
  cmd_.stamp = frame_.cycle.stamp;
  controller_(frame_, plant_->time(), cmd_);
  board_.write(cmd_);
}

bool Runner::record_to(const std::string& path, std::string& error) {
  if (!firmware_) {
    error = "--record: only a firmware run can be recorded (controller.kind: firmware)";
    return false;
  }
  auto r = std::make_unique<SilRecorder>();
  if (!r->open(path, firmware_->app().settings(), mode_events_, sc_.name, error)) return false;
  recorder_ = std::move(r);
  rec_port_.attach(recorder_.get());
  return true;
}

bool Runner::use_realtime_driver(std::string& error) {
  if (!firmware_) {
    error = "--timing: only a firmware run has a real-time driver (controller.kind: firmware)";
    return false;
  }
  const auto ticks = static_cast<std::size_t>(std::lround(sc_.duration / kTickSeconds));
  realtime_ = std::make_unique<RealtimeFirmware>(board_, firmware_->app(), mode_events_, ticks);
  return true;
}

bool Runner::finish_recording(std::string& error) {
  if (!recorder_) return true;
  rec_port_.attach(nullptr);
  const bool ok = recorder_->close(error);
  recorder_.reset();
  return ok;
}

void Runner::log_columns(RunLog& log) const {
  std::vector<std::string> c = {"t", "base_x", "base_y", "base_z", "base_roll", "base_pitch", "base_yaw",
                                "com_x", "com_y", "com_z", "rfoot_x", "rfoot_y", "rfoot_z", "lfoot_x", "lfoot_y", "lfoot_z"};
  for (int k = 0; k < kNumFt; ++k)
    for (const char* a : {"fx", "fy", "fz", "nx", "ny", "nz"}) c.push_back(std::string("ft_") + ft_site_name(k) + "_" + a);
  for (const char* a : {"ankle_fz_world", "wrist_fz_world", "gyro_x", "gyro_y", "gyro_z", "acc_x", "acc_y", "acc_z",
                        "obj_x", "obj_y", "obj_z", "obj_vx", "obj_vy", "obj_vz", "hand_x", "hand_y", "hand_z",
                        "human_fx", "human_fy", "human_fz", "human_nx", "human_ny", "human_nz", "human_speed"})
    c.push_back(a);
  for (const auto& n : plant_->joint_names()) c.push_back("q_" + n);
  for (const auto& n : plant_->joint_names()) c.push_back("tau_" + n);
  if (firmware_) log_firmware_columns(c);
  log.set_columns(std::move(c));
}

void Runner::log_row(RunLog& log) const {
  const Plant& p = *plant_;
  std::vector<double> r;
  r.reserve(log.columns().size());
  const Eigen::Isometry3d base = p.robot().body_pose(0);
  const Eigen::Vector3d rpy = rpy_of(base.linear());
  const Eigen::Vector3d com = p.com();
  const Eigen::Vector3d rf = p.frame_pose("rfsensor").translation(), lf = p.frame_pose("lfsensor").translation();
  r.push_back(p.time());
  for (const Eigen::Vector3d& v : {Eigen::Vector3d(base.translation()), rpy, com, rf, lf})
    for (int i = 0; i < 3; ++i) r.push_back(v(i));
  const SensorState& s = p.sensors();
  for (int k = 0; k < kNumFt; ++k) {
    for (int i = 0; i < 3; ++i) r.push_back(s.ft[static_cast<std::size_t>(k)].f(i));
    for (int i = 0; i < 3; ++i) r.push_back(s.ft[static_cast<std::size_t>(k)].n(i));
  }
  r.push_back(p.ft_world(kFtRightFoot).f.z() + p.ft_world(kFtLeftFoot).f.z());
  r.push_back(p.ft_world(kFtRightHand).f.z() + p.ft_world(kFtLeftHand).f.z());
  for (int i = 0; i < 3; ++i) r.push_back(s.gyro(i));
  for (int i = 0; i < 3; ++i) r.push_back(s.accel(i));
  Eigen::Vector3d op = Eigen::Vector3d::Zero(), ov = op, hp = op;
  Wrench hw;
  double hs = 0;
  if (object_) {
    op = object_->pose().translation();
    ov = object_->velocity();
  }
  if (human_) {
    hp = human_->hand().translation();
    hw = human_->last_wrench();
    hs = human_->commanded_speed();
  }
  for (const Eigen::Vector3d& v : {op, ov, hp, hw.f, hw.n})
    for (int i = 0; i < 3; ++i) r.push_back(v(i));
  r.push_back(hs);
  for (double q : s.q) r.push_back(q);
  for (double t : s.tau) r.push_back(t);
  if (firmware_) log_firmware_row(r);
  log.add_row(std::move(r));
}

double Runner::cop_edge_margin() const {
  const Plant& p = *plant_;
  // Net ground wrench about the world origin; the CoP on z = 0 is where its horizontal moment vanishes.
  Eigen::Vector3d f = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
  for (int site : {kFtRightFoot, kFtLeftFoot}) {
    const Wrench w = p.ft_world(site);
    f += w.f;
    n += w.n + p.frame_pose(p.settings().ft_frames[static_cast<std::size_t>(site)]).translation().cross(w.f);
  }
  if (f.z() < 1.0) return std::numeric_limits<double>::infinity();
  const Eigen::Vector2d cop(-n.y() / f.z(), n.x() / f.z());
  // Support rectangle: bounding box of both soles' corners (feet side by side, as the posture hold stands).
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e9), hi = -lo;
  for (const auto& foot : p.settings().build.feet) {
    const FrameDesc* fr = p.description().frame(foot.body);
    if (!fr) continue;
    const Eigen::Isometry3d T = p.robot().body_pose(fr->body) * fr->pose;
    for (int cx = -1; cx <= 1; cx += 2)
      for (int cy = -1; cy <= 1; cy += 2) {
        const Eigen::Vector3d c = T * (foot.sole_center + Eigen::Vector3d(cx * foot.size.x() / 2, cy * foot.size.y() / 2, 0));
        lo = lo.cwiseMin(c.head<2>());
        hi = hi.cwiseMax(c.head<2>());
      }
  }
  return std::min({cop.x() - lo.x(), hi.x() - cop.x(), cop.y() - lo.y(), hi.y() - cop.y()});
}

void Runner::log_firmware_columns(std::vector<std::string>& c) const {
  for (const char* a : {"fw_phase", "fw_behaviour", "fw_support", "fw_wbc_state", "fw_tick_status", "fw_plan_status",
                        "fw_com_ref_x", "fw_com_ref_y", "fw_com_ref_z", "fw_com_target_x", "fw_com_target_y",
                        "fw_com_est_x", "fw_com_est_y", "fw_zmp_ref_x", "fw_zmp_ref_y", "fw_zmp_est_x", "fw_zmp_est_y",
                        "zmp_x", "zmp_y", "fw_dcm_err_x", "fw_dcm_err_y", "fw_hext_fx", "fw_hext_fy", "fw_hext_fz",
                        "fw_hext_nx", "fw_hext_ny", "fw_hext_nz", "fw_lfoot_x", "fw_lfoot_y", "fw_rfoot_x", "fw_rfoot_y",
                        "fw_encoder_err", "fw_qp_iterations", "fw_input_faults", "fw_joints_lost", "fsm_state",
                        "fsm_gripper", "fsm_fault_mask", "fsm_frame_error",
                        "fw_rhand_x", "fw_rhand_y", "fw_rhand_z", "fw_lhand_x", "fw_lhand_y", "fw_lhand_z",
                        "fw_rhand_ref_x", "fw_rhand_ref_y", "fw_rhand_ref_z", "fw_lhand_ref_x", "fw_lhand_ref_y",
                        "fw_lhand_ref_z", "fw_anchor_ref_x", "fw_anchor_ref_y", "fw_anchor_ref_z", "fw_object_x",
                        "fw_object_y", "fw_object_z", "rhand_x", "rhand_y", "rhand_z", "lhand_x", "lhand_y", "lhand_z"})
    c.push_back(a);
  for (int i = 0; i < exec::kTaskCount; ++i) c.push_back(std::string("us_") + exec::to_string(static_cast<exec::TaskId>(i)));
}

void Runner::log_firmware_row(std::vector<double>& r) const {
  // References and estimates in the plant's world (the firmware's odometry frame mapped once at
  // activation, see firmware_metrics.hpp).
  const app::TelemetryRecord& m = firmware_->app().last_record();
  for (double v : {double(m.phase), double(m.behaviour), double(m.support), double(m.wbc_state), double(m.tick_status),
                   double(m.plan_status)})
    r.push_back(v);
  auto plant_xy = [&](double x, double y, double z = 0.0) {
    const double p[3] = {x, y, z};
    return metrics_.aligned() ? metrics_.to_plant(p) : Eigen::Vector3d(x, y, z);
  };
  const Eigen::Vector3d cref = plant_xy(m.com_ref[0], m.com_ref[1], m.com_ref[2]);
  const Eigen::Vector3d ctgt = plant_xy(m.com_target[0], m.com_target[1]);
  const Eigen::Vector3d cest = plant_xy(m.com_est[0], m.com_est[1]);
  const Eigen::Vector3d zref = plant_xy(m.zmp_ref[0], m.zmp_ref[1]);
  const Eigen::Vector3d zest = plant_xy(m.zmp_meas[0], m.zmp_meas[1]);
  const Eigen::Vector3d lf = plant_xy(m.left_foot[0], m.left_foot[1]), rf = plant_xy(m.right_foot[0], m.right_foot[1]);
  for (double v : {cref.x(), cref.y(), cref.z(), ctgt.x(), ctgt.y(), cest.x(), cest.y(), zref.x(), zref.y(), zest.x(),
                   zest.y(), metrics_.zmp().x(), metrics_.zmp().y(), m.dcm_error[0], m.dcm_error[1]})
    r.push_back(v);
  for (double v : m.h_ext) r.push_back(v);
  for (double v : {lf.x(), lf.y(), rf.x(), rf.y(), m.encoder_error, double(m.qp_iterations), double(m.input_faults),
                   double(m.joints_lost), m.fsm_state == 255 ? -1.0 : double(m.fsm_state), double(m.gripper),
                   double(m.fsm_fault_mask), m.fsm_frame_error})
    r.push_back(v);
  // Grasp frames and their set points (firmware, mapped into the plant's world), and the palms (plant).
  for (const auto* src : {&m.hand_pos, &m.hand_target})
    for (int h = 0; h < 2; ++h) {
      const double q[3] = {(*src)[h][0], (*src)[h][1], (*src)[h][2]};
      const Eigen::Vector3d w = metrics_.aligned() ? metrics_.to_plant(q) : Eigen::Vector3d(q[0], q[1], q[2]);
      for (int i = 0; i < 3; ++i) r.push_back(w(i));
    }
  for (const double* src : {m.anchor_target, m.object_est}) {
    const double q[3] = {src[0], src[1], src[2]};
    const Eigen::Vector3d w = metrics_.aligned() ? metrics_.to_plant(q) : Eigen::Vector3d(q[0], q[1], q[2]);
    for (int i = 0; i < 3; ++i) r.push_back(w(i));
  }
  for (bool right : {true, false}) {
    const Eigen::Vector3d w =
        (plant_->frame_pose(right ? "rhsensor" : "lhsensor") * palm_offset(right)).translation();
    for (int i = 0; i < 3; ++i) r.push_back(w(i));
  }
  for (int i = 0; i < exec::kTaskCount; ++i)
    r.push_back(1e-3 * static_cast<double>(firmware_->last_task_ns(static_cast<exec::TaskId>(i))));
}

void Runner::fill_firmware_summary(RunSummary& sum) const {
  const FirmwareLoop& f = *firmware_;
  sum.fw = metrics_.finish();
  sum.allocations_after_init = f.allocations();
  sum.mode_rejections = f.rejected_mode_events() + static_cast<long>(f.app().rejected_requests());
  sum.final_phase = app::to_string(f.app().phase());
  // The executive that ran the firmware: the lockstep one, or the real-time driver's (--timing).
  auto fill = [&sum](const auto& e, const auto& perf) {
    sum.safe_stopped = e.safe_stopped();
    sum.safe_stop_reason = exec::to_string(e.safe_stop_reason());
    auto timing = [](const core::PerfCounter& c, unsigned long skipped) {
      TaskTiming t;
      t.name = c.name() ? c.name() : "?";
      t.count = c.count();
      t.overruns = c.overruns();
      t.skipped = skipped;
      t.min_us = 1e-3 * static_cast<double>(c.min().count());
      t.mean_us = 1e-3 * static_cast<double>(c.mean().count());
      t.max_us = 1e-3 * static_cast<double>(c.max().count());
      t.p99_upper_us = 1e-3 * static_cast<double>(c.quantile_upper_bound(0.99).count());
      t.budget_us = 1e-3 * static_cast<double>(c.budget().count());
      return t;
    };
    for (int i = 0; i < exec::kTaskCount; ++i) {
      const auto id = static_cast<exec::TaskId>(i);
      sum.tasks.push_back(timing(perf.perf(id), e.skipped(id)));
    }
    sum.frame = timing(perf.frame_perf(), 0);
  };
  if (realtime_) {
    sum.allocations_after_init = -1;  // counted by the lockstep loop's task wrapper only
    fill(realtime_->executive(), realtime_->executive());
    sum.mode_rejections += static_cast<long>(realtime_->rejected_mode_events());
  } else {
    fill(f.executive(), f.measured());  // lockstep: the measured CPU times (firmware_loop.hpp)
  }
}

RunSummary Runner::run(const RunOptions& options, RunLog* log) {
  RunSummary sum;
  sum.scenario = sc_.name;
  sum.controller = firmware_ ? "firmware" : "posture_hold";
  Plant& p = *plant_;
  const double g = p.settings().gravity;
  sum.weight = desc_.total_mass * g;
  sum.object_weight = object_ ? object_->spec().mass * g : 0.0;
  const long ticks = std::lround(sc_.duration / kTickSeconds);
  if (log) log_columns(*log);
  const int frame_every = std::max(1, options.frames_every_ticks);
  if (options.frames) frame_columns(*options.frames);
  const Eigen::Vector3d rf0 = p.frame_pose("rfsensor").translation(), lf0 = p.frame_pose("lfsensor").translation();
  const double base_z0 = p.robot().body_pose(0).translation().z();
  double ankle_acc = 0, wrist_acc = 0, hf_acc[3] = {0, 0, 0};
  long window = 0;
  const auto wall0 = std::chrono::steady_clock::now();
  auto cpu_now = [] {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  };
  const double cpu0 = cpu_now();
  if (realtime_) {
    std::string error;
    if (!realtime_->start(error)) {
      sum.stopped = true;
      sum.stop_reason = error;
      return sum;
    }
  }
  auto last_progress = 0.0;
  double fell_at = -1;
  for (long k = 0; k < ticks; ++k) {
    tick();
    const double t = p.time();
    if (firmware_) {
      app::TelemetryRecord rec;
      while (ok(firmware_->app().telemetry().pop(rec))) {
        std::int64_t frame_ns = 0;
        for (int i = 0; i < exec::kTaskCount; ++i) frame_ns += firmware_->last_task_ns(static_cast<exec::TaskId>(i));
        metrics_.add(t, p, rec, human_.get(), frame_ns, sc_.duration);
        if (sc_.carry) track_carry(t, rec);
      }
    }
    const Eigen::Isometry3d base = p.robot().body_pose(0);
    if (!base.translation().allFinite() || !base.linear().allFinite()) {  // NaN would pass the fall test
      sum.diverged = true;
      sum.diverged_time = t;
      break;
    }
    if (base.translation().z() < 0.6 * base_z0 || base.linear()(2, 2) < std::cos(0.6)) {
      if (!sum.fell) fell_at = t;
      sum.fell = true;
    }
    if (firmware_ && sum.fell && t > fell_at + 0.5) break;  // nothing more to learn
    sum.max_foot_drift_mm = std::max({sum.max_foot_drift_mm, 1e3 * (p.frame_pose("rfsensor").translation() - rf0).norm(),
                                      1e3 * (p.frame_pose("lfsensor").translation() - lf0).norm()});
    if (human_) sum.human_force_max = std::max(sum.human_force_max, human_->last_wrench().f.norm());
    const double margin = cop_edge_margin();
    if (k == 0 || margin < sum.cop_edge_margin_min) sum.cop_edge_margin_min = margin;
    if (!firmware_ && sc_.guard && !sum.fell && t >= sc_.guard_after) {
      char buf[160] = "";
      if (margin < sc_.guard_cop_margin)
        std::snprintf(buf, sizeof buf, "dragged: centre of pressure %.1f mm from the support edge at t = %.3f s (partner force %.1f N)",
                      1e3 * margin, t, human_ ? human_->last_wrench().f.norm() : 0.0);
      else if (sum.max_foot_drift_mm > 1e3 * sc_.guard_max_foot_slip)
        std::snprintf(buf, sizeof buf, "dragged: a foot slid %.1f mm at t = %.3f s (partner force %.1f N)", sum.max_foot_drift_mm, t,
                      human_ ? human_->last_wrench().f.norm() : 0.0);
      if (buf[0]) {
        sum.stopped = true;
        sum.stop_time = t;
        sum.stop_reason = buf;
        if (log) log_row(*log);
        break;
      }
    }
    if (t > sc_.duration - 1.0 + 1e-9) {
      ankle_acc += p.ft_world(kFtRightFoot).f.z() + p.ft_world(kFtLeftFoot).f.z();
      wrist_acc += p.ft_world(kFtRightHand).f.z() + p.ft_world(kFtLeftHand).f.z();
      if (human_)
        for (int i = 0; i < 3; ++i) hf_acc[i] += human_->last_wrench().f(i);
      ++window;
    }
    if (log && k % sc_.log_every_ticks == 0) log_row(*log);
    if (options.frames && k % frame_every == 0) frame_row(*options.frames);
    if (options.realtime && !realtime_) std::this_thread::sleep_until(wall0 + std::chrono::nanoseconds((k + 1) * hal::count_ns(hal::kFramePeriod)));
    if (options.stop_when && options.stop_when(t)) break;
    if (options.progress && t - last_progress >= options.progress_every - 1e-9) {
      last_progress = t;
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      char buf[128];
      const double cpu = cpu_now() - cpu0;
      std::snprintf(buf, sizeof buf, "[%s] t = %6.2f / %.2f s   real-time factor %5.1fx (CPU %5.1fx)\n", sc_.name.c_str(), t,
                    sc_.duration, wall > 0 ? t / wall : 0.0, cpu > 0 ? t / cpu : 0.0);
      *options.progress << buf << std::flush;
    }
  }
  if (realtime_) realtime_->stop();
  sum.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  sum.cpu_time = cpu_now() - cpu0;
  sum.duration = p.time();
  sum.ticks = std::lround(sum.duration / kTickSeconds);
  sum.plant_steps = sum.ticks * kStepsPerTick;
  sum.real_time_factor = sum.wall_time > 0 ? sum.duration / sum.wall_time : 0;
  sum.us_per_plant_step = 1e6 * sum.wall_time / static_cast<double>(std::max(1L, sum.plant_steps));
  sum.cpu_real_time_factor = sum.cpu_time > 0 ? sum.duration / sum.cpu_time : 0;
  sum.cpu_us_per_plant_step = 1e6 * sum.cpu_time / static_cast<double>(std::max(1L, sum.plant_steps));
  if (window > 0) {
    sum.ankle_fz_sum = ankle_acc / static_cast<double>(window);
    sum.wrist_fz_sum = wrist_acc / static_cast<double>(window);
    for (int i = 0; i < 3; ++i) sum.human_force_mean[i] = hf_acc[i] / static_cast<double>(window);
  }
  // What the feet should carry: the robot plus whatever the hands and body carry (the object's
  // weight minus what the human holds up).
  const double expected = sum.weight + (object_ ? sum.object_weight - sum.human_force_mean[2] : 0.0);
  // Only over a full last second (a run the guard stopped early has no window: 0).
  sum.ankle_error_pct = window > 0 ? 100.0 * std::abs(sum.ankle_fz_sum - expected) / expected : 0.0;
  sum.grasped = object_ && sc_.grasp != GraspType::kNone && grasp_done_ &&
                static_cast<int>(grasp_ids_.size()) == static_cast<int>(sc_.grasp_hands.size());
  sum.grasp_message = grasp_message_;
  if (firmware_) fill_firmware_summary(sum);
  if (firmware_ && sc_.carry) finish_carry(sum);
  if (object_) sum.object_travel = (object_->pose().translation() - object_start_.translation()).head<2>().norm();
  const hal::BusHealth& h = board_.health();
  sum.board_frames_ok = h.frames_ok;
  {
    // Which devices reported out-of-range values (joints by name, then the F/T sensors, the IMU).
    const bus::BoardSpec& spec = board_.spec();
    std::ostringstream d;
    const int n_dev = spec.n_joints + hal::kNumForceSensors + 1;
    for (int i = 0; i < n_dev; ++i) {
      const std::uint32_t n = board_.device_counters(static_cast<std::uint16_t>(i)).range_errors;
      if (n == 0) continue;
      const std::string name = i < spec.n_joints ? spec.joints[i].name
                               : i < spec.n_joints + hal::kNumForceSensors ? "ft" + std::to_string(i - spec.n_joints)
                                                                          : "imu";
      d << (d.tellp() > 0 ? ", " : "") << name << ": " << n;
    }
    sum.board_range_errors = d.str();
    sum.board_range_error_count = h.range_errors;
  }
  sum.board_errors = h.length_errors + h.header_errors + h.crc_errors + h.frames_lost + h.duplicates + h.range_errors +
                     h.send_errors + h.rejected_commands;
  return sum;
}

}  // namespace cocarry::sim

#include "sim/runner/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <set>
#include <sstream>

namespace cocarry::sim {
namespace {

struct ParseError {
  std::string message;
  int line;  // 1-based, 0 = unknown
};

int line_of(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }

[[noreturn]] void fail(const YAML::Node& n, const std::string& msg) { throw ParseError{msg, line_of(n)}; }

double as_number(const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) fail(n, "key '" + key + "': expected a number");
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    fail(n, "key '" + key + "': expected a number, got '" + n.Scalar() + "'");
  }
}

std::string as_string(const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) fail(n, "key '" + key + "': expected a string");
  return n.Scalar();
}

bool as_bool(const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) fail(n, "key '" + key + "': expected true/false");
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    fail(n, "key '" + key + "': expected true/false, got '" + n.Scalar() + "'");
  }
}

std::vector<double> as_numbers(const YAML::Node& n, const std::string& key, std::size_t size) {
  if (!n.IsSequence() || (size && n.size() != size))
    fail(n, "key '" + key + "': expected a list of " + std::to_string(size) + " numbers");
  std::vector<double> v;
  for (const auto& e : n) v.push_back(as_number(e, key));
  return v;
}

Eigen::Vector3d as_vec3(const YAML::Node& n, const std::string& key) {
  auto v = as_numbers(n, key, 3);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

// A mapping whose keys must all be known: unknown keys are an error naming key and line.
class Section {
 public:
  Section(const YAML::Node& n, std::string path) : n_(n), path_(std::move(path)) {
    if (!n_.IsMap()) fail(n_, "'" + path_ + "' must be a mapping");
  }
  bool has(const std::string& k) {
    used_.insert(k);
    return static_cast<bool>(n_[k]);
  }
  YAML::Node get(const std::string& k) {
    used_.insert(k);
    return n_[k];
  }
  std::string key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }
  double number(const std::string& k, double def) { return has(k) ? as_number(get(k), key(k)) : def; }
  int integer(const std::string& k, int def) {
    if (!has(k)) return def;
    const double v = as_number(get(k), key(k));
    if (v != static_cast<int>(v)) fail(get(k), "key '" + key(k) + "': expected an integer");
    return static_cast<int>(v);
  }
  double positive(const std::string& k, double def) {
    const double v = number(k, def);
    if (!(v > 0)) fail(has(k) ? get(k) : n_, "key '" + key(k) + "': must be > 0");
    return v;
  }
  double non_negative(const std::string& k, double def) {
    const double v = number(k, def);
    if (!(v >= 0)) fail(has(k) ? get(k) : n_, "key '" + key(k) + "': must be >= 0");
    return v;
  }
  std::string string(const std::string& k, const std::string& def) { return has(k) ? as_string(get(k), key(k)) : def; }
  bool boolean(const std::string& k, bool def) { return has(k) ? as_bool(get(k), key(k)) : def; }
  void finish() const {
    for (const auto& kv : n_) {
      const std::string k = kv.first.Scalar();
      if (!used_.count(k)) fail(kv.first, "unknown key '" + key(k) + "'");
    }
  }
  const YAML::Node& node() const { return n_; }

 private:
  YAML::Node n_;
  std::string path_;
  std::set<std::string> used_;
};

std::map<std::string, double> joint_map(const YAML::Node& n, const std::string& key) {
  if (!n.IsMap()) fail(n, "key '" + key + "': expected a mapping joint: angle");
  std::map<std::string, double> m;
  for (const auto& kv : n) m[kv.first.Scalar()] = as_number(kv.second, key + "." + kv.first.Scalar());
  return m;
}

// controller.modes: [{t: 0, behaviour: stand|lead|follow, hold: bool, vx, vy, yaw_rate}, ...]
void parse_modes(const YAML::Node& n, Scenario& sc) {
  if (!n.IsSequence()) fail(n, "key 'controller.modes': expected a list of {t, behaviour, ...}");
  double last = -1e300;
  for (const auto& e : n) {
    Section m(e, "controller.modes[]");
    ScheduledMode sm;
    sm.t = m.non_negative("t", 0);
    if (sm.t < last) fail(e, "key 'controller.modes[].t': times must not decrease");
    last = sm.t;
    const std::string b = m.string("behaviour", "stand");
    if (b == "stand") sm.mode.behaviour = app::Behaviour::kStand;
    else if (b == "lead") sm.mode.behaviour = app::Behaviour::kLead;
    else if (b == "follow") sm.mode.behaviour = app::Behaviour::kFollow;
    else fail(m.get("behaviour"), "key 'controller.modes[].behaviour': expected stand, lead or follow, got '" + b + "'");
    sm.mode.hold = m.boolean("hold", false);
    sm.mode.vx = m.number("vx", 0);
    sm.mode.vy = m.number("vy", 0);
    sm.mode.yaw_rate = m.number("yaw_rate", 0);
    const Status st = app::ModeLimits{}.check(sm.mode);
    if (!ok(st)) fail(e, std::string("controller.modes[]: the firmware refuses this mode (") + to_string(st) + ")");
    m.finish();
    sc.modes.push_back(sm);
  }
}

// controller.carry: {case, role, variant, lead_velocity: [vx, vy, yaw_rate], carry_distance,
// half_extents, commands: [{t, request: start|place|reset|leader|follower}], fsm: {...}}
void parse_carry(Section c, Scenario& sc) {
  using namespace cocarry::fsm;
  sc.carry = true;
  app::CarrySettings& cs = sc.carry_settings;
  cs.enabled = true;
  const std::string name = c.string("case", "");
  bool found = false;
  for (int i = 0; i < kCaseCount; ++i)
    if (name == kCarryCases[i].name) {
      cs.task = default_task(static_cast<CaseId>(i));
      found = true;
    }
  if (!found)
    fail(c.has("case") ? c.get("case") : c.node(),
         "key 'controller.carry.case': expected table, pipe_shoulder, stretcher, bucket, pipe_side or pipe_front, got '" + name + "'");
  if (c.has("role")) {
    const std::string r = c.string("role", "");
    if (r == "leader") cs.task.role = Role::kLeader;
    else if (r == "follower") cs.task.role = Role::kFollower;
    else fail(c.get("role"), "key 'controller.carry.role': expected leader or follower");
  }
  if (c.has("variant")) {
    const std::string v = c.string("variant", "");
    if (v == "two_handed") cs.task.variant = HandVariant::kTwoHanded;
    else if (v == "one_handed") cs.task.variant = HandVariant::kOneHanded;
    else fail(c.get("variant"), "key 'controller.carry.variant': expected two_handed or one_handed");
  }
  if (c.has("half_extents")) {
    cs.task.half_extents = as_vec3(c.get("half_extents"), "controller.carry.half_extents");
    sc.carry_half_extents_given = true;
  }
  if (c.has("lead_velocity")) {
    const Eigen::Vector3d v = as_vec3(c.get("lead_velocity"), "controller.carry.lead_velocity");
    cs.lead_vx = v.x();
    cs.lead_vy = v.y();
    cs.lead_yaw_rate = v.z();
  }
  cs.carry_distance = c.non_negative("carry_distance", cs.carry_distance);
  cs.hand_orientation = c.string("hand_targets", "pose") == "pose";
  if (c.has("hand_targets") && c.string("hand_targets", "") != "pose" && c.string("hand_targets", "") != "position")
    fail(c.get("hand_targets"), "key 'controller.carry.hand_targets': expected pose or position");
  if (c.has("fsm")) {
    Section f(c.get("fsm"), "controller.carry.fsm");
    FsmSettings& fs = cs.fsm;
    fs.approach_gain = f.positive("approach_gain", fs.approach_gain);
    fs.approach_max_speed = f.positive("approach_max_speed", fs.approach_max_speed);
    fs.stance_position_tolerance = f.positive("stance_position_tolerance", fs.stance_position_tolerance);
    fs.quasi_static_com_speed = f.positive("quasi_static_com_speed", fs.quasi_static_com_speed);
    fs.force_max = f.positive("force_max", fs.force_max);
    f.finish();
  }
  if (c.has("commands")) {
    const YAML::Node n = c.get("commands");
    if (!n.IsSequence()) fail(n, "key 'controller.carry.commands': expected a list of {t, request}");
    double last = -1e300;
    for (const auto& e : n) {
      Section m(e, "controller.carry.commands[]");
      CarryEvent ev;
      ev.t = m.non_negative("t", 0);
      if (ev.t < last) fail(e, "key 'controller.carry.commands[].t': times must not decrease");
      last = ev.t;
      const std::string r = m.string("request", "");
      if (r == "start") ev.request = app::CarryRequest::kStart;
      else if (r == "place") ev.request = app::CarryRequest::kPlace;
      else if (r == "reset") ev.request = app::CarryRequest::kReset;
      else if (r == "leader") ev.request = app::CarryRequest::kLeader;
      else if (r == "follower") ev.request = app::CarryRequest::kFollower;
      else fail(e, "key 'controller.carry.commands[].request': expected start, place, reset, leader or follower");
      m.finish();
      sc.carry_events.push_back(ev);
    }
  }
  const Status st = cs.validate();
  if (!ok(st)) fail(c.node(), std::string("controller.carry: the firmware refuses this carry (") + to_string(st) +
                                  "; body-grasp cases need body frames the firmware robot's model does not have)");
  c.finish();
}

// pushes: [{t, duration, force: [fx, fy, fz]}, ...] on the pelvis, world axes.
void parse_pushes(const YAML::Node& n, Scenario& sc) {
  if (!n.IsSequence()) fail(n, "key 'pushes': expected a list of {t, duration, force}");
  for (const auto& e : n) {
    Section p(e, "pushes[]");
    Push push;
    push.t = p.non_negative("t", 0);
    push.duration = p.positive("duration", push.duration);
    if (!p.has("force")) fail(e, "key 'pushes[].force': required");
    push.force = as_vec3(p.get("force"), "pushes[].force");
    p.finish();
    sc.pushes.push_back(push);
  }
}

void parse_plant(Section s, PlantSettings& p) {
  p.solver_iterations = s.integer("solver_iterations", p.solver_iterations);
  if (p.solver_iterations < 1) fail(s.get("solver_iterations"), "key 'plant.solver_iterations': must be >= 1");
  p.residual_threshold = s.non_negative("residual_threshold", p.residual_threshold);
  p.contact_erp = s.positive("contact_erp", p.contact_erp);
  p.articulated_warmstart = s.boolean("warmstart", p.articulated_warmstart);
  p.ground_friction = s.positive("ground_friction", p.ground_friction);
  p.build.hull_shapes = s.string("collision_shapes", "boxes") == "hulls";
  p.servo.latency_ticks = s.integer("latency_ticks", p.servo.latency_ticks);
  if (p.servo.latency_ticks < 0) fail(s.get("latency_ticks"), "key 'plant.latency_ticks': must be >= 0");
  p.servo.encoder_resolution = s.non_negative("encoder_resolution", p.servo.encoder_resolution);
  if (s.has("noise")) {
    Section n(s.get("noise"), s.key("noise"));
    NoiseSettings& ns = p.noise;
    ns.ft_force_std = n.non_negative("ft_force_std", 0);
    ns.ft_torque_std = n.non_negative("ft_torque_std", 0);
    ns.ft_force_bias = n.non_negative("ft_force_bias", 0);
    ns.ft_torque_bias = n.non_negative("ft_torque_bias", 0);
    ns.gyro_std = n.non_negative("gyro_std", 0);
    ns.gyro_bias = n.non_negative("gyro_bias", 0);
    ns.accel_std = n.non_negative("accel_std", 0);
    ns.accel_bias = n.non_negative("accel_bias", 0);
    ns.seed = static_cast<std::uint64_t>(n.integer("seed", 1));
    n.finish();
  }
  s.finish();
}

void parse_object(Section s, Scenario& sc) {
  if (!s.has("kind")) fail(s.node(), "missing key 'object.kind'");
  ObjectKind kind;
  const std::string k = s.string("kind", "");
  if (!parse_object_kind(k, kind)) fail(s.get("kind"), "key 'object.kind': unknown object '" + k + "' (box, stretcher, bucket, pipe, table)");
  sc.has_object = true;
  sc.object = default_object(kind);
  sc.object.mass = s.positive("mass", sc.object.mass);
  if (s.has("size")) sc.object.size = as_vec3(s.get("size"), "object.size");
  sc.object.friction = s.positive("friction", sc.object.friction);
  if (kind == ObjectKind::kTable) sc.object.table_height = s.positive("height", sc.object.table_height);
  const std::string section = s.string("section", "round");
  if (section != "round" && section != "square") fail(s.get("section"), "key 'object.section': expected round or square");
  sc.object.square_section = section == "square";
  if (s.has("handles")) {
    Section h(s.get("handles"), "object.handles");
    for (const auto& kv : h.node()) {
      const std::string name = kv.first.Scalar();
      Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
      t.translation() = as_vec3(h.get(name), h.key(name));
      sc.object.handles[name] = t;
    }
  }
  if (s.has("position")) {
    sc.object_pose_given = true;
    sc.object_position = as_vec3(s.get("position"), "object.position");
  }
  if (s.has("rpy")) sc.object_rpy = as_vec3(s.get("rpy"), "object.rpy");
  if (s.has("stands")) {
    const YAML::Node n = s.get("stands");
    if (!n.IsSequence()) fail(n, "key 'object.stands': expected a list of {size, position}");
    for (const auto& e : n) {
      Section st(e, "object.stands[]");
      Stand sd;
      if (!st.has("size") || !st.has("position")) fail(e, "key 'object.stands[]': needs size and position");
      sd.size = as_vec3(st.get("size"), "object.stands[].size");
      sd.position = as_vec3(st.get("position"), "object.stands[].position");
      if (!(sd.size.minCoeff() > 0)) fail(e, "key 'object.stands[].size': must be > 0");
      st.finish();
      sc.stands.push_back(sd);
    }
  }
  if (s.has("grasp")) {
    Section g(s.get("grasp"), "object.grasp");
    const std::string type = g.string("type", "hands");
    if (type == "hands") sc.grasp = GraspType::kHands;
    else if (type == "body") sc.grasp = GraspType::kBody;
    else if (type == "none") sc.grasp = GraspType::kNone;
    else fail(g.get("type"), "key 'object.grasp.type': expected hands, body or none");
    // Body grasps hold by contact: hands only take part when listed (e.g. a steadying hand).
    sc.grasp_hands = sc.grasp == GraspType::kBody ? std::vector<std::string>{} : std::vector<std::string>{"right", "left"};
    if (g.has("hands")) {
      sc.grasp_hands.clear();
      const YAML::Node hands = g.get("hands");
      if (!hands.IsSequence()) fail(hands, "key 'object.grasp.hands': expected a list of right/left");
      for (const auto& h : hands) {
        const std::string v = as_string(h, "object.grasp.hands");
        if (v != "right" && v != "left") fail(h, "key 'object.grasp.hands': expected right or left, got '" + v + "'");
        sc.grasp_hands.push_back(v);
      }
    }
    sc.grasp_time = g.non_negative("time", 0.0);
    const std::string by = g.string("by", "time");
    if (by != "time" && by != "gripper") fail(g.get("by"), "key 'object.grasp.by': expected time or gripper");
    sc.grasp_by_gripper = by == "gripper";
    sc.grasp_capture = g.positive("capture_distance", sc.grasp_capture);
    sc.point_second_hand = g.string("second_hand", "point") == "point";
    const std::string first = g.string("first_hand", "weld");
    if (first != "weld" && first != "point") fail(g.get("first_hand"), "key 'object.grasp.first_hand': expected weld or point");
    sc.point_first_hand = first == "point";
    g.finish();
  }
  for (const auto& h : sc.grasp_hands)
    if (sc.grasp != GraspType::kNone && !sc.object.handles.count("robot_" + h))
      fail(s.node(), "object '" + k + "' has no handle 'robot_" + h + "'");
  s.finish();
}

void parse_human(Section s, Scenario& sc) {
  HumanSettings& h = sc.human;
  sc.has_human = true;
  const std::string b = s.string("behaviour", "hold");
  if (!parse_human_behaviour(b, h.behaviour))
    fail(s.get("behaviour"), "key 'human.behaviour': unknown behaviour '" + b + "' (hold, leader, follower, scripted)");
  sc.human_handle = s.string("handle", "human");
  h.grip = s.boolean("grip", true);
  h.k_lin = s.positive("stiffness", h.k_lin);
  h.d_lin = s.non_negative("damping", h.d_lin);
  h.k_ang = s.non_negative("angular_stiffness", h.k_ang);
  h.d_ang = s.non_negative("angular_damping", h.d_ang);
  h.speed = s.number("speed", h.speed);
  if (s.has("heading")) h.heading = as_vec3(s.get("heading"), "human.heading");
  h.accel = s.positive("accel", h.accel);
  h.start = s.non_negative("start", h.start);
  h.follower_damping = s.positive("follower_damping", h.follower_damping);
  if (s.has("cooperate")) {
    Section c(s.get("cooperate"), "human.cooperate");
    PartnerScript& p = sc.partner;
    p.enabled = true;
    p.grip_time = c.number("grip_time", p.grip_time);
    p.grip_delay = c.non_negative("grip_delay", p.grip_delay);
    p.lift = c.number("lift", p.lift);
    p.lift_speed = c.positive("lift_speed", p.lift_speed);
    p.release_delay = c.non_negative("release_delay", p.release_delay);
    c.finish();
  }
  if (s.has("pauses")) {
    const YAML::Node p = s.get("pauses");
    if (!p.IsSequence()) fail(p, "key 'human.pauses': expected a list of [t0, t1]");
    for (const auto& e : p) {
      auto v = as_numbers(e, "human.pauses", 2);
      if (v[1] < v[0]) fail(e, "key 'human.pauses': t1 < t0");
      h.pauses.push_back(Pause{v[0], v[1]});
    }
  }
  if (s.has("forces")) {
    const YAML::Node f = s.get("forces");
    if (!f.IsSequence()) fail(f, "key 'human.forces': expected a list of {t0, t1, force, ramp}");
    for (const auto& e : f) {
      Section fs(e, "human.forces[]");
      ForceSegment seg;
      seg.t0 = fs.non_negative("t0", 0);
      seg.t1 = fs.number("t1", 1e9);
      if (!fs.has("force")) fail(e, "missing key 'human.forces[].force'");
      seg.force = as_vec3(fs.get("force"), "human.forces[].force");
      seg.ramp = fs.non_negative("ramp", seg.ramp);
      fs.finish();
      h.forces.push_back(seg);
    }
  }
  if (!sc.has_object) fail(s.node(), "'human' needs an 'object' to hold");
  if (!sc.object.handles.count(sc.human_handle))
    fail(s.node(), "object has no handle '" + sc.human_handle + "' for the human");
  s.finish();
}

void parse_root(const YAML::Node& root, Scenario& sc) {
  Section s(root, "");
  sc.name = s.string("name", sc.name);
  if (!s.has("duration")) fail(root, "missing key 'duration'");
  sc.duration = s.positive("duration", 10.0);
  if (s.has("robot")) {
    Section r(s.get("robot"), "robot");
    const std::string urdf = r.string("urdf", "default");
    sc.urdf = urdf == "default" ? "" : urdf;
    if (r.has("posture")) sc.posture = joint_map(r.get("posture"), "robot.posture");
    if (r.has("position")) {
      auto v = as_numbers(r.get("position"), "robot.position", 2);
      sc.x = v[0];
      sc.y = v[1];
    }
    sc.yaw = r.number("yaw", 0);
    r.finish();
  }
  if (s.has("plant")) parse_plant(Section(s.get("plant"), "plant"), sc.plant);
  if (s.has("controller")) {
    Section c(s.get("controller"), "controller");
    const std::string kind = c.string("kind", "firmware");
    if (kind == "posture_hold") {
      sc.controller = ControllerKind::kPostureHold;
    } else if (kind == "firmware") {
      sc.controller = ControllerKind::kFirmware;
    } else {
      fail(c.get("kind"), "key 'controller.kind': expected 'firmware' or 'posture_hold', got '" + kind + "'");
    }
    if (c.has("modes")) parse_modes(c.get("modes"), sc);
    if (c.has("carry")) {
      if (c.has("modes")) fail(c.get("carry"), "'controller.carry' and 'controller.modes' exclude each other (the FSM owns the mode)");
      parse_carry(Section(c.get("carry"), "controller.carry"), sc);
    }
    sc.ramp_time = c.non_negative("ramp_time", sc.ramp_time);
    if (c.has("tuning")) {
      Section t(c.get("tuning"), "controller.tuning");
      FirmwareTuning& f = sc.tuning;
      if (t.has("stabilizer")) f.stabilizer = t.boolean("stabilizer", true) ? 1 : 0;
      if (t.has("torque_feedforward")) f.torque_feedforward = t.boolean("torque_feedforward", true) ? 1 : 0;
      if (t.has("external_forces")) f.external_forces = t.boolean("external_forces", true) ? 1 : 0;
      f.dcm_gain = t.number("dcm_gain", f.dcm_gain);
      f.zmp_gain = t.number("zmp_gain", f.zmp_gain);
      f.attitude_gain = t.number("attitude_gain", f.attitude_gain);
      f.step_gain = t.number("step_gain", f.step_gain);
      f.offset_leak_time = t.number("offset_leak_time", f.offset_leak_time);
      f.com_stiffness = t.number("com_stiffness", f.com_stiffness);
      f.follower_damping = t.number("follower_damping", f.follower_damping);
      f.grasp_weight = t.number("grasp_weight", f.grasp_weight);
      f.grasp_stiffness = t.number("grasp_stiffness", f.grasp_stiffness);
      f.posture_weight = t.number("posture_weight", f.posture_weight);
      f.posture_stiffness = t.number("posture_stiffness", f.posture_stiffness);
      t.finish();
    }
    if (c.has("target")) sc.target_posture = joint_map(c.get("target"), "controller.target");
    sc.posture_start = c.non_negative("start", sc.posture_start);
    sc.posture_ramp = c.positive("ramp", sc.posture_ramp);
    sc.gravity_compensation = c.boolean("gravity_compensation", sc.gravity_compensation);
    c.finish();
  }
  if (s.has("object")) parse_object(Section(s.get("object"), "object"), sc);
  if (s.has("human")) parse_human(Section(s.get("human"), "human"), sc);
  if (s.has("pushes")) parse_pushes(s.get("pushes"), sc);
  if (s.has("summary")) {
    Section m(s.get("summary"), "summary");
    if (m.has("baseline")) {
      const auto v = as_numbers(m.get("baseline"), "summary.baseline", 2);
      if (!(v[0] >= 0 && v[1] > v[0])) fail(m.get("baseline"), "key 'summary.baseline': expected [t0, t1] with 0 <= t0 < t1");
      sc.baseline_t0 = v[0];
      sc.baseline_t1 = v[1];
    }
    m.finish();
  }
  if (s.has("guard")) {
    Section g(s.get("guard"), "guard");
    sc.guard = g.boolean("enabled", sc.guard);
    sc.guard_cop_margin = g.number("cop_margin", sc.guard_cop_margin);
    sc.guard_max_foot_slip = g.positive("max_foot_slip", sc.guard_max_foot_slip);
    sc.guard_after = g.non_negative("after", sc.guard_after);
    g.finish();
  }
  if (s.has("log")) {
    Section l(s.get("log"), "log");
    sc.log_every_ticks = l.integer("every_ticks", 1);
    if (sc.log_every_ticks < 1) fail(l.get("every_ticks"), "key 'log.every_ticks': must be >= 1");
    l.finish();
  }
  s.finish();
}

}  // namespace

std::map<std::string, double> default_standing_posture() {
  std::map<std::string, double> p;
  for (const char* s : {"R_", "L_"}) {
    const std::string side(s);
    p[side + "HIP_P"] = -0.38;
    p[side + "KNEE"] = 0.72;
    p[side + "ANKLE_P"] = -0.34;
    p[side + "ELBOW_P"] = -0.5;
  }
  p["R_SHOULDER_R"] = -0.15;
  p["L_SHOULDER_R"] = 0.15;
  return p;
}

bool parse_scenario(const std::string& text, const std::string& source, Scenario& out, std::string& error) {
  out = Scenario{};
  out.source = source;
  auto slash = source.find_last_of('/');
  out.name = source.substr(slash == std::string::npos ? 0 : slash + 1);
  try {
    const YAML::Node root = YAML::Load(text);
    if (!root || root.IsNull()) throw ParseError{"empty scenario", 0};
    parse_root(root, out);
  } catch (const ParseError& e) {
    error = source + ":" + std::to_string(e.line) + ": " + e.message;
    return false;
  } catch (const YAML::Exception& e) {
    error = source + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg;
    return false;
  }
  return true;
}

bool load_scenario(const std::string& path, Scenario& out, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = path + ": cannot open scenario file";
    return false;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_scenario(ss.str(), path, out, error);
}

}  // namespace cocarry::sim

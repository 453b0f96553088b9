#include "sim/runner/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cmath>
#include <set>

#include "toolchain/common/host_io.hpp"

namespace cocarry::sim {
namespace {

using hostio::Range;

struct ParseError {
  std::string message;
  int line;  // 1-based, 0 = unknown
};

int line_of(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }

[[noreturn]] void fail(const YAML::Node& n, const std::string& msg) { throw ParseError{msg, line_of(n)}; }

// Limits of the values a scenario may give (docs/sim.md "Validation"): beyond them a number is a
// typo or nonsense (a 1e300 kg box, a 1 km push), not an experiment.
constexpr double kMaxDuration = 3600;     ///< [s] (cocarry-sil --duration has the same bound)
constexpr double kMaxTime = 1e6;          ///< [s] any event time (later than any run: never happens)
constexpr double kMaxAngle = 6.2832;      ///< [rad] joint angles, yaw, rpy
constexpr double kMaxDistance = 100;      ///< [m] placements
constexpr double kMaxSize = 10;           ///< [m] object dimensions, handle offsets
constexpr double kMaxMass = 1000;         ///< [kg]
constexpr double kMaxForce = 1e4;         ///< [N] pushes, scripted forces
constexpr double kMaxGain = 1e6;          ///< stiffness [N/m], damping [N s/m] and the like
constexpr std::size_t kMaxDescription = 160;  ///< one line of cocarry-sil list
constexpr int kMaxBaseDepth = 4;          ///< overlays of overlays: deeper is a cycle or a mess

// The scalar as a finite number in `range`; the message names the key and what was wrong.
double as_number(const YAML::Node& n, const std::string& key, const Range& range = Range::any()) {
  if (!n.IsScalar()) fail(n, "key '" + key + "': expected a number");
  double v = 0;
  std::string why;
  if (!hostio::parse_number(n.Scalar(), Range::any(), v, why)) {
    // YAML spells the non-finite values .nan / .inf: refused like nan / inf.
    std::string s = n.Scalar();
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (s == ".nan" || s == ".inf" || s == "+.inf" || s == "-.inf" || s == "nan" || s == "inf" || s == "-inf" ||
        why.find("finite") != std::string::npos || why.find("out of range") != std::string::npos)
      fail(n, "key '" + key + "': expected a finite number, got '" + n.Scalar() + "'");
    fail(n, "key '" + key + "': expected a number, got '" + n.Scalar() + "'");
  }
  if (!range.contains(v)) {
    const std::string d = range.describe();
    fail(n, "key '" + key + "': must be " + (d[0] == '(' || d[0] == '[' ? "in " : "") + d + ", got " + n.Scalar());
  }
  return v;
}

long long as_integer(const YAML::Node& n, const std::string& key, long long lo, long long hi) {
  if (!n.IsScalar()) fail(n, "key '" + key + "': expected an integer");
  const double v = as_number(n, key);
  if (v != std::floor(v)) fail(n, "key '" + key + "': expected an integer");
  if (!(v >= static_cast<double>(lo) && v <= static_cast<double>(hi)))
    fail(n, "key '" + key + "': must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + n.Scalar());
  return static_cast<long long>(v);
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

// One of `names` (the message lists them).
std::string as_enum(const YAML::Node& n, const std::string& key, std::initializer_list<const char*> names) {
  const std::string v = as_string(n, key);
  std::string list;
  for (const char* c : names) {
    if (v == c) return v;
    list += (list.empty() ? "" : ", ") + std::string(c);
  }
  fail(n, "key '" + key + "': expected one of " + list + ", got '" + v + "'");
}

std::vector<double> as_numbers(const YAML::Node& n, const std::string& key, std::size_t size,
                               const Range& range = Range::any()) {
  if (!n.IsSequence() || (size && n.size() != size))
    fail(n, "key '" + key + "': expected a list of " + std::to_string(size) + " numbers");
  std::vector<double> v;
  for (const auto& e : n) v.push_back(as_number(e, key, range));
  return v;
}

Eigen::Vector3d as_vec3(const YAML::Node& n, const std::string& key, const Range& range = Range::any()) {
  auto v = as_numbers(n, key, 3, range);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

// Keys of a mapping: plain scalars, each once (yaml-cpp keeps duplicates and returns the first).
void check_keys(const YAML::Node& n, const std::string& path) {
  std::map<std::string, int> seen;
  for (const auto& kv : n) {
    if (!kv.first.IsScalar()) fail(kv.first, "'" + (path.empty() ? std::string("scenario") : path) + "': keys must be plain names");
    const std::string k = kv.first.Scalar();
    const auto it = seen.find(k);
    const std::string full = path.empty() ? k : path + "." + k;
    if (it != seen.end())
      fail(kv.first, "duplicate key '" + full + "' (first on line " + std::to_string(it->second) + ")");
    seen[k] = line_of(kv.first);
  }
}

// A mapping whose keys must all be known: unknown keys are an error naming key and line.
class Section {
 public:
  Section(const YAML::Node& n, std::string path) : n_(n), path_(std::move(path)) {
    if (!n_.IsMap()) fail(n_, path_.empty() ? "a scenario is a mapping of keys (name, duration, robot, ...)"
                                           : "'" + path_ + "' must be a mapping");
    check_keys(n_, path_);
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
  double number(const std::string& k, double def, const Range& range) {
    return has(k) ? as_number(get(k), key(k), range) : def;
  }
  int integer(const std::string& k, int def, long long lo, long long hi) {
    return has(k) ? static_cast<int>(as_integer(get(k), key(k), lo, hi)) : def;
  }
  std::string string(const std::string& k, const std::string& def) { return has(k) ? as_string(get(k), key(k)) : def; }
  std::string choice(const std::string& k, const std::string& def, std::initializer_list<const char*> names) {
    return has(k) ? as_enum(get(k), key(k), names) : def;
  }
  bool boolean(const std::string& k, bool def) { return has(k) ? as_bool(get(k), key(k)) : def; }
  Eigen::Vector3d vec3(const std::string& k, const Range& range) { return as_vec3(get(k), key(k), range); }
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
  check_keys(n, key);
  std::map<std::string, double> m;
  for (const auto& kv : n)
    m[kv.first.Scalar()] = as_number(kv.second, key + "." + kv.first.Scalar(), Range::magnitude(kMaxAngle));
  return m;
}

// controller.modes: [{t: 0, behaviour: stand|lead|follow, hold: bool, vx, vy, yaw_rate}, ...]
void parse_modes(const YAML::Node& n, Scenario& sc) {
  if (!n.IsSequence()) fail(n, "key 'controller.modes': expected a list of {t, behaviour, ...}");
  double last = -1e300;
  for (const auto& e : n) {
    Section m(e, "controller.modes[]");
    ScheduledMode sm;
    sm.t = m.number("t", 0, Range::non_negative(kMaxTime));
    if (sm.t < last) fail(e, "key 'controller.modes[].t': times must not decrease");
    last = sm.t;
    const std::string b = m.choice("behaviour", "stand", {"stand", "lead", "follow"});
    if (b == "stand") sm.mode.behaviour = app::Behaviour::kStand;
    else if (b == "lead") sm.mode.behaviour = app::Behaviour::kLead;
    else sm.mode.behaviour = app::Behaviour::kFollow;
    sm.mode.hold = m.boolean("hold", false);
    sm.mode.vx = m.number("vx", 0, Range::any());
    sm.mode.vy = m.number("vy", 0, Range::any());
    sm.mode.yaw_rate = m.number("yaw_rate", 0, Range::any());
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
  if (c.has("role"))
    cs.task.role = c.choice("role", "", {"leader", "follower"}) == "leader" ? Role::kLeader : Role::kFollower;
  if (c.has("variant")) {
    const std::string v = c.choice("variant", "", {"two_handed", "one_handed", "no_hand"});
    cs.task.variant = v == "two_handed" ? HandVariant::kTwoHanded : v == "one_handed" ? HandVariant::kOneHanded : HandVariant::kNoHand;
  }
  if (c.has("half_extents")) {
    cs.task.half_extents = c.vec3("half_extents", Range::positive(kMaxSize));
    sc.carry_half_extents_given = true;
  }
  if (c.has("lead_velocity")) {
    const Eigen::Vector3d v = c.vec3("lead_velocity", Range::magnitude(0.3));
    cs.lead_vx = v.x();
    cs.lead_vy = v.y();
    cs.lead_yaw_rate = v.z();
  }
  cs.carry_distance = c.number("carry_distance", cs.carry_distance, Range::non_negative(kMaxDistance));
  cs.approach_crouch = c.number("approach_crouch", cs.approach_crouch, Range::non_negative(0.15));
  cs.hand_orientation = c.choice("hand_targets", "pose", {"pose", "position"}) == "pose";
  cs.hold_hand_height = c.boolean("hold_height", cs.hold_hand_height);
  if (c.has("fsm")) {
    Section f(c.get("fsm"), "controller.carry.fsm");
    FsmSettings& fs = cs.fsm;
    fs.approach_gain = f.number("approach_gain", fs.approach_gain, Range::positive(10));
    fs.approach_max_speed = f.number("approach_max_speed", fs.approach_max_speed, Range::positive(0.3));
    fs.stance_position_tolerance = f.number("stance_position_tolerance", fs.stance_position_tolerance, Range::positive(1));
    fs.quasi_static_com_speed = f.number("quasi_static_com_speed", fs.quasi_static_com_speed, Range::positive(1));
    fs.force_max = f.number("force_max", fs.force_max, Range::positive(kMaxForce));
    f.finish();
  }
  if (c.has("commands")) {
    const YAML::Node n = c.get("commands");
    if (!n.IsSequence()) fail(n, "key 'controller.carry.commands': expected a list of {t, request}");
    double last = -1e300;
    for (const auto& e : n) {
      Section m(e, "controller.carry.commands[]");
      CarryEvent ev;
      ev.t = m.number("t", 0, Range::non_negative(kMaxTime));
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
  if (!ok(st)) {
    const char* why = ok(cs.task.validate()) ? app::refusal(cs.task) : nullptr;
    fail(c.node(), std::string("controller.carry: the firmware refuses this carry (") + to_string(st) +
                       (why != nullptr ? std::string(": ") + why : std::string()) + ")");
  }
  c.finish();
}

// pushes: [{t, duration, force: [fx, fy, fz]}, ...] on the pelvis, world axes.
void parse_pushes(const YAML::Node& n, Scenario& sc) {
  if (!n.IsSequence()) fail(n, "key 'pushes': expected a list of {t, duration, force}");
  for (const auto& e : n) {
    Section p(e, "pushes[]");
    Push push;
    push.t = p.number("t", 0, Range::non_negative(kMaxTime));
    push.duration = p.number("duration", push.duration, Range::positive(kMaxDuration));
    if (!p.has("force")) fail(e, "key 'pushes[].force': required");
    push.force = p.vec3("force", Range::magnitude(kMaxForce));
    p.finish();
    sc.pushes.push_back(push);
  }
}

void parse_plant(Section s, PlantSettings& p) {
  p.solver_iterations = s.integer("solver_iterations", p.solver_iterations, 1, 10000);
  p.residual_threshold = s.number("residual_threshold", p.residual_threshold, Range::non_negative(1));
  p.contact_erp = s.number("contact_erp", p.contact_erp, Range::positive(1));
  p.articulated_warmstart = s.boolean("warmstart", p.articulated_warmstart);
  p.ground_friction = s.number("ground_friction", p.ground_friction, Range::positive(10));
  p.build.hull_shapes = s.choice("collision_shapes", "boxes", {"boxes", "hulls"}) == "hulls";
  p.servo.latency_ticks = s.integer("latency_ticks", p.servo.latency_ticks, 0, 1000);
  p.servo.encoder_resolution = s.number("encoder_resolution", p.servo.encoder_resolution, Range::non_negative(0.1));
  if (s.has("noise")) {
    Section n(s.get("noise"), s.key("noise"));
    NoiseSettings& ns = p.noise;
    ns.ft_force_std = n.number("ft_force_std", 0, Range::non_negative(1e3));
    ns.ft_torque_std = n.number("ft_torque_std", 0, Range::non_negative(1e2));
    ns.ft_force_bias = n.number("ft_force_bias", 0, Range::non_negative(1e3));
    ns.ft_torque_bias = n.number("ft_torque_bias", 0, Range::non_negative(1e2));
    ns.gyro_std = n.number("gyro_std", 0, Range::non_negative(10));
    ns.gyro_bias = n.number("gyro_bias", 0, Range::non_negative(10));
    ns.accel_std = n.number("accel_std", 0, Range::non_negative(100));
    ns.accel_bias = n.number("accel_bias", 0, Range::non_negative(100));
    ns.seed = static_cast<std::uint64_t>(n.has("seed") ? as_integer(n.get("seed"), n.key("seed"), 0, 9007199254740991LL) : 1);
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
  sc.object.mass = s.number("mass", sc.object.mass, Range::positive(kMaxMass));
  if (s.has("size")) sc.object.size = s.vec3("size", Range::positive(kMaxSize));
  sc.object.friction = s.number("friction", sc.object.friction, Range::positive(10));
  if (kind == ObjectKind::kTable) sc.object.table_height = s.number("height", sc.object.table_height, Range::positive(kMaxSize));
  sc.object.square_section = s.choice("section", "round", {"round", "square"}) == "square";
  if (s.has("handles")) {
    Section h(s.get("handles"), "object.handles");
    for (const auto& kv : h.node()) {
      const std::string name = kv.first.Scalar();
      Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
      t.translation() = h.vec3(name, Range::magnitude(kMaxSize));
      sc.object.handles[name] = t;
    }
  }
  if (s.has("position")) {
    sc.object_pose_given = true;
    sc.object_position = s.vec3("position", Range::magnitude(kMaxDistance));
  }
  if (s.has("rpy")) sc.object_rpy = s.vec3("rpy", Range::magnitude(kMaxAngle));
  if (s.has("stands")) {
    const YAML::Node n = s.get("stands");
    if (!n.IsSequence()) fail(n, "key 'object.stands': expected a list of {size, position}");
    for (const auto& e : n) {
      Section st(e, "object.stands[]");
      Stand sd;
      if (!st.has("size") || !st.has("position")) fail(e, "key 'object.stands[]': needs size and position");
      sd.size = st.vec3("size", Range::positive(kMaxSize));
      sd.position = st.vec3("position", Range::magnitude(kMaxDistance));
      st.finish();
      sc.stands.push_back(sd);
    }
  }
  if (s.has("grasp")) {
    Section g(s.get("grasp"), "object.grasp");
    const std::string type = g.choice("type", "hands", {"hands", "body", "none"});
    sc.grasp = type == "hands" ? GraspType::kHands : type == "body" ? GraspType::kBody : GraspType::kNone;
    // Body grasps hold by contact: hands only take part when listed (e.g. a steadying hand).
    sc.grasp_hands = sc.grasp == GraspType::kBody ? std::vector<std::string>{} : std::vector<std::string>{"right", "left"};
    if (g.has("hands")) {
      sc.grasp_hands.clear();
      const YAML::Node hands = g.get("hands");
      if (!hands.IsSequence()) fail(hands, "key 'object.grasp.hands': expected a list of right/left");
      for (const auto& h : hands) {
        const std::string v = as_enum(h, "object.grasp.hands", {"right", "left"});
        for (const auto& prev : sc.grasp_hands)
          if (prev == v) fail(h, "key 'object.grasp.hands': '" + v + "' listed twice");
        sc.grasp_hands.push_back(v);
      }
    }
    sc.grasp_time = g.number("time", 0.0, Range::non_negative(kMaxTime));
    sc.grasp_by_gripper = g.choice("by", "time", {"time", "gripper"}) == "gripper";
    sc.grasp_capture = g.number("capture_distance", sc.grasp_capture, Range::positive(1));
    sc.point_second_hand = g.choice("second_hand", "point", {"point", "weld"}) == "point";
    sc.point_first_hand = g.choice("first_hand", "weld", {"weld", "point"}) == "point";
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
  h.k_lin = s.number("stiffness", h.k_lin, Range::positive(kMaxGain));
  h.d_lin = s.number("damping", h.d_lin, Range::non_negative(kMaxGain));
  if (s.has("horizontal_stiffness")) h.k_horizontal = s.number("horizontal_stiffness", 0, Range::positive(kMaxGain));
  if (s.has("horizontal_damping")) h.d_horizontal = s.number("horizontal_damping", 0, Range::non_negative(kMaxGain));
  h.k_ang = s.number("angular_stiffness", h.k_ang, Range::non_negative(kMaxGain));
  h.d_ang = s.number("angular_damping", h.d_ang, Range::non_negative(kMaxGain));
  h.speed = s.number("speed", h.speed, Range::magnitude(5));
  if (s.has("heading")) {
    h.heading = s.vec3("heading", Range::magnitude(1e3));
    if (!(h.heading.norm() > 1e-9)) fail(s.get("heading"), "key 'human.heading': must not be the zero vector");
  }
  h.accel = s.number("accel", h.accel, Range::positive(100));
  h.start = s.number("start", h.start, Range::non_negative(kMaxTime));
  h.follower_damping = s.number("follower_damping", h.follower_damping, Range::positive(kMaxGain));
  if (s.has("cooperate")) {
    Section c(s.get("cooperate"), "human.cooperate");
    PartnerScript& p = sc.partner;
    p.enabled = true;
    p.grip_time = c.number("grip_time", p.grip_time, Range::magnitude(kMaxTime));
    p.grip_delay = c.number("grip_delay", p.grip_delay, Range::non_negative(kMaxTime));
    p.lift = c.number("lift", p.lift, Range::magnitude(kMaxSize));
    p.lift_speed = c.number("lift_speed", p.lift_speed, Range::positive(10));
    p.release_delay = c.number("release_delay", p.release_delay, Range::non_negative(kMaxTime));
    c.finish();
  }
  if (s.has("pauses")) {
    const YAML::Node p = s.get("pauses");
    if (!p.IsSequence()) fail(p, "key 'human.pauses': expected a list of [t0, t1]");
    for (const auto& e : p) {
      auto v = as_numbers(e, "human.pauses", 2, Range::non_negative(kMaxTime));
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
      seg.t0 = fs.number("t0", 0, Range::non_negative(kMaxTime));
      seg.t1 = fs.number("t1", 1e9, Range::non_negative(1e9));
      if (seg.t1 < seg.t0) fail(fs.get("t1"), "key 'human.forces[].t1': t1 < t0");
      if (!fs.has("force")) fail(e, "missing key 'human.forces[].force'");
      seg.force = fs.vec3("force", Range::magnitude(kMaxForce));
      seg.ramp = fs.number("ramp", seg.ramp, Range::non_negative(kMaxTime));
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
  if (s.has("name")) {
    sc.name = as_string(s.get("name"), "name");
    if (sc.name.empty() || sc.name.size() > 200) fail(s.get("name"), "key 'name': must be 1 to 200 characters");
  }
  if (s.has("description")) {
    sc.description = as_string(s.get("description"), "description");
    if (sc.description.empty() || sc.description.size() > kMaxDescription ||
        sc.description.find('\n') != std::string::npos)
      fail(s.get("description"), "key 'description': must be one line of 1 to " + std::to_string(kMaxDescription) + " characters");
  }
  if (!s.has("duration")) fail(root, "missing key 'duration'");
  sc.duration = s.number("duration", 10.0, Range::positive(kMaxDuration));
  if (s.has("robot")) {
    Section r(s.get("robot"), "robot");
    const std::string urdf = r.string("urdf", "default");
    sc.urdf = urdf == "default" ? "" : urdf;
    if (!sc.urdf.empty()) {
      std::string why;
      if (!hostio::check_input_file(sc.urdf, why)) fail(r.get("urdf"), "key 'robot.urdf': " + why);
    }
    if (r.has("posture")) sc.posture = joint_map(r.get("posture"), "robot.posture");
    if (r.has("position")) {
      auto v = as_numbers(r.get("position"), "robot.position", 2, Range::magnitude(kMaxDistance));
      sc.x = v[0];
      sc.y = v[1];
    }
    sc.yaw = r.number("yaw", 0, Range::magnitude(kMaxAngle));
    r.finish();
  }
  if (s.has("plant")) parse_plant(Section(s.get("plant"), "plant"), sc.plant);
  // Keys that only one controller kind reads: given to the other kind they would be ignored.
  std::vector<std::pair<std::string, YAML::Node>> firmware_only, posture_only;
  if (s.has("controller")) {
    Section c(s.get("controller"), "controller");
    const std::string kind = c.choice("kind", "firmware", {"firmware", "posture_hold"});
    sc.controller = kind == "posture_hold" ? ControllerKind::kPostureHold : ControllerKind::kFirmware;
    for (const char* k : {"modes", "ramp_time", "tuning"})
      if (c.has(k)) firmware_only.push_back({std::string("controller.") + k, c.get(k)});
    for (const char* k : {"target", "start", "ramp", "gravity_compensation"})
      if (c.has(k)) posture_only.push_back({std::string("controller.") + k, c.get(k)});
    if (c.has("modes")) parse_modes(c.get("modes"), sc);
    if (c.has("carry")) {
      if (c.has("modes")) fail(c.get("carry"), "'controller.carry' and 'controller.modes' exclude each other (the FSM owns the mode)");
      parse_carry(Section(c.get("carry"), "controller.carry"), sc);
    }
    sc.ramp_time = c.number("ramp_time", sc.ramp_time, Range::non_negative(60));
    if (c.has("tuning")) {
      Section t(c.get("tuning"), "controller.tuning");
      FirmwareTuning& f = sc.tuning;
      if (t.has("stabilizer")) f.stabilizer = t.boolean("stabilizer", true) ? 1 : 0;
      if (t.has("torque_feedforward")) f.torque_feedforward = t.boolean("torque_feedforward", true) ? 1 : 0;
      if (t.has("external_forces")) f.external_forces = t.boolean("external_forces", true) ? 1 : 0;
      f.dcm_gain = t.number("dcm_gain", f.dcm_gain, Range::non_negative(100));
      f.zmp_gain = t.number("zmp_gain", f.zmp_gain, Range::non_negative(10));
      f.attitude_gain = t.number("attitude_gain", f.attitude_gain, Range::non_negative(10));
      f.step_gain = t.number("step_gain", f.step_gain, Range::non_negative(10));
      f.offset_leak_time = t.number("offset_leak_time", f.offset_leak_time, Range::non_negative(kMaxDuration));
      f.com_stiffness = t.number("com_stiffness", f.com_stiffness, Range::non_negative(1e4));
      f.follower_damping = t.number("follower_damping", f.follower_damping, Range::positive(kMaxGain));
      f.follower_lateral_damping =
          t.number("follower_lateral_damping", f.follower_lateral_damping, Range::positive(kMaxGain));
      f.grasp_weight = t.number("grasp_weight", f.grasp_weight, Range::positive(1e6));
      f.grasp_stiffness = t.number("grasp_stiffness", f.grasp_stiffness, Range::non_negative(1e4));
      f.posture_weight = t.number("posture_weight", f.posture_weight, Range::positive(1e6));
      f.posture_stiffness = t.number("posture_stiffness", f.posture_stiffness, Range::non_negative(1e4));
      t.finish();
    }
    if (c.has("target")) sc.target_posture = joint_map(c.get("target"), "controller.target");
    sc.posture_start = c.number("start", sc.posture_start, Range::non_negative(kMaxTime));
    sc.posture_ramp = c.number("ramp", sc.posture_ramp, Range::positive(kMaxDuration));
    sc.gravity_compensation = c.boolean("gravity_compensation", sc.gravity_compensation);
    c.finish();
  }
  if (s.has("object")) parse_object(Section(s.get("object"), "object"), sc);
  if (s.has("human")) parse_human(Section(s.get("human"), "human"), sc);
  if (s.has("pushes")) parse_pushes(s.get("pushes"), sc);
  if (s.has("summary")) {
    firmware_only.push_back({"summary", s.get("summary")});
    Section m(s.get("summary"), "summary");
    if (m.has("baseline")) {
      const auto v = as_numbers(m.get("baseline"), "summary.baseline", 2, Range::non_negative(kMaxTime));
      if (!(v[1] > v[0])) fail(m.get("baseline"), "key 'summary.baseline': expected [t0, t1] with 0 <= t0 < t1");
      sc.baseline_t0 = v[0];
      sc.baseline_t1 = v[1];
    }
    m.finish();
  }
  if (s.has("guard")) {
    posture_only.push_back({"guard", s.get("guard")});
    Section g(s.get("guard"), "guard");
    sc.guard = g.boolean("enabled", sc.guard);
    // A NaN or huge margin would silently disable the guard (margin < NaN is never true).
    sc.guard_cop_margin = g.number("cop_margin", sc.guard_cop_margin, Range::closed(-0.1, 0.1));
    sc.guard_max_foot_slip = g.number("max_foot_slip", sc.guard_max_foot_slip, Range::positive(1));
    sc.guard_after = g.number("after", sc.guard_after, Range::non_negative(kMaxDuration));
    if (sc.guard && sc.guard_after >= sc.duration)
      fail(g.has("after") ? g.get("after") : g.node(),
           "key 'guard.after': the guard would never be armed (after >= duration " + hostio::format_number(sc.duration) +
               " s); set guard.enabled: false to run without it");
    g.finish();
  }
  if (s.has("log")) {
    Section l(s.get("log"), "log");
    sc.log_every_ticks = l.integer("every_ticks", 1, 1, 1000000);
    l.finish();
  }
  s.finish();
  const bool firmware = sc.controller == ControllerKind::kFirmware;
  for (const auto& [key, node] : firmware ? posture_only : firmware_only)
    fail(node, "key '" + key + "': only read with controller.kind " + (firmware ? "posture_hold" : "firmware") +
                   " (this scenario runs " + (firmware ? "firmware" : "posture_hold") + ")");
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

namespace {

// An overlay's keys merged into its base: mappings key by key, any other value (a number, a list
// such as human.pauses) replaced whole. The base's name and description are dropped: a variant
// names and describes itself (else it would be listed as its base).
YAML::Node merge_overlay(const YAML::Node& base, const YAML::Node& over, const std::string& path) {
  if (!base.IsMap() || !over.IsMap()) return over;
  check_keys(over, path);
  YAML::Node out(YAML::NodeType::Map);
  for (const auto& kv : base) {
    const std::string k = kv.first.Scalar();
    if (path.empty() && (k == "name" || k == "description")) continue;
    if (!over[k]) out.force_insert(kv.first, kv.second);
  }
  for (const auto& kv : over) {
    const std::string k = kv.first.Scalar();
    if (path.empty() && k == "base") continue;
    const YAML::Node b = base[k];
    out.force_insert(kv.first, b ? merge_overlay(b, kv.second, path.empty() ? k : path + "." + k) : kv.second);
  }
  return out;
}

// Parses `text`; `root` is the document after resolving its base chain (depth = overlays above).
bool parse_at(const std::string& text, const std::string& source, int depth, YAML::Node& root, Scenario& out,
              std::string& error) {
  out = Scenario{};
  out.source = source;
  auto slash = source.find_last_of('/');
  out.name = source.substr(slash == std::string::npos ? 0 : slash + 1);
  try {
    if (text.find('\0') != std::string::npos) throw ParseError{"not a text file (contains NUL bytes)", 1};
    root = YAML::Load(text);
    if (!root || root.IsNull()) throw ParseError{"empty scenario (no keys; 'duration' is required)", 1};
    if (root.IsMap() && root["base"]) {
      const YAML::Node b = root["base"];
      const std::string file = as_string(b, "base");
      if (file.empty()) fail(b, "key 'base': empty file name");
      if (depth >= kMaxBaseDepth)
        fail(b, "key 'base': more than " + std::to_string(kMaxBaseDepth) + " levels of bases (a cycle?)");
      // Relative to the overlay's folder, so a variant names its base as it sits beside it.
      const std::string path = file[0] == '/' || slash == std::string::npos ? file : source.substr(0, slash + 1) + file;
      std::string base_text, why;
      YAML::Node base_root;
      Scenario base_sc;
      // The base is checked on its own first: its errors name its file and line.
      if (!hostio::read_text_file(path, base_text, why, kMaxScenarioBytes) ||
          !parse_at(base_text, path, depth + 1, base_root, base_sc, why))
        fail(b, "key 'base': " + why);
      root = merge_overlay(base_root, root, "");
      out.base = path;
    }
    parse_root(root, out);
  } catch (const ParseError& e) {
    error = source + ":" + std::to_string(e.line) + ": " + e.message;
    return false;
  } catch (const YAML::Exception& e) {
    error = source + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg;
    return false;
  } catch (const std::exception& e) {  // e.g. std::bad_alloc
    error = source + ": cannot parse: " + e.what();
    return false;
  }
  return true;
}

}  // namespace

bool parse_scenario(const std::string& text, const std::string& source, Scenario& out, std::string& error) {
  YAML::Node root;
  return parse_at(text, source, 0, root, out, error);
}

bool check_scenario(const Scenario& sc, std::string& error) {
  std::string why;
  if (!hostio::check_number(sc.duration, Range::positive(kMaxDuration), why)) {
    error = sc.source + ": duration: " + why;
    return false;
  }
  if (sc.controller == ControllerKind::kPostureHold && sc.guard && sc.guard_after >= sc.duration) {
    error = sc.source + ": guard.after " + hostio::format_number(sc.guard_after) + " s >= duration " +
            hostio::format_number(sc.duration) + " s: the tip-over guard would never be armed";
    return false;
  }
  return true;
}

bool load_scenario(const std::string& path, Scenario& out, std::string& error) {
  std::string text;
  if (!hostio::read_text_file(path, text, error, kMaxScenarioBytes)) return false;
  return parse_scenario(text, path, out, error);
}

}  // namespace cocarry::sim

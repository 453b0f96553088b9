// cocarry-model: the run-time path. Loads a URDF (and optionally the YAML robot description)
// through the compiler's front end, builds a Model with run-time counts and runs the same
// algorithm templates as the firmware.
//   cocarry-model info --urdf F [--robot Y] [--repair-inertia]
//   cocarry-model dynamics --urdf F [--robot Y] [--repair-inertia] --state S.json
// S.json: {"q": [nq numbers], "v": [nv numbers]} (v optional, zero by default).
// Output: JSON on stdout. Exit status (docs/model.md "cocarry-model"): 0 ok, 1 invalid robot,
// state or a non-finite result (one message on stderr), 2 usage (the message names the option).
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "fw/model/algorithms.hpp"
#include "toolchain/common/host_io.hpp"
#include "toolchain/modelc/robot_description.hpp"
#include "toolchain/modelc/runtime_tables.hpp"

namespace {

using namespace cocarry;
constexpr int kMaxBodies = 128;
constexpr int kMaxFrames = 512;
using RuntimeModel = model::Model<double, kMaxBodies, kMaxFrames>;
using RuntimeData = model::Data<double, kMaxBodies, kMaxFrames>;

constexpr int kExitOk = 0, kExitInvalid = 1, kExitUsage = 2;

void print_usage(FILE* f) {
  std::fprintf(f,
               "usage: cocarry-model info --urdf F [--robot Y] [--repair-inertia]\n"
               "       cocarry-model dynamics --urdf F [--robot Y] [--repair-inertia] --state S.json\n"
               "exit status: 0 ok, 1 invalid robot, state or non-finite result, 2 bad usage\n");
}

int usage_error(const std::string& message) {
  std::fprintf(stderr, "cocarry-model: %s\n", message.c_str());
  print_usage(stderr);
  return kExitUsage;
}

std::string num(double x) {
  if (!std::isfinite(x)) return "null";  // JSON has no infinity (unlimited joints)
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string str(const std::string& s) { return hostio::json_string(s); }

template <typename V>
std::string vec(const V& v, int n) {
  std::string s = "[";
  for (int i = 0; i < n; ++i) s += (i ? ", " : "") + num(v[i]);
  return s + "]";
}

const char* kind_name(modelc::FrameKind k) {
  switch (k) {
    case modelc::FrameKind::kLink: return "link";
    case modelc::FrameKind::kForceSensor: return "force_sensor";
    case modelc::FrameKind::kImu: return "imu";
    case modelc::FrameKind::kFoot: return "foot";
    case modelc::FrameKind::kHand: return "hand";
    case modelc::FrameKind::kGrasp: return "grasp";
    case modelc::FrameKind::kOther: return "other";
  }
  return "other";
}

void print_info(const modelc::RobotDescription& d) {
  std::printf("{\n  \"robot\": %s,\n  \"urdf\": %s,\n", str(d.name).c_str(), str(d.urdf_file).c_str());
  std::printf("  \"nq\": %d,\n  \"nv\": %d,\n  \"njoints\": %d,\n  \"mass\": %s,\n", d.nq(), d.nv(), d.njoints(),
              num(d.total_mass()).c_str());
  std::printf(
      "  \"configuration\": {\n"
      "    \"q\": [\"base position x y z (world) [m]\", \"base quaternion x y z w (world_R_base)\", \"joint positions in model order [rad|m]\"],\n"
      "    \"v\": [\"base linear velocity (base frame) [m/s]\", \"base angular velocity (base frame) [rad/s]\", \"joint velocities in model order\"],\n"
      "    \"base_link\": %s,\n    \"base_position_index\": 0,\n    \"base_quaternion_index\": 3,\n"
      "    \"base_quaternion_order\": \"xyzw\",\n    \"first_joint_q_index\": 7,\n    \"first_joint_v_index\": 6\n  },\n",
      str(d.bodies[0].link).c_str());
  std::printf("  \"joints\": [\n");
  for (int j = 0; j < d.njoints(); ++j) {
    const modelc::Body& b = d.bodies[static_cast<size_t>(j + 1)];
    std::printf("    {\"name\": %s, \"link\": %s, \"parent_link\": %s, \"type\": %s, \"q_index\": %d, \"v_index\": %d, "
                "\"lower\": %s, \"upper\": %s, \"velocity\": %s, \"effort\": %s}%s\n",
                str(b.joint).c_str(), str(b.link).c_str(), str(d.bodies[static_cast<size_t>(b.parent)].link).c_str(),
                b.kind == modelc::JointKind::kPrismatic ? "\"prismatic\"" : "\"revolute\"", 7 + j, 6 + j,
                num(b.lower).c_str(), num(b.upper).c_str(), num(b.velocity).c_str(), num(b.effort).c_str(),
                j + 1 < d.njoints() ? "," : "");
  }
  std::printf("  ],\n  \"frames\": [\n");
  for (size_t f = 0; f < d.frames.size(); ++f) {
    const modelc::Frame& fr = d.frames[f];
    std::printf("    {\"name\": %s, \"kind\": \"%s\", \"body_link\": %s}%s\n", str(fr.name).c_str(), kind_name(fr.kind),
                str(d.bodies[static_cast<size_t>(fr.body)].link).c_str(), f + 1 < d.frames.size() ? "," : "");
  }
  std::printf("  ],\n  \"locked_joints\": [");
  for (size_t i = 0; i < d.locked_joints.size(); ++i) std::printf("%s%s", i ? ", " : "", str(d.locked_joints[i]).c_str());
  std::printf("],\n  \"repairs\": [");
  for (size_t i = 0; i < d.repairs.size(); ++i) std::printf("%s%s", i ? ", " : "", str(d.repairs[i]).c_str());
  std::printf("]\n}\n");
}

bool read_vector(const YAML::Node& n, int size, RuntimeModel::ConfigVector& out, std::string& error, const char* key) {
  if (!n || !n.IsSequence() || static_cast<int>(n.size()) != size) {
    error = std::string("'") + key + "' must be a list of " + std::to_string(size) + " numbers";
    return false;
  }
  for (int i = 0; i < size; ++i) {
    const YAML::Node e = n[static_cast<size_t>(i)];
    std::string why;
    double v = 0;
    if (!e.IsScalar() || !hostio::parse_number(e.Scalar(), hostio::Range::any(), v, why)) {
      error = std::string(key) + "[" + std::to_string(i) + "]: " + (e.IsScalar() ? why : "expected a number");
      return false;
    }
    out[i] = v;
  }
  return true;
}


int run_dynamics(const modelc::RobotDescription& d, const std::string& state_file) {
  modelc::RuntimeTables t;
  modelc::make_tables(d, t);
  static RuntimeModel m;  // large: static storage
  static RuntimeData data;
  const Status s = model::build_model(t.tables, m);
  if (s != Status::kOk) {
    std::fprintf(stderr, "cocarry-model: cannot build the model: %s (capacity %d bodies, %d frames)\n", to_string(s),
                 kMaxBodies, kMaxFrames);
    return 1;
  }
  RuntimeModel::ConfigVector q = RuntimeModel::ConfigVector::Zero();
  RuntimeModel::ConfigVector vbuf = RuntimeModel::ConfigVector::Zero();
  std::string error;
  std::string text;
  if (!hostio::read_text_file(state_file, text, error, std::size_t{1} << 20)) {
    std::fprintf(stderr, "cocarry-model: --state %s\n", error.c_str());
    return kExitInvalid;
  }
  try {
    const YAML::Node root = YAML::Load(text);  // JSON is YAML
    if (!root.IsMap()) throw std::runtime_error("expected an object {\"q\": [...], \"v\": [...]}");
    for (const auto& kv : root)
      if (!kv.first.IsScalar() || (kv.first.Scalar() != "q" && kv.first.Scalar() != "v"))
        throw std::runtime_error("unknown key (expected q and v)");
    if (!read_vector(root["q"], m.nq, q, error, "q")) throw std::runtime_error(error);
    if (root["v"] && !read_vector(root["v"], m.nv, vbuf, error, "v")) throw std::runtime_error(error);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cocarry-model: %s: %s\n", state_file.c_str(), e.what());
    return 1;
  }
  RuntimeModel::TangentVector v = RuntimeModel::TangentVector::Zero();
  v.head(m.nv) = vbuf.head(m.nv);
  if (model::check_state(m, q, v) != Status::kOk) {
    std::fprintf(stderr, "cocarry-model: %s: non-finite value or base quaternion not of unit norm\n", state_file.c_str());
    return 1;
  }
  const int nv = m.nv;
  model::center_of_mass(m, data, q, v);
  const Eigen::Vector3d com = data.com, vcom = data.vcom;
  const Eigen::MatrixXd M = model::crba(m, data, q).topLeftCorner(nv, nv);
  const Eigen::VectorXd nle = model::nonlinear_effects(m, data, q, v).head(nv);
  const Eigen::VectorXd g = model::gravity_torques(m, data, q).head(nv);
  model::forward_kinematics(m, data, q);
  model::update_frame_placements(m, data);
  bool finite = com.allFinite() && vcom.allFinite() && M.allFinite() && nle.allFinite() && g.allFinite();
  for (int f = 0; f < m.nframes; ++f) finite = finite && data.opf[f].allFinite() && data.oRf[f].allFinite();
  if (!finite) {
    std::fprintf(stderr, "cocarry-model: %s: the state gives non-finite dynamics (values too large?)\n", state_file.c_str());
    return kExitInvalid;
  }
  std::printf("{\n  \"robot\": %s,\n  \"nq\": %d,\n  \"nv\": %d,\n  \"mass\": %s,\n  \"com\": %s,\n  \"com_velocity\": %s,\n",
              str(d.name).c_str(), m.nq, nv, num(data.mass).c_str(), vec(com, 3).c_str(), vec(vcom, 3).c_str());
  std::printf("  \"M\": [\n");
  for (int i = 0; i < nv; ++i) std::printf("    %s%s\n", vec(M.row(i), nv).c_str(), i + 1 < nv ? "," : "");
  std::printf("  ],\n  \"nle\": %s,\n  \"gravity\": %s,\n  \"frames\": {\n", vec(nle, nv).c_str(), vec(g, nv).c_str());
  for (int f = 0; f < m.nframes; ++f) {
    const Eigen::Quaterniond qf(data.oRf[f]);
    const Eigen::Vector4d xyzw(qf.x(), qf.y(), qf.z(), qf.w());
    std::printf("    %s: {\"position\": %s, \"quaternion_xyzw\": %s}%s\n", str(d.frames[static_cast<size_t>(f)].name).c_str(),
                vec(data.opf[f], 3).c_str(), vec(xyzw, 4).c_str(), f + 1 < m.nframes ? "," : "");
  }
  std::printf("  }\n}\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  hostio::Options o(argc, argv, 1);
  std::string command, urdf, yaml, state, a;
  if (!o.next(command)) return usage_error("missing command (info or dynamics)");
  if (command == "--help" || command == "-h") {
    print_usage(stdout);
    return kExitOk;
  }
  if (command != "info" && command != "dynamics") return usage_error("unknown command '" + command + "' (info or dynamics)");
  modelc::LoadOptions options;
  while (o.next(a)) {
    if (a == "--urdf") {
      if (!o.value(a, urdf)) return usage_error(o.error());
    } else if (a == "--robot") {
      if (!o.value(a, yaml)) return usage_error(o.error());
    } else if (a == "--state") {
      if (!o.value(a, state)) return usage_error(o.error());
    } else if (a == "--repair-inertia") {
      options.repair_inertia = true;
    } else {
      o.unknown(a);
      return usage_error(o.error());
    }
  }
  if (urdf.empty() && yaml.empty()) return usage_error("needs --urdf F or --robot Y");
  if (command == "dynamics" && state.empty()) return usage_error("dynamics needs --state S.json");
  if (command == "info" && !state.empty()) return usage_error("--state is only read by dynamics");
  modelc::RobotDescription d;
  modelc::LoadResult r;
  try {
    r = urdf.empty() ? modelc::load_robot(yaml, d, options) : modelc::load_urdf(urdf, yaml, d, options);
  } catch (const std::exception& e) {  // a library exception the front end did not expect
    r.ok = false;
    r.error = (urdf.empty() ? yaml : urdf) + ": cannot load: " + e.what();
  }
  if (!r.ok) {
    std::fprintf(stderr, "cocarry-model: error: %s\n", r.error.c_str());
    return kExitInvalid;
  }
  if (command == "info") {
    print_info(d);
    return kExitOk;
  }
  return run_dynamics(d, state);
}

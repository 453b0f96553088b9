// The run's animation frames (frames.csv, skeleton.json; docs/sim.md "Animation"): the plant's
// ground truth at a decimated rate, enough for plot_run.py to draw the robot as a stick figure
// (every body's joint origin, palms, sole ends), the object (pose + geometry) and the partner's hand.
#include <cmath>
#include <sstream>

#include "sim/runner/palm.hpp"
#include "sim/runner/runner.hpp"
#include "toolchain/common/host_io.hpp"

namespace cocarry::sim {
namespace {

void push(std::vector<double>& r, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) r.push_back(v(i));
}

void xyz(std::vector<std::string>& c, const std::string& name) {
  for (const char* a : {"_x", "_y", "_z"}) c.push_back(name + a);
}

std::string vec_json(const Eigen::Vector3d& v) {
  return "[" + hostio::json_number(v.x(), "%.6g") + ", " + hostio::json_number(v.y(), "%.6g") + ", " +
         hostio::json_number(v.z(), "%.6g") + "]";
}

}  // namespace

void Runner::frame_columns(RunLog& log) const {
  std::vector<std::string> c = {"t", "fsm_state"};
  for (std::size_t i = 0; i < desc_.bodies.size(); ++i) xyz(c, "b" + std::to_string(i));
  for (const char* s : {"rpalm", "lpalm", "rsole_heel", "rsole_toe", "lsole_heel", "lsole_toe", "obj", "hand"}) xyz(c, s);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c.push_back("obj_r" + std::to_string(i) + std::to_string(j));
  log.set_columns(std::move(c));
}

void Runner::frame_row(RunLog& log) const {
  const Plant& p = *plant_;
  std::vector<double> r;
  r.reserve(log.columns().size());
  r.push_back(p.time());
  r.push_back(static_cast<double>(fsm_state_));
  for (std::size_t i = 0; i < desc_.bodies.size(); ++i) push(r, p.robot().body_pose(static_cast<int>(i)).translation());
  for (bool right : {true, false}) push(r, (p.frame_pose(right ? "rhsensor" : "lhsensor") * palm_offset(right)).translation());
  // Soles: heel and toe ends of each sole rectangle's centre line (the right foot first).
  const auto& feet = p.settings().build.feet;
  for (const char* side : {"R", "L"}) {
    const FootBox* foot = nullptr;
    for (const auto& f : feet)
      if (f.body.rfind(side, 0) == 0) foot = &f;
    for (double s : {-0.5, 0.5}) {
      const FrameDesc* fr = foot ? p.description().frame(foot->body) : nullptr;
      if (!fr) {
        push(r, Eigen::Vector3d::Constant(NAN));
        continue;
      }
      push(r, p.robot().body_pose(fr->body) * fr->pose * (foot->sole_center + Eigen::Vector3d(s * foot->size.x(), 0, 0)));
    }
  }
  Eigen::Isometry3d obj = Eigen::Isometry3d::Identity();
  obj.translation().setConstant(NAN);
  if (object_) obj = object_->pose();
  push(r, obj.translation());
  // The partner's hand; a carrying-FSM partner not holding yet (or any more) waits at its handle.
  Eigen::Vector3d hand = Eigen::Vector3d::Constant(NAN);
  if (human_) {
    const bool holding = !sc_.partner.enabled || partner_gripping_;
    hand = holding || !object_ ? Eigen::Vector3d(human_->hand().translation())
                               : Eigen::Vector3d(object_->handle_pose(sc_.human_handle).translation());
  }
  push(r, hand);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.push_back(obj.linear()(i, j));
  log.add_row(std::move(r));
}

std::string Runner::skeleton_json(int every_ticks) const {
  std::ostringstream o;
  o << "{\n  \"scenario\": " << hostio::json_string(sc_.name) << ",\n  \"frame_period_s\": "
    << hostio::json_number(every_ticks * hal::kFramePeriod.seconds(), "%.6g") << ",\n  \"bodies\": [";
  for (std::size_t i = 0; i < desc_.bodies.size(); ++i)
    o << (i ? ", " : "") << "{\"name\": " << hostio::json_string(desc_.bodies[i].name) << ", \"parent\": " << desc_.bodies[i].parent
      << "}";
  o << "],\n  \"object\": ";
  if (object_) {
    const ObjectSpec& s = object_->spec();
    o << "{\"kind\": " << hostio::json_string(to_string(s.kind)) << ", \"size\": " << vec_json(s.size)
      << ", \"half_extents\": " << vec_json(bounding_half_extents(s)) << ", \"table_height\": "
      << hostio::json_number(s.table_height, "%.6g") << "}";
  } else {
    o << "null";
  }
  o << ",\n  \"stands\": [";
  for (std::size_t i = 0; i < sc_.stands.size(); ++i)
    o << (i ? ", " : "") << "{\"size\": " << vec_json(sc_.stands[i].size) << ", \"position\": " << vec_json(sc_.stands[i].position)
      << "}";
  o << "],\n  \"partner\": " << (human_ ? "true" : "false") << "\n}\n";
  return o.str();
}

}  // namespace cocarry::sim

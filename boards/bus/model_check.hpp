#pragma once
// Where a board's tables meet the robot model's: constexpr checks that a board table (joint map)
// and a target (sensor map) agree with a model's tables (fw/model/model_tables.hpp, the plain
// tables the model compiler generates). Used in static_asserts where a board is paired with its
// model (boards/sil/target_config.hpp) and in tests (tests/boards/test_target_config.cpp).
#include "boards/hal/target.hpp"
#include "boards/bus/spec.hpp"
#include "fw/model/model_tables.hpp"

namespace cocarry::bus {

/// Model joint i is body i + 1 (body 0 is the floating base).
constexpr const model::BodyRecord& model_joint(const model::RobotTables& m, int model_index) {
  return m.bodies[model_index + 1];
}

/// Joint map: the model has exactly the board's model joints, and every bus joint with a model
/// index names that model joint and carries its limits (within tol [rad]).
constexpr bool joints_match_model(const BoardSpec& b, const model::RobotTables& m, double tol) {
  if (m.nbodies != b.n_model_joints + 1 || m.bodies[0].type != model::JointType::kFreeFlyer) return false;
  for (std::uint16_t i = 0; i < b.n_joints; ++i) {
    const JointSpec& j = b.joints[i];
    if (j.model_index == kHeldByBoard) continue;
    const model::BodyRecord& body = model_joint(m, j.model_index);
    const double dl = j.lower - body.lower, du = j.upper - body.upper;
    if (!model::names_equal(j.name, body.joint) || dl > tol || -dl > tol || du > tol || -du > tol) return false;
  }
  return true;
}

/// The side a model joint name is on: "L_..." left, "R_..." right; false if neither.
constexpr bool joint_side(const char* joint, hal::Side& side) {
  if (joint[0] == '\0' || joint[1] != '_') return false;
  if (joint[0] == 'L') side = hal::Side::kLeft;
  else if (joint[0] == 'R') side = hal::Side::kRight;
  else return false;
  return true;
}

/// Sensor map: each F/T slot's model frame exists, is a force sensor, and sits on a body of the
/// slot's side (its joint is "L_..." for a left slot, "R_..." for a right one).
constexpr bool sensors_match_model(const hal::TargetConfig& t, const model::RobotTables& m) {
  for (int k = 0; k < hal::kNumForceSensors; ++k) {
    const int f = model::find_frame(m, t.ft_frame[k]);
    if (f < 0 || m.frames[f].kind != model::FrameKind::kForceSensor) return false;
    hal::Side side = hal::Side::kLeft;
    if (!joint_side(m.bodies[m.frames[f].body].joint, side)) return false;
    if (side != hal::side_of(static_cast<hal::ForceSensor>(k))) return false;
  }
  return true;
}

}  // namespace cocarry::bus

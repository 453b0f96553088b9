// The firmware's compile-time robot (default JVRC-1): sizes as constants, the generated constexpr
// tables, and Model/Data types with exact capacities.
//
//   #include "fw/model/robot.hpp"
//   static cocarry::model::RobotModel<double> model;   // build_robot_model(model) once at init
//   static cocarry::model::RobotData<double> data;
//   constexpr int kRightFoot = cocarry::model::robot::frames::kRightFoot;   // or
//   constexpr int kLeftFoot = cocarry::model::find_frame(cocarry::model::robot::kTables, "LeftFoot");
//
// The generated header (${PROJECT_BINARY_DIR}/generated/cocarry/model/<robot>_model.hpp) is
// produced at build time by cocarry-modelc from toolchain/robots/<robot>.yaml.
#pragma once

#include "fw/model/algorithms.hpp"
#include "fw/model/data.hpp"
#include "fw/model/model.hpp"

#ifndef COCARRY_MODEL_ROBOT_HEADER
#define COCARRY_MODEL_ROBOT_HEADER "cocarry/model/jvrc1_model.hpp"
#define COCARRY_MODEL_ROBOT_NS jvrc1
#endif
#include COCARRY_MODEL_ROBOT_HEADER

namespace cocarry::model {

namespace robot = COCARRY_MODEL_ROBOT_NS;

inline constexpr int kNjoints = robot::kNjoints;  ///< 32 for JVRC-1
inline constexpr int kNbodies = robot::kNbodies;  ///< kNjoints + 1 (floating base)
inline constexpr int kNq = robot::kNq;            ///< 7 + kNjoints
inline constexpr int kNv = robot::kNv;            ///< 6 + kNjoints
inline constexpr int kNframes = robot::kNframes;
inline constexpr int kNsurfaces = robot::kNsurfaces;

template <typename S>
using RobotModel = Model<S, kNbodies, kNframes>;
template <typename S>
using RobotData = Data<S, kNbodies, kNframes>;

static_assert(RobotModel<double>::kMaxNq == kNq && RobotModel<double>::kMaxNv == kNv,
              "the firmware robot's capacities are exact");

/// Fills the firmware robot's model from its generated tables (once, at initialisation).
template <typename S>
[[nodiscard]] Status build_robot_model(RobotModel<S>& model) {
  return build_model(robot::kTables, model);
}

}  // namespace cocarry::model

// RobotDescription -> the plain tables of fw/model/model_tables.hpp, at run time. The generator
// prints exactly these records as constexpr C++; cocarry-model and the tests build a Model from
// them directly, so the compile-time and run-time paths share one conversion.
#pragma once

#include <vector>

#include "fw/model/model_tables.hpp"
#include "toolchain/modelc/robot_description.hpp"

namespace cocarry::modelc {

/// Owns the records; names point into the RobotDescription, which must outlive it.
struct RuntimeTables {
  std::vector<model::BodyRecord> bodies;
  std::vector<model::FrameRecord> frames;
  std::vector<model::SurfaceRecord> surfaces;
  std::vector<model::CornerRecord> corners;
  model::RobotTables tables{};
};

/// Fills `out` (tables.* point into out's vectors: do not copy `out` afterwards).
void make_tables(const RobotDescription& d, RuntimeTables& out);

model::FrameKind to_model_kind(FrameKind k);

}  // namespace cocarry::modelc

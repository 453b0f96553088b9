// Structural pre-scan of a URDF with TinyXML, before urdfdom: names the joint or link and the rule
// for the errors urdfdom only logs (loops, unsupported joint types, non-finite numbers), and keeps
// the file's own link and joint order (urdfdom's maps are alphabetical).
#pragma once

#include <string>
#include <vector>

#include "toolchain/modelc/robot_description.hpp"

namespace cocarry::modelc {

struct PrescanResult {
  std::string root;                                   ///< the one link without a parent joint
  std::vector<std::string> link_order;                ///< links in file order
  std::vector<std::string> joint_order;               ///< joints in file order
  std::vector<std::string> topological_moving_joints; ///< moving joints, depth-first from the root, file order among siblings
};

LoadResult prescan_urdf(const std::string& file, PrescanResult& out);

}  // namespace cocarry::modelc

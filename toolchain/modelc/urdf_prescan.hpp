// Structural pre-scan of a URDF with TinyXML, before urdfdom: names the joint or link and the rule
// for the errors urdfdom only logs (loops, unsupported joint types, non-finite numbers), and keeps
// the file's own link and joint order (urdfdom's maps are alphabetical).
#pragma once

#include <cstddef>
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

/// Largest URDF / rsdf read (JVRC-1's URDF is 44 kB) and deepest element nesting accepted: TinyXML
/// and urdfdom parse recursively, so a deeply nested file would overflow the stack.
inline constexpr std::size_t kMaxUrdfBytes = std::size_t{8} << 20;
inline constexpr int kMaxXmlDepth = 64;

/// Reads an XML file for the front end: a regular file of at most kMaxUrdfBytes, text (no NUL),
/// nested at most kMaxXmlDepth deep. On failure returns the error (rule "urdf-parse" or `rule`).
LoadResult read_xml_file(const std::string& file, std::string& text, const std::string& rule = "urdf-parse");

/// Pre-scans the URDF text read from `file` (messages name `file`).
LoadResult prescan_urdf_text(const std::string& file, const std::string& text, PrescanResult& out);
/// read_xml_file + prescan_urdf_text.
LoadResult prescan_urdf(const std::string& file, PrescanResult& out);

}  // namespace cocarry::modelc

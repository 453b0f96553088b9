#include "toolchain/modelc/urdf_prescan.hpp"

#include <tinyxml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "toolchain/common/host_io.hpp"

namespace cocarry::modelc {
namespace {

LoadResult fail(const std::string& file, const std::string& what, const std::string& rule, const std::string& detail) {
  LoadResult r;
  r.rule = rule;
  r.error = file + ": " + what + ": rule " + rule + ": " + detail;
  return r;
}

/// Every whitespace-separated number of the attribute is finite (absent attribute: true).
bool finite_attribute(const TiXmlElement* e, const char* attr, std::string& bad) {
  if (e == nullptr || e->Attribute(attr) == nullptr) return true;
  std::istringstream s(e->Attribute(attr));
  std::string tok;
  while (s >> tok) {
    char* end = nullptr;
    const double x = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || !std::isfinite(x)) {
      bad = std::string(e->Value()) + " " + attr + "=\"" + e->Attribute(attr) + "\"";
      return false;
    }
  }
  return true;
}

bool finite_element(const TiXmlElement* e, std::initializer_list<const char*> attrs, std::string& bad) {
  for (const char* a : attrs)
    if (!finite_attribute(e, a, bad)) return false;
  return true;
}

/// Deepest element nesting of an XML text, by a conservative scan of '<' (comments and CDATA
/// skipped; a '<' inside an attribute value can only make the estimate larger).
int xml_depth(const std::string& t) {
  int depth = 0, max_depth = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] != '<') continue;
    if (t.compare(i, 4, "<!--") == 0) {
      const std::size_t e = t.find("-->", i + 4);
      if (e == std::string::npos) break;
      i = e + 2;
      continue;
    }
    if (t.compare(i, 9, "<![CDATA[") == 0) {
      const std::size_t e = t.find("]]>", i + 9);
      if (e == std::string::npos) break;
      i = e + 2;
      continue;
    }
    if (i + 1 < t.size() && (t[i + 1] == '?' || t[i + 1] == '!')) continue;
    if (i + 1 < t.size() && t[i + 1] == '/') {
      --depth;
      continue;
    }
    const std::size_t close = t.find('>', i);
    const bool empty_element = close != std::string::npos && close > i && t[close - 1] == '/';
    if (!empty_element) max_depth = std::max(max_depth, ++depth);
    else max_depth = std::max(max_depth, depth + 1);
  }
  return max_depth;
}

}  // namespace

LoadResult read_xml_file(const std::string& file, std::string& text, const std::string& rule) {
  std::string error;
  if (!hostio::read_text_file(file, text, error, kMaxUrdfBytes)) {
    if (error.rfind(file + ": ", 0) == 0) error.erase(0, file.size() + 2);  // the message names the file once
    return fail(file, "file", rule, error);
  }
  if (text.find('\0') != std::string::npos) return fail(file, "file", rule, "not a text file (contains NUL bytes)");
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return fail(file, "file", rule, "empty file");
  if (text[first] != '<' && text.compare(first, 3, "\xEF\xBB\xBF") != 0)
    return fail(file, "file", rule, "not XML (does not start with '<')");
  if (xml_depth(text) > kMaxXmlDepth)
    return fail(file, "file", rule, "elements nested deeper than " + std::to_string(kMaxXmlDepth) + " levels");
  return LoadResult{true, "", ""};
}

LoadResult prescan_urdf(const std::string& file, PrescanResult& out) {
  std::string text;
  const LoadResult r = read_xml_file(file, text);
  if (!r.ok) return r;
  return prescan_urdf_text(file, text, out);
}

LoadResult prescan_urdf_text(const std::string& file, const std::string& text, PrescanResult& out) {
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  if (doc.Error()) return fail(file, "file", "urdf-parse", std::string("cannot parse XML: ") + doc.ErrorDesc());
  const TiXmlElement* robot = doc.RootElement();
  if (robot == nullptr || std::string(robot->Value()) != "robot") return fail(file, "file", "urdf-parse", "no <robot> element");
  PrescanResult pre;
  std::set<std::string> links;
  for (const TiXmlElement* l = robot->FirstChildElement("link"); l != nullptr; l = l->NextSiblingElement("link")) {
    const char* name = l->Attribute("name");
    if (name == nullptr) return fail(file, "link", "urdf-parse", "link without a name");
    const std::string what = std::string("link '") + name + "'";
    if (!links.insert(name).second) return fail(file, what, "duplicate-name", "link defined twice");
    pre.link_order.push_back(name);
    const TiXmlElement* in = l->FirstChildElement("inertial");
    if (in != nullptr) {
      std::string bad;
      if (!finite_element(in->FirstChildElement("origin"), {"xyz", "rpy"}, bad) ||
          !finite_element(in->FirstChildElement("mass"), {"value"}, bad) ||
          !finite_element(in->FirstChildElement("inertia"), {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}, bad))
        return fail(file, what, "non-finite", "not a finite number: " + bad);
      if (in->FirstChildElement("mass") == nullptr || in->FirstChildElement("inertia") == nullptr)
        return fail(file, what, "moving-link-inertia", "<inertial> needs <mass> and <inertia>");
    }
  }
  if (pre.link_order.empty()) return fail(file, "file", "urdf-parse", "the robot has no <link>");
  std::map<std::string, std::string> parent_of;             // child link -> joint
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> children;  // link -> (joint, child)
  std::map<std::string, bool> moving;
  std::set<std::string> joints;
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j != nullptr; j = j->NextSiblingElement("joint")) {
    const char* name = j->Attribute("name");
    if (name == nullptr) return fail(file, "joint", "urdf-parse", "joint without a name");
    const std::string what = std::string("joint '") + name + "'";
    if (!joints.insert(name).second) return fail(file, what, "duplicate-name", "joint defined twice");
    const std::string type = j->Attribute("type") ? j->Attribute("type") : "";
    if (type != "revolute" && type != "continuous" && type != "prismatic" && type != "fixed")
      return fail(file, what, "joint-type-unsupported",
                  "type '" + type + "' is not supported (revolute, continuous, prismatic, fixed)");
    std::string bad;
    if (!finite_element(j->FirstChildElement("origin"), {"xyz", "rpy"}, bad) ||
        !finite_element(j->FirstChildElement("axis"), {"xyz"}, bad) ||
        !finite_element(j->FirstChildElement("limit"), {"lower", "upper", "effort", "velocity"}, bad))
      return fail(file, what, "non-finite", "not a finite number: " + bad);
    const TiXmlElement* pe = j->FirstChildElement("parent");
    const TiXmlElement* ce = j->FirstChildElement("child");
    if (pe == nullptr || ce == nullptr || pe->Attribute("link") == nullptr || ce->Attribute("link") == nullptr)
      return fail(file, what, "urdf-parse", "needs <parent link> and <child link>");
    const std::string parent = pe->Attribute("link"), child = ce->Attribute("link");
    if (!links.count(parent)) return fail(file, what, "unknown-link", "parent link '" + parent + "' is not defined");
    if (!links.count(child)) return fail(file, what, "unknown-link", "child link '" + child + "' is not defined");
    if (parent == child) return fail(file, what, "kinematic-loop", "link '" + child + "' is its own parent");
    auto prev = parent_of.find(child);
    if (prev != parent_of.end())
      return fail(file, what, "kinematic-loop",
                  "link '" + child + "' already has parent joint '" + prev->second + "' (closed chains are not supported)");
    parent_of[child] = name;
    children[parent].push_back({name, child});
    moving[name] = type != "fixed";
    pre.joint_order.push_back(name);
  }
  std::vector<std::string> roots;
  for (const std::string& l : pre.link_order)
    if (!parent_of.count(l)) roots.push_back(l);
  if (roots.empty()) return fail(file, "file", "kinematic-loop", "every link has a parent: the joints form a cycle");
  if (roots.size() > 1)
    return fail(file, "link '" + roots[1] + "'", "multiple-roots", "second root link (first is '" + roots[0] + "'): the links do not form one tree");
  pre.root = roots[0];
  size_t reached = 0;
  std::function<void(const std::string&)> visit = [&](const std::string& l) {
    ++reached;
    for (const auto& jc : children[l]) {
      if (moving[jc.first]) pre.topological_moving_joints.push_back(jc.first);
      visit(jc.second);
    }
  };
  visit(pre.root);
  if (reached != pre.link_order.size()) {
    std::set<std::string> tree;
    std::function<void(const std::string&)> mark = [&](const std::string& l) {
      tree.insert(l);
      for (const auto& jc : children[l]) mark(jc.second);
    };
    mark(pre.root);
    for (const std::string& l : pre.link_order)
      if (!tree.count(l))
        return fail(file, "joint '" + parent_of[l] + "'", "kinematic-loop",
                    "link '" + l + "' is on a cycle of joints, not reachable from root '" + pre.root + "'");
  }
  out = pre;
  return LoadResult{true, "", ""};
}

}  // namespace cocarry::modelc

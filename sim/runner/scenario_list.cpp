#include "sim/runner/scenario_list.hpp"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "sim/runner/scenario.hpp"

namespace cocarry::sim {

namespace fs = std::filesystem;

bool list_scenarios(const std::string& dir, std::vector<ScenarioEntry>& out, std::vector<std::string>& errors) {
  out.clear();
  errors.clear();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    errors.push_back(dir + ": " + (fs::exists(dir, ec) ? "is not a directory" : "no such directory"));
    return false;
  }
  std::vector<fs::path> files;
  fs::directory_iterator it(dir, ec), end;
  if (ec) {
    errors.push_back(dir + ": cannot read (" + ec.message() + ")");
    return false;
  }
  for (; it != end; it.increment(ec)) {
    if (ec) break;
    if (it->path().extension() == ".yaml") files.push_back(it->path());
  }
  if (ec) {
    errors.push_back(dir + ": cannot read (" + ec.message() + ")");
    return false;
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) errors.push_back(dir + ": no scenarios (*.yaml)");
  for (const fs::path& f : files) {
    Scenario sc;
    std::string error;
    if (!load_scenario(f.string(), sc, error)) {
      errors.push_back(error);
      continue;
    }
    if (sc.description.empty()) {
      errors.push_back(f.string() + ": missing key 'description' (the scenario's line in cocarry-sil list)");
      continue;
    }
    out.push_back({f.string(), f.stem().string(), sc.description, sc.base.empty() ? "" : fs::path(sc.base).stem().string()});
  }
  return errors.empty();
}

std::string format_scenario_list(const std::vector<ScenarioEntry>& entries) {
  std::size_t width = 0;
  for (const auto& e : entries) width = std::max(width, e.stem.size());
  std::string text;
  for (const auto& e : entries) {
    text += e.stem + std::string(width + 2 - e.stem.size(), ' ') + e.description;
    if (!e.base.empty()) text += " [variant of " + e.base + "]";
    text += "\n";
  }
  return text;
}

}  // namespace cocarry::sim

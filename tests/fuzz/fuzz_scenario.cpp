// libFuzzer target for the SIL scenario loader (sim/runner/scenario.cpp): any bytes either parse
// into a scenario whose numbers are all finite and in range, or give one "file:line: message"
// error. Crashes, sanitizer reports, an exception escaping, an empty error or an accepted
// scenario with a non-finite number abort.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "sim/runner/scenario.hpp"

// PlantSettings' defaults name the JVRC-1 model folder (sim/plant/robot_description.cpp, which
// pulls in the URDF front end): the loader never reads it, so the fuzzer links this stand-in.
namespace cocarry::sim {
std::string default_model_dir() { return "/nonexistent/jvrc1"; }
}  // namespace cocarry::sim

namespace {

bool finite(const cocarry::sim::Scenario& s) {
  bool ok = std::isfinite(s.duration) && s.duration > 0 && std::isfinite(s.x) && std::isfinite(s.y) && std::isfinite(s.yaw) &&
            std::isfinite(s.ramp_time) && std::isfinite(s.grasp_time) && std::isfinite(s.guard_cop_margin) &&
            s.object.size.allFinite() && (s.object.size.array() > 0).all() && std::isfinite(s.object.mass) &&
            s.object.mass > 0 && s.object_position.allFinite() && s.object_rpy.allFinite() && s.human.heading.allFinite() &&
            std::isfinite(s.human.k_lin) && std::isfinite(s.human.speed) && s.log_every_ticks >= 1;
  for (const auto& [k, v] : s.posture) ok = ok && std::isfinite(v);
  for (const auto& [k, v] : s.target_posture) ok = ok && std::isfinite(v);
  for (const auto& p : s.pushes) ok = ok && p.force.allFinite() && std::isfinite(p.t) && p.duration > 0;
  for (const auto& m : s.modes) ok = ok && std::isfinite(m.t) && std::isfinite(m.mode.vx);
  for (const auto& f : s.human.forces) ok = ok && f.force.allFinite() && f.t1 >= f.t0;
  for (const auto& [k, h] : s.object.handles) ok = ok && h.translation().allFinite();
  const auto& t = s.tuning;
  for (double g : {t.dcm_gain, t.zmp_gain, t.attitude_gain, t.step_gain, t.offset_leak_time, t.com_stiffness, t.follower_damping})
    ok = ok && (std::isnan(g) /* not set */ || std::isfinite(g));
  return ok;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  cocarry::sim::Scenario sc;
  std::string error;
  if (cocarry::sim::parse_scenario(text, "fuzz.yaml", sc, error)) {
    // The one field whose NaN is legitimate: tuning values not given (checked above).
    if (!finite(sc) || !error.empty()) std::abort();
  } else if (error.rfind("fuzz.yaml", 0) != 0 || error.size() <= 10) {
    std::abort();  // every error names the file
  }
  return 0;
}

// libFuzzer target for the model compiler's URDF front end (toolchain/modelc: XML pre-scan,
// urdfdom, inertia rules, merge): any bytes, written to a URDF file, either load into a robot
// description (finite masses, unit axes) or give one error naming the file and a rule. Crashes,
// sanitizer reports, exceptions and violated properties abort.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "toolchain/modelc/robot_description.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // On tmpfs when there is one: on ext4, rewriting a truncated file makes close() start its
  // writeback (auto_da_alloc), which took about a fifth of each run's time.
  static const std::string path = std::string(::access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp") +
                                  "/cocarry_fuzz_urdf_" + std::to_string(::getpid()) + ".urdf";
  FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  cocarry::modelc::RobotDescription d;
  cocarry::modelc::LoadOptions options;
  options.repair_inertia = (size & 1) != 0;  // both paths of the inertia rules
  const cocarry::modelc::LoadResult r = cocarry::modelc::load_urdf(path, "", d, options);
  if (!r.ok) {
    if (r.error.rfind(path, 0) != 0 || r.rule.empty()) std::abort();
    return 0;
  }
  if (d.bodies.empty() || !std::isfinite(d.total_mass()) || !(d.total_mass() > 0)) std::abort();
  for (const auto& b : d.bodies) {
    if (b.parent >= static_cast<int>(&b - d.bodies.data())) std::abort();  // parents first
    if (!b.placement.p.allFinite() || !b.placement.R.allFinite() || !b.inertia.inertia_com.allFinite()) std::abort();
    if (b.kind != cocarry::modelc::JointKind::kFreeFlyer && std::abs(b.axis.norm() - 1.0) > 1e-9) std::abort();
  }
  return 0;
}

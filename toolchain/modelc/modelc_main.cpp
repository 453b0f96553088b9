// cocarry-modelc: the model compiler. Reads a YAML robot description (URDF, rsdf, joints, frames)
// and writes a header of constexpr tables for fw/model.
//   cocarry-modelc --robot toolchain/robots/jvrc1.yaml --out build/generated/cocarry/model/jvrc1_model.hpp
//                  [--depfile header.d] [--repair-inertia]
// Exit status: 0 written, 1 invalid robot (one message on stderr naming file, link/joint and rule),
// 2 usage or output error.
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "toolchain/common/host_io.hpp"
#include "toolchain/modelc/generate_header.hpp"
#include "toolchain/modelc/robot_description.hpp"
#include "toolchain/modelc/runtime_tables.hpp"

int main(int argc, char** argv) {
  std::string yaml, out, depfile;
  cocarry::modelc::LoadOptions options;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--robot") && i + 1 < argc) {
      yaml = argv[++i];
    } else if (!std::strcmp(argv[i], "--out") && i + 1 < argc) {
      out = argv[++i];
    } else if (!std::strcmp(argv[i], "--depfile") && i + 1 < argc) {
      depfile = argv[++i];
    } else if (!std::strcmp(argv[i], "--repair-inertia")) {
      options.repair_inertia = true;
    } else {
      std::fprintf(stderr, "usage: cocarry-modelc --robot ROBOT.yaml --out HEADER [--depfile D] [--repair-inertia]\n");
      return 2;
    }
  }
  if (yaml.empty() || out.empty()) {
    std::fprintf(stderr, "usage: cocarry-modelc --robot ROBOT.yaml --out HEADER [--repair-inertia]\n");
    return 2;
  }
  cocarry::modelc::RobotDescription d;
  const cocarry::modelc::LoadResult r = cocarry::modelc::load_robot(yaml, d, options);
  if (!r.ok) {
    std::fprintf(stderr, "cocarry-modelc: error: %s\n", r.error.c_str());
    return 1;
  }
  for (const std::string& rep : d.repairs) std::fprintf(stderr, "cocarry-modelc: repaired: %s\n", rep.c_str());
  cocarry::modelc::RuntimeTables t;
  cocarry::modelc::make_tables(d, t);
  const std::string text = cocarry::modelc::generate_header(
      d, t, std::filesystem::path(yaml).filename().string() + " (" + std::filesystem::path(d.urdf_file).filename().string() + ")");
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(out).parent_path(), ec);
  std::string why;
  if (!cocarry::hostio::check_output_file(out, why)) {
    std::fprintf(stderr, "cocarry-modelc: --out %s\n", why.c_str());
    return 2;
  }
  // Unchanged header: left untouched, so a rebuild of the model compiler does not rebuild the
  // firmware (Ninja restats custom command outputs).
  std::string old;
  if (!cocarry::hostio::read_text_file(out, old, why) || old != text) {
    const std::string tmp = out + ".tmp";
    {
      std::ofstream f(tmp);
      f << text;
      f.close();
      if (!f) {
        std::fprintf(stderr, "cocarry-modelc: cannot write %s\n", tmp.c_str());
        return 2;
      }
    }
    std::filesystem::rename(tmp, out, ec);
    if (ec) {
      std::fprintf(stderr, "cocarry-modelc: cannot write %s: %s\n", out.c_str(), ec.message().c_str());
      return 2;
    }
  }
  if (!depfile.empty()) {
    // Make-style dependency file: the header depends on every input the front end read.
    std::ofstream f(depfile);
    f << out << ":";
    for (const std::string& in : d.input_files) f << " " << in;
    f << "\n";
  }
  return 0;
}

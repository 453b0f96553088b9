// cocarry-model (run-time URDF path): info and dynamics JSON, checked against the compile-time
// firmware robot and against physics (static base wrench = weight), plus its error exits.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include "cocarry/model/jvrc1_model.hpp"
#include "fw/model/algorithms.hpp"

namespace {

const std::string kCli = COCARRY_MODEL_CLI;
const std::string kUrdf = COCARRY_ROBOTS_DIR "/../../../shared/models/jvrc1/urdf/jvrc1.urdf";  // ../shared beside the repo
const std::string kYaml = COCARRY_ROBOTS_DIR "/jvrc1.yaml";

/// Runs a command, returns stdout; `status` receives the exit code.
std::string run(const std::string& cmd, int& status) {
  std::string out;
  FILE* p = popen((cmd + " 2>/dev/null").c_str(), "r");
  if (p == nullptr) return out;
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  const int rc = pclose(p);
  status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return out;
}

TEST(ModelCli, InfoListsSizesJointsFramesAndConvention) {
  int status = -1;
  const YAML::Node j = YAML::Load(run(kCli + " info --urdf " + kUrdf + " --robot " + kYaml, status));
  ASSERT_EQ(status, 0);
  EXPECT_EQ(j["nq"].as<int>(), 39);
  EXPECT_EQ(j["nv"].as<int>(), 38);
  EXPECT_NEAR(j["mass"].as<double>(), 62.4, 1e-9);
  EXPECT_EQ(j["configuration"]["base_quaternion_order"].as<std::string>(), "xyzw");
  ASSERT_EQ(j["joints"].size(), 32u);
  for (int k = 0; k < 32; ++k) EXPECT_EQ(j["joints"][k]["name"].as<std::string>(), cocarry::model::jvrc1::kBodies[k + 1].joint);
  bool found = false;
  for (const auto& f : j["frames"]) found = found || f["name"].as<std::string>() == "RightFoot";
  EXPECT_TRUE(found);
}

TEST(ModelCli, DynamicsMatchesTheCompiledRobotAndStatics) {
  using namespace cocarry::model;
  using M = Model<double, jvrc1::kNbodies, jvrc1::kNframes>;
  M::ConfigVector q = M::ConfigVector::Zero();
  q.head<7>() << 0.1, -0.2, 0.8, 0.0, 0.0, 0.0, 1.0;  // base pose (xyz, quaternion xyzw); joints zero,
  // then bend the knees and an elbow
  q[7 + jvrc1::joints::kR_KNEE] = 0.6;
  q[7 + jvrc1::joints::kL_KNEE] = 0.4;
  q[7 + jvrc1::joints::kR_ELBOW_P] = -0.9;
  M::TangentVector v = M::TangentVector::Zero();
  for (int i = 0; i < jvrc1::kNv; ++i) v[i] = 0.01 * (i % 7) - 0.03;
  const std::string state = ::testing::TempDir() + "/cocarry_model_state.json";
  {
    std::ofstream f(state);
    f << "{\"q\": [";
    for (int i = 0; i < jvrc1::kNq; ++i) f << (i ? ", " : "") << q[i];
    f << "], \"v\": [";
    for (int i = 0; i < jvrc1::kNv; ++i) f << (i ? ", " : "") << v[i];
    f << "]}\n";
  }
  int status = -1;
  const YAML::Node j = YAML::Load(run(kCli + " dynamics --urdf " + kUrdf + " --robot " + kYaml + " --state " + state, status));
  ASSERT_EQ(status, 0);
  auto m = std::make_unique<M>();
  ASSERT_EQ(build_model(jvrc1::kTables, *m), cocarry::Status::kOk);
  auto d = std::make_unique<Data<double, jvrc1::kNbodies, jvrc1::kNframes>>(*m);
  const auto Mx = crba(*m, *d, q);
  for (int r = 0; r < jvrc1::kNv; ++r)
    for (int c = 0; c < jvrc1::kNv; ++c) ASSERT_NEAR(j["M"][r][c].as<double>(), Mx(r, c), 1e-12);
  const auto nle = nonlinear_effects(*m, *d, q, v);
  const auto g = gravity_torques(*m, *d, q);
  for (int i = 0; i < jvrc1::kNv; ++i) {
    EXPECT_NEAR(j["nle"][i].as<double>(), nle[i], 1e-10);
    EXPECT_NEAR(j["gravity"][i].as<double>(), g[i], 1e-10);
  }
  // Statics with an upright base: the base must carry the weight, 62.4 kg * 9.81 m/s^2 along z.
  EXPECT_NEAR(j["gravity"][2].as<double>(), 62.4 * 9.81, 1e-9);
  EXPECT_NEAR(j["mass"].as<double>(), 62.4, 1e-9);
  const double foot_z = j["frames"]["RightFoot"]["position"][2].as<double>();
  EXPECT_LT(foot_z, 0.8);  // the sole is below the pelvis
}

TEST(ModelCli, BadInputsExitWithStatusOne) {
  int status = -1;
  run(kCli + " info --urdf " COCARRY_MODEL_TEST_DATA "/loop.urdf", status);
  EXPECT_EQ(status, 1);
  const std::string state = ::testing::TempDir() + "/cocarry_model_bad_state.json";
  std::ofstream(state) << "{\"q\": [1, 2, 3]}\n";
  run(kCli + " dynamics --robot " + kYaml + " --state " + state, status);
  EXPECT_EQ(status, 1);
  run(kCli + " frobnicate --robot " + kYaml, status);
  EXPECT_EQ(status, 2);
}

}  // namespace

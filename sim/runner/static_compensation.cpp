#include "sim/runner/static_compensation.hpp"

namespace cocarry::sim {

StaticCompensation::StaticCompensation(const Plant& plant) {
  const auto& bodies = plant.description().bodies;
  const int n = plant.num_joints();
  auto in_subtree = [&](int b, int root) {
    for (int k = b; k >= 0; k = bodies[static_cast<std::size_t>(k)].parent)
      if (k == root) return true;
    return false;
  };
  beyond_.resize(static_cast<std::size_t>(n));
  sensors_.resize(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    const int root = j + 1;  // body moved by joint j
    for (int b = 1; b < static_cast<int>(bodies.size()); ++b)
      if (in_subtree(b, root)) beyond_[static_cast<std::size_t>(j)].push_back(b);
    for (int s = 0; s < kNumFt; ++s)
      if (in_subtree(plant.ft_body(s), root)) sensors_[static_cast<std::size_t>(j)].push_back(s);
    // Support legs are left to the PD: feeding the measured ground wrench back into the ankle and
    // knee torques closes an algebraic loop of gain 1 (the torque sets the ground moment it reads)
    // and tipped the robot over within 0.3 s.
    for (int s : {kFtRightFoot, kFtLeftFoot})
      if (in_subtree(plant.ft_body(s), root)) {
        beyond_[static_cast<std::size_t>(j)].clear();
        sensors_[static_cast<std::size_t>(j)].clear();
      }
  }
}

void StaticCompensation::compute(const Plant& plant, std::vector<double>& tau) const {
  const auto& bodies = plant.description().bodies;
  const Eigen::Vector3d g(0, 0, -plant.settings().gravity);
  const std::size_t n = beyond_.size();
  tau.assign(n, 0.0);
  // World poses once per call: body frames (at the joints) and centres of mass.
  std::vector<Eigen::Isometry3d> pose(bodies.size());
  for (std::size_t b = 0; b < bodies.size(); ++b) pose[b] = plant.robot().body_pose(static_cast<int>(b));
  std::array<Eigen::Vector3d, kNumFt> sensor_at;
  for (int s = 0; s < kNumFt; ++s)
    sensor_at[static_cast<std::size_t>(s)] = plant.frame_pose(plant.settings().ft_frames[static_cast<std::size_t>(s)]).translation();
  for (std::size_t j = 0; j < n; ++j) {
    const BodyDesc& d = bodies[j + 1];
    const Eigen::Vector3d p = pose[j + 1].translation();
    const Eigen::Vector3d a = pose[j + 1].linear() * d.axis;
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    for (int b : beyond_[j]) {
      const BodyDesc& bb = bodies[static_cast<std::size_t>(b)];
      m += (pose[static_cast<std::size_t>(b)] * bb.com - p).cross(bb.mass * g);
    }
    for (int s : sensors_[j]) {
      const Wrench w = plant.ft_world(s);
      m += (sensor_at[static_cast<std::size_t>(s)] - p).cross(w.f) + w.n;
    }
    tau[j] = -a.dot(m);
  }
}

}  // namespace cocarry::sim

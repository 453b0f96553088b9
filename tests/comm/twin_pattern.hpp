#pragma once
// The telemetry pattern twin_publisher sends and test_ros2_twin expects (plain numbers, no
// fw/comm types: the test side does not link the bridge).
#include <cstdint>

namespace cocarry::testing {

inline constexpr int kTwinJoints = 32;                    // JVRC-1 body joints
inline double twin_q(int j) { return 0.01 * j; }          // [rad]
inline double twin_qdot(int j) { return -0.02 * j; }
inline double twin_tau(int j) { return 0.5 * j; }
inline double twin_wrench(int sensor, int axis) { return 10.0 * sensor + axis; }
inline std::int64_t twin_stamp_ns(std::uint64_t tick) { return static_cast<std::int64_t>(tick) * 5'000'000 + 1'000'000'007; }

/// R: app::TelemetryRecord (a template so that this header needs no fw/app include).
template <typename R>
void fill_twin_pattern(R& r, std::uint64_t tick) {
  r.tick = tick;
  r.stamp_ns = twin_stamp_ns(tick);
  r.n_joints = kTwinJoints;
  for (int j = 0; j < kTwinJoints; ++j) {
    r.q[j] = twin_q(j);
    r.qdot[j] = twin_qdot(j);
    r.tau[j] = twin_tau(j);
  }
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 6; ++i) r.wrench[k][i] = twin_wrench(k, i);
  r.base_pos[0] = 0.25;
  r.base_pos[2] = 0.8;
  r.base_quat[0] = 0.0;
  r.base_quat[2] = 0.6;
  r.base_quat[3] = 0.8;
  r.base_twist[0] = 0.1;
  r.base_twist[5] = -0.05;
}

}  // namespace cocarry::testing

#pragma once
// Host-side driver of the WPG (tests, CLI, benchmarks): runs plan() every 100 ms and sample()
// every 5 ms over a scenario and logs every sample. Uses the standard library (host only).
#include <cstdint>
#include <functional>
#include <vector>

#include "fw/wpg/generator.hpp"

namespace cocarry::wpg::tools {

struct WalkScenario {
  Settings<double> settings{};
  double duration_s{20.0};
  Eigen::Vector2d velocity{0.1, 0.0};  ///< reference (standard / leader)
  /// Optional time-varying reference velocity (overrides `velocity`).
  std::function<Eigen::Vector2d(double t)> velocity_fn{};
  double heading{0.0};
  /// External wrench [f; n] at time t (default: none).
  std::function<void(double t, Eigen::Vector3d& f, Eigen::Vector3d& n)> wrench{};
  FootPose<double> left{0.0, 0.095, 0.0};
  FootPose<double> right{0.0, -0.095, 0.0};
  bool time_plans{false};  ///< measure the wall-clock time of each plan() call
  /// Optional runtime command: called before each plan(); returning true sends `cmd` to
  /// Wpg::request() (its status is logged in PlanLog::request_status).
  std::function<bool(double t, WpgCommand<double>& cmd)> command{};
  /// Optional initial CoM state (default: centred at rest).
  bool has_initial_com{false};
  InitialCom<double> initial_com{};
};

struct SampleLog {
  WpgReference<double> ref;
  Eigen::Vector3d force;
  Eigen::Vector3d torque;
  /// ZMP in the frame of the current support (sole centre, or standing midpoint) and the box.
  double zmp_margin;  ///< signed distance of the ZMP to the edge of polygon-minus-margin (>= 0 inside)
  /// eq. 7 on the reference CoM state with the wrench actually applied (not the plan's prediction).
  Eigen::Vector2d zmp_applied;
  double zmp_margin_applied;  ///< the same margin for zmp_applied
  double sole_margin_applied;  ///< distance of zmp_applied to the physical sole edges (no security margin)
};

struct PlanLog {
  double t;
  WpgStatus status;
  int iterations;
  int n;
  double micros;  ///< wall clock of plan() (when timed)
  Eigen::Vector4d wrench0;  ///< first-interval wrench used by the plan (fx, fy, nx, ny)
  WpgStatus request_status{WpgStatus::kOk};  ///< of the request() sent before this plan (if any)
  bool requested{false};
};

struct WalkLog {
  std::vector<SampleLog> samples;
  std::vector<PlanLog> plans;
  WpgStatus init_status{WpgStatus::kNotReady};
};

/// Runs the scenario with its own static-size generator (one object, reused: no heap in ticks).
WalkLog run_walk(const WalkScenario& sc, Wpg<double>& wpg);

/// Margin of a ZMP sample w.r.t. the polygon minus the security margins of `st`: the ZMP must be
/// inside one of the soles on the ground (in DS: either sole or the standing box of both).
double zmp_margin(const Settings<double>& st, const WpgReference<double>& r);
/// Same for any point z in the support of r (phase, feet); shrink: the margins applied (else the
/// physical soles).
double support_margin(const Settings<double>& st, const WpgReference<double>& r, const Eigen::Vector2d& z,
                      bool shrink = true);

}  // namespace cocarry::wpg::tools

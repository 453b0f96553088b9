#pragma once
// What a closed-loop run shows, accumulated tick by tick from the plant (ground truth, never given
// to the firmware) and the firmware's telemetry:
// - the frame between the firmware's odometry (origin between its feet at start-up) and the
//   plant's world, fixed when the firmware activates (both stand on the same feet then);
// - CoM tracking: the plant's CoM against the WPG reference mapped into the plant's world (RMS,
//   max, over the active phase after a settling second); and the same relative to the feet that
//   carry the robot (the plant's stance sole, or the soles' midpoint in double support, against
//   the firmware's planned one, each in its sole's heading): the once-fixed frame above also
//   accumulates every slip and landing error of the plant's feet, this one does not;
// - the measured ZMP (ankle F/T of the plant) against the support polygon of the feet in contact;
// - the CoM relative to the feet, at the start of the active phase and over the last second
//   (Fig. 6: the posture change under a sustained wrench);
// - travel, partner force and the distance kept to the partner's hand; task timing per tick.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "fw/app/telemetry.hpp"
#include "sim/human/human_partner.hpp"
#include "sim/plant/plant.hpp"

namespace cocarry::sim {

struct FirmwareFigures {
  double activation_time = -1;     ///< [s] when the firmware's whole-body control started
  double com_rms_mm = 0, com_max_mm = 0;  ///< plant CoM vs WPG reference (horizontal)
  double com_stance_rms_mm = 0, com_stance_max_mm = 0;  ///< the same, each relative to its stance sole(s)
  double zmp_margin_min_m = 0;     ///< smallest signed distance of the measured ZMP to the support polygon
  long zmp_outside_ticks = 0;      ///< ticks with the measured ZMP outside it
  double com_rel_start[2] = {0, 0};  ///< [m] CoM - feet midpoint, mean over 0.5 s after activation + 0.5 s
  double com_rel_end[2] = {0, 0};    ///< [m] the same over the last second
  double travel_m = 0;             ///< base displacement in x, y from activation to the end
  double final_yaw = 0;            ///< [rad] base yaw change from activation to the end
  double partner_force_mean = 0;   ///< [N] mean |horizontal partner force| over the active phase
  double partner_distance_mean = 0, partner_distance_min = 0, partner_distance_max = 0;  ///< base <-> partner hand, xy [m]
  long ticks_active = 0, plan_failures = 0, sensor_fault_ticks = 0, controller_fault_ticks = 0;
  long steps = 0;                  ///< single-support phases entered
  double tick_us_median = 0, tick_us_p99 = 0, tick_us_max = 0;  ///< the whole minor frame (all tasks)
};

class FirmwareMetrics {
 public:
  /// One tick: t [s], the firmware's record of this tick, the task time of the whole frame [ns].
  void add(double t, const Plant& plant, const app::TelemetryRecord& rec, const HumanPartner* human,
           std::int64_t frame_ns, double duration);
  FirmwareFigures finish() const;
  /// The window [t0, t1) of com_rel_start (default: 0.5 .. 1.0 s after activation).
  void set_baseline(double t0, double t1) {
    base_t0_ = t0;
    base_t1_ = t1;
  }
  /// The WPG CoM reference of the record in the plant's world (valid once active).
  Eigen::Vector3d to_plant(const double (&p)[3]) const;
  bool aligned() const { return aligned_; }
  /// Measured ZMP (CoP of both ankle F/T, plant) of the last tick, world.
  const Eigen::Vector2d& zmp() const { return zmp_; }

 private:
  void align(const Plant& plant, const app::TelemetryRecord& rec);
  Eigen::Vector2d feet_mid(const Plant& plant) const;

  bool aligned_ = false;
  Eigen::Isometry3d fw_to_plant_ = Eigen::Isometry3d::Identity();
  double t_active_ = -1;
  double base_t0_ = -1, base_t1_ = -1;
  Eigen::Vector3d base0_ = Eigen::Vector3d::Zero(), base_last_ = Eigen::Vector3d::Zero();
  double yaw0_ = 0, yaw_last_ = 0;
  double sum2_ = 0, max_ = 0;
  double stance_sum2_ = 0, stance_max_ = 0;
  long n_track_ = 0;
  double zmp_min_ = 1e9;
  long zmp_out_ = 0;
  Eigen::Vector2d zmp_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d rel_start_ = Eigen::Vector2d::Zero(), rel_end_ = Eigen::Vector2d::Zero();
  long n_start_ = 0, n_end_ = 0;
  double force_sum_ = 0, dist_sum_ = 0, dist_min_ = 1e9, dist_max_ = 0;
  long n_partner_ = 0, active_ = 0, plan_fail_ = 0, sensor_ = 0, ctrl_ = 0, steps_ = 0;
  std::uint8_t last_support_ = 0;
  std::vector<double> frame_us_;
};

}  // namespace cocarry::sim

#include "sim/runner/firmware_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "fw/core/spatial/yaw.hpp"
#include "fw/wbc/whole_body_tick.hpp"
#include "sim/runner/support_polygon.hpp"

namespace cocarry::sim {
namespace {

constexpr double kContactForce = 20.0;  ///< [N] a foot carrying more is in contact
constexpr double kSettle = 1.0;         ///< [s] after activation before tracking is scored

struct Sole {
  Eigen::Isometry3d pose;  ///< sole centre, world
  Eigen::Vector2d size;
  double fz;
};

/// Plant soles [right, left] (build order) with their world pose and vertical load.
std::vector<Sole> soles(const Plant& p) {
  std::vector<Sole> out;
  const int sites[2] = {kFtRightFoot, kFtLeftFoot};
  int k = 0;
  for (const auto& foot : p.settings().build.feet) {
    const FrameDesc* fr = p.description().frame(foot.body);
    if (!fr) continue;
    Eigen::Isometry3d T = p.robot().body_pose(fr->body) * fr->pose;
    T.translation() = T * foot.sole_center;
    out.push_back({T, foot.size, k < 2 ? p.ft_world(sites[k]).f.z() : 0.0});
    ++k;
  }
  return out;
}

}  // namespace

Eigen::Vector2d FirmwareMetrics::feet_mid(const Plant& plant) const {
  Eigen::Vector2d m = Eigen::Vector2d::Zero();
  const auto s = soles(plant);
  for (const auto& f : s) m += f.pose.translation().head<2>();
  return s.empty() ? m : Eigen::Vector2d(m / static_cast<double>(s.size()));
}

void FirmwareMetrics::align(const Plant& plant, const app::TelemetryRecord& r) {
  const auto s = soles(plant);
  if (s.size() != 2) return;
  // Plant: the feet's midpoint and mean yaw; firmware: its planned soles.
  const Eigen::Vector3d mid_p = 0.5 * (s[0].pose.translation() + s[1].pose.translation());
  const double yaw_p = 0.5 * (core::yaw_of<double>(s[0].pose.linear()) + core::yaw_of<double>(s[1].pose.linear()));
  const Eigen::Vector3d mid_f(0.5 * (r.left_foot[0] + r.right_foot[0]), 0.5 * (r.left_foot[1] + r.right_foot[1]), 0.0);
  const double yaw_f = 0.5 * (r.left_foot[2] + r.right_foot[2]);
  fw_to_plant_ = Eigen::Translation3d(Eigen::Vector3d(mid_p.x(), mid_p.y(), 0.0)) *
                 Eigen::AngleAxisd(yaw_p - yaw_f, Eigen::Vector3d::UnitZ()) * Eigen::Translation3d(-mid_f);
  aligned_ = true;
}

Eigen::Vector3d FirmwareMetrics::to_plant(const double (&p)[3]) const {
  return fw_to_plant_ * Eigen::Vector3d(p[0], p[1], p[2]);
}

void FirmwareMetrics::add(double t, const Plant& plant, const app::TelemetryRecord& rec, const HumanPartner* human,
                          std::int64_t frame_ns, double duration) {
  frame_us_.push_back(1e-3 * static_cast<double>(frame_ns));
  // Measured ZMP: the CoP of both ankle wrenches on the ground plane (plant sensors).
  Eigen::Vector3d f = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
  for (int site : {kFtRightFoot, kFtLeftFoot}) {
    const Wrench w = plant.ft_world(site);
    f += w.f;
    n += w.n + plant.frame_pose(plant.settings().ft_frames[static_cast<std::size_t>(site)]).translation().cross(w.f);
  }
  if (f.z() > kContactForce) zmp_ = Eigen::Vector2d(-n.y() / f.z(), n.x() / f.z());
  if (rec.phase != app::Phase::kActive) return;
  if (!aligned_) {
    align(plant, rec);
    t_active_ = t;
    const Eigen::Isometry3d b = plant.robot().body_pose(0);
    base0_ = b.translation();
    yaw0_ = core::yaw_of<double>(b.linear());
  }
  ++active_;
  const Eigen::Isometry3d b = plant.robot().body_pose(0);
  base_last_ = b.translation();
  yaw_last_ = core::yaw_of<double>(b.linear());
  if (rec.plan_status != static_cast<std::uint8_t>(wpg::WpgStatus::kOk)) ++plan_fail_;
  if (rec.tick_status == static_cast<std::uint8_t>(wbc::TickStatus::kSensorFault)) ++sensor_;
  if (rec.tick_status == static_cast<std::uint8_t>(wbc::TickStatus::kControllerFault)) ++ctrl_;
  const auto ds = static_cast<std::uint8_t>(wpg::SupportPhase::kDoubleSupport);
  if (rec.support != ds && last_support_ == ds) ++steps_;
  last_support_ = rec.support;

  const Eigen::Vector2d rel = plant.com().head<2>() - feet_mid(plant);
  const bool custom = base_t1_ > base_t0_;
  if (custom ? (t >= base_t0_ && t < base_t1_) : (t >= t_active_ + 0.5 && t < t_active_ + 1.0)) {
    rel_start_ += rel;
    ++n_start_;
  }
  if (t > duration - 1.0) {
    rel_end_ += rel;
    ++n_end_;
  }
  if (t < t_active_ + kSettle) return;
  const Eigen::Vector3d ref = to_plant(rec.com_ref);
  const double e = (plant.com() - ref).head<2>().norm();
  sum2_ += e * e;
  max_ = std::max(max_, e);
  ++n_track_;
  {
    // Relative to the stance sole(s): plant soles are [right, left], the record's [x, y, yaw].
    const auto s = soles(plant);
    const auto lss = static_cast<std::uint8_t>(wpg::SupportPhase::kLeftSingleSupport);
    const auto rss = static_cast<std::uint8_t>(wpg::SupportPhase::kRightSingleSupport);
    const double wl = rec.support == rss ? 0.0 : rec.support == lss ? 1.0 : 0.5;
    // The stance heading: the stance sole's, or the mean of both (core::mean_yaw: no wrap at +-pi).
    auto heading = [wl](double right, double left) {
      return wl == 0.0 ? right : wl == 1.0 ? left : core::mean_yaw(right, left);
    };
    if (s.size() == 2) {
      const Eigen::Vector2d sole_p = (1 - wl) * s[0].pose.translation().head<2>() + wl * s[1].pose.translation().head<2>();
      const double yaw_p = heading(core::yaw_of<double>(s[0].pose.linear()), core::yaw_of<double>(s[1].pose.linear()));
      const Eigen::Vector2d sole_f((1 - wl) * rec.right_foot[0] + wl * rec.left_foot[0],
                                   (1 - wl) * rec.right_foot[1] + wl * rec.left_foot[1]);
      const double yaw_f = heading(rec.right_foot[2], rec.left_foot[2]);
      const Eigen::Vector2d rel_p = core::rotation_2d(yaw_p).transpose() * (plant.com().head<2>() - sole_p);
      const Eigen::Vector2d rel_f =
          core::rotation_2d(yaw_f).transpose() * (Eigen::Vector2d(rec.com_ref[0], rec.com_ref[1]) - sole_f);
      const double es = (rel_p - rel_f).norm();
      stance_sum2_ += es * es;
      stance_max_ = std::max(stance_max_, es);
    }
  }
  // Support polygon of the feet in contact.
  std::vector<Eigen::Vector2d> corners;
  for (const Sole& s : soles(plant)) {
    if (s.fz < kContactForce) continue;
    for (int cx = -1; cx <= 1; cx += 2)
      for (int cy = -1; cy <= 1; cy += 2)
        corners.push_back((s.pose * Eigen::Vector3d(cx * s.size.x() / 2, cy * s.size.y() / 2, 0)).head<2>());
  }
  const double d = signed_distance(convex_hull(corners), zmp_);
  zmp_min_ = std::min(zmp_min_, d);
  if (d < 0) ++zmp_out_;
  if (human) {
    const Eigen::Vector3d hf = human->last_wrench().f;
    force_sum_ += hf.head<2>().norm();
    const double dist = (human->hand().translation() - base_last_).head<2>().norm();
    dist_sum_ += dist;
    dist_min_ = std::min(dist_min_, dist);
    dist_max_ = std::max(dist_max_, dist);
    ++n_partner_;
  }
}

FirmwareFigures FirmwareMetrics::finish() const {
  FirmwareFigures r;
  r.activation_time = t_active_;
  r.ticks_active = active_;
  r.plan_failures = plan_fail_;
  r.sensor_fault_ticks = sensor_;
  r.controller_fault_ticks = ctrl_;
  r.steps = steps_;
  if (n_track_ > 0) {
    r.com_rms_mm = 1e3 * std::sqrt(sum2_ / static_cast<double>(n_track_));
    r.com_max_mm = 1e3 * max_;
    r.com_stance_rms_mm = 1e3 * std::sqrt(stance_sum2_ / static_cast<double>(n_track_));
    r.com_stance_max_mm = 1e3 * stance_max_;
    r.zmp_margin_min_m = zmp_min_;
    r.zmp_outside_ticks = zmp_out_;
  }
  for (int i = 0; i < 2; ++i) {
    r.com_rel_start[i] = n_start_ > 0 ? rel_start_(i) / static_cast<double>(n_start_) : 0.0;
    r.com_rel_end[i] = n_end_ > 0 ? rel_end_(i) / static_cast<double>(n_end_) : 0.0;
  }
  r.travel_m = (base_last_ - base0_).head<2>().norm();
  r.final_yaw = yaw_last_ - yaw0_;
  if (n_partner_ > 0) {
    r.partner_force_mean = force_sum_ / static_cast<double>(n_partner_);
    r.partner_distance_mean = dist_sum_ / static_cast<double>(n_partner_);
    r.partner_distance_min = dist_min_;
    r.partner_distance_max = dist_max_;
  }
  if (!frame_us_.empty()) {
    std::vector<double> v = frame_us_;
    std::sort(v.begin(), v.end());
    auto at = [&](double q) { return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5))]; };
    r.tick_us_median = at(0.5);
    r.tick_us_p99 = at(0.99);
    r.tick_us_max = v.back();
  }
  return r;
}

}  // namespace cocarry::sim

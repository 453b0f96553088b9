#include "toolchain/cli/wpg/walk_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace cocarry::wpg::tools {

namespace {

/// Signed margin of point p inside the sole box (minus margins) of foot f.
double box_margin(const Settings<double>& st, const FootPose<double>& f, const Eigen::Vector2d& p, bool shrink) {
  const double c = std::cos(f.yaw), s = std::sin(f.yaw);
  const Eigen::Vector2d d = p - Eigen::Vector2d(f.x, f.y);
  const double lx = c * d.x() + s * d.y(), ly = -s * d.x() + c * d.y();
  const double hx = st.sole_length / 2 - (shrink ? st.margin_x : 0.0), hy = st.sole_width / 2 - (shrink ? st.margin_y : 0.0);
  return std::min(hx - std::abs(lx), hy - std::abs(ly));
}

}  // namespace

double zmp_margin(const Settings<double>& st, const WpgReference<double>& r) {
  return support_margin(st, r, r.zmp, true);
}

double support_margin(const Settings<double>& st, const WpgReference<double>& r, const Eigen::Vector2d& z,
                      bool shrink) {
  if (r.phase == SupportPhase::kLeftSingleSupport) return box_margin(st, r.left_foot, z, shrink);
  if (r.phase == SupportPhase::kRightSingleSupport) return box_margin(st, r.right_foot, z, shrink);
  // Double support: the convex hull of both soles, each shrunk by the security margins.
  Eigen::Vector2d pts[8];
  int np = 0;
  const double hx = st.sole_length / 2 - (shrink ? st.margin_x : 0.0);
  const double hy = st.sole_width / 2 - (shrink ? st.margin_y : 0.0);
  for (const FootPose<double>* f : {&r.left_foot, &r.right_foot}) {
    const double c = std::cos(f->yaw), s = std::sin(f->yaw);
    for (int sx = -1; sx <= 1; sx += 2) {
      for (int sy = -1; sy <= 1; sy += 2) {
        pts[np++] = Eigen::Vector2d(f->x + c * sx * hx - s * sy * hy, f->y + s * sx * hx + c * sy * hy);
      }
    }
  }
  // Andrew's monotone chain, counter-clockwise.
  std::sort(pts, pts + np, [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  Eigen::Vector2d hull[16];
  int k = 0;
  for (int i = 0; i < np; ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (int i = np - 2, t = k + 1; i >= 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  --k;  // last point repeats the first
  // Signed distance to the edge lines (exact inside, sign-correct outside).
  double m = 1e9;
  for (int i = 0; i < k; ++i) {
    const Eigen::Vector2d a = hull[i], b = hull[(i + 1) % k];
    const Eigen::Vector2d e = b - a;
    m = std::min(m, cross(a, b, z) / e.norm());
  }
  return m;
}

WalkLog run_walk(const WalkScenario& sc, Wpg<double>& wpg) {
  WalkLog log;
  log.init_status = sc.has_initial_com ? wpg.init(sc.settings, sc.left, sc.right, 0, sc.initial_com)
                                       : wpg.init(sc.settings, sc.left, sc.right, 0);
  if (log.init_status != WpgStatus::kOk) return log;
  const std::int64_t end_us = static_cast<std::int64_t>(std::llround(sc.duration_s * 1e6));
  log.samples.reserve(static_cast<std::size_t>(end_us / kTickUs + 1));
  log.plans.reserve(static_cast<std::size_t>(end_us / kSamplePeriodUs + 1));
  Eigen::Vector3d f = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
  WpgReference<double> ref;
  for (std::int64_t t = 0; t <= end_us; t += kTickUs) {
    const double ts = static_cast<double>(t) * 1e-6;
    f.setZero();
    n.setZero();
    if (sc.wrench) sc.wrench(ts, f, n);
    if (t % kSamplePeriodUs == 0) {
      WpgInput<double> in;
      in.now_us = t;
      in.force = f;
      in.torque = n;
      in.velocity_ref = sc.velocity_fn ? sc.velocity_fn(ts) : sc.velocity;
      in.heading_ref = sc.heading;
      PlanLog pl;
      WpgCommand<double> cmd;
      if (sc.command && sc.command(ts, cmd)) {
        pl.requested = true;
        pl.request_status = wpg.request(cmd);
      }
      const auto t0 = std::chrono::steady_clock::now();
      const WpgStatus st = wpg.plan(in);
      const auto t1 = std::chrono::steady_clock::now();
      pl.t = ts;
      pl.status = st;
      pl.iterations = wpg.info().qp_iterations;
      pl.n = wpg.info().n;
      pl.micros = sc.time_plans ? std::chrono::duration<double, std::micro>(t1 - t0).count() : 0.0;
      const Plan<double>& p = wpg.current_plan();
      pl.wrench0 = Eigen::Vector4d(p.force[0].x(), p.force[0].y(), p.torque[0].x(), p.torque[0].y());
      log.plans.push_back(pl);
    }
    wpg.sample(t, ref);
    SampleLog s;
    s.ref = ref;
    s.force = f;
    s.torque = n;
    s.zmp_margin = zmp_margin(sc.settings, ref);
    const Settings<double>& cur = wpg.settings();
    s.zmp_applied = zmp_eq7<double>(ref.com_pos.head<2>(), ref.com_acc.head<2>(), f, n, cur.mass, cur.com_height,
                                    cur.gravity);
    s.zmp_margin_applied = support_margin(sc.settings, ref, s.zmp_applied, true);
    s.sole_margin_applied = support_margin(sc.settings, ref, s.zmp_applied, false);
    log.samples.push_back(s);
  }
  return log;
}

}  // namespace cocarry::wpg::tools

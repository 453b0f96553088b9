// Commands as the tick applies them (pushed straight into the command ring, no DDS): run-time
// parameter updates (validated again, applied at their defined point, reported in the
// telemetry, and acting on the robot: the follower's velocity under a constant pull is f / B,
// eq. 17), the plan's footsteps over the horizon in the telemetry, and an abort that the cyclic
// executive follows.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <gtest/gtest.h>

#include "fw/app/controller.hpp"
#include "fw/exec/executive.hpp"
#include "tests/comm/echo_board.hpp"

using namespace cocarry;
using cocarry::testing::EchoBoard;
using cocarry::testing::run_tick;

namespace {

using App = app::Controller<EchoBoard>;

/// Runs ticks until pred(record) holds or `max` ticks passed; true when it held.
template <class Pred>
bool run_until(App& a, std::uint64_t& t, std::uint64_t max, Pred pred) {
  for (std::uint64_t n = 0; n < max; ++n) {
    run_tick(a, t++);
    if (pred(a.last_record())) return true;
  }
  return false;
}

app::CommandRecord param(std::uint64_t seq, app::ParamId id, double v) {
  app::CommandRecord c;
  c.sequence = seq;
  c.kind = app::CommandKind::kParam;
  c.param = id;
  c.value = v;
  return c;
}

app::CommandRecord mode(std::uint64_t seq, app::Behaviour b, double vx = 0.0) {
  app::CommandRecord c;
  c.sequence = seq;
  c.kind = app::CommandKind::kMode;
  c.mode = app::ModeCommand{b, false, vx, 0.0, 0.0};
  return c;
}

/// Pushes c and runs one tick; the record of that tick.
const app::TelemetryRecord& apply(App& a, std::uint64_t& t, const app::CommandRecord& c) {
  EXPECT_EQ(a.commands().push(c), Status::kOk);
  run_tick(a, t++);
  return a.last_record();
}

constexpr auto kOk = static_cast<std::uint8_t>(Status::kOk);
constexpr auto kInvalid = static_cast<std::uint8_t>(Status::kInvalidInput);
constexpr auto kRange = static_cast<std::uint8_t>(Status::kOutOfRange);
constexpr auto kNotReady = static_cast<std::uint8_t>(Status::kNotReady);
constexpr int kB = static_cast<int>(app::ParamId::kFollowDampingX);

bool active(const app::TelemetryRecord& r) { return r.phase == app::Phase::kActive; }

App g_params;
EchoBoard g_params_board;

}  // namespace

TEST(CommandsInTick, ParameterUpdatesAreCheckedAppliedAndReported) {
  App& a = g_params;
  ASSERT_EQ(a.init(g_params_board), Status::kOk);
  std::uint64_t t = 0;
  // The values in force are the settings' (one source): telemetry reports them from the start.
  run_tick(a, t++);
  EXPECT_EQ(a.last_record().params[kB], a.settings().wpg.imp_damping[0]);
  EXPECT_EQ(a.last_record().param_revision, 0u);
  // Refused in the tick as in the bridge: unknown id, not finite, out of range; nothing changes.
  app::CommandRecord bad = param(1, app::ParamId::kCount, 1.0);
  EXPECT_EQ(apply(a, t, bad).command_status, kInvalid);
  bad = param(2, app::ParamId::kFollowDampingX, std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(apply(a, t, bad).command_status, kInvalid);
  bad = param(3, app::ParamId::kFollowDampingX, 10.0);  // below 50 N s/m
  EXPECT_EQ(apply(a, t, bad).command_status, kRange);
  bad = param(4, app::ParamId::kMaxSpeed, 0.31);  // the speed limits can only be lowered
  EXPECT_EQ(apply(a, t, bad).command_status, kRange);
  EXPECT_EQ(a.last_record().param_revision, 0u);
  EXPECT_EQ(a.parameter(app::ParamId::kFollowDampingX), 200.0);
  // Before the active phase nothing runs: a value takes effect at once.
  const app::TelemetryRecord& r = apply(a, t, param(5, app::ParamId::kFollowDampingX, 400.0));
  EXPECT_EQ(r.command_status, kOk);
  EXPECT_EQ(r.param_revision, 1u);
  EXPECT_EQ(r.params[kB], 400.0);
  EXPECT_EQ(a.settings().wpg.imp_damping[0], 400.0);
  EXPECT_EQ(apply(a, t, param(6, app::ParamId::kDcmGain, 4.0)).param_revision, 2u);

  // Active, standing (double support throughout): the WPG plans with the new value.
  ASSERT_TRUE(run_until(a, t, 600, active));
  EXPECT_EQ(a.walking().generator().settings().imp_damping[0], 400.0);
  // A speed limit below the mode in force is refused until the robot slows down.
  EXPECT_EQ(apply(a, t, mode(7, app::Behaviour::kLead, 0.2)).command_status, kOk);
  ASSERT_TRUE(run_until(a, t, 40, [&](const app::TelemetryRecord&) { return a.mode().vx == 0.2; }));
  EXPECT_EQ(apply(a, t, param(8, app::ParamId::kMaxSpeed, 0.1)).command_status, kNotReady);
  EXPECT_EQ(a.settings().mode_limits.max_speed, 0.3);
  EXPECT_EQ(apply(a, t, param(9, app::ParamId::kMaxSpeed, 0.25)).command_status, kOk);
  EXPECT_EQ(a.last_record().params[static_cast<int>(app::ParamId::kMaxSpeed)], 0.25);
  // ... and from then on a request above it is refused by the controller.
  EXPECT_EQ(apply(a, t, mode(10, app::Behaviour::kLead, 0.28)).command_status, kRange);

  // Walking: a walking parameter waits for double support (pending, reported), then applies.
  ASSERT_TRUE(run_until(a, t, 400, [](const app::TelemetryRecord& x) {
    return x.support != static_cast<std::uint8_t>(wpg::SupportPhase::kDoubleSupport);
  }));
  const std::uint32_t rev = a.last_record().param_revision;
  const app::TelemetryRecord& p = apply(a, t, param(11, app::ParamId::kZmpMarginX, 0.03));
  EXPECT_EQ(p.command_status, kOk);
  EXPECT_EQ(p.param_revision, rev);
  EXPECT_EQ(p.param_pending, 1u << static_cast<int>(app::ParamId::kZmpMarginX));
  EXPECT_TRUE(a.parameter_pending(app::ParamId::kZmpMarginX));
  EXPECT_EQ(a.walking().generator().settings().margin_x, a.settings().wpg.margin_x);  // not yet
  const bool applied = run_until(a, t, 200, [&](const app::TelemetryRecord& x) { return x.param_revision == rev + 1; });
  ASSERT_TRUE(applied);
  // Applied in a tick whose reference is in double support.
  EXPECT_EQ(a.last_record().support, static_cast<std::uint8_t>(wpg::SupportPhase::kDoubleSupport));
  EXPECT_EQ(a.last_record().param_pending, 0u);
  EXPECT_EQ(a.walking().generator().settings().margin_x, 0.03);
  EXPECT_EQ(a.last_record().params[static_cast<int>(app::ParamId::kZmpMarginX)], 0.03);
  EXPECT_EQ(a.last_record().tick_status, static_cast<std::uint8_t>(wbc::TickStatus::kOk));

  // In safe stop nothing is tuned any more.
  app::CommandRecord abort;
  abort.sequence = 12;
  abort.kind = app::CommandKind::kAbort;
  (void)apply(a, t, abort);
  EXPECT_EQ(apply(a, t, param(13, app::ParamId::kFollowDampingX, 300.0)).command_status, kNotReady);
  EXPECT_EQ(a.parameter(app::ParamId::kFollowDampingX), 400.0);
}

namespace {
App g_solver;
EchoBoard g_solver_board;
}  // namespace

// The iteration caps reach the solvers and act on them. Standing they apply at the next tick; a
// fraction is refused. Walking with the whole-body cap at 1, a contact switch needs more
// active-set changes than that: the QP stops at its cap and the tick takes its failure policy; the
// MPC at a cap of 1 fails its plans (the WPG's degraded path). At their defaults again, both solve.
TEST(CommandsInTick, IterationCapsReachTheSolversAndActOnThem) {
  App& a = g_solver;
  ASSERT_EQ(a.init(g_solver_board), Status::kOk);
  std::uint64_t t = 0;
  ASSERT_TRUE(run_until(a, t, 600, active));
  for (int k = 0; k < 5; ++k) run_tick(a, t++);
  ASSERT_EQ(a.last_record().tick_status, static_cast<std::uint8_t>(wbc::TickStatus::kOk));
  EXPECT_EQ(apply(a, t, param(1, app::ParamId::kWbcMaxIterations, 50.0)).command_status, kOk);
  EXPECT_EQ(apply(a, t, param(2, app::ParamId::kWpgMaxIterations, 40.0)).command_status, kOk);
  run_tick(a, t++);
  EXPECT_EQ(a.whole_body_tick().controller().settings().qp.max_iterations, 50);
  EXPECT_EQ(a.walking().generator().settings().qp_max_iterations, 40);
  EXPECT_EQ(a.parameter(app::ParamId::kWbcMaxIterations), 50.0);
  EXPECT_EQ(apply(a, t, param(3, app::ParamId::kWbcMaxIterations, 7.5)).command_status, kInvalid);
  EXPECT_EQ(a.parameter(app::ParamId::kWbcMaxIterations), 50.0);

  // Walking at the default caps: every tick solves, and some need more than one change.
  EXPECT_EQ(apply(a, t, param(4, app::ParamId::kWbcMaxIterations, 1000.0)).command_status, kOk);
  EXPECT_EQ(apply(a, t, param(5, app::ParamId::kWpgMaxIterations, 300.0)).command_status, kOk);
  EXPECT_EQ(apply(a, t, mode(6, app::Behaviour::kLead, 0.1)).command_status, kOk);
  int most = 0;
  for (int k = 0; k < 400; ++k) {
    run_tick(a, t++);
    ASSERT_EQ(a.tick_output().wbc_status, wbc::WbcStatus::kOk) << "tick " << k;
    ASSERT_EQ(a.last_record().plan_status, static_cast<std::uint8_t>(wpg::WpgStatus::kOk)) << "tick " << k;
    most = std::max(most, static_cast<int>(a.last_record().qp_iterations));
  }
  ASSERT_GT(most, 1);

  // Capped at 1: the whole-body QP stops at its cap within a step.
  EXPECT_EQ(apply(a, t, param(7, app::ParamId::kWbcMaxIterations, 1.0)).command_status, kOk);
  bool capped = false;
  for (int k = 0; k < 400 && !capped; ++k) {
    run_tick(a, t++);
    capped = a.whole_body_tick().controller().output().qp_status == qp::QpStatus::kIterationLimit;
  }
  EXPECT_TRUE(capped);
  EXPECT_NE(a.tick_output().wbc_status, wbc::WbcStatus::kOk);

  // The MPC capped at 1 (the whole-body cap back at its default): plans fail.
  EXPECT_EQ(apply(a, t, param(8, app::ParamId::kWbcMaxIterations, 1000.0)).command_status, kOk);
  EXPECT_EQ(apply(a, t, param(9, app::ParamId::kWpgMaxIterations, 1.0)).command_status, kOk);
  bool plan_failed = false;
  for (int k = 0; k < 400 && !plan_failed; ++k) {
    run_tick(a, t++);
    plan_failed = a.last_record().plan_status != static_cast<std::uint8_t>(wpg::WpgStatus::kOk);
  }
  EXPECT_TRUE(plan_failed);
  std::printf("walking: most QP changes in a tick %d; capped at 1: QP %s, plan %s\n", most, capped ? "at its cap" : "solved",
              wpg::to_string(static_cast<wpg::WpgStatus>(a.last_record().plan_status)));
}

namespace {
App g_follow;
EchoBoard g_follow_board;

/// Mean forward velocity of the WPG's CoM reference and mean h_ext x over `ticks` ticks.
void measure(App& a, std::uint64_t& t, int ticks, double& v, double& f) {
  const double x0 = a.last_record().com_ref[0];
  f = 0;
  for (int i = 0; i < ticks; ++i) {
    run_tick(a, t++);
    f += a.walking().wrench_used()(0);
  }
  f /= ticks;
  v = (a.last_record().com_ref[0] - x0) / (ticks * 0.005);
}
}  // namespace

TEST(CommandsInTick, TheFollowersVelocityFollowsTheDampingAnOperatorSets) {
  // Eq. 17 with M = K = 0: B c_dot = f. Under a constant pull the follower walks at f / B; an
  // operator who doubles B over DDS halves it. f is the wrench the WPG planned with (the
  // estimate of the wrists' constant reading).
  App& a = g_follow;
  ASSERT_EQ(a.init(g_follow_board), Status::kOk);
  std::uint64_t t = 0;
  ASSERT_TRUE(run_until(a, t, 600, active));
  // A pull along the wrist sensors' axis that maps to the robot's forward direction (h_ext x).
  double w[6] = {0, 0, 0, 0, 0, 0};
  int axis = -1;
  double sign = 1.0;
  for (int i = 0; i < 3 && axis < 0; ++i) {
    w[i] = 10.0;
    g_follow_board.set_wrist_wrench(w);
    for (int k = 0; k < 40; ++k) run_tick(a, t++);
    const double hx = a.last_record().h_ext[0];
    if (std::abs(hx) > 15.0) {  // both wrists: 20 N forward or back
      axis = i;
      sign = hx > 0 ? 1.0 : -1.0;
    }
    w[i] = 0.0;
  }
  ASSERT_GE(axis, 0) << "no wrist axis maps to world x";
  w[axis] = 10.0 * sign;  // 20 N forward in total (eq. 7's f_x)
  g_follow_board.set_wrist_wrench(w);
  EXPECT_EQ(apply(a, t, mode(1, app::Behaviour::kFollow)).command_status, kOk);
  run_until(a, t, 1000, [](const app::TelemetryRecord&) { return false; });  // 5 s: start and settle
  double v1 = 0, f1 = 0;
  measure(a, t, 1280, v1, f1);  // 6.4 s: four gait cycles
  const double b1 = a.parameter(app::ParamId::kFollowDampingX);
  EXPECT_EQ(apply(a, t, param(2, app::ParamId::kFollowDampingX, 2 * b1)).command_status, kOk);
  run_until(a, t, 640, [](const app::TelemetryRecord&) { return false; });
  EXPECT_EQ(a.parameter(app::ParamId::kFollowDampingX), 2 * b1);
  double v2 = 0, f2 = 0;
  measure(a, t, 1280, v2, f2);
  std::printf("follower: f %.2f N, B %.0f: v %.4f m/s (f/B %.4f); B %.0f: v %.4f m/s (f/B %.4f)\n", f1, b1, v1, f1 / b1,
              2 * b1, v2, f2 / (2 * b1));
  EXPECT_GT(f1, 15.0);
  EXPECT_NEAR(v1, f1 / b1, 0.15 * f1 / b1);
  EXPECT_NEAR(v2, f2 / (2 * b1), 0.15 * f2 / (2 * b1));
  EXPECT_EQ(a.last_record().tick_status, static_cast<std::uint8_t>(wbc::TickStatus::kOk));
}

namespace {
App g_steps;
EchoBoard g_steps_board;
}  // namespace

TEST(CommandsInTick, TheTelemetryCarriesThePlansFootstepsOverTheHorizon) {
  App& a = g_steps;
  ASSERT_EQ(a.init(g_steps_board), Status::kOk);
  std::uint64_t t = 0;
  ASSERT_TRUE(run_until(a, t, 600, active));
  EXPECT_EQ(a.last_record().n_footsteps, 0u);  // standing: no landing planned
  EXPECT_EQ(apply(a, t, mode(1, app::Behaviour::kLead, 0.1)).command_status, kOk);
  int checked = 0, max_count = 0;
  for (int n = 0; n < 1200; ++n) {
    run_tick(a, t++);
    const app::TelemetryRecord& r = a.last_record();
    // The oracle: the published plan's landings after this tick's frame start, in time order.
    const wpg::Plan<double>& p = a.walking().generator().current_plan();
    const std::int64_t now_us = r.stamp_ns / 1000;
    int k = 0;
    for (int j = 0; j < wpg::kMaxFootsteps; ++j) {
      const wpg::Footstep<double>& s = p.steps[j].step;
      if (s.land_time_us == std::numeric_limits<std::int64_t>::max() || s.land_time_us <= now_us) continue;
      ASSERT_LT(k, r.n_footsteps) << "tick " << r.tick;
      EXPECT_EQ(r.footstep_foot[k], static_cast<std::uint8_t>(s.foot));
      EXPECT_EQ(r.footstep_pose[k][0], s.pose.x);
      EXPECT_EQ(r.footstep_pose[k][1], s.pose.y);
      EXPECT_EQ(r.footstep_pose[k][2], s.pose.yaw);
      EXPECT_EQ(r.footstep_land_ns[k], s.land_time_us * 1000);
      if (k > 0) {
        EXPECT_GT(r.footstep_land_ns[k], r.footstep_land_ns[k - 1]);
      }
      ++k;
    }
    ASSERT_EQ(k, r.n_footsteps) << "tick " << r.tick;
    for (; k < wpg::kMaxFootsteps; ++k) EXPECT_EQ(r.footstep_land_ns[k], 0);
    max_count = std::max(max_count, static_cast<int>(r.n_footsteps));
    ++checked;
  }
  EXPECT_EQ(checked, 1200);
  EXPECT_GE(max_count, 2);  // the 1.6 s horizon holds two landings of the 0.8 s steps
  // Walking forward at 0.1 m/s the planned landings lie ahead of the CoM.
  const app::TelemetryRecord& r = a.last_record();
  ASSERT_GT(r.n_footsteps, 0);
  EXPECT_GT(r.footstep_pose[r.n_footsteps - 1][0], r.com_ref[0]);
}

namespace {
App g_exec_app;
EchoBoard g_exec_board;
struct StepClock {
  core::Nanoseconds t{0};
  core::Nanoseconds now() {
    t += core::Nanoseconds(1000);  // 1 us per reading: every task within budget
    return t;
  }
};
}  // namespace

TEST(CommandsInTick, AnAbortStopsTheExecutiveToo) {
  // The abort reaches the controller's safe stop in kBoardRead; the executive follows it at once
  // (the rest of the frame runs as a safe-stopped one, its outcome and reason say so), instead of
  // running every task of a stopped controller and judging their overruns.
  App& a = g_exec_app;
  ASSERT_EQ(a.init(g_exec_board), Status::kOk);
  StepClock clock;
  exec::Executive<StepClock> ex;
  ASSERT_EQ(ex.configure(exec::kControllerFrameTable, exec::kControllerFrameTableSize, exec::ExecSettings{}, clock),
            Status::kOk);
  for (int i = 0; i < 500 && a.phase() != app::Phase::kActive; ++i) {
    (void)ex.run_frame(a, core::TickCounter(ex.ticks()).start());
  }
  ASSERT_EQ(a.phase(), app::Phase::kActive);
  EXPECT_GE(ex.ticks(), 400u);  // the 2 s ramp
  EXPECT_FALSE(ex.safe_stopped());
  app::CommandRecord abort;
  abort.sequence = 1;
  abort.kind = app::CommandKind::kAbort;
  ASSERT_EQ(a.commands().push(abort), Status::kOk);
  const exec::FrameOutcome o = ex.run_frame(a, core::TickCounter(ex.ticks()).start());
  EXPECT_EQ(a.phase(), app::Phase::kSafeStop);
  EXPECT_TRUE(o.entered_safe_stop);
  EXPECT_EQ(o.safe_stop_reason, exec::SafeStopReason::kCommanded);
  EXPECT_TRUE(ex.safe_stopped());
  EXPECT_EQ(ex.safe_stop_reason(), exec::SafeStopReason::kCommanded);
  EXPECT_EQ(o.tasks_run, 3u);  // read (the abort), then write and telemetry only
  EXPECT_EQ(a.last_record().phase, app::Phase::kSafeStop);
  EXPECT_EQ(a.last_record().command_kind, static_cast<std::uint8_t>(app::CommandKind::kAbort));
}

#pragma once
// Parameters of the walking pattern generator, read at initialisation; the
// mode and its weights can change at run time (Wpg::request()).
// Defaults: JVRC-1 (62.4 kg, CoM ~0.8 m, 0.20 x 0.08 m soles) and the spec's experiments
// (t_swf = 0.7 s, r_sth = 0.07 m, 0.1 m/s); the whole-body side passes the model's real values.
#include <cmath>
#include <cstdint>

#include "fw/wpg/config.hpp"
#include "fw/wpg/types.hpp"

namespace cocarry::wpg {

/// Which MPC of Sect. 3.2 runs.
enum class Mode : std::uint8_t {
  kStandard = 0,        ///< velocity tracking, no external wrench (Sect. 3.2.2, last sentence)
  kLeader = 1,          ///< CoM trajectory tracking with B, K (eq. 20-22), predicted wrench in s_z
  kLeaderWithWrench = 2,  ///< eq. 22 with the wrench in x: bounded and minimised
  kFollower = 3,        ///< impedance M, B, K on the predicted force (eq. 17-19)
};

constexpr const char* to_string(Mode m) {
  switch (m) {
    case Mode::kStandard: return "standard";
    case Mode::kLeader: return "leader";
    case Mode::kLeaderWithWrench: return "leader_wrench";
    case Mode::kFollower: return "follower";
  }
  return "?";
}

enum class Predictor : std::uint8_t {
  kConstant = 0,  ///< f_N = ... = f_1 = f_0 (the spec's choice)
  kLinear = 1,    ///< linear extrapolation of the last two MPC samples, clamped
  kMean = 2,      ///< constant = the mean of the last `predictor_window` samples (force_predictor.hpp)
};

/// The weights that differ per mode (Settings::for_mode; Wpg::request() switches them).
template <typename S>
struct ModeWeights {
  S w_track{S(10)};
  S w_track_lateral{S(0.01)};
  S w_zmp{S(1)};
};

template <typename S>
struct Settings {
  Mode mode{Mode::kStandard};
  Predictor predictor{Predictor::kConstant};
  int predictor_window{16};  ///< kMean: MPC samples averaged (16 x 100 ms = one default gait cycle), 1..32

  // Robot (eq. 7).
  S mass{S(62.4)};         ///< m [kg]
  S com_height{S(0.8)};    ///< c^z [m], constant
  S gravity{S(9.81)};      ///< g^z [m/s^2]

  // Feet.
  S sole_length{S(0.20)};  ///< [m] along the foot x axis
  S sole_width{S(0.08)};   ///< [m]
  S margin_x{S(0.02)};     ///< security margin on the ZMP box (eq. 13), each side [m]
  S margin_y{S(0.01)};
  /// Cap on the MPC QP's active-set changes per plan (a bounded solve time: the plan fails with
  /// kIterationLimit beyond it and the degraded behaviour of docs/wpg.md takes over).
  int qp_max_iterations = 300;
  S foot_separation{S(0.19)};  ///< nominal lateral distance of the sole centres [m]
  // Footstep bounds in the preceding foot's frame (eq. 15); y mirrored for a right foot.
  S step_x_min{S(-0.10)};
  S step_x_max{S(0.20)};
  /// |y| lower bound. The MPC's ZMP and sway costs grow with the stance width, so the stance
  /// settles on this bound (0.16 made the default gait 3 cm narrow and asymmetric): the default
  /// holds the nominal width within 5 mm.
  S step_y_min{S(0.185)};
  S step_y_max{S(0.26)};
  S max_turn_per_step{S(0.3)};  ///< [rad] planned yaw change per step

  // Step timing plan (alternating feet). Multiples of the 5 ms tick.
  std::int64_t single_support_us{700000};   ///< = t_swf
  std::int64_t double_support_us{100000};
  std::int64_t initial_double_support_us{800000};  ///< standing time before the first lift-off
  Foot first_swing_foot{Foot::kRight};
  bool walk{true};          ///< false: stand (double support) for ever
  S step_height{S(0.07)};   ///< r_sth [m]

  // Weights of eq. 19 / 22 and the footstep regulariser that keeps H positive definite.
  S w_track{S(10.0)};       ///< w_1
  S w_track_lateral{S(1.0)};  ///< factor on w_1 for the y axis (lateral sway is needed to walk)
  S w_jerk{S(1e-3)};        ///< w_2
  S w_zmp{S(1.0)};          ///< w_3
  S w_wrench_force{S(1e-5)};   ///< w_4 on f^x, f^y
  S w_wrench_torque{S(1e-4)};  ///< w_4 on n^x, n^y
  S w_footstep{S(1e-3)};    ///< pulls free footsteps towards the nominal step, fixes the unused ones
  /// Extra weight on the lateral component of that pull. Without it the ZMP and sway terms
  /// narrow the stance to the step_y_min bound (the spec's objective has no footstep term).
  S w_footstep_lateral{S(0)};

  S max_jerk{S(50)};        ///< |CoM jerk| bound [m/s^3] (simple bounds on u~)
  S w_stop{S(10)};          ///< recovery plans: weight of ||c_dot||^2, both axes (come to rest)
  /// Relaxed recovery (ZMP bounds dropped): w3 instead of w_zmp, so that the ZMP, and with it
  /// the CoM, returns to the support centre where a regular plan is feasible again.
  S w_zmp_relaxed{S(1000)};

  /// Reuse H, C and their factorisation from the gait-phase slot when their inputs are equal
  /// (config.hpp kPhaseWorkspaces). false: assemble everything and refactorise every tick (the
  /// reference the tests compare the fast path with).
  bool reuse_factorisations{true};

  // Follower impedance (eq. 17), per axis x, y.
  S imp_mass[2]{S(0), S(0)};        ///< M [kg]
  S imp_damping[2]{S(200), S(200)};  ///< B [N s/m]
  S imp_stiffness[2]{S(0), S(0)};   ///< K [N/m] about the CoM position at init()
  /// B [N s/m] across the tracking direction (the heading; world y without one) in place of
  /// imp_damping there; negative: off (imp_damping per world axis). A partner beside the robot
  /// (bucket) pulls across its heading through a sideways arm: a follower that resists lateral
  /// velocity with B pins the ZMP at the inner sole edges (eq. 18 also penalises the gait's own
  /// sway), a small B lets the CoM sway and give way (docs/wpg.md "Follower across its heading").
  S imp_damping_across{S(-1)};

  // Leader tracking gains (eq. 20), per axis.
  S lead_damping[2]{S(2.0), S(2.0)};    ///< B [1/s]
  S lead_stiffness[2]{S(1.0), S(0.2)};  ///< K [1/s^2]

  // Leader-with-wrench bounds (eq. 22) [N], [N m].
  S wrench_force_max{S(30)};
  S wrench_torque_max{S(5)};

  // Input sanity limits (bad input keeps the previous plan).
  S max_force{S(2000)};        ///< |f| per component [N]
  S max_torque{S(500)};        ///< |n| per component [N m]
  S min_normal_force{S(50)};   ///< m g - f_z must exceed this [N]
  S max_velocity{S(1.0)};      ///< |v_ref| per component [m/s]

  /// Defaults tuned per mode: velocity tracking needs a strong w_1; the leader and follower keep
  /// the ZMP centred first (w_3 >> w_1) so that a slowly growing pull is absorbed by leaning.
  static ModeWeights<S> mode_weights(Mode m) {
    ModeWeights<S> w;
    if (m == Mode::kStandard) {
      w = {S(10), S(0.01), S(1)};
    } else if (m == Mode::kFollower) {
      // Eq. 17-19 in both directions: a weaker lateral term (0.01, the former default) let the
      // ZMP centring win and a 35 N lateral push moved the CoM at 3 mm/s.
      w = {S(10), S(1), S(10)};
    } else {
      w = {S(1), S(0.1), S(10)};
    }
    return w;
  }
  void set_weights(const ModeWeights<S>& w) {
    w_track = w.w_track;
    w_track_lateral = w.w_track_lateral;
    w_zmp = w.w_zmp;
  }
  ModeWeights<S> weights() const { return {w_track, w_track_lateral, w_zmp}; }
  static Settings for_mode(Mode m) {
    Settings s;
    s.mode = m;
    s.set_weights(mode_weights(m));
    return s;
  }

  /// True when the settings are physically meaningful and fit the compile-time storage.
  bool validate() const {
    auto pos = [](S v) { return std::isfinite(v) && v > S(0); };
    auto nonneg = [](S v) { return std::isfinite(v) && v >= S(0); };
    if (predictor_window < 1 || predictor_window > 32) return false;
    if (qp_max_iterations < 1) return false;
    if (!pos(mass) || !pos(com_height) || !pos(gravity)) return false;
    if (!pos(sole_length) || !pos(sole_width) || !nonneg(margin_x) || !nonneg(margin_y)) return false;
    if (S(2) * margin_x >= sole_length || S(2) * margin_y >= sole_width) return false;
    if (!(step_x_min < step_x_max) || !(S(0) <= step_y_min && step_y_min < step_y_max)) return false;
    if (!pos(foot_separation) || !nonneg(max_turn_per_step) || !pos(step_height)) return false;
    if (single_support_us <= 0 || double_support_us <= 0 || initial_double_support_us < 0) return false;
    if (single_support_us % kTickUs != 0 || double_support_us % kTickUs != 0 ||
        initial_double_support_us % kTickUs != 0) {
      return false;
    }
    // Landings inside one horizon must fit the footstep storage.
    const std::int64_t step_us = single_support_us + double_support_us;
    const std::int64_t horizon_us = kHorizon * kSamplePeriodUs;
    if (horizon_us / step_us + 1 > kMaxFootsteps) return false;
    if (!pos(w_track) || !nonneg(w_track_lateral) || !pos(w_jerk) || !pos(w_zmp) || !pos(w_footstep)) return false;
    if (!nonneg(w_footstep_lateral)) return false;
    if (!pos(w_wrench_force) || !pos(w_wrench_torque)) return false;
    for (int a = 0; a < 2; ++a) {
      if (!nonneg(imp_mass[a]) || !nonneg(imp_damping[a]) || !nonneg(imp_stiffness[a])) return false;
      if (imp_mass[a] + imp_damping[a] + imp_stiffness[a] <= S(0)) return false;
      if (!nonneg(lead_damping[a]) || !nonneg(lead_stiffness[a])) return false;
    }
    if (!(imp_damping_across < S(0) || imp_damping_across > S(0)) || !(imp_damping_across < S(1e6))) return false;
    if (!pos(max_jerk) || !pos(w_stop) || !pos(w_zmp_relaxed)) return false;
    if (!nonneg(wrench_force_max) || !nonneg(wrench_torque_max)) return false;
    if (!pos(max_force) || !pos(max_torque) || !pos(min_normal_force) || !pos(max_velocity)) return false;
    return true;
  }
};

/// The run-time tunables of `from` (the follower impedance of eq. 17-19, the ZMP margins of
/// eq. 13, the MPC's iteration cap) copied into `to`: what Wpg::retune() changes; everything else of `to` stays.
template <typename S>
void copy_tunables(Settings<S>& to, const Settings<S>& from) {
  for (int a = 0; a < 2; ++a) {
    to.imp_mass[a] = from.imp_mass[a];
    to.imp_damping[a] = from.imp_damping[a];
    to.imp_stiffness[a] = from.imp_stiffness[a];
  }
  to.imp_damping_across = from.imp_damping_across;
  to.margin_x = from.margin_x;
  to.margin_y = from.margin_y;
  to.qp_max_iterations = from.qp_max_iterations;
}

}  // namespace cocarry::wpg

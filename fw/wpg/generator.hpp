#pragma once
// The walking pattern generator: plan() every 100 ms (major frame) solves the MPC of the
// configured mode and publishes the plan; sample() every 5 ms (minor frame) reads the published
// plan and returns the reference for the whole-body controller (CoM integrated from the planned
// jerk, Sect. 5; swing foot eq. 23-24). All storage is inside the object: make it static.
//
// Bad input never destroys the plan: plan() then returns a status and the previous plan stays
// published (its horizon covers 1.6 s); sample() reports kPlanExhausted after that, holds the
// last planned CoM position at rest and reports double support.
// A failed MPC (infeasible, solver failure) is never followed blindly: plan() solves a recovery
// plan from the current reference state instead (a stop: the step in progress lands where it was
// planned, then double support with the CoM coming to rest; the ZMP bounds relaxed only when no
// stop keeps the ZMP inside the support) and says so (kRecoveryStop / kRecoveryRelaxed). The
// phase stays in double support until a regular plan succeeds again; walking resumes by itself
// (if the command says walk) at the next plan() that starts in double support.
//
// Runtime commands (request()): mode, walk/stand, velocity, yaw rate; see command.hpp.
#include <cstdint>

#include "fw/wpg/command.hpp"
#include "fw/wpg/condensing.hpp"
#include "fw/wpg/force_predictor.hpp"
#include "fw/wpg/mpc_qp.hpp"
#include "fw/wpg/plan.hpp"
#include "fw/wpg/reference.hpp"
#include "fw/wpg/schedule.hpp"
#include "fw/wpg/settings.hpp"
#include "fw/wpg/step_plan.hpp"
#include "fw/wpg/swing_foot.hpp"
#include "solvers/qp/dense_qp.hpp"

namespace cocarry::wpg {

/// Inputs of one MPC sample.
template <typename S>
struct WpgInput {
  std::int64_t now_us{0};                 ///< must be on the 100 ms grid of init()
  Vec3<S> force{Vec3<S>::Zero()};         ///< measured f_ext at the CoM [N], world-aligned frame
  Vec3<S> torque{Vec3<S>::Zero()};        ///< measured n_ext [N m]
  Vec2<S> velocity_ref{Vec2<S>::Zero()};  ///< standard / leader reference velocity [m/s], world
  S heading_ref{0};                       ///< desired walking direction [rad]
};

/// What the last plan() did (telemetry, benchmarks).
struct PlanInfo {
  WpgStatus status{WpgStatus::kNotReady};
  qp::QpStatus qp_status{qp::QpStatus::kInvalidInput};
  int qp_iterations{0};
  int n{0};                  ///< decision variables
  int free_footsteps{0};
  bool hessian_changed{true};
  bool constraints_changed{true};
  bool zmp_rows_rebuilt{false};
  int phase_slot{0};         ///< solver workspace used (gait-phase offset, config.hpp)
  bool factorisation_reused{false};  ///< the slot's H and C matched: g / bounds-only solve
  WpgStatus mpc_status{WpgStatus::kNotReady};  ///< the regular MPC's own outcome (before any recovery)
  bool mode_switched{false};     ///< a requested mode change took effect in this plan()
  bool walk_started{false};      ///< a walk start (from standing) took effect in this plan()
  bool stop_started{false};      ///< a requested stop took effect in this plan()
};

/// kMaxN: QP variable capacity. The default fits every mode; Wpg<S, kVarsWithoutWrench> runs the
/// standard, leader and follower modes only (init() refuses kLeaderWithWrench) in far less memory.
template <typename S, int kMaxN = kMaxVars>
class Wpg {
 public:
  using Problem = MpcProblem<S, kMaxN>;
  using Workspace = qp::Workspace<S, kMaxN, 0, kZmpRows>;
  using Solution = qp::Solution<S, kMaxN, 0, kZmpRows>;

  /// Validates the settings, stands the CoM over the middle of the feet at rest and plans once.
  /// now_us: start time; walking (if Settings::walk) starts after initial_double_support_us.
  WpgStatus init(const Settings<S>& settings, const FootPose<S>& left, const FootPose<S>& right,
                 std::int64_t now_us);
  /// Same, from a given CoM state (finite; kInvalidSettings otherwise).
  WpgStatus init(const Settings<S>& settings, const FootPose<S>& left, const FootPose<S>& right,
                 std::int64_t now_us, const InitialCom<S>& com);

  /// 100 ms: solve and publish (or a recovery plan, or keep the previous plan, and say why).
  WpgStatus plan(const WpgInput<S>& in);

  /// 5 ms: the reference at time t_us (t0 of the plan <= t_us). Writes `out` always.
  WpgStatus sample(std::int64_t t_us, WpgReference<S>& out);

  /// Runtime command (command.hpp). Validated: NaN/Inf, |velocity| beyond max_velocity, a yaw
  /// rate the feet cannot follow (|yaw_rate| x step period > max_turn_per_step) or a mode beyond
  /// this generator's capacity give kInvalidCommand and the previous command stays. After the
  /// first accepted request() the command's velocity (heading frame) and the heading integrated
  /// from its yaw rate replace WpgInput::velocity_ref / heading_ref.
  WpgStatus request(const WpgCommand<S>& cmd);
  /// Weights used when `mode` becomes active (default: Settings::mode_weights; the init mode:
  /// the weights of the init() settings). Invalid (non-positive) weights: kInvalidSettings.
  WpgStatus set_mode_weights(Mode mode, const ModeWeights<S>& w);

  /// Run-time retuning: takes the follower impedance (imp_mass, imp_damping, imp_stiffness,
  /// eq. 17) and the ZMP security margins (margin_x, margin_y, eq. 13) from `from`, every other
  /// field stays. Effective from the next plan() (the cached factorisations are dropped: H
  /// depends on the impedance). The caller applies it in double support. Settings that fail
  /// validate() give kInvalidSettings and change nothing.
  WpgStatus retune(const Settings<S>& from);
  /// Replace the force predictor (nullptr: back to the one chosen in Settings).
  void set_predictor(ForcePredictor<S>* p) { custom_predictor_ = p; }

  const PlanInfo& info() const { return info_; }
  const qp::Info& qp_info() const { return qp_info_; }
  const Plan<S>& current_plan() const { return plans_.front(); }
  const Settings<S>& settings() const { return st_; }
  const GaitTiming& timing() const { return timing_; }
  const Problem& problem() const { return slots_[last_slot_].qp; }  ///< QP of the last plan()
  const Solution& solution() const { return sol_; }
  int phase_slots_in_use() const { return period_samples_; }
  WpgStatus last_status() const { return last_status_; }
  const WpgCommand<S>& command() const { return target_; }
  bool degraded() const { return degraded_; }   ///< the published plan is a recovery plan
  S heading() const { return heading_; }        ///< integrated heading (commanded use) [rad]

 private:
  /// One QP stream per gait-phase offset: the problem (its H and C), what they were assembled
  /// from, and the workspace holding their factorisation and the last active set.
  struct PhaseSlot {
    Problem qp{};
    Workspace ws{};
    MatrixInputs<S> inputs{};
    bool valid{false};  ///< qp's H and C belong to `inputs` and ws holds their factorisation
  };
  WpgStatus check_input(const WpgInput<S>& in) const;
  void planned_state_at(const Plan<S>& p, std::int64_t t_us, AxisState<S> (&x)[2]) const;
  void update_landed_feet(std::int64_t now_us);
  void wrench_at(const Plan<S>& p, std::int64_t t_us, Vec3<S>& f, Vec3<S>& n) const;
  void fill_plan(const WpgInput<S>& in, const Schedule<S>& sc, const GaitTiming& g, Plan<S>& out);
  ForcePredictor<S>& predictor();
  void apply_command_at_double_support(std::int64_t now_us, const AxisState<S> (&x0)[2]);
  void switch_mode(Mode m, const AxisState<S> (&x0)[2]);
  void invalidate_slots();
  /// Solves one QP into slot `ps` (kAll, or vectors only when its inputs match); true on success.
  bool solve_into(PhaseSlot& ps, const Schedule<S>& sc, const AxisState<S> (&x0)[2],
                  const TrackingReference<S>& ref, bool allow_reuse);
  WpgStatus recover(const WpgInput<S>& in, const AxisState<S> (&x0)[2], S heading, PhaseSlot& ps);

  Settings<S> st_{};
  GaitTiming timing_{};
  bool ready_{false};
  std::int64_t t_init_us_{0};
  std::uint32_t sequence_{0};
  WpgStatus last_status_{WpgStatus::kNotReady};
  PlanInfo info_{};
  qp::Info qp_info_{};
  qp::Settings qp_settings_{};

  FootPose<S> left_{}, right_{};        ///< sole poses after the landings up to the last plan()
  std::int64_t landings_done_{0};
  Vec2<S> lead_ref_{Vec2<S>::Zero()};   ///< leader reference position at the last plan()
  std::int64_t lead_ref_t_us_{0};
  Vec2<S> anchor_{Vec2<S>::Zero()};
  FixedLanding<S> fixed_{};             ///< known landing of the walk's last step (stop, recovery)
  bool degraded_{false};
  WpgCommand<S> target_{};              ///< the latest accepted command (init: the settings' mode / walk)
  bool commanded_{false};
  S heading_{0};
  std::int64_t last_plan_us_{0};
  ModeWeights<S> weights_[4]{};

  Condensing<S> cd_{};
  WrenchPrediction<S> pred_{};
  ConstantPredictor<S> constant_{};
  LinearPredictor<S> linear_{};
  MeanPredictor<S> mean_{};
  ForcePredictor<S>* custom_predictor_{nullptr};

  int phase_slot_for(std::int64_t now_us) const;
  void reset_slots();

  PhaseSlot slots_[kPhaseWorkspaces]{};
  int last_slot_{0};
  int period_samples_{1};  ///< slots in use: the step period in MPC samples, or 1
  Solution sol_{};
  PlanBuffer<S> plans_{};

  // 5 ms swing state (re-targetable cubics, eq. 23).
  std::int64_t swing_step_{-1};
  SwingCubic<S> swing_x_{}, swing_y_{}, swing_yaw_{};
};

extern template class Wpg<double, kMaxVars>;
extern template class Wpg<float, kMaxVars>;
extern template class Wpg<double, kVarsWithoutWrench>;
extern template class Wpg<float, kVarsWithoutWrench>;

}  // namespace cocarry::wpg

#pragma once
// The walking pattern generator: plan() every 100 ms (major frame) solves the MPC of the
// configured mode and publishes the plan; sample() every 5 ms (minor frame) reads the published
// plan and returns the reference for the whole-body controller (CoM integrated from the planned
// jerk, Sect. 5; swing foot eq. 23-24). All storage is inside the object: make it static.
//
// Bad input never destroys the plan: plan() then returns a status and the previous plan stays
// published (its horizon covers 1.6 s); sample() reports kPlanExhausted after that and holds the
// last planned CoM position at rest.
#include <cstdint>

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

  /// 100 ms: solve and publish (or keep the previous plan and say why).
  WpgStatus plan(const WpgInput<S>& in);

  /// 5 ms: the reference at time t_us (t0 of the plan <= t_us). Writes `out` always.
  WpgStatus sample(std::int64_t t_us, WpgReference<S>& out);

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

 private:
  WpgStatus check_input(const WpgInput<S>& in) const;
  void planned_state_at(const Plan<S>& p, std::int64_t t_us, AxisState<S> (&x)[2]) const;
  void update_landed_feet(std::int64_t now_us);
  void wrench_at(const Plan<S>& p, std::int64_t t_us, Vec3<S>& f, Vec3<S>& n) const;
  void fill_plan(const WpgInput<S>& in, const Schedule<S>& sc, Plan<S>& out);
  ForcePredictor<S>& predictor();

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

  Condensing<S> cd_{};
  WrenchPrediction<S> pred_{};
  ConstantPredictor<S> constant_{};
  LinearPredictor<S> linear_{};
  ForcePredictor<S>* custom_predictor_{nullptr};

  /// One QP stream per gait-phase offset: the problem (its H and C), what they were assembled
  /// from, and the workspace holding their factorisation and the last active set.
  struct PhaseSlot {
    Problem qp{};
    Workspace ws{};
    MatrixInputs<S> inputs{};
    bool valid{false};  ///< qp's H and C belong to `inputs` and ws holds their factorisation
  };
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

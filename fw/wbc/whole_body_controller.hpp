#pragma once
// Whole-body QP controller (Sect. 4): x = [qddot; lambda] (eq. 25), contact forces f = K_fc lambda
// (eq. 26), base objectives (eq. 28-29), base constraints (eq. 30-36: lambda >= 0, floating-base
// dynamics and torque limits, joint position/velocity limits through eq. 35), task library
// (eq. 37-43) and the subtask problems (eq. 44-50) as configurations of ONE QP storage sized for
// the largest (config.hpp): switching state never allocates or changes a capacity.
//
// Which state each tick starts from: the INTEGRATED MODEL STATE (q, v) of the previous tick
// (eq. 35), not the encoders. The joints are position-controlled: the command is the model state,
// so the QP's contact and hold constraints stay exactly consistent from tick to tick (feet do not
// drift in the model), and servo tracking error and encoder noise do not enter the acceleration
// problem. The measured state enters through the stabilizer (CoM/torso references, stabilizer.hpp)
// and through reset_state() (start-up, after a fault), which re-seeds the model state.
//
// Failure policy (QP without solution, non-finite references): qddot = -k_fail qdot is integrated
// instead, so the command keeps the last posture and its velocity decays to zero ("damp to the
// current posture"); status kQpFailed / kInvalidReference and a consecutive-failure count let the
// FSM act. The previous contact forces are cleared (no solution, no forces).
#include <cstdint>

#include <Eigen/Core>

#include "fw/core/status.hpp"
#include "fw/model/algorithms.hpp"
#include "fw/model/data.hpp"
#include "fw/model/model.hpp"
#include "fw/wbc/config.hpp"
#include "fw/wbc/settings.hpp"
#include "fw/wbc/task_math.hpp"
#include "solvers/qp/dense_qp.hpp"

namespace cocarry::wbc {

template <typename S, int NB, int NF>
class WholeBodyController {
 public:
  using ModelT = model::Model<S, NB, NF>;
  using DataT = model::Data<S, NB, NF>;
  static constexpr int kNv = ModelT::kMaxNv;
  static constexpr int kNq = ModelT::kMaxNq;
  static constexpr int kNj = kNv - 6;
  static constexpr int kMaxLambda = kMaxContactPoints * kMaxGenerators;
  static constexpr int kMaxN = kNv + kMaxLambda;
  static constexpr int kMaxEq = 6 + 6 * kFeet + 6 * (kMaxGraspPoints - 1);  ///< base dynamics, feet, hold pairs
  static constexpr int kMaxIneq = kNj;                                     ///< joint torque rows (eq. 34)
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  using Vec6 = Eigen::Matrix<S, 6, 1>;
  using Mat3 = Eigen::Matrix<S, 3, 3>;
  using ConfigVector = typename ModelT::ConfigVector;
  using TangentVector = typename ModelT::TangentVector;
  using JointVector = Eigen::Matrix<S, kNj, 1>;
  using Jacobian = typename DataT::Matrix6xNv;
  using QpProblem = qp::Problem<S, kMaxN, kMaxEq, kMaxIneq>;
  using QpWorkspace = qp::Workspace<S, kMaxN, kMaxEq, kMaxIneq>;
  using QpSolution = qp::Solution<S, kMaxN, kMaxEq, kMaxIneq>;

  struct Pose {
    Mat3 R = Mat3::Identity();
    Vec3 p = Vec3::Zero();  ///< [m] world
  };

  /// Everything the active subtask may read this tick (world frame). Unused fields are ignored
  /// but must be finite.
  struct References {
    Vec3 com = Vec3::Zero(), com_vel = Vec3::Zero(), com_acc = Vec3::Zero();  ///< c_des(t) (WPG/stabilizer)
    Mat3 torso_R = Mat3::Identity();                                         ///< theta_tsdes
    Vec3 swing_pos = Vec3::Zero(), swing_vel = Vec3::Zero(), swing_acc = Vec3::Zero();  ///< r_swdes(t), sole centre
    S swing_yaw = S(0), swing_yaw_rate = S(0);                               ///< [rad], [rad/s]
    Pose grasp[kMaxGraspPoints];                                             ///< p_grdes,i
    Pose object;                                                             ///< o_des
    /// Walking holds (SubtaskConfig::object_height): servo the object frame's height to
    /// object.p.z() alone (false: eq. 49-50 as written, no object task)
    bool object_height = false;
    JointVector posture = JointVector::Zero();                               ///< q_des (eq. 28)
    JointVector posture_weight = JointVector::Ones();  ///< per-joint factor on w_posture (eq. 28; 1 = uniform)
    S grasp_force[kMaxGraspPoints] = {};  ///< [N] measured force magnitude at each grasp point (guarded move)
    /// [N] world: force the object / partner applies at each grasp point (measured), entered in
    /// the dynamics of eq. 33 when WbcSettings::external_forces (see settings.hpp).
    Vec3 grasp_external_force[kMaxGraspPoints] = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  };

  struct Output {
    JointVector q_cmd = JointVector::Zero();     ///< [rad] commanded joint positions (eq. 35)
    JointVector qdot_cmd = JointVector::Zero();  ///< [rad/s]
    JointVector tau = JointVector::Zero();       ///< [N m] joint torques of the solution (eq. 33)
    ConfigVector q = ConfigVector::Zero();       ///< model state the next tick starts from
    TangentVector v = TangentVector::Zero();
    TangentVector qdd = TangentVector::Zero();   ///< solution (or the failure policy's damping)
    Vec3 contact_force[kFeet][kFootCorners] = {};  ///< [N] world, f = K_fc lambda (eq. 26)
    Vec6 foot_wrench[kFeet] = {Vec6::Zero(), Vec6::Zero()};  ///< [N; N m] world axes, at the sole centre
    bool squeeze_latched[kMaxGraspPoints] = {};  ///< guarded move stopped this grasp point
    bool squeeze_complete = false;               ///< every grasp point latched
    WbcState state = WbcState::kDoubleSupport;
    WbcStatus status = WbcStatus::kNotConfigured;
    qp::QpStatus qp_status = qp::QpStatus::kInvalidInput;
    qp::Info qp_info{};
    std::uint32_t consecutive_failures = 0;
    std::uint32_t tick = 0;
  };

  WholeBodyController() = default;

  /// Stores the model (by reference: it must outlive the controller), validates the settings
  /// and seeds the model state with (q0, 0). kInvalidInput for bad settings/frames or q0.
  [[nodiscard]] Status configure(const ModelT& model, const WbcSettings<S>& settings, const ConfigVector& q0);
  /// The subtask of the next ticks. Entering kSqueeze clears the guarded-move latches.
  [[nodiscard]] Status set_state(WbcState s);
  /// Re-seeds the model state (start-up, after a fault) from a measured/estimated state.
  [[nodiscard]] Status reset_state(const ConfigVector& q, const TangentVector& v);
  /// The QP's cap on active-set changes per tick, at run time (a bounded solve time); beyond it
  /// the tick fails over to the failure policy. kInvalidInput (nothing changed) below 1.
  [[nodiscard]] Status retune_iterations(int max_iterations);
  /// One 5 ms tick: assemble, solve (warm-started), integrate.
  const Output& update(const References& ref);

  const Output& output() const { return out_; }
  WbcState state() const { return state_; }
  const QpProblem& problem() const { return qp_; }
  const DataT& data() const { return data_; }
  const WbcSettings<S>& settings() const { return settings_; }
  int num_variables() const { return nv_ + n_lambda_; }
  /// Sole pose each contact's Baumgarte term pulls back to (valid while the foot is in contact).
  const Pose& contact_anchor(int foot) const { return contact_anchor_[foot]; }
  /// Contact-point Jacobian^T times generators (nv x n_lambda) of the last tick (eq. 34).
  const Eigen::Matrix<S, kNv, kMaxLambda>& contact_map() const { return JtK_; }

 private:
  enum FrameSlot { kSlotLeft = 0, kSlotRight, kSlotTorso, kSlotGrasp0, kSlotCount = kSlotGrasp0 + kMaxGraspPoints };

  bool references_finite(const References& ref) const;
  void compute_kinematics(const SubtaskConfig& cfg);
  void update_guard(const References& ref, const SubtaskConfig& cfg);
  void add_external_forces(const References& ref);
  void build_contact_map(const SubtaskConfig& cfg);
  void build_objective(const References& ref, const SubtaskConfig& cfg);
  void build_constraints(const SubtaskConfig& cfg);
  void add_frame_task(int slot, FrameTaskMode mode, const Pose& target, const Vec6& vel_des, const Vec6& acc_des,
                      const TaskGains<S>& gains, S weight);
  void add_task_rows(int dim, S weight);
  void extract_solution(const SubtaskConfig& cfg);
  void integrate_and_publish();
  void apply_failure(WbcStatus why);

  const ModelT* model_ = nullptr;
  WbcSettings<S> settings_{};
  bool configured_ = false;
  WbcState state_ = WbcState::kDoubleSupport;
  int nv_ = 0, nj_ = 0, n_lambda_ = 0;

  ConfigVector q_ = ConfigVector::Zero();
  TangentVector v_ = TangentVector::Zero();
  ConfigVector q_last_good_ = ConfigVector::Zero();

  DataT data_{};
  Jacobian J_[kSlotCount];
  Vec6 bias_[kSlotCount];
  bool slot_used_[kSlotCount] = {};
  Eigen::Matrix<S, 3, kNv> Jcom_ = Eigen::Matrix<S, 3, kNv>::Zero();
  Vec3 com_ = Vec3::Zero(), com_vel_ = Vec3::Zero(), com_bias_ = Vec3::Zero();
  Eigen::Matrix<S, 3, kMaxGenerators> G_[kFeet];
  Eigen::Matrix<S, kNv, kMaxLambda> JtK_ = Eigen::Matrix<S, kNv, kMaxLambda>::Zero();
  Pose latched_pose_[kMaxGraspPoints];
  Pose contact_anchor_[kFeet];        ///< sole pose when the foot entered contact (Baumgarte term)
  bool anchor_valid_[kFeet] = {false, false};

  // One task's rows (at most 6) before they are accumulated into H, g.
  Eigen::Matrix<S, 6, kNv> task_A_ = Eigen::Matrix<S, 6, kNv>::Zero();
  Vec6 task_b_ = Vec6::Zero();
  bool nonzero_[kNv] = {};

  QpProblem qp_{};
  QpWorkspace ws_{};
  QpSolution sol_{};
  Output out_{};
};

}  // namespace cocarry::wbc

#pragma once
// The carrying stage of the tick (frame-table task kMode, after the estimation, before the WPG):
// the carrying FSM (fw/fsm, spec Fig. 2/3) driven by the firmware's own measurements, its output
// mapped onto the mode (WPG behaviour, hold, velocity), the whole-body subtask (eq. 44-50) and the
// manipulation references (grasp set points, object set point).
//
//   inputs   tick; operator / mission commands; the WPG reference of the last tick (support phase,
//            stance = sole midpoint and mean yaw); the estimate (CoM velocity, wrist forces, sensor
//            health); forward kinematics of the grasp frames on the whole-body controller's model
//            state; the object pose: before the grasp from perception (PerceivedObject, relative
//            to the robot's stance and put into the firmware's world with its own stance), while
//            held from the anchor hand (the object moves with the grasp, Sect. 4.3.5); the last
//            QP status.
//   outputs  ModeCommand (a leader with nothing to track stands: the approach within tolerance,
//            a carry whose leader velocity is zero), WbcState, ManipulationReference, the
//            gripper command (SIL: the plant's grasp model reads it).
//
// Grasp frames (grasp_slots.hpp): fw/fsm's right / left hand frames are the whole-body
// controller's grasp points 0 / 1 (the model's "RightGrasp" / "LeftGrasp"), the case's body frame
// (chest, right shoulder) point 2. Hand orientation: fw/fsm's identity (palm down, fingers forward
// in the stance heading) is the hand's orientation in the standing posture q0 (a fixed offset per
// hand). A body frame is servoed in position only: its orientation is the link's, which the
// posture and the torso set (a 6D chest target would turn the whole torso to the case's normal).
//
// Allocation-free, no exceptions, bounded loops; all storage in the object.
#include <cmath>
#include <cstdint>

#include <Eigen/Geometry>

#include "fw/app/grasp_slots.hpp"
#include "fw/app/mode.hpp"
#include "fw/core/spatial/rotation.hpp"
#include "fw/core/spatial/yaw.hpp"
#include "fw/core/status.hpp"
#include "fw/estim/robot_state_estimator.hpp"
#include "fw/fsm/fsm.hpp"
#include "fw/fsm/measurements.hpp"
#include "fw/fsm/wbc_mapping.hpp"
#include "fw/model/algorithms.hpp"
#include "fw/wbc/whole_body_tick.hpp"
#include "fw/wpg/types.hpp"

namespace cocarry::app {

/// Parameters of the carrying stage (read at init).
struct CarrySettings {
  bool enabled = false;          ///< false: the mode comes from request_mode() (scripted modes)
  fsm::FsmSettings fsm{};
  fsm::CarryTask task = fsm::default_task(fsm::CaseId::kTable);
  double lead_vx = 0.1;          ///< [m/s] carrying velocity as leader, heading frame (Sect. 5: 0.1 m/s)
  double lead_vy = 0.0;          ///< [m/s]
  double lead_yaw_rate = 0.0;    ///< [rad/s]
  /// [m] mission: once the object moved this far (horizontally) since the carry started, the
  /// leader stops and the place is requested. 0: only an operator place request ends the carry.
  double carry_distance = 0.0;
  /// Hand set points: position and orientation (the case's, through the q0 offset), or position
  /// only (the orientation target is the hand's current orientation: a 2-DoF wrist, as JVRC-1's,
  /// cannot hold palm-down at every reachable point; a compromise on the 6D task then keeps the
  /// hand off its position target).
  bool hand_orientation = true;
  /// While carrying, the walking holds (eq. 49-50) also servo the anchor hand's height to where
  /// the lift left it (a one-row object task, docs/app.md). The one-handed side carry (bucket)
  /// needs it: with the arm held by the posture alone the hand rose with the leaning torso and
  /// took the partner's share. Off by default: on the stretcher it tilted the held end under the
  /// partner's pull spikes and the robot fell 19 s into the carry (SIL).
  bool hold_hand_height = false;
  /// Factor on the posture weight of the upper body (waist and arms) while carrying (carry, safe hold): the
  /// walking subtasks (eq. 49-50) have no hand task, and with the uniform posture weight the QP
  /// swung the held arms to track the CoM (hands bouncing 5 cm per step, then a fall). Raising the
  /// posture weight of every joint instead made the unloaded walk fall (legs against the swing).
  double carry_arm_posture_weight = 100.0;
  /// [m] the CoM is lowered by this much once the task started, whenever the robot neither
  /// manipulates nor holds (walking to the object, idle after the release; 0: the WPG's c_z): a
  /// body frame that takes the object from below (pipe_shoulder) walks in under it with the
  /// reserve its legs need to lift it, as a person ducks under a beam and straightens up to
  /// shoulder it, and stays low under it once it is placed (fw/app controller free_com_height()).
  double approach_crouch = 0.0;
  Status validate() const {
    if (!enabled) return Status::kOk;
    if (!ok(fsm.validate()) || !ok(task.validate())) return Status::kInvalidInput;
    const double v[] = {lead_vx, lead_vy, lead_yaw_rate, carry_distance};
    for (double x : v)
      if (!std::isfinite(x)) return Status::kInvalidInput;
    if (carry_distance < 0.0 || carry_distance > 100.0) return Status::kOutOfRange;
    if (!std::isfinite(carry_arm_posture_weight) || carry_arm_posture_weight < 0.0 || carry_arm_posture_weight > 1e4)
      return Status::kOutOfRange;
    if (!std::isfinite(approach_crouch) || approach_crouch < 0.0 || approach_crouch > 0.15) return Status::kOutOfRange;
    if (refusal(task) != nullptr) return Status::kInvalidInput;  // grasp_slots.hpp says why
    return Status::kOk;
  }
};

/// An object pose from perception (on the robot: vision; in SIL: the runner), relative to the
/// robot's stance frame: origin at the sole midpoint on the ground, x along the mean foot yaw, z up.
struct PerceivedObject {
  bool valid = false;
  std::uint64_t stamp_us = 0;                                       ///< [us] when it was seen
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               ///< [m] object frame O, stance frame
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< O -> stance frame
};

/// Operator commands to the carrying stage; each is latched until the FSM acts on it.
enum class CarryRequest : std::uint8_t {
  kStart = 0,   ///< idle -> walk to the object (cleared when the FSM leaves idle)
  kPlace,       ///< carry -> place (cleared when the FSM leaves carry)
  kReset,       ///< leave a safe state (cleared when the FSM leaves it)
  kLeader,      ///< role change to leader (one edge)
  kFollower,    ///< role change to follower (one edge)
};

/// Gripper command bits (hal has no gripper channel yet; the SIL runner reads it from the app).
inline constexpr std::uint8_t kGripRight = 1u << 0;
inline constexpr std::uint8_t kGripLeft = 1u << 1;

template <typename S>
class CarryStage {
 public:
  using ModelT = model::RobotModel<S>;
  using DataT = model::RobotData<S>;
  using ConfigVector = typename ModelT::ConfigVector;
  using Mat3 = Eigen::Matrix<S, 3, 3>;
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  static constexpr int kHands = 2;  ///< WBC grasp slots 0 (right), 1 (left)
  static constexpr int kArmJoints = 17;  ///< waist Y/P/R; shoulder P/R/Y, elbow P/Y, wrist R/Y per side
  static constexpr int kWaistPitch = 1;  ///< WAIST_P in the carried joints' list
  using JointVector = Eigen::Matrix<S, model::kNjoints, 1>;

  /// grasp_frame: the WBC's grasp frames [right, left]; body_frame: its grasp point 2, the model
  /// frame of the case's body frame (-1: the case has none; assign_grasp_slots()); q0: the
  /// standing posture (the hand orientation offsets). Not real-time.
  Status configure(const CarrySettings& s, const ModelT& m, DataT& d, const ConfigVector& q0, const int (&grasp_frame)[kHands],
                   int body_frame = -1) {
    settings_ = s;
    enabled_ = false;
    const Status v = s.validate();
    if (!ok(v)) return v;
    if (!s.enabled) return Status::kOk;
    model::forward_kinematics(m, d, q0);
    model::update_frame_placements(m, d);
    for (int i = 0; i < kHands; ++i) {
      if (grasp_frame[i] < 0) return Status::kInvalidInput;
      frame_[i] = grasp_frame[i];
    }
    body_ = body_frame_of(s.task);
    body_frame_ = body_frame;
    if ((body_ != fsm::BodyFrame::kCount) != (body_frame_ >= 0)) return Status::kInvalidInput;
    body_anchor_ = body_frame_ >= 0 && body_is_anchor(s.task);
    // Feet heading of q0 = 0 by construction (robot_standing_configuration).
    for (int i = 0; i < kHands; ++i) {
      const Mat3 R = d.oRf[frame_[i]];
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) hand_offset_[i](r, c) = static_cast<double>(R(r, c));
    }
    const char* arms[kArmJoints] = {"WAIST_Y", "WAIST_P", "WAIST_R", "R_SHOULDER_P", "R_SHOULDER_R", "R_SHOULDER_Y", "R_ELBOW_P", "R_ELBOW_Y",
                                    "R_WRIST_R", "R_WRIST_Y", "L_SHOULDER_P", "L_SHOULDER_R", "L_SHOULDER_Y",
                                    "L_ELBOW_P", "L_ELBOW_Y", "L_WRIST_R", "L_WRIST_Y"};
    for (int k = 0; k < kArmJoints; ++k) {
      arm_[k] = model::find_joint(model::robot::kTables, arms[k]);
      if (arm_[k] < 0) return Status::kInvalidInput;
    }
    // The torso task's target (eq. 49: q0's pelvis orientation turned with the feet's yaw) and the
    // waist pitch's range, for the carried posture (carried_waist_pitch()).
    torso_frame_ = model::find_frame(model::robot::kTables, "base_link");
    if (torso_frame_ < 0) return Status::kInvalidInput;
    model::update_frame_placement(m, d, torso_frame_);
    torso_q0_ = d.oRf[torso_frame_].template cast<double>();
    waist_pitch_lower_ = static_cast<double>(m.lower[arm_[kWaistPitch] + 1]);
    waist_pitch_upper_ = static_cast<double>(m.upper[arm_[kWaistPitch] + 1]);
    q0_posture_ = q0.template tail<model::kNjoints>();
    posture_ = q0_posture_;
    posture_weight_.setOnes();
    const Status f = fsm_.configure(s.fsm, s.task);
    if (!ok(f)) return f;
    clear_requests();
    mission_stop_ = false;
    carry_started_ = false;
    started_ = false;
    rel_valid_ = false;
    perceived_ = PerceivedObject{};
    enabled_ = true;
    return Status::kOk;
  }

  bool enabled() const { return enabled_; }
  /// The FSM has left its first idle (the start request was acted on).
  bool started() const { return started_; }
  const fsm::Fsm& fsm() const { return fsm_; }
  const fsm::FsmOutput& output() const { return fsm_.output(); }
  const fsm::FsmInputs& inputs() const { return in_; }
  const CarrySettings& settings() const { return settings_; }

  void perceive(const PerceivedObject& p) { perceived_ = p; }
  void request(CarryRequest r) {
    switch (r) {
      case CarryRequest::kStart: start_ = true; break;
      case CarryRequest::kPlace: place_ = true; break;
      case CarryRequest::kReset: reset_ = true; break;
      case CarryRequest::kLeader:
      case CarryRequest::kFollower:
        role_edge_ = true;
        role_ = r == CarryRequest::kLeader ? fsm::Role::kLeader : fsm::Role::kFollower;
        break;
    }
  }

  /// One tick. q_model: the whole-body controller's model state (the next tick starts from it).
  /// joints_ok: no joint lost (joint_health.hpp): a lost joint is a sensor fault of the carry.
  void step(std::uint64_t tick, const ModelT& m, DataT& d, const ConfigVector& q_model, const wpg::WpgReference<S>& ref,
            const estim::RobotStateEstimate<S>& est, bool qp_ok, bool joints_ok = true) {
    if (!enabled_) return;
    fill_inputs(tick, m, d, q_model, ref, est, qp_ok, joints_ok);
    const fsm::FsmOutput& o = fsm_.step(in_);
    after_step(o);
    posture_changed_ = false;
    if (o.state_changed && o.state == fsm::State::kCarry) {
      carry_anchor_z_ = anchor_p().z();  // where the lift left the anchor (model state)
      // The upper body holds where the lift left it, stiffly (walking subtasks: no hand task; the
      // waist bent forward for the reach and, pulled back to q0, raised the held hands).
      for (int k = 0; k < kArmJoints; ++k) {
        posture_(arm_[k]) = q_model(7 + arm_[k]);
        posture_weight_(arm_[k]) = static_cast<S>(settings_.carry_arm_posture_weight);
      }
      // The carry's torso task (eq. 49) rights the pelvis that the reach (eq. 46-48, no torso
      // task) leaned forward; the waist takes that lean up so the chest, the arms and the held
      // hands stay where the lift left them.
      model::update_frame_placement(m, d, torso_frame_);
      const Eigen::Matrix3d torso_target = core::rotation_z(in_.stance.yaw) * torso_q0_;
      posture_(arm_[kWaistPitch]) = static_cast<S>(
          carried_waist_pitch(d.oRf[torso_frame_].template cast<double>(), torso_target,
                              static_cast<double>(q_model(7 + arm_[kWaistPitch])), waist_pitch_lower_, waist_pitch_upper_));
      posture_changed_ = true;
    } else if (o.state_changed && o.state == fsm::State::kSafeHold) {
      // A fault while held: the upper body freezes where it is, as stiffly as in the carry. From
      // the carry that is already the posture; from the lift or the place, q0's uniform posture
      // let the QP swing the held arms with the CoM (eq. 49-50 have no hand task): the object
      // sagged, the partner took up to 250 N and the object slipped out (the fault campaign's
      // wrist dropout during the lift).
      for (int k = 0; k < kArmJoints; ++k) {
        posture_(arm_[k]) = q_model(7 + arm_[k]);
        posture_weight_(arm_[k]) = static_cast<S>(settings_.carry_arm_posture_weight);
      }
      posture_changed_ = true;
    } else if (o.state_changed) {
      // Every other state: q0's posture (the hands' own tasks place them), uniform weight; a
      // place keeps the carried arms as its posture reference.
      if (o.state != fsm::State::kPlace) posture_ = q0_posture_;
      posture_weight_.setOnes();
      posture_changed_ = true;
    }
  }

  /// The whole-body posture reference (eq. 28): q0, with the arms held where the lift left them
  /// during the carry (the walking subtasks 49-50 have no hand task: with q0's arms the hands
  /// drifted back to q0's height and tilted the carried object). posture_changed(): this tick.
  const JointVector& posture() const { return posture_; }
  const JointVector& posture_weight() const { return posture_weight_; }
  bool posture_changed() const { return posture_changed_; }

  /// The mode the FSM asks for (ModeLimits-valid: velocities only for the leader).
  ModeCommand mode() const {
    const fsm::FsmOutput& o = fsm_.output();
    return to_mode(o, o.state == fsm::State::kCarry && (mission_stop_ || place_));
  }
  wbc::WbcState wbc_state() const { return fsm::to_wbc_state(fsm_.output().problem); }
  std::uint8_t gripper() const { return grip_; }
  /// [m] largest distance of a grasp frame to its target this tick (0 without targets).
  double frame_error() const {
    const fsm::FsmOutput& o = fsm_.output();
    return o.grasp_count > 0 ? fsm::max_frame_error(in_, o.grasp, o.grasp_count) : 0.0;
  }
  /// [m] mean height error (set point - frame) of the hands the problem servos this tick: the
  /// grasp set points (pregrasp, squeeze, release) or the anchor's object set point (lift, place);
  /// 0 otherwise. manip: this tick's references (manipulation()).
  double hand_height_error(const wbc::ManipulationReference<S>& manip) const {
    const fsm::FsmOutput& o = fsm_.output();
    const wbc::WbcState w = wbc_state();
    if (w == wbc::WbcState::kHoldLift || w == wbc::WbcState::kHoldPlace) {
      return static_cast<double>(manip.object.p.z()) - anchor_p().z();
    }
    if (w != wbc::WbcState::kPregrasp && w != wbc::WbcState::kSqueeze && w != wbc::WbcState::kRelease) return 0.0;
    double e = 0.0;
    int n = 0;
    for (int k = 0; k < o.grasp_count && k < fsm::kMaxGraspPoints; ++k) {
      const int i = fsm::wrist_sensor_index(o.grasp[k].frame);
      if (i < 0) continue;
      e += o.grasp[k].position.z() - hand_p_[i].z();
      ++n;
    }
    return n > 0 ? e / n : 0.0;
  }
  /// Grasp frame position [right, left] (model state, this tick's forward kinematics).
  const Eigen::Vector3d& hand_position(int i) const { return hand_p_[i]; }

  /// The manipulation references of this tick; slots the case does not use follow their frame.
  void manipulation(wbc::ManipulationReference<S>& manip) const {
    const fsm::FsmOutput& o = fsm_.output();
    bool used[kHands] = {false, false};
    bool body_used = false;
    for (int k = 0; k < o.grasp_count && k < fsm::kMaxGraspPoints; ++k) {
      const int i = fsm::wrist_sensor_index(o.grasp[k].frame);
      if (i < 0) {
        if (body_frame_ < 0 || o.grasp[k].frame != body_) continue;
        body_used = true;  // position only: the link's own orientation
        manip.grasp[kBodySlot].p = o.grasp[k].position.template cast<S>();
        manip.grasp[kBodySlot].R = body_R_.template cast<S>();
        continue;
      }
      used[i] = true;
      manip.grasp[i].p = o.grasp[k].position.template cast<S>();
      manip.grasp[i].R = settings_.hand_orientation
                             ? Mat3((o.grasp[k].orientation.toRotationMatrix() * hand_offset_[i]).template cast<S>())
                             : Mat3(hand_R_[i].template cast<S>());
    }
    for (int i = 0; i < kHands; ++i) {
      if (used[i]) continue;
      manip.grasp[i].p = hand_p_[i].template cast<S>();
      manip.grasp[i].R = hand_R_[i].template cast<S>();
    }
    if (body_frame_ >= 0 && !body_used) {
      manip.grasp[kBodySlot].p = body_p_.template cast<S>();
      manip.grasp[kBodySlot].R = body_R_.template cast<S>();
    }
    // The carry's walking holds (eq. 49-50) servo the anchor's height alone (the WBC's object frame: the right hand, or the body frame of a grasp without hands), at the height
    // the lift left it (carry_anchor_z_): with the arms held only by the posture, the hand rose
    // with the torso (the waist leaning back to move the CoM against the load), took the
    // partner's share of the weight and leaned further (SIL, bucket: 0.80 -> 0.86 m, 29 -> 90 N).
    // On the hand, not on the object frame: a set point on O turned with the object's tilt
    // swings the hand by the lever to O (stretcher: 1 m; +-1.5 cm at the hands).
    if (settings_.hold_hand_height && o.state == fsm::State::kCarry && rel_valid_) {
      manip.object_height = true;
      const Eigen::Vector3d& a = anchor_p();
      manip.object.p = Vec3(static_cast<S>(a.x()), static_cast<S>(a.y()), static_cast<S>(carry_anchor_z_));
      manip.object.R = anchor_R().template cast<S>();
      return;
    }
    manip.object_height = false;
    // Object frame o of the WBC = the anchor grasp frame (slot 0, or the body slot of a grasp
    // without hands: assign_grasp_slots()): its set point is where the anchor is when the object
    // is at the FSM's o_des.
    if (o.object_target_valid && rel_valid_) {
      const Eigen::Isometry3d O = pose_of(o.object_target);
      const Eigen::Isometry3d H = O * rel_.inverse();
      manip.object.p = H.translation().template cast<S>();
      manip.object.R = H.linear().template cast<S>();
    } else {
      manip.object.p = anchor_p().template cast<S>();
      manip.object.R = anchor_R().template cast<S>();
    }
  }

  /// The waist pitch that keeps the chest's orientation in the world when the pelvis turns from
  /// `pelvis` to `pelvis_target` (world orientations): the pelvis' lean about its own y axis,
  /// E = pelvis_target^T pelvis, is added to the waist pitch (the waist pitch axis is the
  /// pelvis' y axis with the waist yaw at 0; exact for a lean in the sagittal plane), saturated
  /// to the joint's range [lower, upper].
  static double carried_waist_pitch(const Eigen::Matrix3d& pelvis, const Eigen::Matrix3d& pelvis_target,
                                    double waist_pitch, double lower, double upper) {
    const Eigen::Matrix3d E = pelvis_target.transpose() * pelvis;
    const double lean = std::atan2(E(0, 2), E(2, 2));
    return std::fmin(upper, std::fmax(lower, waist_pitch + lean));
  }

  /// FsmOutput -> ModeCommand. A leader with a zero velocity stands (the WPG leader would step in
  /// place and the quasi-static guards could never hold); stop: the carry is to end (the mission's
  /// distance or an operator's place request): the leader stands, the follower stops stepping
  /// but stays a follower. The follower WPG keeps stepping in place behind a partner who stopped
  /// (the CoM sways at the step frequency above the quasi-static speed: the place never came);
  /// the standing leader (K = 0) leans against the wrench, which pushes the held object into a
  /// partner who holds their end still: a positive feedback (SIL, stretcher: 15 -> 140 N in
  /// 3.5 s). The standing follower gives way to the wrench instead.
  static ModeCommand to_mode(const fsm::FsmOutput& o, bool stop) {
    ModeCommand c;
    c.behaviour = static_cast<Behaviour>(o.behaviour);
    c.hold = o.hold;
    if (c.behaviour == Behaviour::kFollow && stop) c.walk = false;
    if (c.behaviour == Behaviour::kLead) {
      const bool zero = o.vx == 0.0 && o.vy == 0.0 && o.yaw_rate == 0.0;
      if (zero || stop) {
        c.behaviour = Behaviour::kStand;
      } else {
        c.vx = o.vx;
        c.vy = o.vy;
        c.yaw_rate = o.yaw_rate;
      }
    }
    return c;
  }

  /// Stance (sole midpoint, mean yaw) of a WPG reference.
  static fsm::Stance stance_of(const wpg::WpgReference<S>& ref) {
    fsm::Stance s;
    s.x = 0.5 * (static_cast<double>(ref.left_foot.x) + static_cast<double>(ref.right_foot.x));
    s.y = 0.5 * (static_cast<double>(ref.left_foot.y) + static_cast<double>(ref.right_foot.y));
    const double a = static_cast<double>(ref.left_foot.yaw), b = static_cast<double>(ref.right_foot.yaw);
    s.yaw = core::wrap_angle(core::mean_yaw(a, b));
    return s;
  }

  /// A perceived pose (stance frame) in the world of a stance.
  static fsm::ObjectPose to_world(const PerceivedObject& p, const fsm::Stance& s) {
    const Eigen::Quaterniond Rz(Eigen::AngleAxisd(s.yaw, Eigen::Vector3d::UnitZ()));
    fsm::ObjectPose o;
    o.position = Eigen::Vector3d(s.x, s.y, 0.0) + Rz * p.position;
    o.orientation = (Rz * p.orientation).normalized();
    return o;
  }

 private:
  static bool holding(fsm::State s) {
    return s == fsm::State::kLift || s == fsm::State::kCarry || s == fsm::State::kPlace || s == fsm::State::kSafeHold;
  }
  static Eigen::Isometry3d pose_of(const fsm::ObjectPose& o) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = o.orientation.toRotationMatrix();
    T.translation() = o.position;
    return T;
  }
  void clear_requests() { start_ = place_ = reset_ = role_edge_ = false; }
  // The WBC's object anchor (assign_grasp_slots()): the right hand, or the body frame of a grasp
  // without hands.
  const Eigen::Vector3d& anchor_p() const { return body_anchor_ ? body_p_ : hand_p_[0]; }
  const Eigen::Matrix3d& anchor_R() const { return body_anchor_ ? body_R_ : hand_R_[0]; }

  void fill_inputs(std::uint64_t tick, const ModelT& m, DataT& d, const ConfigVector& q_model,
                   const wpg::WpgReference<S>& ref, const estim::RobotStateEstimate<S>& est, bool qp_ok,
                   bool joints_ok) {
    const fsm::State state = fsm_.state();
    fsm::FsmInputs& in = in_;
    in.tick = tick;
    in.command.start = start_;
    in.command.place = place_ || mission_stop_;
    in.command.reset = reset_;
    in.command.role_change = role_edge_;
    in.command.requested_role = role_;
    role_edge_ = false;
    in.command.lead_vx = settings_.lead_vx;
    in.command.lead_vy = settings_.lead_vy;
    in.command.lead_yaw_rate = settings_.lead_yaw_rate;
    in.support = ref.phase;
    in.stance = stance_of(ref);
    in.com_vel = est.com_vel.template cast<double>();
    for (int i = 0; i < fsm::kWrists; ++i) in.wrist_force[i] = est.hand_force_world[i].template cast<double>();
    // The estimates the FSM thresholds: the wrist wrenches and the attitude (its CoM velocity). A
    // rejected encoder or ankle sample (in SIL: the unloaded swing ankle's servo ringing, flagged
    // by the board) degrades the stabilizer's feedback only (docs/wbc.md), not the carrying; a
    // joint lost for good (a silent driver, an alarm) is a sensor fault.
    in.sensors_ok = ok(est.wrench_status) && ok(est.attitude_status) && joints_ok;
    in.qp_ok = qp_ok;
    // Forward kinematics of the grasp frames on the model state.
    model::forward_kinematics(m, d, q_model);
    for (int i = 0; i < kHands; ++i) {
      model::update_frame_placement(m, d, frame_[i]);
      hand_p_[i] = d.opf[frame_[i]].template cast<double>();
      hand_R_[i] = d.oRf[frame_[i]].template cast<double>();
    }
    for (auto& p : in.frame_position) p.setZero();
    in.frame_position[static_cast<int>(fsm::BodyFrame::kRightHand)] = hand_p_[0];
    in.frame_position[static_cast<int>(fsm::BodyFrame::kLeftHand)] = hand_p_[1];
    if (body_frame_ >= 0) {
      model::update_frame_placement(m, d, body_frame_);
      body_p_ = d.opf[body_frame_].template cast<double>();
      body_R_ = d.oRf[body_frame_].template cast<double>();
      in.frame_position[static_cast<int>(body_)] = body_p_;
    }
    Eigen::Isometry3d H = Eigen::Isometry3d::Identity();
    H.linear() = anchor_R();
    H.translation() = anchor_p();
    if (holding(state) && rel_valid_) {
      // Held: the object moves with the anchor.
      const Eigen::Isometry3d O = H * rel_;
      in.object.position = O.translation();
      in.object.orientation = Eigen::Quaterniond(O.linear()).normalized();
      in.object_valid = true;
    } else {
      in.object_valid = perceived_.valid;
      if (perceived_.valid) {
        in.object = to_world(perceived_, in.stance);
        // The anchor -> object transform, latched on the last tick before the hold.
        rel_ = H.inverse() * pose_of(in.object);
        rel_valid_ = true;
      }
    }
  }

  void after_step(const fsm::FsmOutput& o) {
    if (o.state != fsm::State::kIdle) {
      start_ = false;
      started_ = true;
    }
    if (o.state == fsm::State::kPlace) place_ = false;
    if (o.state != fsm::State::kSafeStop && o.state != fsm::State::kSafeHold) reset_ = false;
    // Mission: stop and place once the object travelled carry_distance in the carry.
    if (o.state == fsm::State::kCarry) {
      if (!carry_started_) {
        carry_started_ = true;
        carry_origin_ = in_.object.position;
      }
      if (settings_.carry_distance > 0.0 &&
          (in_.object.position - carry_origin_).template head<2>().norm() >= settings_.carry_distance) {
        mission_stop_ = true;
      }
    } else if (carry_started_) {
      carry_started_ = false;
      mission_stop_ = false;
    }
    grip_ = 0;
    const fsm::State s = o.state;
    if (s == fsm::State::kSqueeze || holding(s)) {
      for (int k = 0; k < o.grasp_count && k < fsm::kMaxGraspPoints; ++k) {
        const int i = fsm::wrist_sensor_index(o.grasp[k].frame);
        if (i == 0) grip_ = static_cast<std::uint8_t>(grip_ | kGripRight);
        if (i == 1) grip_ = static_cast<std::uint8_t>(grip_ | kGripLeft);
      }
      if (s == fsm::State::kSafeHold) grip_ = last_grip_;  // frozen targets: keep what was closed
    }
    last_grip_ = grip_;
  }

  CarrySettings settings_{};
  bool enabled_ = false;
  fsm::Fsm fsm_{};
  fsm::FsmInputs in_{};
  int frame_[kHands] = {-1, -1};
  Eigen::Matrix3d hand_offset_[kHands] = {Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity()};
  Eigen::Vector3d hand_p_[kHands] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  Eigen::Matrix3d hand_R_[kHands] = {Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity()};
  fsm::BodyFrame body_ = fsm::BodyFrame::kCount;  ///< the case's body frame (kCount: none)
  int body_frame_ = -1;                           ///< its model frame (WBC grasp point 2)
  bool body_anchor_ = false;                      ///< the body frame is the object anchor (no hand)
  Eigen::Vector3d body_p_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d body_R_ = Eigen::Matrix3d::Identity();
  PerceivedObject perceived_{};
  Eigen::Isometry3d rel_ = Eigen::Isometry3d::Identity();  ///< anchor -> object O
  bool rel_valid_ = false;
  bool start_ = false, place_ = false, reset_ = false, role_edge_ = false;
  fsm::Role role_ = fsm::Role::kFollower;
  bool mission_stop_ = false;
  bool carry_started_ = false;
  bool started_ = false;
  Eigen::Vector3d carry_origin_ = Eigen::Vector3d::Zero();
  std::uint8_t grip_ = 0, last_grip_ = 0;
  int arm_[kArmJoints] = {};
  int torso_frame_ = -1;
  Eigen::Matrix3d torso_q0_ = Eigen::Matrix3d::Identity();  ///< the torso frame in q0 (feet yaw 0)
  double waist_pitch_lower_ = 0.0, waist_pitch_upper_ = 0.0;  ///< [rad]
  JointVector q0_posture_ = JointVector::Zero(), posture_ = JointVector::Zero();
  JointVector posture_weight_ = JointVector::Ones();
  bool posture_changed_ = false;
  double carry_anchor_z_ = 0.0;  ///< [m] the anchor's height at the start of the carry (its set point)
};

}  // namespace cocarry::app

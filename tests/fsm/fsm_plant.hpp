#pragma once
// A scripted stand-in for the robot, the partner and the object around the FSM: each tick it
// turns the FSM's last output into the next inputs as an ideal controller would (the stance
// follows the approach velocity, the grasp frames move to their targets at a bounded speed, the
// object rises with the hands, the wrists feel the contact / the weight share). Its numbers are
// its own (speeds, forces, the partner's walk), chosen so that every nominal guard is met, and
// every fault can be injected on top.
#include <cmath>
#include <cstdint>

#include "fw/fsm/fsm.hpp"

namespace cocarry::fsm::testing {

struct PlantScript {
  double frame_speed = 0.25;      ///< [m/s] grasp frames to their targets
  double object_speed = 0.05;     ///< [m/s] object height to its set point (lift, place)
  double contact_force = 30.0;    ///< [N] normal force at a sensed contact (squeeze, body grasp hold)
  double weight_share = 20.0;     ///< [N] the robot's share of the weight (hand-borne cases)
  double carry_speed = 0.1;       ///< [m/s] the walk of the carry (leader command / partner's pace)
  double carry_duration = 3.0;    ///< [s]
  double start_after = 1.0;       ///< [s] in idle before the operator's start
  std::uint32_t ds_ticks = 20;    ///< gait: double support 0.1 s ...
  std::uint32_t ss_ticks = 140;   ///< ... single support 0.7 s (t_swf, Sect. 5)
};

class Plant {
 public:
  static constexpr double kDt = 0.005;

  Plant(const CarryTask& task, const ObjectPose& object, const PlantScript& script = {})
      : task_(task), script_(script) {
    in_.tick = 0;
    in_.object = object;
    in_.object_valid = true;
    in_.stance = Stance{0.0, 0.0, 0.0};
    for (Eigen::Vector3d& p : in_.frame_position) p = Eigen::Vector3d(0.1, 0.0, 0.9);
  }

  FsmInputs& inputs() { return in_; }
  const FsmInputs& inputs() const { return in_; }
  double carried_distance() const { return carried_; }

  /// Next inputs from the FSM's output of the last tick.
  void advance(const FsmOutput& out) {
    ++in_.tick;
    // A healthy robot unless a test injects otherwise for this tick.
    in_.qp_ok = true;
    in_.sensors_ok = true;
    in_.object_valid = true;
    in_.command.reset = false;
    in_.command.role_change = false;
    const CarryCase& c = carry_case(task_.case_id);
    if (out.state != State::kCarry) carry_ticks_ = 0;

    // Operator: start once after start_after in idle; place once the carry walk is over.
    in_.command.start = out.state == State::kIdle && !started_ && seconds_in(out) >= script_.start_after;
    if (out.state == State::kWalkToObject) started_ = true;
    in_.command.lead_vx = 0.0;
    in_.command.place = false;

    // Walking: the approach follows the FSM's velocity; the carry walks carry_duration.
    double vx = 0.0, vy = 0.0, wz = 0.0;
    if (out.state == State::kWalkToObject) {
      vx = out.vx;
      vy = out.vy;
      wz = out.yaw_rate;
    } else if (out.state == State::kCarry) {
      const bool walking = carry_ticks_ * kDt < script_.carry_duration;
      ++carry_ticks_;
      in_.command.lead_vx = walking ? script_.carry_speed : 0.0;
      // Leader: the FSM passes the command through; follower: the partner's pace.
      vx = out.behaviour == Behaviour::kLead ? out.vx : in_.command.lead_vx;
      in_.command.place = !walking && gait_tick_ == 0;
    }
    const bool moving = vx != 0.0 || vy != 0.0 || wz != 0.0;
    advance_gait(moving);
    const double cy = std::cos(in_.stance.yaw), sy = std::sin(in_.stance.yaw);
    const Eigen::Vector3d v_world(cy * vx - sy * vy, sy * vx + cy * vy, 0.0);
    in_.stance.x += v_world.x() * kDt;
    in_.stance.y += v_world.y() * kDt;
    in_.stance.yaw += wz * kDt;
    in_.com_vel = v_world;
    if (out.state == State::kCarry) {
      in_.object.position += v_world * kDt;  // the object moves with the robot
      carried_ += v_world.norm() * kDt;
    }

    // Object height to its set point while held (lift, place).
    if ((out.state == State::kLift || out.state == State::kPlace) && out.object_target_valid) {
      const double dz = out.object_target.position.z() - in_.object.position.z();
      in_.object.position.z() += std::fmax(-script_.object_speed * kDt, std::fmin(script_.object_speed * kDt, dz));
    }

    // Grasp frames: carried along by the robot until they have targets, then to their targets.
    if (out.grasp_count == 0) {
      for (int f = 0; f < kBodyFrameCount; ++f) {
        const double side = f == static_cast<int>(BodyFrame::kLeftHand) ? 0.2 : -0.2;
        in_.frame_position[f] = Eigen::Vector3d(in_.stance.x + cy * 0.15 - sy * side,
                                                in_.stance.y + sy * 0.15 + cy * side, 0.85);
      }
    }
    for (int i = 0; i < out.grasp_count; ++i) {
      Eigen::Vector3d& p = in_.frame_position[static_cast<int>(out.grasp[i].frame)];
      const Eigen::Vector3d d = out.grasp[i].position - p;
      const double step = script_.frame_speed * kDt;
      p += d.norm() > step ? Eigen::Vector3d(d * (step / d.norm())) : d;
    }

    // Wrist forces on the robot.
    for (Eigen::Vector3d& f : in_.wrist_force) f.setZero();
    const int hands = hand_count(c, task_.variant);
    for (int i = 0; i < out.grasp_count; ++i) {
      const GraspTarget& g = out.grasp[i];
      const int w = wrist_sensor_index(g.frame);
      if (w < 0) continue;
      const bool at_contact = (in_.frame_position[static_cast<int>(g.frame)] - g.position).norm() < 0.01;
      const bool placed = out.state == State::kPlace && out.object_target_valid &&
                          std::fabs(in_.object.position.z() - out.object_target.position.z()) < 0.005;
      switch (out.state) {
        case State::kSqueeze:
          if (at_contact) in_.wrist_force[w] = -script_.contact_force * g.approach;
          break;
        case State::kLift:
        case State::kCarry:
        case State::kPlace:
          if (!c.weight_on_wrists) {
            in_.wrist_force[w] = -script_.contact_force * g.approach;  // the squeeze holds a body grasp
          } else if (!placed) {
            in_.wrist_force[w] = Eigen::Vector3d(0.0, 0.0, -script_.weight_share / hands);
          }
          break;
        default:
          break;
      }
    }
  }

 private:
  double seconds_in(const FsmOutput& out) const {
    return static_cast<double>(out.tick - out.state_entry_tick) * kDt;
  }
  // DS / LSS / RSS cycle while moving; a step in progress is finished before standing.
  void advance_gait(bool moving) {
    if (!moving && gait_tick_ == 0) {
      in_.support = wpg::SupportPhase::kDoubleSupport;
      return;
    }
    gait_tick_ = (gait_tick_ + 1) % (script_.ds_ticks + script_.ss_ticks);
    if (gait_tick_ == 0) ++steps_;
    const bool ss = gait_tick_ >= script_.ds_ticks;
    in_.support = !ss ? wpg::SupportPhase::kDoubleSupport
                      : (steps_ % 2 == 0 ? wpg::SupportPhase::kLeftSingleSupport : wpg::SupportPhase::kRightSingleSupport);
  }

  CarryTask task_;
  PlantScript script_;
  FsmInputs in_{};
  bool started_ = false;
  std::uint32_t gait_tick_ = 0;
  std::uint32_t steps_ = 0;
  std::uint64_t carry_ticks_ = 0;
  double carried_ = 0.0;
};

/// The object of a case at a resting pose in the world (yawed, away from the robot's start).
inline ObjectPose resting_object(CaseId id, double yaw = 0.3) {
  ObjectPose o;
  o.position = Eigen::Vector3d(2.0, 1.0, carry_case(id).typical_height);
  o.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return o;
}

/// Runs the plant and the FSM until `until` holds for the FSM's output or max_ticks pass;
/// returns true when it held. `on_tick(out)` sees every output.
template <typename Until, typename OnTick>
bool run_until(Fsm& fsm, Plant& plant, Until until, OnTick on_tick, int max_ticks = 40000) {
  for (int i = 0; i < max_ticks; ++i) {
    const FsmOutput& out = fsm.step(plant.inputs());
    on_tick(out);
    if (until(out)) return true;
    plant.advance(out);
  }
  return false;
}

template <typename Until>
bool run_until(Fsm& fsm, Plant& plant, Until until, int max_ticks = 40000) {
  return run_until(fsm, plant, until, [](const FsmOutput&) {}, max_ticks);
}

}  // namespace cocarry::fsm::testing

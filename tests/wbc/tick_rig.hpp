#pragma once
// Kinematic loop around the estimation and whole-body stages for the firmware robot (JVRC-1), in
// the application's order (estimate from last tick's model state, then stabilizer + QP). It is
// NOT a physical closed loop: there is no plant. The "robot" is the tick's own integrated model
// state, and every sensor is synthesised from the controller's own output:
//   - the ankle F/T read the QP's contact forces of the previous tick (moved by `cop_shift` when a
//     test injects a ZMP error), so the measured ZMP is the ZMP the QP itself realised;
//   - the IMU reads the model base's angular velocity and gravity (no tilt error unless injected);
//   - the encoders read the previous command;
//   - the wrists read a wrench the test chooses (`wrist_force` applied at `wrist_contact`; zero
//     by default), and `h_applied` is that wrench summed at the model CoM from the contact points.
// What it can show: the plumbing of the stages, the stabilizer's laws on an ideal tracker, the
// fault outcomes, the estimator against applied wrenches. What it cannot: robustness to a plant
// (contacts, compliance, delays); that is the SIL's job (docs/sim.md, docs/app.md).
#include <cmath>

#include <Eigen/Geometry>

#include "fw/wbc/whole_body_tick.hpp"

namespace cocarry::wbc::testing {

template <typename S>
struct TickRig {
  using Tick = WholeBodyTick<S>;
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  using Mat3 = Eigen::Matrix<S, 3, 3>;
  model::RobotModel<S> model;
  model::RobotData<S> data;  ///< the test's own kinematics (sensor synthesis)
  typename model::RobotModel<S>::ConfigVector q0;
  TickSettings<S> settings;
  estim::RobotStateSettings<S> est_settings;
  estim::RobotStateEstimator<S> estimator;
  Tick tick;
  wpg::WpgReference<S> ref;
  estim::RobotSensors<S> sensors;
  ManipulationReference<S> manip;
  Vec3 c0 = Vec3::Zero();
  std::uint64_t now_us = 0;
  Vec3 cop_shift = Vec3::Zero();  ///< [m] world: added to the measured centre of pressure of both feet
  /// Wrist loads, index = grasp point (0 right, 1 left): the force the environment applies to the
  /// hand [N, world], at the point `wrist_contact` [m, wrist sensor frame]. No moment of its own.
  Vec3 wrist_force[2] = {Vec3::Zero(), Vec3::Zero()};
  Vec3 wrist_contact[2] = {Vec3::Zero(), Vec3::Zero()};
  /// [N; N m] the applied wrist loads summed at the CoM of the state the sensors were synthesised
  /// from (world axes): force sum F_i, moment sum (p_i - c) x F_i, from the contact points p_i.
  Eigen::Matrix<S, 6, 1> h_applied = Eigen::Matrix<S, 6, 1>::Zero();

  /// Defaults of robot_default_tick_settings(); `edit` may change them before configure().
  template <typename Edit>
  Status init(Edit edit) {
    settings = TickSettings<S>{};
    est_settings = estim::RobotStateSettings<S>{};
    cop_shift.setZero();
    for (int i = 0; i < 2; ++i) {
      wrist_force[i].setZero();
      wrist_contact[i].setZero();
    }
    h_applied.setZero();
    if (!ok(model::build_robot_model(model)) || !ok(robot_default_tick_settings(settings)) ||
        !ok(estim::robot_default_state_settings(est_settings)) || !ok(robot_standing_configuration(model, data, q0))) {
      return Status::kInvalidInput;
    }
    edit(settings);
    Status s = tick.configure(model, settings, q0);
    if (!ok(s)) return s;
    s = estimator.configure(model, est_settings, Eigen::Quaternion<S>(q0(6), q0(3), q0(4), q0(5)));
    if (!ok(s)) return s;
    model::center_of_mass(model, data, q0);
    c0 = data.com;
    model::update_frame_placements(model, data);
    const Vec3 pl = data.opf[settings.wbc.foot_frame[0]], pr = data.opf[settings.wbc.foot_frame[1]];
    ref = wpg::WpgReference<S>{};
    ref.com_pos = c0;
    ref.zmp = c0.template head<2>();
    ref.left_foot.x = pl.x();
    ref.left_foot.y = pl.y();
    ref.right_foot.x = pr.x();
    ref.right_foot.y = pr.y();
    ref.phase = wpg::SupportPhase::kDoubleSupport;
    for (int i = 0; i < 2; ++i) {
      manip.grasp[i].R = data.oRf[settings.wbc.grasp_frame[i]];
      manip.grasp[i].p = data.opf[settings.wbc.grasp_frame[i]];
    }
    manip.object.R = manip.grasp[0].R;
    manip.object.p = manip.grasp[0].p;
    now_us = 0;
    return Status::kOk;
  }
  Status init() {
    return init([](TickSettings<S>&) {});
  }

  /// LIPM-consistent CoM reference c0 + (dx, dy) sin(w t) (z constant), ZMP = c - cdd / omega^2.
  void sway(S t, S ax, S ay, S w) {
    const S g = settings.stabilizer.gravity, omega2 = g / c0.z();
    ref.com_pos = c0 + Vec3(ax * std::sin(w * t), ay * std::sin(w * t), S(0));
    ref.com_vel = Vec3(ax * w * std::cos(w * t), ay * w * std::cos(w * t), S(0));
    ref.com_acc = Vec3(-ax * w * w * std::sin(w * t), -ay * w * w * std::sin(w * t), S(0));
    ref.zmp = (ref.com_pos - ref.com_acc / omega2).template head<2>();
  }

  /// Sensors read from the tick's model state (and the QP's forces) of the last tick.
  void synthesise() {
    const auto& w = tick.controller().output();
    model::forward_kinematics(model, data, w.q);
    model::update_frame_placements(model, data);
    for (int foot = 0; foot < kFeet; ++foot) {
      // Ground wrench at the sole centre (world axes) -> sensor frame at the sensor origin.
      const Vec3 p_sole = data.opf[settings.wbc.foot_frame[foot]];
      const int fs = est_settings.ankle_sensor_frame[foot];
      const Mat3 Rs = data.oRf[fs];
      const Vec3 f = w.foot_wrench[foot].template head<3>();
      const Vec3 n = w.foot_wrench[foot].template tail<3>() + cop_shift.cross(f);
      sensors.ankle[foot].force = Rs.transpose() * f;
      sensors.ankle[foot].torque = Rs.transpose() * (n + (p_sole - data.opf[fs]).cross(f));
      sensors.ankle[foot].stamp_us = now_us;
    }
    model::center_of_mass(model, data, w.q);
    const Vec3 com = data.com;
    h_applied.setZero();
    for (int i = 0; i < 2; ++i) {
      // A force F (world) at the contact point p_c: the sensor reads, in its frame, R^T F and the
      // moment about its origin R^T ((p_c - p_s) x F).
      const int fs = est_settings.wrist_sensor_frame[i];
      const Mat3 Rs = data.oRf[fs];
      const Vec3 ps = data.opf[fs];
      const Vec3 pc = ps + Rs * wrist_contact[i];
      const Vec3 F = wrist_force[i];
      sensors.wrist[i] = estim::WrenchSample<S>{};
      sensors.wrist[i].force = Rs.transpose() * F;
      sensors.wrist[i].torque = Rs.transpose() * (pc - ps).cross(F);
      sensors.wrist[i].stamp_us = now_us;
      h_applied.template head<3>() += F;
      h_applied.template tail<3>() += (pc - com).cross(F);
    }
    const Eigen::Quaternion<S> qb(w.q(6), w.q(3), w.q(4), w.q(5));
    sensors.imu.gyro = w.v.template segment<3>(3);
    sensors.imu.accel = qb.toRotationMatrix().transpose() * Vec3(S(0), S(0), settings.stabilizer.gravity);
    sensors.imu.stamp_us = now_us;
    sensors.encoders = w.q_cmd;
    sensors.encoder_stamp_us = now_us;
  }

  /// The estimation stage on the synthesised sensors (the model state of the last tick).
  const estim::RobotStateEstimate<S>& estimate() {
    bool contact[kFeet];
    tick.contacts(contact);
    const auto& w = tick.controller().output();
    return estimator.update(w.q, w.v, w.q_cmd, contact, sensors, now_us);
  }

  /// The estimate of the last step().
  const estim::RobotStateEstimate<S>& est() const { return estimator.output(); }

  /// One 5 ms step of the loop: synthesise the sensors, estimate, run the whole-body stage.
  const TickOutput<S>& step(WbcState state = WbcState::kDoubleSupport) {
    now_us += 5000;
    synthesise();
    return tick.update(ref, estimate(), manip, state);
  }
};

}  // namespace cocarry::wbc::testing

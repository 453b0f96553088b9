#include "boards/hrp4/iob_board.hpp"

#include <cmath>
#include <cstring>

#include "boards/hrp4/iob.hpp"

namespace cocarry::hrp4 {
namespace {

// The same plausibility rules as the bus decoder (docs/boards.md "Decoder checks").
constexpr double kVelocityFactor = 2.0;  ///< |qdot| above 2 max_velocity is implausible
constexpr double kFtFactor = 1.5;        ///< an F/T channel above 1.5x its rated range
constexpr double kTempMin = -40.0, kTempMax = 150.0;  ///< [degC]

bool finite_all(const double* v, int n) {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

bool abs_all_below(const double* v, int n, double limit) {
  for (int i = 0; i < n; ++i) {
    if (!(std::fabs(v[i]) <= limit)) return false;
  }
  return true;
}

hal::ControlMode hal_mode(joint_control_mode m) {
  switch (m) {
    case JCM_POSITION:
    case JCM_POSITION_TORQUE: return hal::ControlMode::kPosition;
    case JCM_TORQUE: return hal::ControlMode::kTorque;
    default: return hal::ControlMode::kFree;
  }
}

}  // namespace

std::uint16_t hal_alarms_from_iob(int ss) {
  std::uint16_t a = 0;
  if ((ss & iob::ss::kOverVoltage) != 0) a |= hal::alarm::kOverVoltage;
  if ((ss & (iob::ss::kOverCurrent | iob::ss::kOverLoad)) != 0) a |= hal::alarm::kOverCurrent;
  if ((ss & iob::ss::kOverHeat) != 0) a |= hal::alarm::kOverTemperature;
  if ((ss & iob::ss::kEncoderError) != 0) a |= hal::alarm::kEncoderError;
  if ((ss & iob::ss::kEmergency) != 0) a |= hal::alarm::kEmergencyStop;
  if ((ss & iob::ss::kPositionError) != 0) a |= hal::alarm::kFollowingError;
  constexpr int kDriver = iob::ss::kOverVelocity | iob::ss::kTorqueLimit | iob::ss::kVelocityLimit |
                          iob::ss::kForwardLimit | iob::ss::kReverseLimit | iob::ss::kOther;
  if ((ss & kDriver) != 0) a |= hal::alarm::kDriverFault;
  return a;
}

IobBoard::IobBoard(const IobSpec& spec, const hal::CommandLimits& limits)
    : spec_(spec), limits_(limits), spec_ok_(check_iob_spec(spec)) {
  for (std::uint16_t i = 0; i < kMaxIobJoints; ++i) {
    servo_[i] = -1;
    power_[i] = -1;
    mode_[i] = JCM_NUM;  // never written
    kp_[i] = -1.0;
    kd_[i] = -1.0;
  }
}

Status IobBoard::open() {
  if (!spec_ok_) return Status::kInvalidInput;
  if (open_iob() != iob::kTrue) return Status::kNotReady;
  const int n = number_of_joints();
  if (n != static_cast<int>(spec_.table->n_joints)) return Status::kCapacityExceeded;
  int max_ft = 0;
  for (int f = 0; f < hal::kNumForceSensors; ++f) max_ft = spec_.ft_id[f] > max_ft ? spec_.ft_id[f] : max_ft;
  if (max_ft >= number_of_force_sensors() || spec_.gyro_id >= number_of_gyro_sensors() ||
      spec_.accel_id >= number_of_accelerometers()) {
    return Status::kCapacityExceeded;
  }
  open_ = true;
  return Status::kOk;
}

Status IobBoard::wait_next_frame() {
  if (!open_) return Status::kNotReady;
  if (wait_for_iob_signal() != iob::kTrue) {
    ++missed_;
    return Status::kTimeout;
  }
  const unsigned long long f = read_iob_frame();
  if (have_frame_ && f > frame_ + 1) {
    const unsigned long long gap = f - frame_ - 1;
    missed_ += gap > 0xFFFFFFFFull ? 0xFFFFFFFFu : static_cast<std::uint32_t>(gap);
  }
  frame_ = f;
  have_frame_ = true;
  ++frame_counter_;
  return Status::kOk;
}

bool IobBoard::frozen(SensorTrack& t, const double* v, int n) {
  if (spec_.frozen_frames == 0) return false;
  if (std::memcmp(t.last, v, sizeof(double) * static_cast<std::size_t>(n)) == 0) {
    if (t.same < 0xFFFF) ++t.same;
  } else {
    t.same = 0;
    std::memcpy(t.last, v, sizeof(double) * static_cast<std::size_t>(n));
  }
  const bool now = t.same >= spec_.frozen_frames;
  if (now && !t.frozen) ++health_.stale_events;
  t.frozen = now;
  return now;
}

void IobBoard::read_joints(hal::SensorFrame& out, hal::Nanoseconds stamp, bool fresh) {
  const bus::BoardSpec& tb = *spec_.table;
  const bool q_ok = read_actual_angles(q_) == iob::kTrue;
  if (!q_ok) ++health_.frames_lost;
  bool dq_ok = false;
  if (velocities_measured_) {
    velocities_measured_ = read_actual_velocities(dq_) == iob::kTrue;
    dq_ok = velocities_measured_;
  }
  // Without measured velocities: backward difference over the frames since the last read.
  const unsigned long long frames = read_frame_ < frame_ ? frame_ - read_frame_ : 0;
  const bool diff_ok = !velocities_measured_ && have_read_ && q_ok && frames > 0;
  const double dt = static_cast<double>(frames) * (static_cast<double>(hal::count_ns(hal::kFramePeriod)) * 1e-9);
  const bool tau_ok = read_actual_torques(tau_) == iob::kTrue;
  for (std::uint16_t i = 0; i < tb.n_joints; ++i) {
    const bus::JointSpec& js = tb.joints[i];
    const int id = spec_.joint_id[i];
    hal::JointSample& s = sample_[i];
    double qdot = dq_ok ? dq_[id] : 0.0;
    if (diff_ok) qdot = (q_[id] - q_prev_[id]) / dt;
    const bool have_v = dq_ok || diff_ok;
    const bool in_range = q_ok && std::isfinite(q_[id]) && q_[id] >= js.lower - tb.range_margin &&
                          q_[id] <= js.upper + tb.range_margin && std::isfinite(qdot) &&
                          std::fabs(qdot) <= kVelocityFactor * js.max_velocity &&
                          (!tau_ok || std::isfinite(tau_[id]));
    int st = iob::kOff, pw = iob::kOff, ss = 0;
    unsigned char temp = 0;
    const bool state_ok = read_servo_state(id, &st) == iob::kTrue && read_power_state(id, &pw) == iob::kTrue &&
                          read_servo_alarm(id, &ss) == iob::kTrue;
    const bool have_temp = read_driver_temperature(id, &temp) == iob::kTrue;
    if (q_ok && !in_range) ++health_.range_errors;
    if (!state_ok) ++health_.frames_lost;
    if (in_range) {  // an invalid reading keeps the previous values (flagged invalid)
      s.q = q_[id];
      s.qdot = have_v ? qdot : 0.0;
      s.tau = tau_ok ? tau_[id] : 0.0;
      s.tau_valid = tau_ok;
      s.stamp = stamp;
    }
    if (state_ok) {
      s.alarms = hal_alarms_from_iob(ss);
      s.power = pw == iob::kOn ? hal::PowerState::kOn : hal::PowerState::kOff;
      s.servo = st == iob::kOn ? hal::ServoState::kOn : (s.alarms != 0 ? hal::ServoState::kFault : hal::ServoState::kOff);
    } else {
      s.servo = hal::ServoState::kUnknown;
      s.power = hal::PowerState::kUnknown;
    }
    if (have_temp) {
      const double t = static_cast<double>(temp);
      s.temperature = t >= kTempMin && t <= kTempMax ? t : s.temperature;
    }
    s.q_cmd = cmd_q_[id];
    s.mode = mode_[i] == JCM_NUM ? hal::ControlMode::kFree : hal_mode(mode_[i]);
    s.valid = fresh && in_range && state_ok && have_v;
    if (in_range) q_prev_[id] = q_[id];  // the next difference starts from a good reading
    if (js.model_index != bus::kHeldByBoard) {
      out.joints[js.model_index] = s;
    } else {
      out.held_joints_ok = out.held_joints_ok && s.valid && s.alarms == 0;
    }
  }
  if (q_ok) {
    have_read_ = true;
    read_frame_ = frame_;
  }
}

void IobBoard::read_sensors(hal::SensorFrame& out, hal::Nanoseconds stamp, bool fresh) {
  const bus::BoardSpec& tb = *spec_.table;
  for (int f = 0; f < hal::kNumForceSensors; ++f) {
    const bus::ForceSensorSpec& fs = tb.ft[f];
    const int slot = hal::sensor_index(fs.slot);
    double w[6] = {0, 0, 0, 0, 0, 0};
    hal::ForceTorqueSample& s = ft_[slot];
    const bool got = read_force_sensor(spec_.ft_id[slot], w) == iob::kTrue;
    if (!got) ++health_.frames_lost;
    const bool ok = got && finite_all(w, 6) && abs_all_below(w, 3, kFtFactor * fs.force_range) &&
                    abs_all_below(w + 3, 3, kFtFactor * fs.torque_range);
    if (got && !ok) ++health_.range_errors;
    const bool stuck = ok && frozen(ft_track_[slot], w, 6);
    if (ok && !stuck) {
      std::memcpy(s.wrench, w, sizeof(w));
      s.saturated = !abs_all_below(w, 3, fs.force_range) || !abs_all_below(w + 3, 3, fs.torque_range);
      s.stamp = stamp;
    }
    s.valid = fresh && ok && !stuck;
    out.ft[slot] = s;
  }
  double g[3] = {0, 0, 0}, a[3] = {0, 0, 0};
  const bool got_g = read_gyro_sensor(spec_.gyro_id, g) == iob::kTrue;
  const bool got_a = read_accelerometer(spec_.accel_id, a) == iob::kTrue;
  if (!got_g || !got_a) ++health_.frames_lost;
  const bool ok = got_g && got_a && finite_all(g, 3) && finite_all(a, 3) && abs_all_below(g, 3, tb.imu.gyro_range) &&
                  abs_all_below(a, 3, tb.imu.accel_range);
  if (got_g && got_a && !ok) ++health_.range_errors;
  const bool stuck_g = ok && frozen(gyro_track_, g, 3);
  const bool stuck_a = ok && frozen(accel_track_, a, 3);
  const bool stuck = stuck_g || stuck_a;
  if (ok && !stuck) {
    std::memcpy(imu_.gyro, g, sizeof(g));
    std::memcpy(imu_.accel, a, sizeof(a));
    imu_.stamp = stamp;
  }
  imu_.valid = fresh && ok && !stuck;
  out.imu = imu_;
}

Status IobBoard::read(hal::SensorFrame& out) {
  out.n_joints = spec_ok_ ? spec_.table->n_model_joints : 0;
  out.all_valid = false;
  out.held_joints_ok = false;
  out.health = health_;
  if (!spec_ok_) return Status::kInvalidInput;
  if (!open_ || !have_frame_) return Status::kNotReady;
  // The iob process stopped (no new frame since the last read): every sample is stale.
  const bool fresh = !have_read_ || frame_ != read_frame_;
  if (!fresh && !all_stale_) ++health_.stale_events;
  all_stale_ = !fresh;
  const std::uint64_t period = static_cast<std::uint64_t>(hal::count_ns(hal::kFramePeriod));
  const hal::Nanoseconds stamp = hal::from_ns(static_cast<std::int64_t>(frame_ * period));
  out.cycle.stamp = stamp;
  out.cycle.frame_counter = frame_counter_;
  out.cycle.missed_frames = missed_;
  out.held_joints_ok = true;
  read_joints(out, stamp, fresh);
  read_sensors(out, stamp, fresh);
  ++health_.frames_ok;
  bool all = true, alarm = false;
  for (std::uint16_t j = 0; j < out.n_joints; ++j) {
    all = all && out.joints[j].valid;
    alarm = alarm || out.joints[j].alarms != 0 || out.joints[j].servo == hal::ServoState::kFault;
  }
  for (const hal::ForceTorqueSample& f : out.ft) all = all && f.valid;
  all = all && out.imu.valid;
  out.all_valid = all;
  out.health = health_;
  if (!all) return Status::kStale;
  return alarm ? Status::kFault : Status::kOk;
}

bool IobBoard::write_on_change(int id, std::uint16_t i, double kp, double kd, joint_control_mode mode, bool servo,
                               bool power) {
  bool ok = true;
  const signed char pw = power ? 1 : 0, sv = servo ? 1 : 0;
  // Power before servo on, servo off before power off (the drivers' order).
  if (power && power_[i] != pw) {
    ok = write_power_command(id, iob::kOn) == iob::kTrue && ok;
    power_[i] = pw;
  }
  if (kp != kp_[i]) {
    ok = write_pgain(id, kp) == iob::kTrue && ok;
    kp_[i] = kp;
  }
  if (kd != kd_[i]) {
    ok = write_dgain(id, kd) == iob::kTrue && ok;
    kd_[i] = kd;
  }
  if (mode != mode_[i]) {
    ok = write_control_mode(id, mode) == iob::kTrue && ok;
    mode_[i] = mode;
  }
  if (servo_[i] != sv) {
    ok = write_servo(id, servo ? iob::kOn : iob::kOff) == iob::kTrue && ok;
    servo_[i] = sv;
  }
  if (!power && power_[i] != pw) {
    ok = write_power_command(id, iob::kOff) == iob::kTrue && ok;
    power_[i] = pw;
  }
  return ok;
}

Status IobBoard::write(const hal::CommandFrame& cmd) {
  if (!spec_ok_) return Status::kInvalidInput;
  const bus::BoardSpec& tb = *spec_.table;
  Status s = hal::validate_command(cmd, tb.n_model_joints, limits_);
  for (std::uint16_t i = 0; ok(s) && i < tb.n_joints; ++i) {
    const bus::JointSpec& js = tb.joints[i];
    if (js.model_index == bus::kHeldByBoard) continue;
    const hal::JointCommand& c = cmd.joints[js.model_index];
    if (c.q_ref < js.lower || c.q_ref > js.upper || std::fabs(c.qdot_ref) > js.max_velocity) s = Status::kOutOfRange;
  }
  if (!ok(s)) {
    ++health_.rejected_commands;
    return s;
  }
  if (!open_) return Status::kNotReady;
  bool sent = true;
  for (std::uint16_t i = 0; i < tb.n_joints; ++i) {
    const bus::JointSpec& js = tb.joints[i];
    const int id = spec_.joint_id[i];
    if (js.model_index == bus::kHeldByBoard) {  // held: hold angle and gains, follows power_on
      cmd_q_[id] = js.hold_position;
      cmd_dq_[id] = 0.0;
      cmd_tau_[id] = 0.0;
      sent = write_on_change(id, i, js.hold_kp, js.hold_kd, JCM_POSITION, cmd.power_on, cmd.power_on) && sent;
      continue;
    }
    const hal::JointCommand& c = cmd.joints[js.model_index];
    cmd_q_[id] = c.q_ref;
    cmd_dq_[id] = c.qdot_ref;
    cmd_tau_[id] = spec_.torque_feedforward ? c.tau_ff : 0.0;
    joint_control_mode m = JCM_FREE;
    if (c.mode == hal::ControlMode::kPosition) m = spec_.torque_feedforward ? JCM_POSITION_TORQUE : JCM_POSITION;
    if (c.mode == hal::ControlMode::kTorque) m = JCM_TORQUE;
    sent = write_on_change(id, i, c.kp, c.kd, m, c.servo_on, cmd.power_on) && sent;
  }
  sent = write_command_angles(cmd_q_) == iob::kTrue && sent;
  // Velocities and torques are optional in iob (FALSE: not supported): the angles carry the command.
  (void)write_command_velocities(cmd_dq_);
  if (spec_.torque_feedforward) sent = write_command_torques(cmd_tau_) == iob::kTrue && sent;
  if (!sent) {
    ++health_.send_errors;
    return Status::kFault;
  }
  ++health_.frames_sent;
  return Status::kOk;
}

}  // namespace cocarry::hrp4

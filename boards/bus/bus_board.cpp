#include "boards/bus/bus_board.hpp"

#include <cmath>

#include "boards/bus/convert.hpp"

namespace cocarry::bus {
namespace {

constexpr double kMinTemperature = -40.0;   ///< plausible driver temperature [degC]
constexpr double kMaxTemperature = 150.0;
constexpr double kVelocityMargin = 2.0;     ///< |qdot| <= margin x max_velocity is plausible
constexpr double kSensorMargin = 1.5;       ///< |reading| <= margin x rated range is plausible

hal::ControlMode mode_of(unsigned bits) {
  switch (bits) {
    case 1: return hal::ControlMode::kPosition;
    case 2: return hal::ControlMode::kTorque;
    default: return hal::ControlMode::kFree;
  }
}

std::uint8_t mode_bits(hal::ControlMode m) { return static_cast<std::uint8_t>(m); }

}  // namespace

BusBoard::BusBoard(const BoardSpec& spec, BusPort& port, const hal::CommandLimits& limits)
    : spec_(spec), port_(port), limits_(limits), spec_ok_(check_board_spec(spec)) {
  for (std::int16_t& d : device_of_address_) d = -1;
  if (!spec_ok_) return;  // a table that fails its checks is never indexed (every call refuses)
  for (std::uint16_t i = 0; i < spec_.n_joints; ++i) {
    device_of_address_[spec_.joints[i].address] = static_cast<std::int16_t>(i);
    joints_[i].sample.tau_valid = false;
  }
  for (std::uint8_t k = 0; k < hal::kNumForceSensors; ++k) {
    device_of_address_[spec_.ft[k].address] = static_cast<std::int16_t>(spec_.n_joints + k);
  }
  device_of_address_[spec_.imu.address] = static_cast<std::int16_t>(spec_.n_joints + hal::kNumForceSensors);
}

const DeviceCounters& BusBoard::device_counters(std::uint16_t device) const {
  const std::uint16_t last = static_cast<std::uint16_t>(spec_.n_joints + hal::kNumForceSensors);
  return dev_[device <= last ? device : last];
}

Status BusBoard::wait_next_frame() {
  const Status s = port_.wait_next_frame(frame_start_, missed_frames_);
  if (s == Status::kOk) ++frame_counter_;
  return s;
}

void BusBoard::count(DecodeStatus s) {
  switch (s) {
    case DecodeStatus::kShort:
    case DecodeStatus::kLong: ++health_.length_errors; break;
    case DecodeStatus::kBadCrc: ++health_.crc_errors; break;
    default: ++health_.header_errors; break;
  }
}

Status BusBoard::ingest(const std::uint8_t* data, std::size_t n) {
  if (!spec_ok_) return Status::kInvalidInput;
  if (data == nullptr || n < 3) {
    ++health_.length_errors;
    return Status::kCorrupt;
  }
  if (data[0] != kFrameMagic) {
    ++health_.header_errors;
    return Status::kCorrupt;
  }
  const std::int16_t dev = device_of_address_[data[2]];
  const auto n_joints = static_cast<std::int16_t>(spec_.n_joints);
  switch (static_cast<FrameType>(data[1])) {
    case FrameType::kJointStatus:
      if (dev >= 0 && dev < n_joints) return ingest_joint(data, n, static_cast<std::uint16_t>(dev));
      break;
    case FrameType::kForceTorque:
      if (dev >= n_joints && dev < n_joints + hal::kNumForceSensors) {
        return ingest_ft(data, n, static_cast<std::uint8_t>(dev - n_joints));
      }
      break;
    case FrameType::kImu:
      if (dev == n_joints + hal::kNumForceSensors) return ingest_imu(data, n);
      break;
    default: break;  // unknown type, or a command frame travelling the wrong way
  }
  ++health_.header_errors;
  return Status::kCorrupt;
}

Status BusBoard::ingest_joint(const std::uint8_t* data, std::size_t n, std::uint16_t i) {
  JointStatusMsg m;
  const DecodeStatus d = decode(data, n, m);
  if (d != DecodeStatus::kOk) {
    count(d);
    ++dev_[i].rejected;
    return Status::kCorrupt;
  }
  JointState& js = joints_[i];
  std::uint32_t lost = 0;
  if (check_sequence(js.stream, m.seq, lost) == SeqVerdict::kDuplicate) {
    ++health_.duplicates;
    ++dev_[i].duplicates;
    return Status::kCorrupt;
  }
  health_.frames_lost += lost;
  dev_[i].frames_lost += lost;
  const JointSpec& j = spec_.joints[i];
  const double q = counts_to_rad(j, m.position);
  const double qdot = counts_to_rad_s(j, m.velocity);
  const double temperature = static_cast<double>(m.temperature) * kTemperatureLsb;
  if (!(q >= j.lower - spec_.range_margin && q <= j.upper + spec_.range_margin) ||
      !(std::fabs(qdot) <= kVelocityMargin * j.max_velocity) ||
      !(temperature >= kMinTemperature && temperature <= kMaxTemperature)) {
    ++health_.range_errors;
    ++dev_[i].range_errors;
    js.sample.valid = false;  // previous values kept, flagged until the next good frame
    return Status::kOutOfRange;
  }
  hal::JointSample& s = js.sample;
  s.stamp = port_.now();
  s.q = q;
  s.qdot = qdot;
  s.tau_valid = j.torque_constant > 0.0;
  s.tau = s.tau_valid ? current_to_torque(j, static_cast<double>(m.current) * kCurrentLsb) : 0.0;
  s.temperature = temperature;
  s.alarms = m.alarms;
  const unsigned servo = m.state & status_flag::kServoMask;
  s.servo = servo == 1u ? hal::ServoState::kOn : (servo == 2u ? hal::ServoState::kFault : hal::ServoState::kOff);
  s.power = (m.state & status_flag::kPowerOn) != 0u ? hal::PowerState::kOn : hal::PowerState::kOff;
  s.mode = mode_of((m.state & status_flag::kModeMask) >> status_flag::kModeShift);
  s.valid = true;
  mark_fresh(js.stream, s.stamp);
  ++health_.frames_ok;
  ++dev_[i].frames_ok;
  return Status::kOk;
}

Status BusBoard::ingest_ft(const std::uint8_t* data, std::size_t n, std::uint8_t k) {
  ForceTorqueMsg m;
  const DecodeStatus d = decode(data, n, m);
  if (d != DecodeStatus::kOk) {
    count(d);
    ++dev_[spec_.n_joints + k].rejected;
    return Status::kCorrupt;
  }
  ForceState& fs = ft_[k];
  std::uint32_t lost = 0;
  if (check_sequence(fs.stream, m.seq, lost) == SeqVerdict::kDuplicate) {
    ++health_.duplicates;
    ++dev_[spec_.n_joints + k].duplicates;
    return Status::kCorrupt;
  }
  health_.frames_lost += lost;
  dev_[spec_.n_joints + k].frames_lost += lost;
  const ForceSensorSpec& f = spec_.ft[k];
  double w[6];
  for (int c = 0; c < 6; ++c) {
    const bool force = c < 3;
    w[c] = static_cast<double>(m.raw[c]) * (force ? f.force_lsb : f.torque_lsb);
    if (!(std::fabs(w[c]) <= kSensorMargin * (force ? f.force_range : f.torque_range))) {
      ++health_.range_errors;
      ++dev_[spec_.n_joints + k].range_errors;
      fs.sample.valid = false;
      return Status::kOutOfRange;
    }
  }
  hal::ForceTorqueSample& s = fs.sample;
  s.stamp = port_.now();
  for (int c = 0; c < 6; ++c) s.wrench[c] = w[c];
  s.saturated = (m.status & sensor_flag::kSaturated) != 0u;
  fs.fault = (m.status & sensor_flag::kFault) != 0u;
  s.valid = !fs.fault;
  mark_fresh(fs.stream, s.stamp);
  ++health_.frames_ok;
  ++dev_[spec_.n_joints + k].frames_ok;
  return Status::kOk;
}

Status BusBoard::ingest_imu(const std::uint8_t* data, std::size_t n) {
  ImuMsg m;
  const DecodeStatus d = decode(data, n, m);
  if (d != DecodeStatus::kOk) {
    count(d);
    ++dev_[spec_.n_joints + hal::kNumForceSensors].rejected;
    return Status::kCorrupt;
  }
  std::uint32_t lost = 0;
  if (check_sequence(imu_.stream, m.seq, lost) == SeqVerdict::kDuplicate) {
    ++health_.duplicates;
    ++dev_[spec_.n_joints + hal::kNumForceSensors].duplicates;
    return Status::kCorrupt;
  }
  health_.frames_lost += lost;
  dev_[spec_.n_joints + hal::kNumForceSensors].frames_lost += lost;
  const ImuSpec& spec = spec_.imu;
  double g[3];
  double a[3];
  for (int c = 0; c < 3; ++c) {
    g[c] = static_cast<double>(m.gyro[c]) * spec.gyro_lsb;
    a[c] = static_cast<double>(m.accel[c]) * spec.accel_lsb;
    if (!(std::fabs(g[c]) <= spec.gyro_range) || !(std::fabs(a[c]) <= spec.accel_range)) {
      ++health_.range_errors;
      ++dev_[spec_.n_joints + hal::kNumForceSensors].range_errors;
      imu_.sample.valid = false;
      return Status::kOutOfRange;
    }
  }
  hal::ImuSample& s = imu_.sample;
  s.stamp = port_.now();
  for (int c = 0; c < 3; ++c) {
    s.gyro[c] = g[c];
    s.accel[c] = a[c];
  }
  imu_.fault = (m.status & sensor_flag::kFault) != 0u;
  s.valid = !imu_.fault;
  mark_fresh(imu_.stream, s.stamp);
  ++health_.frames_ok;
  ++dev_[spec_.n_joints + hal::kNumForceSensors].frames_ok;
  return Status::kOk;
}

Status BusBoard::read(hal::SensorFrame& out) {
  if (!spec_ok_) return Status::kInvalidInput;
  // Bounded drain: a babbling transport cannot keep the tick here forever.
  const std::uint32_t max_frames = 4u * (spec_.n_joints + hal::kNumForceSensors + 1u);
  std::uint8_t buf[kMaxFrameSize + 1];  // +1: an over-long frame is seen as such
  for (std::uint32_t f = 0; f < max_frames; ++f) {
    const std::size_t len = port_.receive(buf, sizeof buf);
    if (len == 0) break;
    (void)ingest(buf, len);
  }
  const hal::Nanoseconds now = port_.now();
  const hal::Nanoseconds timeout = spec_.stale_timeout;
  bool any_received = false;
  bool all_valid = true;
  bool fault = false;
  bool held_ok = true;

  for (std::uint16_t i = 0; i < spec_.n_joints; ++i) {
    JointState& js = joints_[i];
    if (update_staleness(js.stream, now, timeout)) {
      ++health_.stale_events;
      ++dev_[i].stale_events;
    }
    if (js.stream.stale) js.sample.valid = false;
    js.sample.q_cmd = q_cmd_[i];
    any_received = any_received || js.stream.ever_fresh;
    const std::int16_t m = spec_.joints[i].model_index;
    if (m == kHeldByBoard) {  // held joints are the board's business, not the model's
      held_ok = held_ok && js.sample.valid && js.sample.alarms == 0u && js.sample.servo != hal::ServoState::kFault;
      continue;
    }
    all_valid = all_valid && js.sample.valid;
    fault = fault || js.sample.alarms != 0u || js.sample.servo == hal::ServoState::kFault;
    out.joints[m] = js.sample;
  }
  for (std::uint8_t k = 0; k < hal::kNumForceSensors; ++k) {
    ForceState& fs = ft_[k];
    if (update_staleness(fs.stream, now, timeout)) {
      ++health_.stale_events;
      ++dev_[spec_.n_joints + k].stale_events;
    }
    if (fs.stream.stale) fs.sample.valid = false;
    any_received = any_received || fs.stream.ever_fresh;
    all_valid = all_valid && fs.sample.valid;
    fault = fault || fs.fault;
    out.ft[k] = fs.sample;
  }
  if (update_staleness(imu_.stream, now, timeout)) {
    ++health_.stale_events;
    ++dev_[spec_.n_joints + hal::kNumForceSensors].stale_events;
  }
  if (imu_.stream.stale) imu_.sample.valid = false;
  any_received = any_received || imu_.stream.ever_fresh;
  all_valid = all_valid && imu_.sample.valid;
  fault = fault || imu_.fault;
  out.imu = imu_.sample;

  out.n_joints = spec_.n_model_joints;
  out.cycle.stamp = frame_start_;
  out.cycle.frame_counter = frame_counter_;
  out.cycle.missed_frames = missed_frames_;
  out.health = health_;
  out.all_valid = all_valid;
  out.held_joints_ok = held_ok;
  if (!any_received) return Status::kNotReady;
  if (!all_valid) return Status::kStale;
  if (fault) return Status::kFault;
  return Status::kOk;
}

Status BusBoard::convert(const hal::CommandFrame& cmd) {
  Status s = hal::validate_command(cmd, spec_.n_model_joints, limits_);
  if (s != Status::kOk) return s;
  JointCommandMsg* next = scratch_targets_;  // members, not the stack (1.5 KB)
  double* q_next = scratch_q_;
  for (std::uint16_t i = 0; i < spec_.n_joints; ++i) {
    const JointSpec& j = spec_.joints[i];
    hal::JointCommand c;
    if (j.model_index == kHeldByBoard) {
      c.q_ref = j.hold_position;
      c.kp = j.hold_kp;
      c.kd = j.hold_kd;
      c.mode = hal::ControlMode::kPosition;
      c.servo_on = cmd.power_on;
    } else {
      c = cmd.joints[j.model_index];
    }
    if (!(c.q_ref >= j.lower && c.q_ref <= j.upper) || std::fabs(c.qdot_ref) > j.max_velocity) {
      return Status::kOutOfRange;
    }
    JointCommandMsg& m = next[i];
    m.address = j.address;
    const double tau_bus = static_cast<double>(j.direction) * c.tau_ff;
    if (!rad_to_counts(j, c.q_ref, m.position) || !rad_s_to_counts(j, c.qdot_ref, m.velocity) ||
        !to_i16(tau_bus, kTorqueLsb, m.tau_ff) || !to_u16(c.kp, kKpLsb, m.kp) || !to_u16(c.kd, kKdLsb, m.kd)) {
      return Status::kOutOfRange;
    }
    m.flags = static_cast<std::uint8_t>((c.servo_on ? cmd_flag::kServoOn : 0u) |
                                        (cmd.power_on ? cmd_flag::kPowerOn : 0u) |
                                        (cmd.clear_alarms ? cmd_flag::kClearAlarms : 0u) |
                                        static_cast<std::uint8_t>(mode_bits(c.mode) << cmd_flag::kModeShift));
    q_next[i] = c.q_ref;
  }
  for (std::uint16_t i = 0; i < spec_.n_joints; ++i) {
    targets_[i] = next[i];
    q_cmd_[i] = q_next[i];
  }
  have_targets_ = true;
  return Status::kOk;
}

Status BusBoard::send_targets() {
  Status result = Status::kOk;
  std::uint8_t buf[kJointCommandSize];
  for (std::uint16_t i = 0; i < spec_.n_joints; ++i) {
    targets_[i].seq = tx_seq_[i]++;
    const std::size_t len = encode(targets_[i], buf, sizeof buf);
    if (len == 0 || port_.send(buf, len) != Status::kOk) {
      ++health_.send_errors;
      result = Status::kFault;
    } else {
      ++health_.frames_sent;
    }
  }
  const Status f = port_.flush();
  if (f != Status::kOk) {
    ++health_.send_errors;
    result = Status::kFault;
  }
  return result;
}

Status BusBoard::write(const hal::CommandFrame& cmd) {
  if (!spec_ok_) return Status::kInvalidInput;
  const Status s = convert(cmd);
  if (s != Status::kOk) {
    ++health_.rejected_commands;
    if (have_targets_) (void)send_targets();  // keep the drivers fed with the last good targets
    return s;
  }
  return send_targets();
}

}  // namespace cocarry::bus

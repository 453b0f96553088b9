#include "boards/bus/device_side.hpp"

#include "boards/bus/convert.hpp"
#include "boards/bus/frames.hpp"

namespace cocarry::bus {
namespace {

constexpr std::uint16_t kMaxFramesPerReceive = 4 * kMaxBusJoints;

void count_decode_error(hal::BusHealth& h, DecodeStatus s) {
  switch (s) {
    case DecodeStatus::kShort:
    case DecodeStatus::kLong: ++h.length_errors; break;
    case DecodeStatus::kBadCrc: ++h.crc_errors; break;
    default: ++h.header_errors; break;
  }
}

hal::ControlMode mode_of(std::uint8_t bits) {
  switch (bits) {
    case 1: return hal::ControlMode::kPosition;
    case 2: return hal::ControlMode::kTorque;
    default: return hal::ControlMode::kFree;
  }
}

}  // namespace

DeviceSide::DeviceSide(const BoardSpec& spec, FrameLink& link)
    : spec_(spec), link_(link), spec_ok_(check_board_spec(spec)) {
  for (std::int16_t& j : joint_of_address_) j = -1;
  if (!spec_ok_) return;
  for (std::uint16_t i = 0; i < spec_.n_joints; ++i) {
    joint_of_address_[spec_.joints[i].address] = static_cast<std::int16_t>(i);
  }
}

Status DeviceSide::ingest(const std::uint8_t* data, std::size_t n, DeviceJointCommand* out) {
  JointCommandMsg m;
  const DecodeStatus d = decode(data, n, m);
  if (d != DecodeStatus::kOk) {
    count_decode_error(health_, d);
    return Status::kCorrupt;
  }
  const std::int16_t i = joint_of_address_[m.address];
  if (i < 0) {
    ++health_.header_errors;
    return Status::kCorrupt;
  }
  const auto k = static_cast<std::uint16_t>(i);
  std::uint32_t lost = 0;
  if (check_sequence(rx_[k], m.seq, lost) == SeqVerdict::kDuplicate) {
    ++health_.duplicates;
    return Status::kCorrupt;
  }
  health_.frames_lost += lost;
  const JointSpec& j = spec_.joints[k];
  DeviceJointCommand& c = out[k];
  c.q_ref = counts_to_rad(j, m.position);
  c.qdot_ref = counts_to_rad_s(j, m.velocity);
  c.tau_ff = static_cast<double>(j.direction) * static_cast<double>(m.tau_ff) * kTorqueLsb;
  c.kp = static_cast<double>(m.kp) * kKpLsb;
  c.kd = static_cast<double>(m.kd) * kKdLsb;
  c.mode = mode_of(static_cast<std::uint8_t>((m.flags & cmd_flag::kModeMask) >> cmd_flag::kModeShift));
  c.servo_on = (m.flags & cmd_flag::kServoOn) != 0u;
  c.power_on = (m.flags & cmd_flag::kPowerOn) != 0u;
  c.clear_alarms = (m.flags & cmd_flag::kClearAlarms) != 0u;
  c.fresh = true;
  c.received = true;
  rx_seq_last_[k] = m.seq;
  silent_frames_[k] = 0;
  if (c.clear_alarms) watchdog_tripped_[k] = false;
  if (watchdog_tripped_[k]) c.servo_on = false;  // a tripped driver stays off until cleared
  servo_on_[k] = c.servo_on && c.power_on;
  power_on_[k] = c.power_on;
  mode_bits_[k] = static_cast<std::uint8_t>((m.flags & cmd_flag::kModeMask) >> cmd_flag::kModeShift);
  ++health_.frames_ok;
  return Status::kOk;
}

Status DeviceSide::receive_commands(DeviceJointCommand* out, std::uint16_t n, std::uint32_t& frames) {
  frames = 0;
  if (!spec_ok_ || out == nullptr || n != spec_.n_joints) return Status::kInvalidInput;
  for (std::uint16_t i = 0; i < n; ++i) out[i].fresh = false;
  bool corrupt = false;
  std::uint8_t buf[kMaxFrameSize + 1];
  for (std::uint16_t f = 0; f < kMaxFramesPerReceive; ++f) {
    const std::size_t len = link_.receive(buf, sizeof buf);
    if (len == 0) break;
    if (ingest(buf, len, out) == Status::kOk) {
      ++frames;
    } else {
      corrupt = true;
    }
  }
  // Driver command watchdog (off when watchdog_frames_ == 0): too many cycles without a command
  // latch the kCommandTimeout alarm and switch the servo off, as a real driver does.
  for (std::uint16_t i = 0; i < n; ++i) {
    if (out[i].fresh || !out[i].received || watchdog_frames_ == 0 || watchdog_tripped_[i]) continue;
    if (++silent_frames_[i] > watchdog_frames_) {
      watchdog_tripped_[i] = true;
      out[i].servo_on = false;
      servo_on_[i] = false;
    }
  }
  if (corrupt) return Status::kCorrupt;
  for (std::uint16_t i = 0; i < n; ++i) {
    if (!out[i].fresh) return Status::kStale;
  }
  return Status::kOk;
}

Status DeviceSide::send_sensors(const DeviceSensors& in) {
  if (!spec_ok_ || in.joints == nullptr || in.n_joints != spec_.n_joints || in.gyro == nullptr || in.accel == nullptr) {
    return Status::kInvalidInput;
  }
  for (const double* w : in.ft) {
    if (w == nullptr) return Status::kInvalidInput;
  }
  Status result = Status::kOk;
  std::uint8_t buf[kMaxFrameSize];
  auto emit = [&](std::size_t len) {
    if (len == 0 || link_.send(buf, len) != Status::kOk) {
      ++health_.send_errors;
      result = Status::kCapacityExceeded;
    } else {
      ++health_.frames_sent;
    }
  };
  for (std::uint16_t i = 0; i < spec_.n_joints; ++i) {
    const JointSpec& j = spec_.joints[i];
    const DeviceJointState& s = in.joints[i];
    JointStatusMsg m;
    m.address = j.address;
    m.seq = tx_seq_[i]++;
    m.alarms = static_cast<std::uint16_t>((s.alarms | (watchdog_tripped_[i] ? hal::alarm::kCommandTimeout : 0u)) &
                                          hal::alarm::kAll);
    m.cmd_seq = rx_seq_last_[i];
    // Current and temperature clip like a real driver's measurements; angles never do.
    const double amps = j.torque_constant > 0.0
                            ? static_cast<double>(j.direction) * s.tau / (j.torque_constant * j.gear_ratio)
                            : 0.0;
    if (!rad_to_counts(j, s.q, m.position) || !rad_s_to_counts(j, s.qdot, m.velocity) ||
        !to_i16_saturating(amps, kCurrentLsb, m.current) ||
        !to_i16_saturating(s.temperature, kTemperatureLsb, m.temperature)) {
      ++health_.range_errors;
      result = Status::kOutOfRange;
      continue;
    }
    // The emulated driver echoes the last command it applied; a latched alarm means fault.
    const std::uint8_t servo = m.alarms != 0u ? 2u : (servo_on_[i] ? 1u : 0u);
    m.state = static_cast<std::uint8_t>(servo | (power_on_[i] ? status_flag::kPowerOn : 0u) |
                                        static_cast<std::uint8_t>(mode_bits_[i] << status_flag::kModeShift));
    emit(encode(m, buf, sizeof buf));
  }
  for (std::uint8_t k = 0; k < hal::kNumForceSensors; ++k) {
    const ForceSensorSpec& f = spec_.ft[k];
    ForceTorqueMsg m;
    m.address = f.address;
    m.seq = tx_seq_[spec_.n_joints + k]++;
    m.status = in.ft_saturated[k] ? sensor_flag::kSaturated : 0u;
    bool ok = true;
    for (int c = 0; c < 6; ++c) ok = ok && to_i32(in.ft[k][c], c < 3 ? f.force_lsb : f.torque_lsb, m.raw[c]);
    if (!ok) {
      ++health_.range_errors;
      result = Status::kOutOfRange;
      continue;
    }
    emit(encode(m, buf, sizeof buf));
  }
  {
    ImuMsg m;
    m.address = spec_.imu.address;
    m.seq = tx_seq_[spec_.n_joints + hal::kNumForceSensors]++;
    bool ok = true;
    for (int c = 0; c < 3; ++c) {
      ok = ok && to_i32(in.gyro[c], spec_.imu.gyro_lsb, m.gyro[c]) &&
           to_i32(in.accel[c], spec_.imu.accel_lsb, m.accel[c]);
    }
    if (ok) {
      emit(encode(m, buf, sizeof buf));
    } else {
      ++health_.range_errors;
      result = Status::kOutOfRange;
    }
  }
  const Status f = link_.flush();
  if (f != Status::kOk && result == Status::kOk) result = f;
  return result;
}

}  // namespace cocarry::bus

#include "sim/faults/injector.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "boards/bus/frames.hpp"
#include "cocarry.h"
#include "boards/sil/jvrc1_table.hpp"
#include "fw/exec/frame_table.hpp"

namespace cocarry::faults {
namespace {

constexpr double kFrameSeconds = hal::kFramePeriod.seconds();
static_assert(hal::kFramePeriod == hal::Nanoseconds::from_millis(5) && kOneFrame == 0.005, "one bus frame is 5 ms");
static_assert(kTaskWpg == static_cast<int>(exec::TaskId::kWpg) && kTaskWholeBody == static_cast<int>(exec::TaskId::kWholeBody),
              "fault_table.hpp's task ids follow fw/exec");
// A command decoded from the bus is quantised (encoder counts): a q_ref at a limit may read a few
// counts past it. 1e-4 rad is above JVRC-1's count size and far below any real excursion.
constexpr double kLimitTolerance = 1e-4;

std::uint8_t right_wrist_slot() {
  const bus::BoardSpec& spec = sil::jvrc1_board_spec();
  for (std::uint8_t k = 0; k < hal::kNumForceSensors; ++k)
    if (spec.ft[k].slot == hal::ForceSensor::kRightWrist) return k;
  return 0;
}

bool is_frame(const std::uint8_t* b, std::size_t n, bus::FrameType type, std::uint8_t address) {
  return n >= 3 && b[0] == bus::kFrameMagic && b[1] == static_cast<std::uint8_t>(type) && b[2] == address;
}

}  // namespace

Injector::Injector(const FaultSpec& fault, sim::Runner& runner, std::uint64_t seed) : f_(fault), r_(runner), rng_(seed) {
  const bus::BoardSpec& spec = sil::jvrc1_board_spec();
  wrist_address_ = spec.ft[right_wrist_slot()].address;
  if (f_.joint != nullptr) {
    joint_ = sil::jvrc_bus_index(f_.joint);
    if (joint_ >= 0) joint_address_ = spec.joints[joint_].address;
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  lower_.assign(sil::kJvrcBusJoints, nan);
  upper_.assign(sil::kJvrcBusJoints, nan);
  vmax_.assign(sil::kJvrcBusJoints, nan);
  const sim::RobotDescription& d = r_.description();
  for (int b = 0; b < sil::kJvrcBusJoints; ++b) {
    const int body = d.body_of_joint(sil::kJvrcJointTable[b].name);
    if (body < 1) continue;  // a finger: held by the board, not a plant joint
    lower_[static_cast<std::size_t>(b)] = d.bodies[static_cast<std::size_t>(body)].lower;
    upper_[static_cast<std::size_t>(b)] = d.bodies[static_cast<std::size_t>(body)].upper;
    vmax_[static_cast<std::size_t>(b)] = d.bodies[static_cast<std::size_t>(body)].velocity;
  }
}

bool Injector::applicable(std::string& why) const {
  switch (f_.kind) {
    case Kind::kPartnerLetGo:
    case Kind::kPartnerDrift:
      if (r_.human() == nullptr) {
        why = "the scenario has no partner";
        return false;
      }
      return true;
    case Kind::kPartnerSpeed:
      if (r_.human() == nullptr || r_.human()->settings().behaviour != sim::HumanBehaviour::kLeader) {
        why = "the partner does not lead (no walking speed to change)";
        return false;
      }
      return true;
    case Kind::kEncoderGlitch:
    case Kind::kDriverSilent:
    case Kind::kServoAlarm:
      if (joint_ < 0) {
        why = "unknown joint";
        return false;
      }
      return true;
    default: return true;
  }
}

void Injector::start() {
  start_frame_ = frame_ + 1;
  const double frames = std::ceil(f_.duration_s / kFrameSeconds - 1e-9);
  end_frame_ = frames > 1e8 ? std::numeric_limits<long>::max() : start_frame_ + std::max(1L, static_cast<long>(frames));
}

void Injector::tick() {
  if (!started()) return;
  // tick() runs after frame_ - 1 completed: what it sets acts in the frame that starts next.
  const bool next_active = frame_ + 1 >= start_frame_ && frame_ + 1 < end_frame_;
  sim::HumanPartner* h = r_.human();
  switch (f_.kind) {
    case Kind::kTaskOverrun:
      if (next_active && !time_injected_ && r_.firmware() != nullptr) {
        r_.firmware()->inject_task_time(static_cast<exec::TaskId>(f_.param), std::llround(f_.magnitude * 1e9));
        time_injected_ = true;
      }
      break;
    case Kind::kPartnerLetGo:
      if (next_active && !partner_applied_) {
        r_.partner_let_go();
        partner_applied_ = true;
      }
      break;
    case Kind::kPartnerDrift:
      if (h == nullptr) break;
      if (next_active && !partner_applied_) {
        const Eigen::Vector3d x = h->settings().heading.normalized();
        const Eigen::Vector3d dir = f_.param == 0 ? x : Eigen::Vector3d(Eigen::Vector3d::UnitZ().cross(x)).normalized();
        h->set_drift(f_.magnitude * dir);
        partner_applied_ = true;
      } else if (partner_applied_ && !next_active && !partner_ended_) {
        h->set_drift(Eigen::Vector3d::Zero());
        partner_ended_ = true;
      }
      break;
    case Kind::kPartnerSpeed:
      if (h == nullptr) break;
      if (next_active && !partner_applied_) {
        h->override_speed(f_.magnitude);
        partner_applied_ = true;
      } else if (partner_applied_ && !next_active && !partner_ended_) {
        h->override_speed(-1);
        partner_ended_ = true;
      }
      break;
    case Kind::kCommands:
      if (next_active) send_commands();
      break;
    case Kind::kSolverCap:
      if (r_.firmware() == nullptr) break;
      if (next_active && !cap_sent_) {
        cap_saved_ = r_.firmware()->app().parameter(static_cast<app::ParamId>(f_.param));
        cap_sent_ = send_param(f_.param, f_.magnitude);
      } else if (cap_sent_ && !next_active && !cap_restored_) {
        cap_restored_ = send_param(f_.param, cap_saved_);
      }
      break;
    default: break;
  }
}

bool Injector::send_param(int id, double value) {
  cocarry_comm_Command c{};
  c.seq = ++seq_;
  c.kind = static_cast<std::uint8_t>(app::CommandKind::kParam);
  c.param = static_cast<std::uint8_t>(id);
  c.value = value;
  ++offered_;
  const comm::CheckResult res = validator_.check(c, std::llround(r_.time() * 1e9));
  if (res.reject != comm::Reject::kNone || !ok(r_.firmware()->app().commands().push(res.record))) {
    ++refused_;
    return false;
  }
  ++accepted_;
  return true;
}

void Injector::send_commands() {
  // What a bridge thread would do with DDS samples: validate, then copy into the ring.
  if (r_.firmware() == nullptr) return;
  const int n = f_.param == 2 ? static_cast<int>(f_.magnitude) : 1;
  const std::int64_t now_ns = std::llround(r_.time() * 1e9);
  for (int i = 0; i < n; ++i) {
    cocarry_comm_Command c{};
    c.seq = ++seq_;
    if (f_.param == 0) {
      c.kind = static_cast<std::uint8_t>(app::CommandKind::kCount) + 7;  // no such kind
    } else if (f_.param == 1) {
      c.kind = static_cast<std::uint8_t>(app::CommandKind::kMode);
      c.behaviour = 1;  // lead
      const bool nan = (seq_ & 1u) == 0;
      c.vx = nan ? 0.1 : 5.0;  // 5 m/s: far above ModeLimits' 0.3 m/s
      c.yaw_rate = nan ? std::numeric_limits<double>::quiet_NaN() : 0.0;
    } else {
      c.kind = static_cast<std::uint8_t>(app::CommandKind::kStop);
    }
    ++offered_;
    const comm::CheckResult res = validator_.check(c, now_ns);
    if (res.reject != comm::Reject::kNone) {
      ++refused_;
      continue;
    }
    if (ok(r_.firmware()->app().commands().push(res.record))) ++accepted_;
    else ++refused_;  // the ring is full: the bridge counts it as refused too
  }
}

void Injector::drain(sil::FrameQueue& q, std::vector<Frame>& out) {
  out.clear();
  Frame f{};
  while (q.size() > 0) {
    f.n = q.pop(f.bytes, sizeof f.bytes);
    out.push_back(f);
  }
}

void Injector::refill(sil::FrameQueue& q, const std::vector<Frame>& in) {
  for (const Frame& f : in) (void)q.push(f.bytes, f.n);
}

bool Injector::lost() { return std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < f_.magnitude; }

void Injector::command_frames(sil::FrameQueue& q) {
  ++frame_;  // the first hook of every plant frame
  if (!active() && !(f_.kind == Kind::kLateCommand && !held_.empty())) return;
  if (f_.kind == Kind::kFrameLoss) {
    drain(q, scratch_);
    std::vector<Frame> kept;
    for (const Frame& f : scratch_)
      if (!lost()) kept.push_back(f);
    refill(q, kept);
  } else if (f_.kind == Kind::kLateCommand) {
    // This frame's commands wait one frame; last frame's go out now (after the window: both).
    drain(q, scratch_);
    refill(q, held_);
    if (active()) {
      held_ = scratch_;
    } else {
      refill(q, scratch_);
      held_.clear();
    }
  }
}

void Injector::check_commands(const sil::PlantCommands& c) {
  for (int b = 0; b < sil::kJvrcBusJoints; ++b) {
    const sil::PlantJointCommand& j = c.joints[b];
    const std::size_t i = static_cast<std::size_t>(b);
    if (!j.fresh || std::isnan(lower_[i])) continue;
    ++commands_checked_;
    const bool finite = std::isfinite(j.q_ref) && std::isfinite(j.qdot_ref) && std::isfinite(j.tau_ff) &&
                        std::isfinite(j.kp) && std::isfinite(j.kd);
    const bool in_range = finite && j.q_ref >= lower_[i] - kLimitTolerance && j.q_ref <= upper_[i] + kLimitTolerance &&
                          (!(vmax_[i] > 0) || std::abs(j.qdot_ref) <= vmax_[i] * (1 + 1e-6) + kLimitTolerance);
    if (in_range) continue;
    if (bad_commands_++ == 0) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "%s at t = %.3f s: q_ref %.4f (limits %.4f .. %.4f), qdot_ref %.3f (limit %.3f)",
                    sil::kJvrcJointTable[b].name, r_.time(), j.q_ref, lower_[i], upper_[i], j.qdot_ref, vmax_[i]);
      first_bad_ = buf;
    }
  }
}

void Injector::commands(sil::PlantCommands& c) {
  check_commands(c);  // what the firmware sent, before the fault changes what the drivers do
  if (joint_ < 0) return;
  sil::PlantJointCommand& j = c.joints[joint_];
  if (f_.kind == Kind::kDriverSilent) {
    // The driver's link is dead both ways: it keeps servoing its last command.
    if (!frozen_saved_ || !active()) {
      frozen_ = j;
      frozen_saved_ = active();
      if (!active()) return;
    }
    j = frozen_;
    j.fresh = false;
  } else if (f_.kind == Kind::kServoAlarm && active()) {
    j.servo_on = false;  // an alarm latches the servo off (only clear_alarms would restart it)
  }
}

void Injector::sensors(sil::PlantSensors& s) {
  if (!active()) return;
  const std::uint8_t k = right_wrist_slot();
  const double elapsed = static_cast<double>(frame_ - start_frame_ + 1) * kFrameSeconds;
  switch (f_.kind) {
    case Kind::kFtSpike: s.ft[k][2] += f_.magnitude; break;
    case Kind::kFtSaturation: s.ft_saturated[k] = true; break;
    case Kind::kWristBiasRamp: s.ft[k][2] += f_.magnitude * elapsed; break;
    case Kind::kImuBiasStep: s.gyro[0] += f_.magnitude; break;
    case Kind::kEncoderGlitch: s.joints[joint_].q += f_.magnitude; break;
    case Kind::kServoAlarm: s.joints[joint_].alarms |= hal::alarm::kOverCurrent; break;
    default: break;
  }
}

void Injector::sensor_frames(sil::FrameQueue& q) {
  if (!active()) return;
  switch (f_.kind) {
    case Kind::kFrameLoss: {
      drain(q, scratch_);
      std::vector<Frame> kept;
      for (const Frame& f : scratch_)
        if (!lost()) kept.push_back(f);
      refill(q, kept);
      break;
    }
    case Kind::kCrcBurst:
      drain(q, scratch_);
      for (Frame& f : scratch_)
        if (f.n > 6) f.bytes[6] ^= 0x01;  // one payload bit: the CRC-32C no longer matches
      refill(q, scratch_);
      break;
    case Kind::kFtDropout:
    case Kind::kFtStale:
    case Kind::kDriverSilent: {
      drain(q, scratch_);
      std::vector<Frame> kept;
      for (const Frame& f : scratch_) {
        const bool wrist = is_frame(f.bytes, f.n, bus::FrameType::kForceTorque, wrist_address_);
        const bool joint = joint_ >= 0 && is_frame(f.bytes, f.n, bus::FrameType::kJointStatus, joint_address_);
        if (f_.kind == Kind::kFtStale && wrist) {
          // The sensor repeats the frame it sent when the fault began (its sequence number too).
          if (!stale_saved_) {
            stale_ = f;
            stale_saved_ = true;
          }
          kept.push_back(stale_);
        } else if (!((f_.kind == Kind::kFtDropout && wrist) || (f_.kind == Kind::kDriverSilent && joint))) {
          kept.push_back(f);
        }
      }
      refill(q, kept);
      break;
    }
    default: break;
  }
}

}  // namespace cocarry::faults

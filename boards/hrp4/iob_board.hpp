#pragma once
// HRP-4's board: a hal Board over hrpsys-base's iob C interface (iob.hpp), the interface HRP-4
// controllers expose. The user links the robot's iob library; nothing here touches hardware.
//
//   open()            open_iob(), the joint and sensor counts checked against the table
//   wait_next_frame() wait_for_iob_signal(); read_iob_frame() gives the frame number (the stamp
//                     and the missed frames)
//   read()            angles, velocities (finite difference when iob has none), torques, servo /
//                     power state, SS_* alarms, driver temperature, F/T, gyro, accelerometer;
//                     NaN / out-of-range values and frozen sensors flagged invalid
//   write()           checked as a whole (hal::validate_command + joint limits), then command
//                     angles / velocities / torques and, on change only, gains, mode, servo, power
// No heap, no exceptions: fixed arrays sized by kMaxIobJoints.
#include <cstdint>

#include "boards/hal/board.hpp"
#include "boards/hal/frames.hpp"
#include "boards/hal/validate.hpp"
#include "boards/hrp4/iob.hpp"
#include "boards/hrp4/iob_spec.hpp"

namespace cocarry::hrp4 {

/// iob.h SS_* alarm bits -> hal::alarm bits (reserved bits dropped).
std::uint16_t hal_alarms_from_iob(int ss);

class IobBoard {
 public:
  explicit IobBoard(const IobSpec& spec, const hal::CommandLimits& limits = {});

  /// kOk; kNotReady: open_iob() failed; kCapacityExceeded: the iob's joint / sensor counts do
  /// not match the table; kInvalidInput: the spec fails check_iob_spec.
  Status open();
  Status wait_next_frame();
  Status read(hal::SensorFrame& out);
  Status write(const hal::CommandFrame& cmd);

  std::uint32_t frame_counter() const { return frame_counter_; }
  std::uint32_t missed_frames() const { return missed_; }
  std::uint16_t model_joint_count() const { return spec_.table->n_model_joints; }
  const hal::BusHealth& health() const { return health_; }
  bool spec_ok() const { return spec_ok_; }
  bool is_open() const { return open_; }
  /// The iob supports read_actual_velocities (else velocities are finite differences).
  bool measured_velocities() const { return velocities_measured_; }

 private:
  struct SensorTrack {  ///< last raw values and how many frames they have not changed
    double last[6]{};
    std::uint16_t same = 0;
    bool frozen = false;
  };
  bool frozen(SensorTrack& t, const double* v, int n);
  void read_joints(hal::SensorFrame& out, hal::Nanoseconds stamp, bool fresh);
  void read_sensors(hal::SensorFrame& out, hal::Nanoseconds stamp, bool fresh);
  bool write_on_change(int id, std::uint16_t i, double kp, double kd, joint_control_mode mode, bool servo, bool power);

  IobSpec spec_;
  hal::CommandLimits limits_;
  bool spec_ok_ = false;
  bool open_ = false;
  bool have_frame_ = false;       ///< a frame number was seen
  bool have_read_ = false;        ///< a previous read gave q (finite difference base)
  bool velocities_measured_ = true;
  unsigned long long frame_ = 0;  ///< read_iob_frame() at the last wait_next_frame
  unsigned long long read_frame_ = 0;  ///< frame of the last read()
  std::uint32_t frame_counter_ = 0;
  std::uint32_t missed_ = 0;
  hal::BusHealth health_{};

  // Indexed by iob joint id.
  double q_[kMaxIobJoints]{}, q_prev_[kMaxIobJoints]{}, dq_[kMaxIobJoints]{}, tau_[kMaxIobJoints]{};
  double cmd_q_[kMaxIobJoints]{}, cmd_dq_[kMaxIobJoints]{}, cmd_tau_[kMaxIobJoints]{};
  // Indexed by table joint: the last sample (kept while invalid) and what was last written.
  hal::JointSample sample_[kMaxIobJoints]{};
  double kp_[kMaxIobJoints]{}, kd_[kMaxIobJoints]{};
  joint_control_mode mode_[kMaxIobJoints]{};
  signed char servo_[kMaxIobJoints]{}, power_[kMaxIobJoints]{};  ///< -1 never written, 0 off, 1 on
  SensorTrack ft_track_[hal::kNumForceSensors]{}, gyro_track_{}, accel_track_{};
  hal::ForceTorqueSample ft_[hal::kNumForceSensors]{};
  hal::ImuSample imu_{};
  bool all_stale_ = false;  ///< the iob frame stopped advancing
};

static_assert(hal::is_board_v<IobBoard>, "IobBoard must satisfy the hal Board concept");

}  // namespace cocarry::hrp4

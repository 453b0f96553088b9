#pragma once
// The fault injector: one fault of the table (fault_table.hpp) applied on the plant's side of the
// SIL bus, so the firmware sees it exactly as it would on the robot: as bus frames (lost,
// corrupt, repeated, late), as sensor values (spikes, biases, saturation flags, alarms), as a
// driver that stops answering, as a partner who behaves differently, or as a task that the
// executive measures late (the lockstep clock's injected time, never a sleep). It also checks
// every command frame the drivers decode against the plant's joint limits (the URDF as the plant
// read it, not the firmware's tables).
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "fw/comm/command_check.hpp"
#include "sim/faults/fault_table.hpp"
#include "sim/runner/runner.hpp"

namespace cocarry::faults {

class Injector final : public sim::PlantFrameHooks {
 public:
  /// seed: the frame-loss draws (reproducible per row).
  Injector(const FaultSpec& fault, sim::Runner& runner, std::uint64_t seed);

  /// Whether the fault can be injected in this scenario (a partner fault needs a partner, a
  /// speed fault a leading one). false with the reason.
  bool applicable(std::string& why) const;
  /// The fault starts with the next plant frame.
  void start();
  /// After every runner tick: the partner and timing faults, the end of the window.
  void tick();
  bool started() const { return start_frame_ >= 0; }
  bool active() const { return started() && frame_ >= start_frame_ && frame_ < end_frame_; }
  long frame() const { return frame_; }

  // The command check (every decoded command frame, the whole run).
  long commands_checked() const { return commands_checked_; }
  long bad_commands() const { return bad_commands_; }
  const std::string& first_bad_command() const { return first_bad_; }
  // The command faults: samples offered to the validator, refused by it, refused by the ring.
  long commands_offered() const { return offered_; }
  long commands_refused() const { return refused_; }
  long commands_accepted() const { return accepted_; }

  void command_frames(sil::FrameQueue& q) override;
  void commands(sil::PlantCommands& c) override;
  void sensors(sil::PlantSensors& s) override;
  void sensor_frames(sil::FrameQueue& q) override;

 private:
  struct Frame {
    std::uint8_t bytes[sil::FrameQueue::kSlotBytes];
    std::size_t n;
  };
  static void drain(sil::FrameQueue& q, std::vector<Frame>& out);
  static void refill(sil::FrameQueue& q, const std::vector<Frame>& in);
  bool lost();
  void check_commands(const sil::PlantCommands& c);
  void send_commands();
  /// One param command (the bridge's path: validator, then the ring); false when refused.
  bool send_param(int id, double value);

  const FaultSpec& f_;
  sim::Runner& r_;
  std::mt19937_64 rng_;
  long frame_ = 0;  ///< plant frames so far (incremented at each frame's start)
  long start_frame_ = -1, end_frame_ = -1;
  bool partner_applied_ = false, partner_ended_ = false, time_injected_ = false;
  bool cap_sent_ = false, cap_restored_ = false;
  double cap_saved_ = 0.0;  ///< the parameter's value in force before the cap
  int joint_ = -1;  ///< bus index of the fault's joint
  std::uint8_t joint_address_ = 0, wrist_address_ = 0;
  sil::PlantJointCommand frozen_{};
  bool frozen_saved_ = false;
  Frame stale_{};
  bool stale_saved_ = false;
  std::vector<Frame> held_, scratch_;
  // joint limits by bus index (NaN: not a plant joint, e.g. the fingers the board holds)
  std::vector<double> lower_, upper_, vmax_;
  comm::CommandCheck validator_{};
  std::uint64_t seq_ = 0;
  long offered_ = 0, refused_ = 0, accepted_ = 0;
  long commands_checked_ = 0, bad_commands_ = 0;
  std::string first_bad_;
};

}  // namespace cocarry::faults

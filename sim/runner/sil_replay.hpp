#pragma once
// Replays a SIL recording (sil_recorder.hpp) through the firmware without the plant: the same
// application type as in the SIL (app::Controller<sil::SilBoard>), its SIL board over a
// ReplayPort that hands back the recorded bus frames, cycle signals and clock reads, the
// runner's recorded inputs applied before each frame, and the cyclic executive in lockstep on a
// simulated clock (every task measures 0 ns: the schedule is the table's, nothing depends on the
// host). The firmware is deterministic, so the replay reaches the recorded states; the command
// frames it sends are compared byte for byte with the recorded ones and each frame's schedule with
// the recorded one (a run whose executive skipped a WPG plan or stopped on an overrun differs
// there, which check() reports).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "boards/bus/link.hpp"
#include "boards/sil/sil_board.hpp"
#include "fw/app/controller.hpp"
#include "fw/exec/lockstep_driver.hpp"
#include "fw/exec/simulated_clock.hpp"
#include "sim/runner/firmware_loop.hpp"
#include "sim/runner/sil_record_format.hpp"

namespace cocarry::sim {

/// A recording in memory with a read cursor.
class RecordReader {
 public:
  /// Reads the whole file and its header. false with a message (bad magic, other layout, short).
  bool load(const std::string& path, std::string& error);
  const app::AppSettings<double>& settings() const { return settings_; }
  const std::vector<ModeEvent>& events() const { return events_; }
  const std::string& scenario() const { return scenario_; }
  /// The next tag (kEnd past the end).
  record::Tag peek() const;
  /// Reads the next tag if it is `t` (else false, cursor unchanged).
  bool take(record::Tag t);
  bool get(void* p, std::size_t n);
  template <class T>
  bool get_value(T& v) {
    return get(&v, sizeof v);
  }
  bool get_frame(std::uint8_t* buf, std::size_t cap, std::size_t& n);
  /// The next frame in place (no copy): its bytes stay valid while the reader lives.
  bool frame_view(const std::uint8_t*& data, std::size_t& n);
  std::size_t offset() const { return pos_; }
  bool at_eof() const { return pos_ >= bytes_.size(); }

 private:
  std::vector<std::uint8_t> bytes_;
  std::size_t pos_ = 0;
  app::AppSettings<double> settings_{};
  std::vector<ModeEvent> events_;
  std::string scenario_;
};

/// What the replay found against the recording.
struct ReplayCheck {
  std::uint64_t frames_compared = 0;   ///< command frames sent by the replay and compared
  std::uint64_t frame_mismatches = 0;  ///< of them, different from the recorded bytes or length
  std::uint64_t schedule_mismatches = 0;  ///< frames whose tasks run / skipped / stop differ
  std::int64_t first_mismatch_tick = -1;
  bool diverged = false;               ///< the firmware's calls left the recorded sequence
  std::string message;                 ///< the first divergence, in words
  bool exact() const { return frame_mismatches == 0 && schedule_mismatches == 0 && !diverged; }
};

/// The board side of the replay: BusPort calls answered from the recording.
class ReplayPort final : public bus::BusPort {
 public:
  ReplayPort(RecordReader& r, ReplayCheck& c) : r_(r), check_(c) {
    sent_.reserve(kSentCapacity);
    frames_.reserve(kSentCapacity / 16);
  }
  void set_tick(std::uint64_t k) { tick_ = k; }
  /// Compares this tick's sent frames with the recorded ones (after the frame, so the comparison
  /// is not part of the board-write task's cost: send() only copies, as a transmit queue would).
  void verify_sent();

  Status send(const std::uint8_t* frame, std::size_t n) override;
  Status flush() override;
  std::size_t receive(std::uint8_t* buf, std::size_t cap) override;
  Status wait_next_frame(hal::Nanoseconds& frame_start, std::uint32_t& missed_total) override;
  hal::Nanoseconds now() const override;

 private:
  void diverge(const char* what) const;
  RecordReader& r_;
  ReplayCheck& check_;
  std::uint64_t tick_ = 0;
  mutable hal::Nanoseconds last_now_{0};
  struct Sent {
    std::size_t offset, length;            ///< the replay's frame in sent_
    const std::uint8_t* recorded;          ///< the recorded frame (in the reader's bytes)
    std::size_t recorded_length;
  };
  static constexpr std::size_t kSentCapacity = 1 << 16;
  std::vector<std::uint8_t> sent_;
  std::vector<Sent> frames_;
};

class SilReplay {
 public:
  using App = app::Controller<sil::SilBoard>;
  using Clock = exec::SimulatedClock;

  /// Loads the recording and initialises the firmware as the SIL did (defaults, then the recorded
  /// settings). nullptr with a message on failure.
  static std::unique_ptr<SilReplay> open(const std::string& path, std::string& error);

  /// Replays one recorded tick: the runner's inputs, the due mode requests, one frame of the
  /// executive run on `exec_app` (the application itself or a wrapper forwarding to app()).
  /// false at the end of the recording or once the replay diverged (check()).
  template <class ExecApp>
  bool step(ExecApp& exec_app) {
    if (!begin_tick()) return false;
    const exec::FrameOutcome o = driver_.step(exec_app);
    return end_tick(o);
  }
  bool step() { return step(*app_); }

  App& app() { return *app_; }
  const ReplayCheck& check() const { return check_; }
  const RecordReader& recording() const { return reader_; }
  const exec::Executive<Clock>& executive() const { return exec_; }
  std::uint64_t ticks() const { return ticks_; }
  double time() const { return t_; }  ///< plant time of the current tick [s]

 private:
  SilReplay() : port_(reader_, check_), board_(port_), driver_(board_, exec_, clock_) {}
  bool begin_tick();
  bool end_tick(const exec::FrameOutcome& o);
  RecordReader reader_;
  ReplayCheck check_;
  ReplayPort port_;
  sil::SilBoard board_;
  std::unique_ptr<App> app_;
  Clock clock_{};
  exec::Executive<Clock> exec_{};
  exec::LockstepDriver<sil::SilBoard, Clock> driver_;
  std::size_t next_event_ = 0;
  std::uint64_t ticks_ = 0;
  double t_ = 0;
  bool done_ = false;
};

}  // namespace cocarry::sim

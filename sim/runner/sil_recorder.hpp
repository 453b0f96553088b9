#pragma once
// Records a SIL run's firmware inputs (format: sil_record_format.hpp) so that a replay
// (sil_replay.hpp) reproduces the firmware's state sequence without the plant. RecordingPort sits
// between the SIL board and the lockstep link and logs every BusPort call; the runner logs the
// inputs it gives the application directly (operator requests, perception) and each frame's
// schedule. Writing never allocates after open() (the stream buffer is the recorder's own), so the
// firmware's allocation count is unchanged by recording.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "boards/bus/link.hpp"
#include "fw/app/controller.hpp"
#include "sim/runner/firmware_loop.hpp"

namespace cocarry::sim {

class SilRecorder {
 public:
  SilRecorder() = default;
  SilRecorder(const SilRecorder&) = delete;
  SilRecorder& operator=(const SilRecorder&) = delete;
  ~SilRecorder();

  /// Creates `path` and writes the header. false with a message when it cannot.
  bool open(const std::string& path, const app::AppSettings<double>& settings, const std::vector<ModeEvent>& events,
            const std::string& scenario, std::string& error);
  bool is_open() const { return f_ != nullptr; }

  void tick(double t);
  void carry(app::CarryRequest r);
  void perceive(const app::PerceivedObject& p);
  void outcome(const exec::FrameOutcome& o);
  void wait(Status s, hal::Nanoseconds start, std::uint32_t missed);
  void receive(const std::uint8_t* data, std::size_t n);
  void now(hal::Nanoseconds t);
  void send(const std::uint8_t* data, std::size_t n, Status s);
  void flush(Status s);

  /// Writes the end mark and closes. false with a message if any write failed.
  bool close(std::string& error);
  std::uint64_t ticks() const { return ticks_; }

 private:
  void put(const void* p, std::size_t n);
  template <class T>
  void put_value(const T& v) {
    put(&v, sizeof v);
  }
  void put_frame(const std::uint8_t* data, std::size_t n);
  std::FILE* f_ = nullptr;
  std::vector<char> buffer_;
  std::string path_;
  bool failed_ = false;
  std::uint64_t ticks_ = 0;
};

/// A BusPort that forwards to `inner` and logs each call to the attached recorder (none: a
/// plain pass-through).
class RecordingPort final : public bus::BusPort {
 public:
  explicit RecordingPort(bus::BusPort& inner) : inner_(inner) {}
  void attach(SilRecorder* r) { rec_ = r; }

  Status send(const std::uint8_t* frame, std::size_t n) override {
    const Status s = inner_.send(frame, n);
    if (rec_) rec_->send(frame, n, s);
    return s;
  }
  Status flush() override {
    const Status s = inner_.flush();
    if (rec_) rec_->flush(s);
    return s;
  }
  std::size_t receive(std::uint8_t* buf, std::size_t cap) override {
    const std::size_t n = inner_.receive(buf, cap);
    if (rec_) rec_->receive(buf, n);
    return n;
  }
  Status wait_next_frame(hal::Nanoseconds& frame_start, std::uint32_t& missed_total) override {
    const Status s = inner_.wait_next_frame(frame_start, missed_total);
    if (rec_) rec_->wait(s, frame_start, missed_total);
    return s;
  }
  hal::Nanoseconds now() const override {
    const hal::Nanoseconds t = inner_.now();
    if (rec_) rec_->now(t);
    return t;
  }

 private:
  bus::BusPort& inner_;
  SilRecorder* rec_ = nullptr;
};

}  // namespace cocarry::sim

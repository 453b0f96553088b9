#include "sim/runner/sil_replay.hpp"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>

namespace cocarry::sim {

using record::Tag;

bool RecordReader::load(const std::string& path, std::string& error) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    error = "cannot open recording '" + path + "'";
    return false;
  }
  bytes_.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  pos_ = 0;
  char magic[sizeof record::kMagic];
  std::uint32_t version = 0, settings_size = 0, mode_size = 0, n_events = 0, name_size = 0;
  if (!get(magic, sizeof magic) || std::memcmp(magic, record::kMagic, sizeof magic) != 0) {
    error = "'" + path + "' is not a cocarry SIL recording (bad magic)";
    return false;
  }
  if (!get_value(version) || version != record::kVersion) {
    error = "'" + path + "': recording version " + std::to_string(version) + ", this build reads " +
            std::to_string(record::kVersion);
    return false;
  }
  if (!get_value(settings_size) || !get_value(mode_size) || settings_size != sizeof(app::AppSettings<double>) ||
      mode_size != sizeof(app::ModeCommand)) {
    error = "'" + path + "' was recorded by a build with another settings layout (record it again with this build)";
    return false;
  }
  if (!get(&settings_, sizeof settings_) || !get_value(n_events) || n_events > 100000) {
    error = "'" + path + "': truncated header";
    return false;
  }
  events_.resize(n_events);
  for (ModeEvent& e : events_) {
    if (!get_value(e.t) || !get(&e.mode, sizeof e.mode)) {
      error = "'" + path + "': truncated mode events";
      return false;
    }
  }
  if (!get_value(name_size) || name_size > 4096 || pos_ + name_size > bytes_.size()) {
    error = "'" + path + "': truncated scenario name";
    return false;
  }
  scenario_.assign(reinterpret_cast<const char*>(bytes_.data() + pos_), name_size);
  pos_ += name_size;
  return true;
}

Tag RecordReader::peek() const { return pos_ < bytes_.size() ? static_cast<Tag>(bytes_[pos_]) : Tag::kEnd; }

bool RecordReader::take(Tag t) {
  if (pos_ >= bytes_.size() || static_cast<Tag>(bytes_[pos_]) != t) return false;
  ++pos_;
  return true;
}

bool RecordReader::get(void* p, std::size_t n) {
  if (n > bytes_.size() - pos_) return false;
  std::memcpy(p, bytes_.data() + pos_, n);
  pos_ += n;
  return true;
}

bool RecordReader::get_frame(std::uint8_t* buf, std::size_t cap, std::size_t& n) {
  std::uint16_t len = 0;
  if (!get_value(len) || len > bytes_.size() - pos_) return false;
  n = len < cap ? len : cap;  // the caller's buffer bounds what it gets, as a real receive() would
  std::memcpy(buf, bytes_.data() + pos_, n);
  pos_ += len;
  return true;
}

bool RecordReader::frame_view(const std::uint8_t*& data, std::size_t& n) {
  std::uint16_t len = 0;
  if (!get_value(len) || len > bytes_.size() - pos_) return false;
  data = bytes_.data() + pos_;
  n = len;
  pos_ += len;
  return true;
}

void ReplayPort::diverge(const char* what) const {
  if (check_.diverged) return;
  check_.diverged = true;
  if (check_.first_mismatch_tick < 0) check_.first_mismatch_tick = static_cast<std::int64_t>(tick_);
  char buf[160];
  std::snprintf(buf, sizeof buf, "tick %llu: the firmware called %s where the recording has '%c' (offset %zu)",
                static_cast<unsigned long long>(tick_), what, static_cast<char>(r_.peek()), r_.offset());
  check_.message = buf;
}

Status ReplayPort::send(const std::uint8_t* frame, std::size_t n) {
  const std::uint8_t* rec = nullptr;
  std::size_t len = 0;
  std::int32_t s = 0;
  if (!r_.take(Tag::kSend) || !r_.frame_view(rec, len) || !r_.get_value(s)) {
    diverge("send()");
    return Status::kFault;
  }
  // Copied like a transmit queue; compared after the frame (verify_sent).
  const std::size_t at = sent_.size();
  if (at + n <= kSentCapacity && frames_.size() < frames_.capacity()) {
    sent_.insert(sent_.end(), frame, frame + n);
    frames_.push_back({at, n, rec, len});
  } else {
    ++check_.frames_compared;
    ++check_.frame_mismatches;  // more than a frame's worth of commands: cannot be the recording's
  }
  return static_cast<Status>(s);
}

void ReplayPort::verify_sent() {
  for (const Sent& f : frames_) {
    ++check_.frames_compared;
    if (f.length != f.recorded_length || std::memcmp(sent_.data() + f.offset, f.recorded, f.length) != 0) {
      ++check_.frame_mismatches;
      if (check_.first_mismatch_tick < 0) check_.first_mismatch_tick = static_cast<std::int64_t>(tick_);
    }
  }
  sent_.clear();
  frames_.clear();
}

Status ReplayPort::flush() {
  std::int32_t s = 0;
  if (!r_.take(Tag::kFlush) || !r_.get_value(s)) {
    diverge("flush()");
    return Status::kFault;
  }
  return static_cast<Status>(s);
}

std::size_t ReplayPort::receive(std::uint8_t* buf, std::size_t cap) {
  std::size_t n = 0;
  if (!r_.take(Tag::kReceive) || !r_.get_frame(buf, cap, n)) {
    diverge("receive()");
    return 0;
  }
  return n;
}

Status ReplayPort::wait_next_frame(hal::Nanoseconds& frame_start, std::uint32_t& missed_total) {
  std::int32_t s = 0;
  std::int64_t start = 0;
  if (!r_.take(Tag::kWait) || !r_.get_value(s) || !r_.get_value(start) || !r_.get_value(missed_total)) {
    diverge("wait_next_frame()");
    return Status::kTimeout;
  }
  frame_start = hal::from_ns(start);
  return static_cast<Status>(s);
}

hal::Nanoseconds ReplayPort::now() const {
  std::int64_t t = 0;
  if (!r_.take(Tag::kNow) || !r_.get_value(t)) {
    diverge("now()");
    return last_now_;
  }
  last_now_ = hal::from_ns(t);
  return last_now_;
}

std::unique_ptr<SilReplay> SilReplay::open(const std::string& path, std::string& error) {
  std::unique_ptr<SilReplay> r(new SilReplay());
  if (!r->reader_.load(path, error)) return nullptr;
  r->app_ = std::make_unique<App>();
  // As FirmwareLoop::create: the defaults first (they need the model), then the run's settings.
  Status s = r->app_->init(r->board_);
  if (ok(s)) {
    const app::AppSettings<double> settings = r->reader_.settings();
    s = r->app_->init(r->board_, &settings);
  }
  if (!ok(s)) {
    error = std::string("firmware init refused the recorded settings: ") + to_string(s);
    return nullptr;
  }
  // The simulated clock reads 0 ns for every task: no overrun policy can act, so the schedule is
  // the table's (the recorded run's thresholds do not matter here).
  s = r->exec_.configure(exec::kControllerFrameTable, exec::kControllerFrameTableSize, exec::ExecSettings{}, r->clock_);
  if (!ok(s)) {
    error = std::string("executive configuration failed: ") + to_string(s);
    return nullptr;
  }
  return r;
}

bool SilReplay::begin_tick() {
  if (done_) return false;
  if (reader_.take(Tag::kEnd)) {
    done_ = true;
    return false;
  }
  std::uint64_t k = 0;
  if (!reader_.take(Tag::kTick) || !reader_.get_value(k) || !reader_.get_value(t_)) {
    port_.set_tick(ticks_);
    check_.diverged = true;
    check_.message = "tick " + std::to_string(ticks_) +
                     (reader_.at_eof() ? ": the recording ends without its end mark (truncated)"
                                       : ": no tick mark where one was expected (corrupt)");
    if (check_.first_mismatch_tick < 0) check_.first_mismatch_tick = static_cast<std::int64_t>(ticks_);
    done_ = true;
    return false;
  }
  port_.set_tick(k);
  // The runner's inputs of this tick, in their order (Runner::tick).
  for (;;) {
    if (reader_.take(Tag::kCarry)) {
      std::uint8_t c = 0;
      if (!reader_.get_value(c)) break;
      app_->carry_request(static_cast<app::CarryRequest>(c));
    } else if (reader_.take(Tag::kPerceive)) {
      app::PerceivedObject p;
      std::uint8_t valid = 0;
      double pos[3], q[4];
      if (!reader_.get_value(valid) || !reader_.get_value(p.stamp_us) || !reader_.get(pos, sizeof pos) ||
          !reader_.get(q, sizeof q))
        break;
      p.valid = valid != 0;
      p.position = Eigen::Vector3d(pos[0], pos[1], pos[2]);
      p.orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
      app_->perceive_object(p);
    } else {
      break;
    }
  }
  // Mode requests due by this frame's start: the rule of FirmwareLoop::step.
  const std::vector<ModeEvent>& ev = reader_.events();
  while (next_event_ < ev.size() && ev[next_event_].t <= t_ + 1e-9) (void)app_->request_mode(ev[next_event_++].mode);
  return true;
}

bool SilReplay::end_tick(const exec::FrameOutcome& o) {
  port_.verify_sent();
  ++ticks_;
  std::uint32_t run = 0, skipped = 0, overruns = 0;
  std::uint8_t stop = 0;
  if (!reader_.take(Tag::kOutcome) || !reader_.get_value(run) || !reader_.get_value(skipped) ||
      !reader_.get_value(overruns) || !reader_.get_value(stop)) {
    port_.set_tick(ticks_ - 1);
    if (!check_.diverged) {
      check_.diverged = true;
      check_.message = "tick " + std::to_string(ticks_ - 1) + ": the frame made other bus calls than recorded";
      if (check_.first_mismatch_tick < 0) check_.first_mismatch_tick = static_cast<std::int64_t>(ticks_ - 1);
    }
    done_ = true;
    return false;
  }
  if (run != o.tasks_run || skipped != o.tasks_skipped || stop != static_cast<std::uint8_t>(o.safe_stop_reason)) {
    ++check_.schedule_mismatches;
    if (check_.first_mismatch_tick < 0) check_.first_mismatch_tick = static_cast<std::int64_t>(ticks_ - 1);
  }
  if (check_.diverged) done_ = true;
  return !done_;
}

}  // namespace cocarry::sim

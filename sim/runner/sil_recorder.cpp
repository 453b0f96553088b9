#include "sim/runner/sil_recorder.hpp"

#include <cerrno>
#include <cstring>
#include <type_traits>

#include "sim/runner/sil_record_format.hpp"

namespace cocarry::sim {

// Stored raw, so they must stay plain data: no owning members (strings, vectors: not trivially
// destructible) and no pointers. Eigen's fixed-size matrices in them are plain arrays, although
// their user-written copy constructors keep them from being "trivially copyable".
static_assert(std::is_trivially_destructible_v<app::AppSettings<double>>, "AppSettings is recorded byte for byte");
static_assert(std::is_trivially_copyable_v<app::ModeCommand>, "ModeCommand is recorded byte for byte");

namespace {
constexpr std::size_t kStreamBuffer = 1 << 20;
}

SilRecorder::~SilRecorder() {
  if (f_ != nullptr) std::fclose(f_);
}

bool SilRecorder::open(const std::string& path, const app::AppSettings<double>& settings,
                       const std::vector<ModeEvent>& events, const std::string& scenario, std::string& error) {
  f_ = std::fopen(path.c_str(), "wb");
  if (f_ == nullptr) {
    error = "--record: cannot create '" + path + "': " + std::strerror(errno);
    return false;
  }
  path_ = path;
  buffer_.assign(kStreamBuffer, 0);  // the stream's buffer: no allocation once recording runs
  std::setvbuf(f_, buffer_.data(), _IOFBF, buffer_.size());
  put(record::kMagic, sizeof record::kMagic);
  put_value(record::kVersion);
  put_value(static_cast<std::uint32_t>(sizeof(app::AppSettings<double>)));
  put_value(static_cast<std::uint32_t>(sizeof(app::ModeCommand)));
  put(&settings, sizeof settings);
  put_value(static_cast<std::uint32_t>(events.size()));
  for (const ModeEvent& e : events) {
    put_value(e.t);
    put(&e.mode, sizeof e.mode);
  }
  put_value(static_cast<std::uint32_t>(scenario.size()));
  put(scenario.data(), scenario.size());
  if (failed_) {
    error = "--record: cannot write '" + path + "'";
    return false;
  }
  return true;
}

void SilRecorder::put(const void* p, std::size_t n) {
  if (f_ == nullptr || n == 0) return;
  if (std::fwrite(p, 1, n, f_) != n) failed_ = true;
}

void SilRecorder::put_frame(const std::uint8_t* data, std::size_t n) {
  // A frame longer than the format's limit is cut there (the replay then sees a truncated frame,
  // which the bus decoder rejects exactly as it would a truncated frame on the wire).
  const std::uint16_t len = static_cast<std::uint16_t>(n < record::kMaxFrameBytes ? n : record::kMaxFrameBytes);
  put_value(len);
  put(data, len);
}

void SilRecorder::tick(double t) {
  put_value(record::Tag::kTick);
  put_value(ticks_);
  put_value(t);
  ++ticks_;
}

void SilRecorder::carry(app::CarryRequest r) {
  put_value(record::Tag::kCarry);
  put_value(static_cast<std::uint8_t>(r));
}

void SilRecorder::perceive(const app::PerceivedObject& p) {
  put_value(record::Tag::kPerceive);
  put_value(static_cast<std::uint8_t>(p.valid ? 1 : 0));
  put_value(p.stamp_us);
  for (int i = 0; i < 3; ++i) put_value(p.position(i));
  const double q[4] = {p.orientation.w(), p.orientation.x(), p.orientation.y(), p.orientation.z()};
  put(q, sizeof q);
}

void SilRecorder::outcome(const exec::FrameOutcome& o) {
  put_value(record::Tag::kOutcome);
  put_value(o.tasks_run);
  put_value(o.tasks_skipped);
  put_value(o.overruns);
  put_value(static_cast<std::uint8_t>(o.safe_stop_reason));
}

void SilRecorder::wait(Status s, hal::Nanoseconds start, std::uint32_t missed) {
  put_value(record::Tag::kWait);
  put_value(static_cast<std::int32_t>(s));
  put_value(start.count());
  put_value(missed);
}

void SilRecorder::receive(const std::uint8_t* data, std::size_t n) {
  put_value(record::Tag::kReceive);
  put_frame(data, n);
}

void SilRecorder::now(hal::Nanoseconds t) {
  put_value(record::Tag::kNow);
  put_value(t.count());
}

void SilRecorder::send(const std::uint8_t* data, std::size_t n, Status s) {
  put_value(record::Tag::kSend);
  put_frame(data, n);
  put_value(static_cast<std::int32_t>(s));
}

void SilRecorder::flush(Status s) {
  put_value(record::Tag::kFlush);
  put_value(static_cast<std::int32_t>(s));
}

bool SilRecorder::close(std::string& error) {
  if (f_ == nullptr) return true;
  put_value(record::Tag::kEnd);
  if (std::fclose(f_) != 0) failed_ = true;
  f_ = nullptr;
  if (failed_) {
    error = "--record: write to '" + path_ + "' failed";
    return false;
  }
  return true;
}

}  // namespace cocarry::sim

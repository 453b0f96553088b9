// Seeded random-bytes "fuzz" run of every decoder (>= 1e6 frames each), in every CI build.
// Properties checked on every input:
//  * no crash / no sanitizer report (run the sanitizer build for the latter);
//  * an accepted frame is canonical: re-encoding the decoded message gives back the input bytes;
//  * a valid frame with one error burst of <= 32 bits is never accepted (CRC-32 detects every
//    burst up to its width, so this cannot pass by luck);
//  * the board accounts for every frame it is given in exactly one health counter.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <random>

#include "boards/bus/frames.hpp"
#include "boards/sil/lockstep_link.hpp"
#include "boards/sil/sil_board.hpp"

namespace cocarry::bus {
namespace {

constexpr int kFramesPerDecoder = 1'000'000;

struct Rng {
  std::mt19937_64 g{0xC0CA77ULL};
  std::uint32_t u32() { return static_cast<std::uint32_t>(g()); }
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(g() % n); }
};

void random_message(Rng& r, JointCommandMsg& m) {
  m.address = static_cast<std::uint8_t>(r.u32());
  m.flags = static_cast<std::uint8_t>(r.u32() & 0x37u & ((r.u32() & 1u) ? 0xFFu : 0x1Fu));
  m.seq = static_cast<std::uint16_t>(r.u32());
  m.tau_ff = static_cast<std::int16_t>(r.u32());
  m.position = static_cast<std::int32_t>(r.u32());
  m.velocity = static_cast<std::int32_t>(r.u32());
  m.kp = static_cast<std::uint16_t>(r.u32());
  m.kd = static_cast<std::uint16_t>(r.u32());
}
void random_message(Rng& r, JointStatusMsg& m) {
  m.address = static_cast<std::uint8_t>(r.u32());
  m.state = static_cast<std::uint8_t>((r.u32() % 3u) | (r.u32() & 0x04u) | ((r.u32() % 3u) << 4u));
  m.seq = static_cast<std::uint16_t>(r.u32());
  m.alarms = static_cast<std::uint16_t>(r.u32());
  m.position = static_cast<std::int32_t>(r.u32());
  m.velocity = static_cast<std::int32_t>(r.u32());
  m.current = static_cast<std::int16_t>(r.u32());
  m.temperature = static_cast<std::int16_t>(r.u32());
  m.cmd_seq = static_cast<std::uint16_t>(r.u32());
}
void random_message(Rng& r, ForceTorqueMsg& m) {
  m.address = static_cast<std::uint8_t>(r.u32());
  m.status = static_cast<std::uint8_t>(r.u32() & 0x03u);
  m.seq = static_cast<std::uint16_t>(r.u32());
  for (std::int32_t& v : m.raw) v = static_cast<std::int32_t>(r.u32());
}
void random_message(Rng& r, ImuMsg& m) {
  m.address = static_cast<std::uint8_t>(r.u32());
  m.status = static_cast<std::uint8_t>(r.u32() & 0x03u);
  m.seq = static_cast<std::uint16_t>(r.u32());
  for (std::int32_t& v : m.gyro) v = static_cast<std::int32_t>(r.u32());
  for (std::int32_t& v : m.accel) v = static_cast<std::int32_t>(r.u32());
}

struct Tally {
  long accepted = 0;
  long burst_accepted = 0;
  long non_canonical = 0;
};

template <class Msg>
Tally run_decoder(std::size_t size) {
  Rng r;
  Tally t;
  std::uint8_t b[kMaxFrameSize + 8];
  for (int i = 0; i < kFramesPerDecoder; ++i) {
    std::size_t n = 0;
    bool burst = false;
    switch (i % 4) {
      case 0: {  // pure noise of random length
        n = r.below(kMaxFrameSize + 8);
        for (std::size_t k = 0; k < n; ++k) b[k] = static_cast<std::uint8_t>(r.u32());
        break;
      }
      case 1: {  // noise behind a valid header (gets past the magic and type checks)
        n = size;
        for (std::size_t k = 0; k < n; ++k) b[k] = static_cast<std::uint8_t>(r.u32());
        std::uint8_t probe[kMaxFrameSize];
        encode(Msg{}, probe, sizeof probe);  // this decoder's magic + type bytes
        b[0] = probe[0];
        b[1] = probe[1];
        break;
      }
      case 2: {  // a valid frame with one error burst of 1..32 bits
        Msg m;
        random_message(r, m);
        n = encode(m, b, sizeof b);
        const std::size_t bits = 1 + r.below(32);
        const std::size_t start = r.below(n * 8 - bits + 1);
        // first and last bit of the burst flipped, the ones between random
        for (std::size_t k = 0; k < bits; ++k) {
          const bool flip = k == 0 || k == bits - 1 || (r.u32() & 1u);
          const std::size_t bit = start + k;
          if (flip) b[bit / 8] = static_cast<std::uint8_t>(b[bit / 8] ^ (1u << (bit % 8)));
        }
        burst = true;
        break;
      }
      default: {  // a valid frame, possibly truncated or extended
        Msg m;
        random_message(r, m);
        n = encode(m, b, sizeof b);
        const std::size_t choice = r.below(4);
        if (choice == 1) n = r.below(n);
        if (choice == 2) n += 1 + r.below(8);
        break;
      }
    }
    Msg out;
    if (decode(b, n, out) == DecodeStatus::kOk) {
      ++t.accepted;
      if (burst) ++t.burst_accepted;
      std::uint8_t again[kMaxFrameSize];
      if (encode(out, again, sizeof again) != n || std::memcmp(again, b, n) != 0) ++t.non_canonical;
    }
  }
  return t;
}

template <class Msg>
void check_decoder(std::size_t size, const char* name) {
  const Tally t = run_decoder<Msg>(size);
  EXPECT_EQ(t.burst_accepted, 0) << name;
  EXPECT_EQ(t.non_canonical, 0) << name;
  // the untouched valid frames of case 3 (about 1/4 of 1/4 of them, with valid flags) pass
  EXPECT_GT(t.accepted, kFramesPerDecoder / 32) << name;
}

TEST(RandomFrames, JointCommandDecoder) { check_decoder<JointCommandMsg>(kJointCommandSize, "command"); }
TEST(RandomFrames, JointStatusDecoder) { check_decoder<JointStatusMsg>(kJointStatusSize, "status"); }
TEST(RandomFrames, ForceTorqueDecoder) { check_decoder<ForceTorqueMsg>(kForceTorqueSize, "ft"); }
TEST(RandomFrames, ImuDecoder) { check_decoder<ImuMsg>(kImuSize, "imu"); }

TEST(RandomFrames, BoardAccountsForEveryFrame) {
  auto link = std::make_unique<sil::LockstepLink>();
  auto board = std::make_unique<sil::SilBoard>(link->controller_end());
  Rng r;
  std::uint8_t b[kMaxFrameSize + 8];
  long ok = 0;
  for (int i = 0; i < kFramesPerDecoder; ++i) {
    std::size_t n = 0;
    if (i % 2 == 0) {
      n = r.below(kMaxFrameSize + 8);
      for (std::size_t k = 0; k < n; ++k) b[k] = static_cast<std::uint8_t>(r.u32());
    } else {  // well-formed frames from random addresses with random contents
      const std::uint32_t kind = r.u32() % 3u;
      if (kind == 0) {
        JointStatusMsg m;
        random_message(r, m);
        m.address = static_cast<std::uint8_t>(1 + r.below(0x48));
        if (r.u32() & 1u) m.position = static_cast<std::int32_t>(r.below(400'000)) - 200'000;
        m.velocity = static_cast<std::int32_t>(r.below(1000)) - 500;
        m.temperature = 300;
        n = encode(m, b, sizeof b);
      } else if (kind == 1) {
        ForceTorqueMsg m;
        random_message(r, m);
        m.address = static_cast<std::uint8_t>(0x60 + r.below(6));
        if (r.u32() & 1u) for (std::int32_t& v : m.raw) v = static_cast<std::int32_t>(r.below(200'000)) - 100'000;
        n = encode(m, b, sizeof b);
      } else {
        ImuMsg m;
        random_message(r, m);
        m.address = 0x70;
        n = encode(m, b, sizeof b);
      }
    }
    if (board->ingest(b, n) == Status::kOk) ++ok;
  }
  const hal::BusHealth& h = board->health();
  const std::uint64_t sum = std::uint64_t{h.frames_ok} + h.length_errors + h.header_errors + h.crc_errors +
                            h.duplicates + h.range_errors;
  EXPECT_EQ(sum, static_cast<std::uint64_t>(kFramesPerDecoder));
  EXPECT_EQ(h.frames_ok, static_cast<std::uint32_t>(ok));
  EXPECT_GT(h.frames_ok, 1000u);
  EXPECT_GT(h.range_errors, 1000u);
  EXPECT_GT(h.duplicates, 1000u);
  // whatever was accepted is a plausible reading
  hal::SensorFrame s;
  board->read(s);
  for (int i = 0; i < s.n_joints; ++i) {
    if (s.joints[i].valid) {
      EXPECT_LT(std::fabs(s.joints[i].q), 4.0);
    }
  }
}

}  // namespace
}  // namespace cocarry::bus

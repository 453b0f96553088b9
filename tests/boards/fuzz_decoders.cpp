// libFuzzer target for every decoder and for the board's frame intake (clang -fsanitize=fuzzer).
// The first input byte picks the target (bits 0-2) and whether the frame's CRC is recomputed
// before decoding (bit 3: lets the fuzzer reach the checks behind the CRC); the rest is the frame. Crashes, sanitizer reports and
// violated properties (an accepted frame that does not re-encode to itself) abort.
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "boards/bus/byte_order.hpp"
#include "boards/bus/crc32c.hpp"
#include "boards/bus/frames.hpp"
#include "boards/sil/lockstep_link.hpp"
#include "boards/sil/sil_board.hpp"

namespace {

using namespace cocarry;

template <class Msg>
void decode_and_check(const std::uint8_t* data, std::size_t n) {
  Msg m;
  if (bus::decode(data, n, m) != bus::DecodeStatus::kOk) return;
  std::uint8_t again[bus::kMaxFrameSize];
  if (bus::encode(m, again, sizeof again) != n || std::memcmp(again, data, n) != 0) std::abort();
}

sil::LockstepLink g_link;
sil::SilBoard g_board(g_link.controller_end());
hal::SensorFrame g_frame;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::uint8_t buf[256];
  const std::size_t n = size - 1 < sizeof buf ? size - 1 : sizeof buf;
  std::memcpy(buf, data + 1, n);
  if ((data[0] & 0x08u) != 0u && n >= 4) bus::store_u32(buf + n - 4, bus::crc32c(buf, n - 4));
  const std::uint8_t* frame = buf;
  switch ((data[0] & 0x07u) % 5) {
    case 0: decode_and_check<bus::JointCommandMsg>(frame, n); break;
    case 1: decode_and_check<bus::JointStatusMsg>(frame, n); break;
    case 2: decode_and_check<bus::ForceTorqueMsg>(frame, n); break;
    case 3: decode_and_check<bus::ImuMsg>(frame, n); break;
    default:
      (void)g_board.ingest(frame, n);
      (void)g_board.read(g_frame);
      break;
  }
  return 0;
}

// Sequence and staleness rules (docs/boards.md).
#include <gtest/gtest.h>

#include "boards/bus/stream.hpp"

namespace cocarry::bus {
namespace {

TEST(Stream, FirstFrameSyncsAnySequence) {
  StreamTracker t;
  std::uint32_t lost = 99;
  EXPECT_EQ(check_sequence(t, 40000, lost), SeqVerdict::kAccept);
  EXPECT_EQ(lost, 0u);
  EXPECT_TRUE(t.synced);
}

TEST(Stream, ConsecutiveGapDuplicateAndOld) {
  StreamTracker t;
  std::uint32_t lost = 0;
  check_sequence(t, 10, lost);
  EXPECT_EQ(check_sequence(t, 11, lost), SeqVerdict::kAccept);
  EXPECT_EQ(lost, 0u);
  EXPECT_EQ(check_sequence(t, 15, lost), SeqVerdict::kAccept);  // 12, 13, 14 lost
  EXPECT_EQ(lost, 3u);
  EXPECT_EQ(check_sequence(t, 15, lost), SeqVerdict::kDuplicate);
  EXPECT_EQ(check_sequence(t, 13, lost), SeqVerdict::kDuplicate);  // late / reordered
  EXPECT_EQ(t.last_seq, 15);
}

TEST(Stream, WrapAroundIsContinuous) {
  StreamTracker t;
  std::uint32_t lost = 0;
  check_sequence(t, 65534, lost);
  EXPECT_EQ(check_sequence(t, 65535, lost), SeqVerdict::kAccept);
  EXPECT_EQ(check_sequence(t, 0, lost), SeqVerdict::kAccept);
  EXPECT_EQ(lost, 0u);
  EXPECT_EQ(check_sequence(t, 2, lost), SeqVerdict::kAccept);
  EXPECT_EQ(lost, 1u);
}

TEST(Stream, HalfRangeBoundary) {
  StreamTracker t;
  std::uint32_t lost = 0;
  check_sequence(t, 0, lost);
  EXPECT_EQ(check_sequence(t, 0x7FFF, lost), SeqVerdict::kAccept);  // d = 32767: a (huge) gap
  EXPECT_EQ(lost, 0x7FFEu);
  EXPECT_EQ(check_sequence(t, 0xFFFF, lost), SeqVerdict::kDuplicate);  // d = 32768: behind
}

TEST(Stream, StaleAfterTimeoutOnceThenResyncs) {
  StreamTracker t;
  const hal::Nanoseconds timeout{12'000'000};
  EXPECT_FALSE(update_staleness(t, hal::Nanoseconds{100'000'000}, timeout));  // never fresh: stale, no event
  EXPECT_TRUE(t.stale);
  std::uint32_t lost = 0;
  check_sequence(t, 5, lost);
  mark_fresh(t, hal::Nanoseconds{0});
  EXPECT_FALSE(t.stale);
  EXPECT_FALSE(update_staleness(t, hal::Nanoseconds{12'000'000}, timeout));  // exactly the timeout: fresh
  EXPECT_TRUE(update_staleness(t, hal::Nanoseconds{12'000'001}, timeout));   // one event
  EXPECT_FALSE(update_staleness(t, hal::Nanoseconds{50'000'000}, timeout));  // no second event
  EXPECT_TRUE(t.stale);
  EXPECT_FALSE(t.synced);
  // the device restarted: an "old" sequence number is accepted after staleness
  EXPECT_EQ(check_sequence(t, 0, lost), SeqVerdict::kAccept);
  EXPECT_EQ(lost, 0u);
}

TEST(Stream, AStuckDeviceRepeatingItsLastFrameStaysStale) {
  StreamTracker t;
  const hal::Nanoseconds timeout{12'000'000};
  std::uint32_t lost = 0;
  EXPECT_EQ(check_sequence(t, 7, lost), SeqVerdict::kAccept);
  mark_fresh(t, hal::Nanoseconds{0});
  EXPECT_EQ(check_sequence(t, 7, lost), SeqVerdict::kDuplicate);  // the repeat, while synced
  EXPECT_TRUE(update_staleness(t, hal::Nanoseconds{15'000'000}, timeout));
  // After the stale event the same frame keeps coming: still a duplicate, no resync.
  for (int i = 0; i < 3; ++i) EXPECT_EQ(check_sequence(t, 7, lost), SeqVerdict::kDuplicate);
  EXPECT_FALSE(t.synced);
  EXPECT_TRUE(t.stale);
  // Any other number (the device restarted, or moved on) resyncs.
  EXPECT_EQ(check_sequence(t, 8, lost), SeqVerdict::kAccept);
  EXPECT_TRUE(t.synced);
}

}  // namespace
}  // namespace cocarry::bus

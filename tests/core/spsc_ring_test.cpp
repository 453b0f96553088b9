#include "fw/core/spsc_ring.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <thread>
#include <vector>

#include "toolchain/alloc_guard/alloc_guard.hpp"

namespace {

using cocarry::Status;
using cocarry::core::SpscRing;

struct Sample {
  std::uint64_t seq;
  double payload;
};

TEST(SpscRing, FifoOrderEmptyAndFull) {
  SpscRing<int, 4> ring;
  int out = -1;
  EXPECT_EQ(ring.pop(out), Status::kNotReady);
  EXPECT_EQ(out, -1) << "untouched when empty";
  for (int i = 0; i < 4; ++i) ASSERT_EQ(ring.push(i), Status::kOk);
  EXPECT_EQ(ring.size(), 4u);
  EXPECT_EQ(ring.push(99), Status::kCapacityExceeded);
  EXPECT_EQ(ring.overflows(), 1u);
  for (int i = 0; i < 4; ++i) {
    ASSERT_EQ(ring.pop(out), Status::kOk);
    EXPECT_EQ(out, i) << "the refused 99 must not appear, the older elements stay";
  }
  EXPECT_TRUE(ring.empty());
  EXPECT_EQ(ring.pop(out), Status::kNotReady);
}

TEST(SpscRing, WrapsAroundIndicesManyTimes) {
  SpscRing<std::uint32_t, 8> ring;
  std::uint32_t next_out = 0;
  for (std::uint32_t i = 0; i < 100000; ++i) {
    ASSERT_EQ(ring.push(i), Status::kOk);
    if (i % 3 != 0) {  // drain at a different rate so fill level varies
      std::uint32_t v = 0;
      while (ring.pop(v) == Status::kOk) ASSERT_EQ(v, next_out++);
    }
  }
  EXPECT_EQ(ring.overflows(), 0u);
}

TEST(SpscRing, PushPopDoNotAllocate) {
  static SpscRing<Sample, 256> ring;
  Sample s{1, 2.0};
  cocarry::testing::NoAllocScope strict;
  for (int i = 0; i < 1000; ++i) {
    (void)ring.push(s);
    (void)ring.pop(s);
  }
  EXPECT_EQ(strict.allocations(), 0u);
}

// Two threads, the consumer keeps up (the producer retries when full): every sample arrives,
// exactly once, in order.
TEST(SpscRingStress, NoLossNoReorderWhenProducerWaits) {
  static SpscRing<Sample, 64> ring;
  constexpr std::uint64_t kCount = 100000;
  std::uint64_t retries = 0;
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kCount; ++i) {
      const Sample s{i, static_cast<double>(i) * 0.5};
      while (ring.push(s) != Status::kOk) {
        ++retries;
        std::this_thread::yield();
      }
    }
  });
  std::uint64_t expected = 0;
  bool in_order = true;
  while (expected < kCount) {
    Sample s{};
    if (ring.pop(s) != Status::kOk) {
      std::this_thread::yield();
      continue;
    }
    if (s.seq != expected || s.payload != static_cast<double>(expected) * 0.5) in_order = false;
    ++expected;
  }
  producer.join();
  EXPECT_TRUE(in_order);
  EXPECT_EQ(expected, kCount);
  EXPECT_TRUE(ring.empty());
  // every refused push was counted; each retry is one refused push
  EXPECT_EQ(ring.overflows(), retries);
}

// The producer never waits and the consumer is slow: some samples are refused. The ones that
// arrive are in order, the refused ones are exactly those the producer was told about, and the
// ring's overflow count equals the number of refused pushes.
TEST(SpscRingStress, OverflowCountIsExactWhenFull) {
  static SpscRing<Sample, 16> ring;
  constexpr std::uint64_t kCount = 100000;
  std::vector<std::uint8_t> refused(kCount, 0);
  std::atomic<bool> done{false};
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kCount; ++i) {
      if (ring.push(Sample{i, 0.0}) != Status::kOk) refused[i] = 1;
    }
    done.store(true, std::memory_order_release);
  });
  std::vector<std::uint8_t> received(kCount, 0);
  std::uint64_t last = 0, n_received = 0;
  bool in_order = true, first = true;
  auto take = [&](const Sample& s) {
    if (!first && s.seq <= last) in_order = false;
    first = false;
    last = s.seq;
    received[s.seq] = 1;
    ++n_received;
  };
  std::uint64_t spin = 0;
  while (!done.load(std::memory_order_acquire)) {
    Sample s{};
    if (++spin % 4 == 0 && ring.pop(s) == Status::kOk) take(s);  // deliberately slower than the producer
  }
  producer.join();
  Sample s{};
  while (ring.pop(s) == Status::kOk) take(s);

  std::uint64_t n_refused = 0, mismatches = 0;
  for (std::uint64_t i = 0; i < kCount; ++i) {
    n_refused += refused[i];
    if (refused[i] == received[i]) ++mismatches;  // each sample: exactly one of the two
  }
  EXPECT_TRUE(in_order);
  EXPECT_EQ(mismatches, 0u);
  EXPECT_EQ(n_received + n_refused, kCount);
  EXPECT_EQ(ring.overflows(), n_refused);
  EXPECT_GT(n_refused, 0u) << "the test did not exercise the full ring";
}

}  // namespace

#include "fw/core/static_vector.hpp"

#include <gtest/gtest.h>

#include "toolchain/alloc_guard/alloc_guard.hpp"

namespace {

using cocarry::Status;
using cocarry::core::StaticVector;

// Counts live objects so the tests can see constructions and destructions balance.
struct Tracked {
  static int live;
  int value;
  explicit Tracked(int v = 0) : value(v) { ++live; }
  Tracked(const Tracked& o) : value(o.value) { ++live; }
  Tracked& operator=(const Tracked&) = default;
  ~Tracked() { --live; }
};
int Tracked::live = 0;

TEST(StaticVector, PushPopWithinCapacity) {
  StaticVector<int, 3> v;
  EXPECT_TRUE(v.empty());
  EXPECT_EQ(v.capacity(), 3u);
  EXPECT_EQ(v.push_back(10), Status::kOk);
  EXPECT_EQ(v.push_back(20), Status::kOk);
  EXPECT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0], 10);
  EXPECT_EQ(v[1], 20);
  EXPECT_EQ(v.pop_back(), Status::kOk);
  EXPECT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0], 10);
}

TEST(StaticVector, OverflowReturnsStatusAndKeepsContents) {
  StaticVector<int, 2> v;
  ASSERT_EQ(v.push_back(1), Status::kOk);
  ASSERT_EQ(v.push_back(2), Status::kOk);
  EXPECT_TRUE(v.full());
  EXPECT_EQ(v.push_back(3), Status::kCapacityExceeded);
  EXPECT_EQ(v.emplace_back(4), Status::kCapacityExceeded);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0], 1);
  EXPECT_EQ(v[1], 2);
}

TEST(StaticVector, UnderflowAndOutOfRangeAreReported) {
  StaticVector<int, 2> v;
  EXPECT_EQ(v.pop_back(), Status::kOutOfRange);
  EXPECT_EQ(v.get(0), nullptr);
  ASSERT_EQ(v.push_back(5), Status::kOk);
  ASSERT_NE(v.get(0), nullptr);
  EXPECT_EQ(*v.get(0), 5);
  EXPECT_EQ(v.get(1), nullptr);
  EXPECT_EQ(v.erase(1), Status::kOutOfRange);
  EXPECT_EQ(v.size(), 1u);
}

TEST(StaticVector, EraseKeepsOrder) {
  StaticVector<int, 5> v;
  for (int i = 0; i < 5; ++i) ASSERT_EQ(v.push_back(i * 10), Status::kOk);
  EXPECT_EQ(v.erase(1), Status::kOk);
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[0], 0);
  EXPECT_EQ(v[1], 20);
  EXPECT_EQ(v[2], 30);
  EXPECT_EQ(v[3], 40);
}

TEST(StaticVector, ResizeWithinAndBeyondCapacity) {
  StaticVector<int, 4> v;
  ASSERT_EQ(v.push_back(7), Status::kOk);
  EXPECT_EQ(v.resize(3), Status::kOk);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0], 7);
  EXPECT_EQ(v[2], 0);  // value-initialised
  EXPECT_EQ(v.resize(5), Status::kCapacityExceeded);
  EXPECT_EQ(v.size(), 3u);
  EXPECT_EQ(v.resize(1), Status::kOk);
  EXPECT_EQ(v.size(), 1u);
}

TEST(StaticVector, ConstructsAndDestroysElementsExactlyOnce) {
  Tracked::live = 0;
  {
    StaticVector<Tracked, 4> v;
    EXPECT_EQ(Tracked::live, 0) << "no element constructed before a push";
    ASSERT_EQ(v.emplace_back(1), Status::kOk);
    ASSERT_EQ(v.emplace_back(2), Status::kOk);
    ASSERT_EQ(v.emplace_back(3), Status::kOk);
    EXPECT_EQ(Tracked::live, 3);
    StaticVector<Tracked, 4> copy = v;
    EXPECT_EQ(Tracked::live, 6);
    EXPECT_EQ(copy[2].value, 3);
    ASSERT_EQ(v.erase(0), Status::kOk);
    EXPECT_EQ(Tracked::live, 5);
    EXPECT_EQ(v[0].value, 2);
    copy = v;
    EXPECT_EQ(Tracked::live, 4);
    EXPECT_EQ(copy.size(), 2u);
  }
  EXPECT_EQ(Tracked::live, 0);
}

TEST(StaticVector, IteratesAndNeverAllocates) {
  StaticVector<double, 64> v;
  cocarry::testing::NoAllocScope strict;
  for (int i = 0; i < 70; ++i) (void)v.push_back(static_cast<double>(i));
  double sum = 0.0;
  for (double x : v) sum += x;
  EXPECT_EQ(strict.allocations(), 0u);
  EXPECT_EQ(v.size(), 64u);
  EXPECT_DOUBLE_EQ(sum, 63.0 * 64.0 / 2.0);
}

}  // namespace

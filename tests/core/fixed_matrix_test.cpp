#include "fw/core/fixed_matrix.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "toolchain/alloc_guard/alloc_guard.hpp"

namespace {

using cocarry::Status;
using cocarry::core::FixedCapacityMatrix;
using cocarry::core::FixedCapacityVector;
using cocarry::core::resize_checked;

TEST(FixedMatrix, StorageIsInlineAndSizedByCapacity) {
  using M = FixedCapacityMatrix<double, 8, 6>;
  static_assert(M::MaxRowsAtCompileTime == 8 && M::MaxColsAtCompileTime == 6, "capacity");
  // inline storage (8*6 doubles) plus the two runtime dimensions and alignment padding (up to
  // 64 bytes with AVX-512), no pointer to a heap block
  EXPECT_GE(sizeof(M), 8u * 6u * sizeof(double) + 2 * sizeof(Eigen::Index));
  EXPECT_LE(sizeof(M), 8u * 6u * sizeof(double) + 64 + 2 * sizeof(Eigen::Index));
}

TEST(FixedMatrix, ResizeCheckedWithinCapacity) {
  static FixedCapacityMatrix<double, 8, 6> m;
  cocarry::testing::NoAllocScope strict;
  EXPECT_EQ(resize_checked(m, 5, 3), Status::kOk);
  EXPECT_EQ(m.rows(), 5);
  EXPECT_EQ(m.cols(), 3);
  m.setConstant(2.0);
  EXPECT_EQ(resize_checked(m, 8, 6), Status::kOk);
  EXPECT_EQ(resize_checked(m, 0, 0), Status::kOk);
  EXPECT_EQ(strict.allocations(), 0u);
}

TEST(FixedMatrix, ResizeCheckedRefusesOverCapacityAndKeepsMatrix) {
  FixedCapacityMatrix<double, 4, 4> m;
  ASSERT_EQ(resize_checked(m, 2, 3), Status::kOk);
  m.setConstant(1.5);
  EXPECT_EQ(resize_checked(m, 5, 1), Status::kCapacityExceeded);
  EXPECT_EQ(resize_checked(m, 1, 5), Status::kCapacityExceeded);
  EXPECT_EQ(resize_checked(m, -1, 2), Status::kInvalidInput);
  ASSERT_EQ(m.rows(), 2);
  ASSERT_EQ(m.cols(), 3);
  EXPECT_EQ(m.sum(), 9.0);
}

TEST(FixedMatrix, VectorResizeAndFixedDimensions) {
  FixedCapacityVector<float, 10> v;
  EXPECT_EQ(resize_checked(v, 7), Status::kOk);
  EXPECT_EQ(v.size(), 7);
  EXPECT_EQ(resize_checked(v, 11), Status::kCapacityExceeded);
  EXPECT_EQ(v.size(), 7);
  EXPECT_EQ(resize_checked(v, 3, 2), Status::kInvalidInput);  // a column vector has one column
  Eigen::Matrix<double, 3, 3> fixed;
  EXPECT_EQ(resize_checked(fixed, 3, 3), Status::kOk);
  EXPECT_EQ(resize_checked(fixed, 2, 3), Status::kInvalidInput);
}

TEST(FixedMatrix, AllFiniteSeesNaNAndInf) {
  FixedCapacityVector<double, 6> v;
  ASSERT_EQ(resize_checked(v, 4), Status::kOk);
  v.setOnes();
  EXPECT_TRUE(cocarry::core::all_finite(v));
  v(2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(cocarry::core::all_finite(v));
  v(2) = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(cocarry::core::all_finite(v));
}

}  // namespace

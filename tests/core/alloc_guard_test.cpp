// The no-allocation guard must catch every kind of heap use later tests rely on it to catch.
#include "toolchain/alloc_guard/alloc_guard.hpp"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstdlib>
#include <memory>
#include <new>
#include <thread>
#include <vector>

namespace {

using cocarry::testing::AllocationCounter;
using cocarry::testing::NoAllocScope;

// Keeps the optimiser from eliding a new/delete or malloc/free pair (GCC does, since C++14 allows it).
void escape(const void* p) { asm volatile("" : : "g"(p) : "memory"); }

TEST(AllocGuard, InterposerIsActive) { EXPECT_TRUE(cocarry::testing::interposer_active()); }

TEST(AllocGuard, CountsOperatorNewAndDelete) {
  AllocationCounter counter;
  int* p = new int(7);
  escape(p);
  delete p;
  EXPECT_EQ(counter.allocations(), 1u);
  EXPECT_EQ(counter.deallocations(), 1u);
  EXPECT_GE(counter.bytes(), sizeof(int));
}

TEST(AllocGuard, CountsArrayAlignedAndNothrowNew) {
  struct alignas(64) Wide {
    double x[8];
  };
  AllocationCounter counter;
  double* a = new double[5];
  escape(a);
  Wide* w = new Wide;
  escape(w);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(w) % 64, 0u);
  int* n = new (std::nothrow) int(1);
  escape(n);
  delete[] a;
  delete w;
  delete n;
  EXPECT_EQ(counter.allocations(), 3u);
  EXPECT_EQ(counter.deallocations(), 3u);
}

TEST(AllocGuard, CountsMallocCallocReallocFree) {
  AllocationCounter counter;
  void* m = std::malloc(32);
  escape(m);
  const std::uintptr_t m_address = reinterpret_cast<std::uintptr_t>(m);
  void* c = std::calloc(4, 8);
  escape(c);
  void* r = std::realloc(m, 4096);  // an allocation, and a deallocation of m if the block moved
  escape(r);
  const bool moved = reinterpret_cast<std::uintptr_t>(r) != m_address;
  std::free(r);
  std::free(c);
  EXPECT_EQ(counter.allocations(), 3u);
  EXPECT_EQ(counter.deallocations(), moved ? 3u : 2u);
}

TEST(AllocGuard, FreeOfNullIsNotADeallocation) {
  AllocationCounter counter;
  std::free(nullptr);
  EXPECT_EQ(counter.deallocations(), 0u);
}

TEST(AllocGuard, SeesVectorGrowthButNotReservedPushes) {
  std::vector<int> v;
  v.reserve(4);
  AllocationCounter counter;
  for (int i = 0; i < 4; ++i) v.push_back(i);
  EXPECT_EQ(counter.allocations(), 0u) << "pushes within reserved capacity";
  v.push_back(4);  // exceeds capacity 4: must reallocate
  EXPECT_GE(counter.allocations(), 1u);
}

TEST(AllocGuard, SeesEigenDynamicMatrix) {
  AllocationCounter counter;
  Eigen::MatrixXd m = Eigen::MatrixXd::Identity(10, 10);
  escape(m.data());
  EXPECT_GE(counter.allocations(), 1u);
}

TEST(AllocGuard, FixedSizeEigenDoesNotAllocate) {
  Eigen::Matrix<double, 6, 6> a = Eigen::Matrix<double, 6, 6>::Identity();
  Eigen::Matrix<double, 6, 1> x = Eigen::Matrix<double, 6, 1>::Ones();
  Eigen::Matrix<double, 6, 1> y;
  NoAllocScope strict;
  y.noalias() = a * x;
  escape(y.data());
  EXPECT_EQ(strict.allocations(), 0u);
  EXPECT_DOUBLE_EQ(y.sum(), 6.0);
}

TEST(AllocGuard, ThreadsAreCountedToo) {
  AllocationCounter counter;
  std::thread t([] {
    auto p = std::make_unique<int>(3);
    escape(p.get());
  });
  t.join();
  // thread creation itself allocates; the make_unique inside is at least one more
  EXPECT_GE(counter.allocations(), 1u);
}

TEST(AllocGuardDeathTest, EigenAllocationAbortsInsideNoAllocScope) {
  // Effective in release builds too: eigen_assert is redefined to abort (eigen_assert_abort.hpp).
  EXPECT_DEATH(
      {
        NoAllocScope strict;
        Eigen::VectorXd v(100);
        escape(v.data());
      },
      "heap allocation is forbidden");
}

TEST(AllocGuard, NoAllocScopeRestoresEigenPermission) {
  EXPECT_TRUE(Eigen::internal::is_malloc_allowed());
  {
    NoAllocScope outer;
    {
      NoAllocScope inner;
      EXPECT_FALSE(Eigen::internal::is_malloc_allowed());
    }
    EXPECT_FALSE(Eigen::internal::is_malloc_allowed()) << "inner scope must restore the outer setting";
  }
  EXPECT_TRUE(Eigen::internal::is_malloc_allowed());
}

void allocate_once() {
  int* p = new int(1);
  escape(p);
  delete p;
}
void allocate_nothing() {
  int x = 1;
  escape(&x);
}

TEST(AllocGuard, ExpectMacroFailsOnAllocationAndPassesOtherwise) {
  EXPECT_NONFATAL_FAILURE(COCARRY_EXPECT_NO_ALLOC(allocate_once()), "heap allocation(s) in: allocate_once()");
  COCARRY_EXPECT_NO_ALLOC(allocate_nothing());
}

TEST(AllocGuard, AssertMacroIsFatal) {
  EXPECT_FATAL_FAILURE(COCARRY_ASSERT_NO_ALLOC(allocate_once()), "heap allocation(s)");
}

}  // namespace

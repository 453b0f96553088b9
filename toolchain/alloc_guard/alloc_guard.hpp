#pragma once
// No-allocation guard for tests (host and Linux cross builds only, never firmware).
//
// Two independent witnesses, because each alone has a blind spot:
//  1. A counting interposer (alloc_guard.cpp) replaces malloc/calloc/realloc/free, the aligned
//     allocators and every operator new/delete of the test executable. It sees every heap
//     allocation of every TU, Eigen's included, but counts all threads.
//  2. Eigen's own check (EIGEN_RUNTIME_NO_MALLOC + set_is_malloc_allowed(false)) aborts at the
//     allocating line, so the backtrace points at the culprit. Under NDEBUG Eigen's check is
//     silently off; linking cocarry_alloc_guard defines EIGEN_RUNTIME_NO_MALLOC and redefines
//     eigen_assert to abort in release builds too (see eigen_assert_abort.hpp). It only sees
//     Eigen allocations made in TUs compiled with those definitions (the test's own TUs).
//
// Usage in a gtest:
//   COCARRY_EXPECT_NO_ALLOC(solver.solve(problem));      // counts, reports a non-fatal failure
//   { cocarry::testing::NoAllocScope strict; step(); EXPECT_EQ(strict.allocations(), 0u); }
//
// The counters are read before anything is printed: gtest's own messages allocate.
#include <cstddef>
#include <cstdint>

#ifndef EIGEN_RUNTIME_NO_MALLOC
#error "alloc_guard.hpp: link the cocarry_alloc_guard target, it sets EIGEN_RUNTIME_NO_MALLOC for the whole TU"
#endif

namespace cocarry::testing {

/// Process-wide totals since start-up (all threads).
struct AllocationTotals {
  std::uint64_t allocations;    ///< successful malloc/calloc/realloc(grow)/aligned/new calls
  std::uint64_t deallocations;  ///< free/delete calls with a non-null pointer
  std::uint64_t bytes;          ///< bytes requested by the counted allocations
};
AllocationTotals allocation_totals();

/// True when the interposer is linked in and active (a sanity check tests can assert).
bool interposer_active();

/// Counts allocations made since construction (all threads of the process).
class AllocationCounter {
 public:
  AllocationCounter();
  std::uint64_t allocations() const;
  std::uint64_t deallocations() const;
  std::uint64_t bytes() const;
  /// Restart counting from now.
  void reset();

 private:
  AllocationTotals start_;
};

/// AllocationCounter that also forbids Eigen allocations (abort at the allocating line) for its
/// lifetime. Scopes nest: the previous Eigen setting is restored on destruction.
class NoAllocScope : public AllocationCounter {
 public:
  NoAllocScope();
  ~NoAllocScope();
  NoAllocScope(const NoAllocScope&) = delete;
  NoAllocScope& operator=(const NoAllocScope&) = delete;

 private:
  bool previous_eigen_allowed_;
};

}  // namespace cocarry::testing

/// Runs `stmt` and adds a non-fatal gtest failure if it allocated (count and statement reported).
#define COCARRY_EXPECT_NO_ALLOC(stmt)                                                       \
  do {                                                                                      \
    ::cocarry::testing::AllocationCounter cocarry_alloc_counter_;                           \
    { stmt; }                                                                               \
    const std::uint64_t cocarry_alloc_count_ = cocarry_alloc_counter_.allocations();        \
    EXPECT_EQ(cocarry_alloc_count_, 0u) << "heap allocation(s) in: " #stmt;                  \
  } while (false)

/// As COCARRY_EXPECT_NO_ALLOC but fatal (returns from the test).
#define COCARRY_ASSERT_NO_ALLOC(stmt)                                                       \
  do {                                                                                      \
    ::cocarry::testing::AllocationCounter cocarry_alloc_counter_;                           \
    { stmt; }                                                                               \
    const std::uint64_t cocarry_alloc_count_ = cocarry_alloc_counter_.allocations();        \
    ASSERT_EQ(cocarry_alloc_count_, 0u) << "heap allocation(s) in: " #stmt;                  \
  } while (false)

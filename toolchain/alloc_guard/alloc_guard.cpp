// Counting heap interposer for the no-allocation guard (see alloc_guard.hpp).
//
// Linked as an OBJECT library so these definitions land in the test executable itself and win
// symbol resolution over libc/libstdc++. glibc exports its real allocator as __libc_malloc & co,
// so no dlsym (which itself allocates) is needed. Under AddressSanitizer the sanitizer owns the
// allocator: we count through its malloc/free hooks instead of replacing anything.
#include "toolchain/alloc_guard/alloc_guard.hpp"

#include <Eigen/Core>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <new>

namespace {
// Constant-initialised: valid before any constructor runs (the loader and libstdc++ allocate early).
std::atomic<std::uint64_t> g_allocations{0};
std::atomic<std::uint64_t> g_deallocations{0};
std::atomic<std::uint64_t> g_bytes{0};

inline void count_allocation(std::size_t bytes) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  g_bytes.fetch_add(bytes, std::memory_order_relaxed);
}
inline void count_deallocation() { g_deallocations.fetch_add(1, std::memory_order_relaxed); }
}  // namespace

#if defined(__SANITIZE_ADDRESS__)
// ---------------------------------------------------------------- AddressSanitizer: hooks only
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                          void (*free_hook)(const volatile void*));
namespace {
void asan_malloc_hook(const volatile void*, std::size_t size) { count_allocation(size); }
void asan_free_hook(const volatile void* p) {
  if (p != nullptr) count_deallocation();
}
const int g_hooks_installed = __sanitizer_install_malloc_and_free_hooks(asan_malloc_hook, asan_free_hook);
}  // namespace
namespace cocarry::testing {
bool interposer_active() { return g_hooks_installed != 0; }
}  // namespace cocarry::testing

#elif defined(__GLIBC__)
// ---------------------------------------------------------------- glibc: replace the allocator
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* p);

void* malloc(std::size_t size) {
  void* p = __libc_malloc(size);
  if (p != nullptr) count_allocation(size);
  return p;
}
void* calloc(std::size_t n, std::size_t size) {
  void* p = __libc_calloc(n, size);
  if (p != nullptr) count_allocation(n * size);
  return p;
}
// realloc(p, n) is always a counted allocation, plus a deallocation when the block moved (as
// the ASan hooks see it); realloc(p, 0) is a free.
void* realloc(void* old, std::size_t size) {
  if (old != nullptr && size == 0) {
    count_deallocation();
    __libc_free(old);
    return nullptr;
  }
  const std::uintptr_t old_address = reinterpret_cast<std::uintptr_t>(old);
  void* p = __libc_realloc(old, size);
  if (p != nullptr) {
    count_allocation(size);
    if (old != nullptr && reinterpret_cast<std::uintptr_t>(p) != old_address) count_deallocation();
  }
  return p;
}
void free(void* p) {
  if (p == nullptr) return;
  count_deallocation();
  __libc_free(p);
}
void* memalign(std::size_t alignment, std::size_t size) {
  void* p = __libc_memalign(alignment, size);
  if (p != nullptr) count_allocation(size);
  return p;
}
void* aligned_alloc(std::size_t alignment, std::size_t size) { return memalign(alignment, size); }
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  if (alignment < sizeof(void*) || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* p = memalign(alignment, size);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
}  // extern "C"

namespace {
void* checked_new(std::size_t size, std::size_t alignment) {
  if (size == 0) size = 1;
  for (;;) {
    void* p = alignment > alignof(std::max_align_t) ? memalign(alignment, size) : malloc(size);
    if (p != nullptr) return p;
    std::new_handler handler = std::get_new_handler();
    if (handler == nullptr) throw std::bad_alloc();
    handler();
  }
}
void* nothrow_new(std::size_t size, std::size_t alignment) noexcept {
  try {
    return checked_new(size, alignment);
  } catch (...) {
    return nullptr;
  }
}
constexpr std::size_t kDefault = alignof(std::max_align_t);
constexpr std::size_t al(std::align_val_t a) { return static_cast<std::size_t>(a); }
}  // namespace

void* operator new(std::size_t n) { return checked_new(n, kDefault); }
void* operator new[](std::size_t n) { return checked_new(n, kDefault); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return nothrow_new(n, kDefault); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return nothrow_new(n, kDefault); }
void* operator new(std::size_t n, std::align_val_t a) { return checked_new(n, al(a)); }
void* operator new[](std::size_t n, std::align_val_t a) { return checked_new(n, al(a)); }
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept { return nothrow_new(n, al(a)); }
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept { return nothrow_new(n, al(a)); }
void operator delete(void* p) noexcept { free(p); }
void operator delete[](void* p) noexcept { free(p); }
void operator delete(void* p, std::size_t) noexcept { free(p); }
void operator delete[](void* p, std::size_t) noexcept { free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { free(p); }
void operator delete(void* p, std::align_val_t) noexcept { free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { free(p); }

namespace cocarry::testing {
bool interposer_active() { return true; }
}  // namespace cocarry::testing

#else
#error "alloc_guard.cpp: needs glibc (host, aarch64 Linux) or AddressSanitizer"
#endif

// ---------------------------------------------------------------- common part
extern "C" [[noreturn]] void cocarry_eigen_assert_failed(const char* expr, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: Eigen assertion failed: %s\n", file, line, expr);
  std::fflush(stderr);
  std::abort();
}

namespace cocarry::testing {

AllocationTotals allocation_totals() {
  return AllocationTotals{g_allocations.load(std::memory_order_relaxed),
                          g_deallocations.load(std::memory_order_relaxed),
                          g_bytes.load(std::memory_order_relaxed)};
}

AllocationCounter::AllocationCounter() : start_(allocation_totals()) {}
std::uint64_t AllocationCounter::allocations() const { return allocation_totals().allocations - start_.allocations; }
std::uint64_t AllocationCounter::deallocations() const {
  return allocation_totals().deallocations - start_.deallocations;
}
std::uint64_t AllocationCounter::bytes() const { return allocation_totals().bytes - start_.bytes; }
void AllocationCounter::reset() { start_ = allocation_totals(); }

NoAllocScope::NoAllocScope() : previous_eigen_allowed_(Eigen::internal::is_malloc_allowed()) {
  Eigen::internal::set_is_malloc_allowed(false);
}
NoAllocScope::~NoAllocScope() { Eigen::internal::set_is_malloc_allowed(previous_eigen_allowed_); }

}  // namespace cocarry::testing

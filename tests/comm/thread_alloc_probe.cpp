#include "tests/comm/thread_alloc_probe.hpp"

#include <atomic>
#include <cstddef>

#include <dds/dds.h>

namespace {
// Static TLS of the executable (local-exec): reading it never allocates.
thread_local bool t_probed = false;
std::atomic<std::uint64_t> g_allocs{0}, g_dds_probed{0}, g_dds_other{0};

inline void count_alloc() {
  if (t_probed) g_allocs.fetch_add(1, std::memory_order_relaxed);
}
inline void count_dds() {
  (t_probed ? g_dds_probed : g_dds_other).fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

namespace cocarry::testing {
void mark_probed_thread(bool on) { t_probed = on; }
std::uint64_t probed_allocations() { return g_allocs.load(); }
std::uint64_t probed_dds_calls() { return g_dds_probed.load(); }
std::uint64_t other_dds_calls() { return g_dds_other.load(); }
}  // namespace cocarry::testing

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t n) {
  count_alloc();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t s) {
  count_alloc();
  return __libc_calloc(n, s);
}
void* realloc(void* p, std::size_t n) {
  count_alloc();
  return __libc_realloc(p, n);
}
void* memalign(std::size_t a, std::size_t n) {
  count_alloc();
  return __libc_memalign(a, n);
}
void* aligned_alloc(std::size_t a, std::size_t n) {
  count_alloc();
  return __libc_memalign(a, n);
}
int posix_memalign(void** out, std::size_t a, std::size_t n) {
  count_alloc();
  void* p = __libc_memalign(a, n);
  if (p == nullptr) return 12;  // ENOMEM
  *out = p;
  return 0;
}
void free(void* p) { __libc_free(p); }

// The DDS entry points fw/comm's bridge uses after open() (see its CMake --wrap list).
dds_return_t __real_dds_write(dds_entity_t, const void*);
dds_return_t __real_dds_take(dds_entity_t, void**, dds_sample_info_t*, size_t, uint32_t);
dds_return_t __real_dds_return_loan(dds_entity_t, void**, int32_t);
dds_return_t __real_dds_waitset_wait(dds_entity_t, dds_attach_t*, size_t, dds_duration_t);

dds_return_t __wrap_dds_write(dds_entity_t w, const void* d) {
  count_dds();
  return __real_dds_write(w, d);
}
dds_return_t __wrap_dds_take(dds_entity_t r, void** b, dds_sample_info_t* si, size_t bs, uint32_t m) {
  count_dds();
  return __real_dds_take(r, b, si, bs, m);
}
dds_return_t __wrap_dds_return_loan(dds_entity_t r, void** b, int32_t n) {
  count_dds();
  return __real_dds_return_loan(r, b, n);
}
dds_return_t __wrap_dds_waitset_wait(dds_entity_t ws, dds_attach_t* x, size_t n, dds_duration_t t) {
  count_dds();
  return __real_dds_waitset_wait(ws, x, n, t);
}
}

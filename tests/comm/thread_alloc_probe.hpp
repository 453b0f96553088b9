#pragma once
// Allocation and DDS-call counters of ONE thread (the real-time one), while other threads (the
// bridge, Cyclone's own) allocate and call DDS freely. thread_alloc_probe.cpp replaces the C
// allocator (glibc's __libc_* underneath, which operator new also reaches) and wraps the DDS
// functions the bridge calls (linker --wrap): each call made on a thread that called
// mark_probed_thread() is counted apart.
#include <cstdint>

namespace cocarry::testing {

/// From now on, the calling thread is the probed one.
void mark_probed_thread(bool on = true);
std::uint64_t probed_allocations();  ///< malloc/calloc/realloc/aligned made on a probed thread
std::uint64_t probed_dds_calls();    ///< wrapped dds_* calls made on a probed thread
std::uint64_t other_dds_calls();     ///< wrapped dds_* calls made on any other thread

}  // namespace cocarry::testing

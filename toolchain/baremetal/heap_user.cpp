// Deliberately allocates: the heap-trap self-test (heap_trap_selftest.cmake) links this into a
// bare-metal image and requires the link to FAIL on the wrapped allocator.
#include <cstdlib>
#include <new>

volatile void* g_keep;

int main() {
  g_keep = std::malloc(16);
  g_keep = new int(3);
  return 0;
}

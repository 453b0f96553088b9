// Minimal Cortex-R5 (ARMv7-R, ARM state) start-up for the link-test image: exception vectors,
// stack, VFP enable, .data/.bss initialisation, static constructors, main, trap.
//
// Linked with -nostartfiles: newlib's crt0 registers atexit handlers, and newlib's atexit and
// libsupc++'s verbose terminate handler can reach malloc. The few C++ runtime hooks that would
// pull those in are defined here as traps or no-ops (firmware never exits).
#include <cstdint>

extern "C" {
extern std::uint32_t __data_start[], __data_end[], __data_load[];
extern std::uint32_t __bss_start[], __bss_end[];
using InitFn = void (*)();
extern InitFn __preinit_array_start[], __preinit_array_end[];
extern InitFn __init_array_start[], __init_array_end[];
int main();

/// Every unexpected exception and every fatal runtime error ends here: stop, keep state for a
/// debugger (a board port replaces this with its safe-stop).
[[noreturn]] void cocarry_trap() {
  for (;;) {
    asm volatile("wfi");
  }
}

[[noreturn]] void cocarry_c_reset() {
  for (std::uint32_t *src = __data_load, *dst = __data_start; dst < __data_end;) *dst++ = *src++;
  for (std::uint32_t* p = __bss_start; p < __bss_end;) *p++ = 0u;
  for (InitFn* f = __preinit_array_start; f < __preinit_array_end; ++f) (*f)();
  for (InitFn* f = __init_array_start; f < __init_array_end; ++f) (*f)();
  (void)main();
  cocarry_trap();
}

// Reset: SVC mode stack, enable the VFP (CPACR cp10/cp11 full access, FPEXC.EN), then C.
__attribute__((naked, section(".text.cocarry_reset"))) void cocarry_reset() {
  asm volatile(
      "ldr sp, =__stack_top\n"
      "mrc p15, 0, r0, c1, c0, 2\n"
      "orr r0, r0, #0x00F00000\n"
      "mcr p15, 0, r0, c1, c0, 2\n"
      "isb\n"
      "mov r0, #0x40000000\n"
      "vmsr fpexc, r0\n"
      "b cocarry_c_reset\n");
}

// Exception vectors (ARM state, low vectors): reset, undef, SVC, prefetch abort, data abort,
// reserved, IRQ, FIQ. Every one but reset traps.
asm(".section .vectors, \"ax\", %progbits\n"
    ".arm\n"
    ".global cocarry_vectors\n"
    "cocarry_vectors:\n"
    "  ldr pc, =cocarry_reset\n"
    "  ldr pc, =cocarry_trap\n"
    "  ldr pc, =cocarry_trap\n"
    "  ldr pc, =cocarry_trap\n"
    "  ldr pc, =cocarry_trap\n"
    "  nop\n"
    "  ldr pc, =cocarry_trap\n"
    "  ldr pc, =cocarry_trap\n"
    ".ltorg\n"
    ".text\n");

// ------------------------------------------------------------------ C++ runtime hooks
void* __dso_handle = nullptr;
// Static destructors are never run (firmware does not exit): registering them is a no-op, and
// newlib's registration (which may allocate) is never linked.
int __cxa_atexit(void (*)(void*), void*, void*) { return 0; }
int __aeabi_atexit(void*, void (*)(void*), void*) { return 0; }
int atexit(void (*)()) { return 0; }
// A pure virtual call is a firmware bug: trap instead of libsupc++'s verbose handler (malloc).
void __cxa_pure_virtual() { cocarry_trap(); }
void __cxa_deleted_virtual() { cocarry_trap(); }
void abort() { cocarry_trap(); }
}

// Deleting destructors of classes with a virtual destructor (e.g. the WPG's force predictors)
// reference operator delete although no firmware object is ever deleted: nothing is allocated
// (operator new stays a link error through the wrapped allocator). A call is a firmware bug: trap.
void operator delete(void*) noexcept { cocarry_trap(); }
void operator delete(void*, unsigned int) noexcept { cocarry_trap(); }

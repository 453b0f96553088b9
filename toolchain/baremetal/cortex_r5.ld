/* The cocarry Cortex-R5 image: program and constants in ROM, every static (.data, .bss) in RAM,
 * the stack in its own region. The regions come from the board file (boards/<board>/board.cmake ->
 * cocarry_memory.ld, generated next to the image): statics that do not fit are a link error
 * ("region `RAM' overflowed"), as is a program that does not fit ROM. */
ENTRY(cocarry_reset)

INCLUDE cocarry_memory.ld

SECTIONS
{
  .vectors : { KEEP(*(.vectors)) } > ROM
  .text : {
    *(.text.cocarry_reset)
    *(.text .text.* .gnu.linkonce.t.*)
    *(.glue_7) *(.glue_7t) *(.vfp11_veneer) *(.v4_bx)
    *(.rodata .rodata.* .gnu.linkonce.r.*)
  } > ROM
  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > ROM
  .ARM.exidx : {
    __exidx_start = .;
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    __exidx_end = .;
  } > ROM
  .preinit_array : {
    __preinit_array_start = .;
    KEEP(*(.preinit_array))
    __preinit_array_end = .;
  } > ROM
  .init_array : {
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > ROM
  .fini_array : { KEEP(*(SORT(.fini_array.*))) KEEP(*(.fini_array)) } > ROM

  .data : ALIGN(8) {
    __data_start = .;
    *(.data .data.* .gnu.linkonce.d.*)
    . = ALIGN(8);
    __data_end = .;
  } > RAM AT > ROM
  __data_load = LOADADDR(.data);

  .bss (NOLOAD) : ALIGN(8) {
    __bss_start = .;
    *(.bss .bss.* .gnu.linkonce.b.*)
    *(COMMON)
    . = ALIGN(8);
    __bss_end = .;
  } > RAM

  .stack (NOLOAD) : ALIGN(8) {
    __stack_limit = .;
    . += LENGTH(STACK);
    __stack_top = .;
  } > STACK

  /* No heap: nothing is placed after the stack and no sbrk symbol (`end`) is defined, so even
   * an unwrapped allocator would fail to link. */
  /DISCARD/ : { *(.note.GNU-stack) *(.gnu_debuglink) }
}

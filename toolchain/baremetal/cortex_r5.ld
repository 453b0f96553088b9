/* Memory map of the cocarry Cortex-R5 link-test image: program in ROM (flash / TCM image), data
 * and stack in RAM. Sizes are generous (a board port sets its own): the point of the image is
 * that the firmware links with no OS, no heap, no exceptions, and that its size is reported. */
ENTRY(cocarry_reset)

MEMORY
{
  ROM (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM (rwx) : ORIGIN = 0x80000000, LENGTH = 16M
}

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
    . += 0x10000;
    __stack_top = .;
  } > RAM

  /* No heap: nothing is placed after the stack and no sbrk symbol (`end`) is defined, so even
   * an unwrapped allocator would fail to link. */
  /DISCARD/ : { *(.note.GNU-stack) *(.gnu_debuglink) }
}

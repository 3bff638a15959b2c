/* Minimal memory layout for QEMU's mps2-an500 (Cortex-M7): code and const
 * data in ZBT SSRAM1 at 0x00000000 (4 MiB, stands in for flash), data, bss
 * and stack in SSRAM2/3 at 0x20000000 (4 MiB). The vector table is at 0 (VTOR
 * reset value). The sizes of the board, not of a flight computer: the map
 * file tells what the solver itself needs. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
STACK_SIZE = 0x10000; /* 64 KiB, painted and measured by the driver */
ENTRY(reset_handler)
SECTIONS
{
  .vectors : { KEEP(*(.vectors)) } > FLASH
  .text : { *(.text .text.*) } > FLASH
  .rodata : { *(.rodata .rodata.*) } > FLASH
  .ARM.exidx : { *(.ARM.exidx*) } > FLASH
  __data_load = LOADADDR(.data);
  .data : { __data_start = .; *(.data .data.*) . = ALIGN(8); __data_end = .; } > RAM AT > FLASH
  .bss (NOLOAD) : { __bss_start = .; *(.bss .bss.* COMMON) . = ALIGN(8); __bss_end = .; } > RAM
  .stack (NOLOAD) : { . = ALIGN(8); __stack_bottom = .; . += STACK_SIZE; __stack_top = .; } > RAM
}

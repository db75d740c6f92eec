/* SPDX-License-Identifier: MIT */
/* STM32F405RG (Crazyflie 2.x, qemu netduinoplus2): 1 MB flash at 0x08000000, 128 KB SRAM at
   0x20000000 (SRAM1 112 KB + SRAM2 16 KB; the 64 KB CCM at 0x10000000 is left unused).
   No heap: nothing provides _sbrk or `end`, so code that needs malloc does not link. */
ENTRY(landloc_reset_handler)

MEMORY
{
  FLASH (rx)  : ORIGIN = 0x08000000, LENGTH = 1024K
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
}

landloc_stack_top = ORIGIN(RAM) + LENGTH(RAM);
landloc_stack_size = 16K;

SECTIONS
{
  .isr_vector : { KEEP(*(.isr_vector)) } > FLASH

  .text :
  {
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
  } > FLASH

  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > FLASH

  .init_array :
  {
    . = ALIGN(4);
    landloc_init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    landloc_init_array_end = .;
  } > FLASH

  .data :
  {
    . = ALIGN(4);
    landloc_data_start = .;
    *(.data .data.*)
    . = ALIGN(4);
    landloc_data_end = .;
  } > RAM AT > FLASH
  landloc_data_load = LOADADDR(.data);

  .bss (NOLOAD) :
  {
    . = ALIGN(4);
    landloc_bss_start = .;
    *(.bss .bss.* COMMON)
    . = ALIGN(4);
    landloc_bss_end = .;
  } > RAM

  /* The stack grows down from the top of SRAM; fail the link if data + bss leave it no room. */
  ASSERT(landloc_bss_end + landloc_stack_size <= landloc_stack_top, "RAM: no room left for the 16 KB stack")

  /DISCARD/ : { *(.fini_array*) *(.fini) }
}

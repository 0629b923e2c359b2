/* STM32F407VG: 1 MiB flash at 0x08000000, 128 KiB SRAM at 0x20000000
 * (SRAM1 112 KiB + SRAM2 16 KiB, contiguous) and 64 KiB CCM data RAM at
 * 0x10000000 (RM0090 2.3, 2.3.1). CCM is reachable by the CPU only, never by
 * DMA: DMA targets (frame buffers) stay in SRAM.
 *
 * Sizes chosen per image by rig_board_image() with --defsym:
 *   RIG_STACK_BYTES         main stack (top of SRAM, grows down)
 *   RIG_HEAP_BYTES          newlib heap (0 for firmware; semihosting stdio needs some)
 *   RIG_FRAME_BUFFER_BYTES  DCMI frame-buffer pool (0 when there is no camera)
 * and rig_ccm_inputs.ld (found through -L) lists the input files whose .bss
 * goes to CCM.
 * The link fails when everything does not fit, naming the region.
 */
ENTRY(Reset_Handler)

MEMORY
{
  FLASH (rx)  : ORIGIN = 0x08000000, LENGTH = 1024K
  SRAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
  CCM   (rw)  : ORIGIN = 0x10000000, LENGTH = 64K
}

SECTIONS
{
  .isr_vector : ALIGN(512)
  {
    __isr_vector_start = .;
    KEEP(*(.isr_vector))
  } > FLASH

  .text : ALIGN(4)
  {
    *(.text .text.* .gnu.linkonce.t.*)
    *(.glue_7 .glue_7t .vfp11_veneer .v4_bx)
    *(.rodata .rodata.* .gnu.linkonce.r.*)
    KEEP(*(.init)) KEEP(*(.fini))
    . = ALIGN(4);
  } > FLASH

  /* Unwind tables: present even without exceptions (libgcc, abort paths). */
  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
  .ARM.exidx : ALIGN(4)
  {
    __exidx_start = .;
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    __exidx_end = .;
  } > FLASH

  .preinit_array : ALIGN(4)
  {
    __preinit_array_start = .;
    KEEP(*(.preinit_array*))
    __preinit_array_end = .;
  } > FLASH
  .init_array : ALIGN(4)
  {
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array*))
    __init_array_end = .;
  } > FLASH
  .fini_array : ALIGN(4)
  {
    __fini_array_start = .;
    KEEP(*(SORT(.fini_array.*)))
    KEEP(*(.fini_array*))
    __fini_array_end = .;
  } > FLASH

  .data : ALIGN(4)
  {
    _sdata = .;
    *(.data .data.* .gnu.linkonce.d.*)
    . = ALIGN(4);
    _edata = .;
  } > SRAM AT > FLASH
  _sidata = LOADADDR(.data);

  /* Initialised data in CCM: put a variable in section ".ccm_data". */
  .ccm_data : ALIGN(4)
  {
    _sccm_data = .;
    *(.ccm_data .ccm_data.*)
    . = ALIGN(4);
    _eccm_data = .;
  } > CCM AT > FLASH
  _siccm_data = LOADADDR(.ccm_data);

  /* Zeroed data in CCM: section ".ccm_bss" (large CPU-only tables, model
   * state), and the .bss of the input files an image names with
   * rig_board_image(... CCM_BSS_FROM patterns): rig_ccm_inputs.ld, written
   * per image. Placed before .bss so that those inputs match here first. */
  .ccm_bss (NOLOAD) : ALIGN(4)
  {
    _sccm_bss = .;
    *(.ccm_bss .ccm_bss.*)
    INCLUDE rig_ccm_inputs.ld
    . = ALIGN(4);
    _eccm_bss = .;
  } > CCM

  .bss (NOLOAD) : ALIGN(4)
  {
    _sbss = .;
    __bss_start__ = _sbss;
    *(.bss .bss.* .gnu.linkonce.b.*)
    *(COMMON)
    . = ALIGN(4);
    _ebss = .;
    __bss_end__ = _ebss;
  } > SRAM

  .frame_buffers (NOLOAD) : ALIGN(16)
  {
    __frame_buffers_start = .;
    . = . + RIG_FRAME_BUFFER_BYTES;
    __frame_buffers_end = .;
  } > SRAM

  .heap (NOLOAD) : ALIGN(8)
  {
    __heap_start = .;
    end = .;
    _end = .;
    . = . + RIG_HEAP_BYTES;
    __heap_end = .;
  } > SRAM

  .stack (NOLOAD) : ALIGN(8)
  {
    __stack_bottom = .;
    . = . + RIG_STACK_BYTES;
    . = ALIGN(8);
    __stack_top = .;
  } > SRAM
  _estack = __stack_top;

  /DISCARD/ : { *(.ARM.attributes.discard) }
}

/* QEMU's mps2-an386 (Cortex-M4, ARM Application Note AN386), as hw/arm/mps2.c
   maps it: ZBT SSRAM1 at 0x0000_0000 (4 MiB; QEMU loads the image there and
   the core boots from its vector table) and ZBT SSRAM2&3 at 0x2000_0000
   (4 MiB) for data and stack. Both are RAM under QEMU; FLASH is the name
   cortex-m-rt's link.x expects for the code region. */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   : ORIGIN = 0x20000000, LENGTH = 4M
}

/* MPS2 AN386 (Cortex-M4) / AN500 (Cortex-M7) under QEMU: code in SSRAM1, data in SSRAM2/3. */
MEMORY
{
    CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
    RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
ENTRY(reset_handler)
SECTIONS
{
    .text : {
        KEEP(*(.vectors))
        *(.text*)
        *(.rodata*)
        KEEP(*(.init)) KEEP(*(.fini))
        . = ALIGN(4);
        __preinit_array_start = .; KEEP(*(.preinit_array)) __preinit_array_end = .;
        __init_array_start = .; KEEP(*(SORT(.init_array.*))) KEEP(*(.init_array)) __init_array_end = .;
        __fini_array_start = .; KEEP(*(.fini_array)) __fini_array_end = .;
    } > CODE
    .ARM.exidx : { *(.ARM.exidx*) } > CODE
    .eh_frame : { KEEP(*(.eh_frame)) } > CODE
    __etext = .;
    .data : { __data_start__ = .; *(.data*) . = ALIGN(4); __data_end__ = .; } > RAM
    .bss (NOLOAD) : { __bss_start__ = .; __bss_start = .; *(.bss*) *(COMMON) . = ALIGN(8); __bss_end__ = .; _end = .; end = .; } > RAM
    __stack_top = ORIGIN(RAM) + LENGTH(RAM);
    __stack = __stack_top;
    __end__ = end;
    __heap_limit = __stack_top - 0x10000;
}

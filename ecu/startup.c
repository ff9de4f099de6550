/* Minimal Cortex-M start-up for the MPS2 boards under QEMU: vector table, FPU on, newlib's _start. */
#include <stdint.h>
extern uint32_t __stack_top;
extern void _start(void);
void reset_handler(void);
void fault_handler(void);
void reset_handler(void)
{
    *(volatile uint32_t *)0xE000ED88u |= 0xFu << 20;   /* CPACR: CP10, CP11 full access */
    __asm volatile("dsb\n isb");
    _start();
    for (;;) {
    }
}
void fault_handler(void)
{
    for (;;) {
    }
}
__attribute__((section(".vectors"), used)) static void (*const vectors[16])(void) = {
    (void (*)(void))(uintptr_t)&__stack_top, reset_handler, fault_handler, fault_handler,
    fault_handler, fault_handler, fault_handler, 0, 0, 0, 0, fault_handler, fault_handler, 0,
    fault_handler, fault_handler};

/* Minimal Cortex-M7 start-up for QEMU: vector table, .data/.bss set-up, FPU
 * on, main(), then semihosting exit. Semihosting (BKPT 0xAB) also prints. */
#include <stdint.h>

extern uint32_t __data_load, __data_start, __data_end, __bss_start, __bss_end, __stack_top;
int main(void);
void reset_handler(void);

static void fault_handler(void) {
  for (;;) {
  }
}

__attribute__((section(".vectors"), used)) static const void *const vectors[16] = {
    &__stack_top, (const void *)reset_handler, (const void *)fault_handler, (const void *)fault_handler,
    (const void *)fault_handler, (const void *)fault_handler, (const void *)fault_handler};

static int semihost(int op, const void *arg) {
  register int r0 __asm__("r0") = op;
  register const void *r1 __asm__("r1") = arg;
  __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

void semihost_puts(const char *s) { semihost(0x04, s); } /* SYS_WRITE0 */

void semihost_exit(int code) {
  /* SYS_EXIT with ADP_Stopped_ApplicationExit (AArch32: the reason alone). */
  (void)code;
  semihost(0x18, (const void *)0x20026);
  for (;;) {
  }
}

void reset_handler(void) {
  uint32_t *src = &__data_load, *dst = &__data_start;
  while (dst < &__data_end) *dst++ = *src++;
  for (dst = &__bss_start; dst < &__bss_end;) *dst++ = 0;
  /* CPACR: full access to CP10 and CP11 (the FPU) before any FP instruction. */
  *(volatile uint32_t *)0xE000ED88 |= 0xFu << 20;
  __asm__ volatile("dsb\n\tisb" ::: "memory");
  semihost_exit(main());
}

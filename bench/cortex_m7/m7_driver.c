/* Cortex-M7 driver of the worst-case instruction benchmark: solves each
 * embedded instance (const data in flash) once with the default settings
 * between bench_mark_begin() and bench_mark_end() (the QEMU plugin counts
 * the instructions in between) and prints over semihosting
 *   result INDEX STATUS ITERATIONS OBJECTIVE_BITS
 * then the stack high-water mark of the whole run. The workspace is static
 * (.bss), the data is read in place from flash. Built with
 * -DBENCH_STATIC_REG=V (stress run only): static_reg V and refine_steps =
 * TG_QP_REFINE_BOUND, so that iterative refinement runs and can be priced. */
#include <stdint.h>
#include <string.h>

#include "bench_instances.h"
#include "bench_marks.h"
#include "tg_qp.h"

void semihost_puts(const char *s);
extern uint32_t __stack_bottom, __stack_top;

static tg_qp_workspace work;

static char *put_uint(char *p, unsigned long long v, int base) {
  char digits[24];
  int n = 0;
  do {
    digits[n++] = "0123456789abcdef"[v % (unsigned)base];
    v /= (unsigned)base;
  } while (v);
  while (n) *p++ = digits[--n];
  return p;
}

static char *put_str(char *p, const char *s) {
  while (*s) *p++ = *s++;
  return p;
}

/* Fills the unused stack below the current frame with a pattern. */
static void paint_stack(void) {
  uint32_t *p = &__stack_bottom;
  uint32_t *sp;
  __asm__ volatile("mov %0, sp" : "=r"(sp));
  while (p < sp - 64) *p++ = 0xDEADBEEFu;
}

static unsigned long stack_used(void) {
  uint32_t *p = &__stack_bottom;
  while (p < &__stack_top && *p == 0xDEADBEEFu) ++p;
  return (unsigned long)((char *)&__stack_top - (char *)p);
}

int main(void) {
  char line[160], *p;
  int k;
  tg_qp_settings settings;
  tg_qp_info info;
  paint_stack();
  tg_qp_default_settings(&settings);
#ifdef BENCH_STATIC_REG
  settings.static_reg = BENCH_STATIC_REG;
  settings.refine_steps = TG_QP_REFINE_BOUND;
#endif
  p = put_str(line, "workspace_bytes ");
  p = put_uint(p, sizeof(tg_qp_workspace), 10);
  p = put_str(p, "\ndata_bytes ");
  p = put_uint(p, sizeof(tg_qp_data), 10);
  *p++ = '\n';
  *p = '\0';
  semihost_puts(line);
  for (k = 0; k < bench_qp_count; ++k) {
    uint64_t bits;
    bench_mark_begin();
    tg_qp_solve(&work, &bench_qp[k], &settings, &info);
    bench_mark_end();
    memcpy(&bits, &info.objective, sizeof bits);
    p = put_str(line, "result ");
    p = put_uint(p, (unsigned)k, 10);
    *p++ = ' ';
    p = put_uint(p, (unsigned)info.status, 10);
    *p++ = ' ';
    p = put_uint(p, (unsigned)info.iterations, 10);
    p = put_str(p, " 0x");
    p = put_uint(p, bits, 16);
    *p++ = '\n';
    *p = '\0';
    semihost_puts(line);
  }
  p = put_str(line, "stack_used_bytes ");
  p = put_uint(p, stack_used(), 10);
  *p++ = '\n';
  *p = '\0';
  semihost_puts(line);
  return 0;
}

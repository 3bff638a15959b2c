/* One trajectory solve on a flight target (issue 10, item 3): the example
 * scenario (problems/scenarios/example.json, written out as C data; the moving
 * obstacles through tg_obstacle_velocity) solved through the public API of one
 * spec (-DTG_SPEC_HEADER="ascent_n10/trajgen_solver.h" -DTG_SPEC=ascent_n10
 * -DTG_SPEC_UPPER=ASCENT_N10), with a static workspace. Prints the status and
 * every number of the answer as the hex bit pattern of the double, so that the
 * text needs no printf (newlib-nano has no %g) and loses nothing, per scenario:
 *   status NAME CODE
 *   iterations SCP_ITERATIONS
 *   qp_iterations QP_ITERATIONS
 *   cost BITS
 *   point I t x y z v gamma psi a omega_gamma omega_psi thrust bank alpha (BITS each)
 * Built for the host (prints to stdout) and for Cortex-M7 bare metal under QEMU
 * (bench/cortex_m7/startup.c and m7.ld; prints over semihosting); tests/m7/
 * m7_solve.sh compares the two texts. m7_mark_begin / m7_mark_end bracket the
 * solve for the instruction-counting plugin (scripts/m7_footprint.sh), which
 * builds with -DM7_MEASURE_STACK: a last line "stack_used BYTES", the stack
 * below main's frame that the solves wrote (painted before them).
 * -DTG_SCENARIOS_HEADER="file.h" (bench/cortex_m7/scenarios_to_c.py) solves
 * that header's scenarios instead, one after the other, each bracketed by the
 * marks (bench/cortex_m7/solves.sh); the text is then one block per scenario. */
#include <stdint.h>
#include <string.h>

#include TG_SPEC_HEADER

#define CAT2(a, b) a##b
#define CAT(a, b) CAT2(a, b)
#define SOLVE_WITH CAT(TG_SPEC, _solve_with)
#define WORKSPACE_DOUBLES CAT(TG_SPEC_UPPER, _WORKSPACE_DOUBLES)
#define POINTS CAT(TG_SPEC_UPPER, _TRAJECTORY_POINTS)

#ifdef __arm__
void semihost_puts(const char *s);
#define PUT(s) semihost_puts(s)
#else
#include <stdio.h>
#define PUT(s) fputs(s, stdout)
#endif

#ifdef TG_SCENARIOS_HEADER
#include TG_SCENARIOS_HEADER
#else
#include "../example_scenario.h"
#define TG_SCENARIO_COUNT 1
#define TG_SCENARIO_MAX_OBSTACLES TG_EXAMPLE_OBSTACLES
static void tg_bench_scenario(int k, tg_scenario *sc, tg_obstacle *obstacles) {
  (void)k;
  tg_example_scenario(sc, obstacles);
}
#endif

/* Real functions (not inlined), so that their entries can be marked. */
__attribute__((noinline)) void m7_mark_begin(void) { __asm__ volatile(""); }
__attribute__((noinline)) void m7_mark_end(void) { __asm__ volatile(""); }

static double workspace[WORKSPACE_DOUBLES]; /* .bss: no heap on the target */
static tg_point points[POINTS];
static tg_obstacle obstacles[TG_SCENARIO_MAX_OBSTACLES];


static char *put_str(char *p, const char *s) {
  while (*s) *p++ = *s++;
  return p;
}

static char *put_int(char *p, int v) {
  char digits[12];
  int n = 0;
  unsigned u = v < 0 ? 0u - (unsigned)v : (unsigned)v;
  if (v < 0) *p++ = '-';
  do {
    digits[n++] = (char)('0' + u % 10u);
    u /= 10u;
  } while (u);
  while (n) *p++ = digits[--n];
  return p;
}

static char *put_bits(char *p, double x) {
  uint64_t b;
  int k;
  memcpy(&b, &x, sizeof b);
  *p++ = ' ';
  for (k = 60; k >= 0; k -= 4) *p++ = "0123456789abcdef"[(b >> k) & 0xFu];
  return p;
}

#if defined(__arm__) && defined(M7_MEASURE_STACK)
extern uint32_t __stack_bottom;
static uint32_t *stack_base; /* sp in main, before the solve */

static void paint_stack(void) {
  uint32_t *p = &__stack_bottom;
  __asm__ volatile("mov %0, sp" : "=r"(stack_base));
  while (p < stack_base - 64) *p++ = 0xDEADBEEFu; /* 256 bytes spare for this frame */
}

static unsigned long stack_used(void) {
  uint32_t *p = &__stack_bottom;
  while (p < stack_base && *p == 0xDEADBEEFu) ++p;
  return (unsigned long)((char *)stack_base - (char *)p);
}
#endif

/* Solves scenario k and prints its block; returns the status. */
static int solve_and_print(int k) {
  static char line[400]; /* static: the frame under the solve stays small */
  char *p;
  tg_scenario sc;
  tg_solve_info info;
  int status, i;
  tg_bench_scenario(k, &sc, obstacles);
  memset(&info, 0, sizeof info);
  m7_mark_begin();
  status = SOLVE_WITH(workspace, sizeof workspace, NULL, &sc, points, &info, NULL, NULL);
  m7_mark_end();
  p = put_str(line, "status ");
  p = put_str(p, tg_status_name(status));
  *p++ = ' ';
  p = put_int(p, status);
  p = put_str(p, "\niterations ");
  p = put_int(p, info.iterations);
  p = put_str(p, "\nqp_iterations ");
  p = put_int(p, info.qp_iterations);
  p = put_str(p, "\ncost");
  p = put_bits(p, info.cost);
  p = put_str(p, "\n");
  *p = '\0';
  PUT(line);
  for (i = 0; i < POINTS; ++i) {
    const tg_point *q = &points[i];
    const double v[13] = {q->t, q->x, q->y, q->z, q->v, q->gamma, q->psi, q->a, q->omega_gamma, q->omega_psi,
                          q->thrust, q->bank, q->alpha};
    int c;
    p = put_str(line, "point ");
    p = put_int(p, i);
    for (c = 0; c < 13; ++c) p = put_bits(p, v[c]);
    p = put_str(p, "\n");
    *p = '\0';
    PUT(line);
  }
  return status;
}

int main(void) {
  int k, all_feasible = 1;
#if defined(__arm__) && defined(M7_MEASURE_STACK)
  char line[40], *p;
  paint_stack();
#endif
  for (k = 0; k < TG_SCENARIO_COUNT; ++k)
    if (solve_and_print(k) != TG_STATUS_FEASIBLE) all_feasible = 0;
#if defined(__arm__) && defined(M7_MEASURE_STACK)
  {
    unsigned long used = stack_used();
    char digits[12];
    int n = 0;
    do {
      digits[n++] = (char)('0' + used % 10u);
      used /= 10u;
    } while (used);
    p = put_str(line, "stack_used ");
    while (n) *p++ = digits[--n];
    *p++ = '\n';
    *p = '\0';
    PUT(line);
  }
#endif
  return all_feasible ? 0 : 1;
}

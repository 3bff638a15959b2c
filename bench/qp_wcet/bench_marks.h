/* Marker functions of the worst-case instruction benchmark. Each is an empty
 * function in its own translation unit (bench_marks.c), so a call cannot be
 * optimised away: callgrind dumps its counters before each
 * (--dump-before=bench_mark_*), the QEMU plugin logs its instruction count at
 * each entry. One solve is
 *   begin, scaled, iter x (iterations + 1), unscale, end
 * (scaled, iter, unscale only in the instrumented copy of tg_qp.c that
 * instrument.sh writes; begin and end are called by the drivers). */
#ifndef BENCH_MARKS_H
#define BENCH_MARKS_H
void bench_mark_begin(void);   /* just before tg_qp_solve */
void bench_mark_scaled(void);  /* after the data check and Ruiz scaling */
void bench_mark_iter(void);    /* at the head of every pass of the IPM loop */
void bench_mark_unscale(void); /* after the loop, before unscale_results */
void bench_mark_end(void);     /* just after tg_qp_solve returned */
/* Counted, not dumped: */
void bench_call_ruiz_pass(void);  /* at the head of each Ruiz pass */
void bench_call_factor_end(void); /* at the end of factor() */
#endif

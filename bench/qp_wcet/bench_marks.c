#include "bench_marks.h"
/* The empty asm keeps each function a real one (one return instruction). */
void bench_mark_begin(void) { __asm__ volatile(""); }
void bench_mark_scaled(void) { __asm__ volatile(""); }
void bench_mark_iter(void) { __asm__ volatile(""); }
void bench_mark_unscale(void) { __asm__ volatile(""); }
void bench_mark_end(void) { __asm__ volatile(""); }
void bench_call_ruiz_pass(void) { __asm__ volatile(""); }
void bench_call_factor_end(void) { __asm__ volatile(""); }

/* Recorded SCP subproblems embedded as const data (bench/qp_wcet/qp_instances.py c). */
#ifndef BENCH_INSTANCES_H
#define BENCH_INSTANCES_H
#include "tg_qp.h"
extern const int bench_qp_count;
extern const char *const bench_qp_name[];
extern const tg_qp_data bench_qp[];
#endif

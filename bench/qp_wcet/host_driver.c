/* Host driver of the worst-case instruction benchmark: solves every instance
 * of a file written by `qp_instances.py bin` once with the default settings,
 * between bench_mark_begin() and bench_mark_end(), and prints
 *   result INDEX STATUS ITERATIONS OBJECTIVE
 * Usage: host_driver INSTANCES.bin [STATIC_REG]
 * STATIC_REG (stress runs only): a larger static regularisation with
 * refine_steps = TG_QP_REFINE_BOUND, so that iterative refinement runs and
 * its cost per step can be measured. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench_marks.h"
#include "tg_qp.h"

static tg_qp_workspace work; /* static: as on the flight computer */
static tg_qp_data data;

static void fail(const char *what) {
  fprintf(stderr, "host_driver: %s\n", what);
  exit(2);
}

static void read_exact(FILE *f, void *p, size_t bytes) {
  if (fread(p, 1, bytes, f) != bytes) fail("short instance file");
}

/* Reads one CSC matrix; returns its pattern (colptr then rowind, as int),
 * which CHECK_CSC compares with the solver's tables (of any integer type). */
static int *read_csc(FILE *f, int ncol, int nnz, double *values) {
  int header[2], *buf;
  read_exact(f, header, sizeof header);
  if (header[0] != ncol + 1 || header[1] != nnz) fail("instance pattern size differs from the compiled solver's");
  buf = malloc(sizeof(int) * (size_t)(ncol + 1 + nnz + 1));
  if (!buf) fail("out of memory");
  read_exact(f, buf, sizeof(int) * (size_t)(ncol + 1 + nnz));
  read_exact(f, values, sizeof(double) * (size_t)nnz);
  return buf;
}

#define CHECK_CSC(buf, colptr, rowind, ncol, nnz)                                                    \
  do {                                                                                               \
    int i_;                                                                                          \
    for (i_ = 0; i_ <= (ncol); ++i_)                                                                 \
      if ((buf)[i_] != (int)(colptr)[i_]) fail("instance colptr differs from the solver's");         \
    for (i_ = 0; i_ < (nnz); ++i_)                                                                   \
      if ((buf)[(ncol) + 1 + i_] != (int)(rowind)[i_]) fail("instance rowind differs from the solver's"); \
    free(buf);                                                                                       \
  } while (0)

int main(int argc, char **argv) {
  FILE *f;
  char magic[4];
  int count, k;
  tg_qp_settings settings;
  tg_qp_info info;
  if (argc != 2 && argc != 3) fail("usage: host_driver INSTANCES.bin [STATIC_REG]");
  f = fopen(argv[1], "rb");
  if (!f) fail("cannot open the instance file");
  read_exact(f, magic, 4);
  if (memcmp(magic, "TGQP", 4) != 0) fail("not an instance file");
  read_exact(f, &count, sizeof count);
  tg_qp_default_settings(&settings);
  if (argc == 3) {
    settings.static_reg = strtod(argv[2], NULL);
    settings.refine_steps = TG_QP_REFINE_BOUND;
  }
  printf("workspace_bytes %lu\n", (unsigned long)sizeof(tg_qp_workspace));
  for (k = 0; k < count; ++k) {
    int dims[3], *pattern;
    read_exact(f, dims, sizeof dims);
    if (dims[0] != TG_QP_N || dims[1] != TG_QP_P || dims[2] != TG_QP_M) fail("instance dimensions differ");
    pattern = read_csc(f, TG_QP_N, TG_QP_P_NNZ, data.P);
    CHECK_CSC(pattern, tg_qp_P_colptr, tg_qp_P_rowind, TG_QP_N, TG_QP_P_NNZ);
    pattern = read_csc(f, TG_QP_N, TG_QP_A_NNZ, data.A);
    CHECK_CSC(pattern, tg_qp_A_colptr, tg_qp_A_rowind, TG_QP_N, TG_QP_A_NNZ);
    pattern = read_csc(f, TG_QP_N, TG_QP_G_NNZ, data.G);
    CHECK_CSC(pattern, tg_qp_G_colptr, tg_qp_G_rowind, TG_QP_N, TG_QP_G_NNZ);
    read_exact(f, data.q, sizeof data.q);
    read_exact(f, data.b, sizeof data.b);
    read_exact(f, data.h, sizeof data.h);
    bench_mark_begin();
    tg_qp_solve(&work, &data, &settings, &info);
    bench_mark_end();
    printf("result %d %d %d %.17g\n", k, info.status, info.iterations, info.objective);
  }
  fclose(f);
  return 0;
}

/* Exact guest instruction counting for QEMU (TCG plugin API version 1, as
 * shipped by QEMU 7.2; the few declarations needed are written out below so
 * that no QEMU source tree is needed).
 *
 *   qemu-system-arm ... -plugin ./insn_count_plugin.so,marks=ADDR:ADDR:...,out=FILE
 *
 * Every executed translation block adds its instruction count to one
 * counter (inline, no callback). Each address in `marks` (hex, the entry of
 * a marker function; the Thumb bit is ignored) gets a callback that writes
 *
 *   mark INDEX COUNT
 *
 * to FILE, COUNT being the number of instructions executed before the
 * marker's first instruction. At exit it writes `total COUNT` and the
 * executed instruction mix by mnemonic (`mix MNEMONIC COUNT`).
 *
 * Exact as long as no block is left half way (an exception or an interrupt
 * in the middle of a block): the firmware enables no interrupt and takes no
 * fault while it is measured. */
#include <inttypes.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- QEMU plugin API v1 (include/qemu/qemu-plugin.h of QEMU 4.2 .. 8.x) ---- */
#define QEMU_PLUGIN_EXPORT __attribute__((visibility("default")))
typedef uint64_t qemu_plugin_id_t;
typedef struct {
  const char *target_name;
  struct { int min, cur; } version;
  /* further fields are not used here */
} qemu_info_t;
struct qemu_plugin_tb;
struct qemu_plugin_insn;
enum qemu_plugin_cb_flags { QEMU_PLUGIN_CB_NO_REGS, QEMU_PLUGIN_CB_R_REGS, QEMU_PLUGIN_CB_RW_REGS };
enum qemu_plugin_op { QEMU_PLUGIN_INLINE_ADD_U64 };
typedef void (*qemu_plugin_vcpu_tb_trans_cb_t)(qemu_plugin_id_t id, struct qemu_plugin_tb *tb);
typedef void (*qemu_plugin_vcpu_udata_cb_t)(unsigned int vcpu_index, void *userdata);
typedef void (*qemu_plugin_udata_cb_t)(qemu_plugin_id_t id, void *userdata);
void qemu_plugin_register_vcpu_tb_trans_cb(qemu_plugin_id_t id, qemu_plugin_vcpu_tb_trans_cb_t cb);
void qemu_plugin_register_vcpu_tb_exec_inline(struct qemu_plugin_tb *tb, enum qemu_plugin_op op, void *ptr,
                                              uint64_t imm);
void qemu_plugin_register_vcpu_insn_exec_cb(struct qemu_plugin_insn *insn, qemu_plugin_vcpu_udata_cb_t cb,
                                            enum qemu_plugin_cb_flags flags, void *userdata);
void qemu_plugin_register_atexit_cb(qemu_plugin_id_t id, qemu_plugin_udata_cb_t cb, void *userdata);
size_t qemu_plugin_tb_n_insns(const struct qemu_plugin_tb *tb);
struct qemu_plugin_insn *qemu_plugin_tb_get_insn(const struct qemu_plugin_tb *tb, size_t idx);
uint64_t qemu_plugin_insn_vaddr(const struct qemu_plugin_insn *insn);
char *qemu_plugin_insn_disas(const struct qemu_plugin_insn *insn);
QEMU_PLUGIN_EXPORT int qemu_plugin_version = 1;
/* -------------------------------------------------------------------------- */

#define MAX_MARKS 16
static uint64_t total;
static uint64_t marks[MAX_MARKS];
static int n_marks;
static FILE *out;

/* Per translated block: its execution counter and its mnemonics (for the mix). */
typedef struct block {
  uint64_t executions;
  size_t n;
  int *mnemonic; /* index into names[] per instruction */
  struct block *next;
} block;
static block *blocks;
static char **names;
static size_t n_names, cap_names;

static int mnemonic_index(const char *disas) {
  char word[32];
  size_t k = 0, i;
  while (*disas == ' ' || *disas == '\t') ++disas;
  while (disas[k] && disas[k] != ' ' && disas[k] != '\t' && k + 1 < sizeof word) {
    word[k] = disas[k];
    ++k;
  }
  word[k] = '\0';
  for (i = 0; i < n_names; ++i)
    if (strcmp(names[i], word) == 0) return (int)i;
  if (n_names == cap_names) {
    cap_names = cap_names ? 2 * cap_names : 64;
    names = realloc(names, cap_names * sizeof *names);
  }
  names[n_names] = strdup(word);
  return (int)n_names++;
}

static void on_mark(unsigned int vcpu, void *userdata) {
  const uintptr_t u = (uintptr_t)userdata;
  const unsigned index = (unsigned)(u & 0xff);
  const uint64_t after = (uint64_t)(u >> 8); /* instructions of the block from the marker on */
  (void)vcpu;
  fprintf(out, "mark %u %" PRIu64 "\n", index, total - after);
}

static void on_translate(qemu_plugin_id_t id, struct qemu_plugin_tb *tb) {
  const size_t n = qemu_plugin_tb_n_insns(tb);
  size_t i;
  block *b = calloc(1, sizeof *b);
  (void)id;
  b->n = n;
  b->mnemonic = calloc(n ? n : 1, sizeof *b->mnemonic);
  b->next = blocks;
  blocks = b;
  qemu_plugin_register_vcpu_tb_exec_inline(tb, QEMU_PLUGIN_INLINE_ADD_U64, &total, n);
  qemu_plugin_register_vcpu_tb_exec_inline(tb, QEMU_PLUGIN_INLINE_ADD_U64, &b->executions, 1);
  for (i = 0; i < n; ++i) {
    struct qemu_plugin_insn *insn = qemu_plugin_tb_get_insn(tb, i);
    const uint64_t va = qemu_plugin_insn_vaddr(insn) & ~(uint64_t)1;
    char *d = qemu_plugin_insn_disas(insn);
    int k;
    b->mnemonic[i] = mnemonic_index(d ? d : "?");
    free(d);
    for (k = 0; k < n_marks; ++k)
      if (va == marks[k])
        qemu_plugin_register_vcpu_insn_exec_cb(insn, on_mark, QEMU_PLUGIN_CB_NO_REGS,
                                               (void *)(((uintptr_t)(n - i)) << 8 | (uintptr_t)k));
  }
}

static void on_exit_cb(qemu_plugin_id_t id, void *userdata) {
  uint64_t *mix = calloc(n_names ? n_names : 1, sizeof *mix);
  size_t i;
  block *b;
  (void)id;
  (void)userdata;
  for (b = blocks; b; b = b->next)
    for (i = 0; i < b->n; ++i) mix[b->mnemonic[i]] += b->executions;
  fprintf(out, "total %" PRIu64 "\n", total);
  for (i = 0; i < n_names; ++i)
    if (mix[i]) fprintf(out, "mix %s %" PRIu64 "\n", names[i], mix[i]);
  fclose(out);
}

QEMU_PLUGIN_EXPORT int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t *info, int argc,
                                           char **argv) {
  const char *path = "insn_count.txt";
  int i;
  (void)info;
  for (i = 0; i < argc; ++i) {
    if (strncmp(argv[i], "marks=", 6) == 0) {
      char *p = argv[i] + 6;
      while (*p && n_marks < MAX_MARKS) {
        marks[n_marks++] = strtoull(p, &p, 16) & ~(uint64_t)1;
        if (*p == ':') ++p;
        else break;
      }
    } else if (strncmp(argv[i], "out=", 4) == 0) {
      path = argv[i] + 4;
    } else {
      fprintf(stderr, "insn_count_plugin: unknown argument %s\n", argv[i]);
      return -1;
    }
  }
  out = fopen(path, "w");
  if (!out) return -1;
  qemu_plugin_register_vcpu_tb_trans_cb(id, on_translate);
  qemu_plugin_register_atexit_cb(id, on_exit_cb, NULL);
  return 0;
}

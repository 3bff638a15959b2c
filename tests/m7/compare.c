/* Compares the texts of tests/m7/solve_driver.c from two builds (host, M7):
 * they must be the same, line for line and word for word - status, SCP and
 * QP iteration counts, and every double's bit pattern (a word of 16 hex
 * digits). The runtime's elementary functions are its own (runtime/tg_math.h)
 * and the solver uses + - * / only, so nothing may differ between targets.
 * On a difference prints the line and the two values; exit 0 when the texts
 * are the same, 1 when not.
 *   compare HOST_TEXT M7_TEXT */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int is_bits(const char *w) { return strlen(w) == 16 && strspn(w, "0123456789abcdef") == 16; }

/* The next space-separated word of *p (NUL-terminated in place), or NULL. */
static char *next_word(char **p) {
  char *w = *p + strspn(*p, " \n");
  if (!*w) return NULL;
  *p = w + strcspn(w, " \n");
  if (**p) *(*p)++ = '\0';
  return w;
}

static double to_double(const char *w) {
  uint64_t b = (uint64_t)strtoull(w, NULL, 16);
  double x;
  memcpy(&x, &b, sizeof x);
  return x;
}

int main(int argc, char **argv) {
  FILE *fa, *fb;
  char la[512], lb[512];
  long line = 0, numbers = 0;
  if (argc != 3) return 2;
  fa = fopen(argv[1], "r");
  fb = fopen(argv[2], "r");
  if (!fa || !fb) {
    fprintf(stderr, "compare: cannot open the texts\n");
    return 2;
  }
  for (;;) {
    char *ra = fgets(la, sizeof la, fa), *rb = fgets(lb, sizeof lb, fb);
    char *sa, *sb, *wa, *wb;
    ++line;
    if (!ra || !rb) {
      if (!ra && !rb) break;
      fprintf(stderr, "compare: one text ends at line %ld\n", line);
      return 1;
    }
    sa = la;
    sb = lb;
    for (wa = next_word(&sa), wb = next_word(&sb); wa || wb; wa = next_word(&sa), wb = next_word(&sb)) {
      if (!wa || !wb) {
        fprintf(stderr, "compare: line %ld has a different number of words\n", line);
        return 1;
      }
      numbers += is_bits(wa);
      if (strcmp(wa, wb) == 0) continue;
      if (is_bits(wa) && is_bits(wb)) {
        const double x = to_double(wa), y = to_double(wb);
        fprintf(stderr, "compare: line %ld: %.17g vs %.17g (bits %s vs %s)\n", line, x, y, wa, wb);
      } else {
        fprintf(stderr, "compare: line %ld: '%s' vs '%s'\n", line, wa, wb);
      }
      return 1;
    }
  }
  printf("%ld numbers, every one the same bits\n", numbers);
  return 0;
}

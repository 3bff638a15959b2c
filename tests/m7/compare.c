/* Compares the texts of tests/m7/solve_driver.c from two builds (host, M7):
 * same lines and words, except that the iterations and qp_iterations lines
 * are only reported: a 1-ulp change of the libm's sin/cos/exp/log/atan2 (glibc
 * and newlib round differently) moves ascent_n30's answer by up to 7e-5 and
 * its iteration counts by one (measured on the host with --wrap'd nextafter
 * libm calls), so neither can be equal bit for bit across libms. A word of 16 hex digits is a double's bit pattern:
 * the two must agree within RTOL relative with an absolute floor ATOL, that
 * is |a - b| <= max(RTOL max(|a|, |b|), ATOL); every other word (status, SCP
 * iterations) must be equal. Prints the largest differences and how many
 * numbers are within 1e-9 relative (1e-12 absolute); exit 0 when the
 * texts agree, 1 when they do not.
 *   compare HOST_TEXT M7_TEXT RTOL ATOL */
#include <math.h>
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
  long line = 0, numbers = 0, equal = 0, close = 0;
  double rtol, atol, worst_rel = 0, worst_abs = 0;
  if (argc != 5) return 2;
  rtol = atof(argv[3]);
  atol = atof(argv[4]);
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
    if ((strncmp(la, "iterations ", 11) == 0 && strncmp(lb, "iterations ", 11) == 0) ||
        (strncmp(la, "qp_iterations ", 14) == 0 && strncmp(lb, "qp_iterations ", 14) == 0)) {
      la[strcspn(la, "\n")] = lb[strcspn(lb, "\n")] = '\0';
      printf("%s vs %s, ", la, lb + strcspn(lb, " ") + 1);
      continue;
    }
    sa = la;
    sb = lb;
    for (wa = next_word(&sa), wb = next_word(&sb); wa || wb; wa = next_word(&sa), wb = next_word(&sb)) {
      if (!wa || !wb) {
        fprintf(stderr, "compare: line %ld has a different number of words\n", line);
        return 1;
      }
      if (is_bits(wa) && is_bits(wb)) {
        double x = to_double(wa), y = to_double(wb), d = fabs(x - y), scale = fmax(fabs(x), fabs(y));
        ++numbers;
        equal += strcmp(wa, wb) == 0;
        close += d <= fmax(1e-9 * scale, 1e-12);
        if (!(d <= fmax(rtol * scale, atol))) { /* NaN fails too */
          fprintf(stderr, "compare: line %ld: %.17g vs %.17g (difference %.3g, relative %.3g)\n", line, x, y, d,
                  d / scale);
          return 1;
        }
        if (d > worst_abs) worst_abs = d;
        if (scale > 0 && d / scale > worst_rel) worst_rel = d / scale;
      } else if (strcmp(wa, wb) != 0) {
        fprintf(stderr, "compare: line %ld: '%s' vs '%s'\n", line, wa, wb);
        return 1;
      }
    }
  }
  printf("%ld numbers agree (%ld bit for bit, %ld within 1e-9 relative), largest difference %.3g, largest relative %.3g\n",
         numbers, equal, close, worst_abs, worst_rel);
  return 0;
}

#!/bin/sh
# instrument.sh IN_tg_qp.c OUT_tg_qp.c: a copy of the emitted solver with calls
# to the marker functions of bench_marks.h at three places of tg_qp_solve:
# after scale_problem(), at the head of the IPM loop (before its first
# statement, the residual products), and before unscale_results(); and two that
# only count: at the head of each Ruiz pass, and at the end of factor() (its
# cost is the count there minus the count at its entry). The solver itself is
# not changed; each anchor must occur exactly once, else this fails (the
# template changed: update the anchors).
set -eu
in=$1 out=$2
check() {
  n=$(grep -c -x -F "$1" "$in" || true)
  [ "$n" = 1 ] || { echo "instrument.sh: anchor '$1' found $n times in $in" >&2; exit 1; }
}
check '#include "tg_qp.h"'
check '  scale_problem(work, settings->scaling_iterations);'
check '    xpx = residual_products(work, aty_gtz, norms); /* rg = Gx for now */'
check '  unscale_results(work);'
check '    for (i = 0; i < DIM; ++i) norm[i] = 0.0;'
check '  work->dynamic_regularisations += regularised;'
awk '
  $0 == "#include \"tg_qp.h\"" { print; print "#include \"bench_marks.h\""; next }
  $0 == "  scale_problem(work, settings->scaling_iterations);" { print; print "  bench_mark_scaled();"; next }
  $0 == "    xpx = residual_products(work, aty_gtz, norms); /* rg = Gx for now */" { print "    bench_mark_iter();"; print; next }
  $0 == "  unscale_results(work);" { print "  bench_mark_unscale();"; print; next }
  $0 == "    for (i = 0; i < DIM; ++i) norm[i] = 0.0;" { print "    bench_call_ruiz_pass();"; print; next }
  $0 == "  work->dynamic_regularisations += regularised;" { print "  bench_call_factor_end();"; print; next }
  { print }
' "$in" > "$out"

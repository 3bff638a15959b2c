# Sourced by bench/callgrind_qp.sh and bench/cortex_m7/run.sh: the loop
# bounds and defaults of the emitted solver in $gen that the worst case is
# extrapolated to, read from its tg_qp.h and tg_qp.c. Sets bound,
# refine_bound, refine, ruiz (clipped to its bound) and slack.
bound=$(sed -n 's/^#define TG_QP_MAX_ITERATIONS_BOUND \([0-9]*\).*/\1/p' "$gen/tg_qp.h")
refine_bound=$(sed -n 's/^#define TG_QP_REFINE_BOUND \([0-9]*\).*/\1/p' "$gen/tg_qp.h")
refine=$(sed -n 's/^ *settings->refine_steps = \([0-9]*\);/\1/p' "$gen/tg_qp.c")
ruiz=$(sed -n 's/^ *settings->scaling_iterations = \([0-9]*\);/\1/p' "$gen/tg_qp.c")
ruiz_bound=$(sed -n 's/^#define SCALING_BOUND \([0-9]*\).*/\1/p' "$gen/tg_qp.c")
[ "$ruiz" -le "$ruiz_bound" ] || ruiz=$ruiz_bound
# every step-to-boundary test taking its division: 4 tests per row of G, ~4 instructions each
slack=$((16 * $(sed -n 's/^#define TG_QP_M \([0-9]*\).*/\1/p' "$gen/tg_qp.h")))

/* Clearance along a segment, not only at its end points (docs/scp_subproblem.md,
 * "Segment clearance"): the segment from a = P_{i-1} to b = P_i is flown in a
 * straight line at constant acceleration, speed from va to vb; the point at arc
 * fraction tau in [0, 1] is a + tau (b - a), reached at
 *   t(tau) = ta + (tb - ta) f(tau),  f(tau) = tau (va + vb) / (va + sqrt(va^2 + tau (vb^2 - va^2))),
 * where a moving obstacle is placed. The verifier (generator/verify) uses the
 * same law.
 *
 * C99, no dynamic memory, no recursion, fixed loop bounds; uses libm. */
#ifndef TG_SEGMENT_CLEARANCE_H
#define TG_SEGMENT_CLEARANCE_H

#include "tg_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Coarse samples of the minimum search (tau = k / TG_SEGMENT_GRID) and
 * golden-section steps on the bracket around the smallest (0.618^40 of a
 * quarter segment: below 1e-8 of its length). */
#define TG_SEGMENT_GRID 8
#define TG_SEGMENT_GOLDEN_STEPS 40

/* f(tau) above: the share of the segment's flight time spent when the arc
 * fraction tau is reached (f(0) = 0, f(1) = 1). */
double tg_segment_time_fraction(double va, double vb, double tau);

/* 0 when every point of the segment, with each end point moved by up to
 * `grow` per axis, is provably at h > level of obs at every time in
 * [ta, tb]; 1 when it may not be (also for any NaN). Exact screen: S <=
 * e^level needs |x_k - c_k| <= a_k e^(level / p_k) on every axis, and the
 * test is on the box of the segment against the box the centre sweeps. */
int tg_segment_near(const tg_obstacle *obs, const double a[3], const double b[3], double ta,
                    double tb, double level, double grow);

/* The smallest clearance h = ln S (Eq. 2) over the segment at the times
 * above: coarse samples, then golden section on the bracket of the
 * smallest. S is convex along a segment for a stationary obstacle, so this
 * finds its minimum; for a moving one the relative path bends only through
 * the speed change over the segment. Returns h at the minimiser; *tau_out
 * (may be NULL) its arc fraction; grad (may be NULL) dh/dp there with t
 * held fixed. A NaN anywhere is returned as NaN. */
double tg_segment_min_clearance(const tg_obstacle *obs, const double a[3], const double b[3],
                                double ta, double tb, double va, double vb, double *tau_out,
                                double grad[3]);

#ifdef __cplusplus
}
#endif

#endif

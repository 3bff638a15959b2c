/* Plain data shared by the runtime, its host and its tests. C99, no sizes
 * that depend on the spec: a tg_solve() caller owns all these arrays. */
#ifndef TG_TYPES_H
#define TG_TYPES_H

/* A superellipsoid obstacle (problem.md Eq. 2). velocity is the vector v_o
 * (zero for a stationary one); the centre at time t is center + velocity t. */
typedef struct {
  double center[3];
  double semi_axes[3];
  double exponents[3];
  double velocity[3];
} tg_obstacle;

typedef struct {
  double start[6];      /* x y z v gamma psi of P_0 */
  double goal[3];       /* x y z of P_{N+1} */
  double reference[2];  /* y_d, z_d of the reference line */
  int n_obstacles;
  const tg_obstacle *obstacles;
} tg_scenario;

/* State at P_i and the controls of the segment that leaves it
 * (formats.md, Trajectory). */
typedef struct {
  double t, x, y, z, v, gamma, psi;
  double a, omega_gamma, omega_psi;
  double thrust, bank, alpha;
} tg_point;

/* Vehicle data and bounds the runtime needs (from the spec). */
typedef struct {
  double mass, air_density, wing_area, gravity, cd0, k_induced, cl_alpha;
  double alpha_max, bank_max, thrust_max;
} tg_vehicle;

typedef struct {
  int status;          /* TG_STATUS_* of tg_runtime.h */
  int iterations;      /* SCP iterations */
  int qp_iterations;   /* interior-point iterations, summed */
  double cost;         /* J_G of the returned points */
  double max_violation;
  /* The flown path of a feasible answer (tg_runtime.h, TG_FLOWN_*): the plan
   * flown open loop with its recovered controls (Eq. 1). Reported beside the
   * status, which is formats.md's claim and does not depend on them. */
  double flown_min_h;  /* its smallest h over every obstacle: exact below
                          TG_FLOWN_SCREEN_LEVEL, else TG_FLOWN_SCREEN_LEVEL (it stays above); 0 when unchecked */
  int flown_status;    /* TG_FLOWN_UNCHECKED (not feasible), _CLEAR, _NEAR, _ENTERS, _BROKE */
  int flown_repairs;   /* repair rounds run (0 ... TG_FLOWN_ROUNDS of tg_scp.c) */
} tg_solve_info;

/* Called after each QP solve with the QP's values (in the pattern of
 * tg_qp.h) and its solution; for dumping subproblems. May be NULL. */
typedef void (*tg_qp_observer)(void *ctx, const double *P, const double *q,
                               const double *A, const double *b,
                               const double *G, const double *h,
                               const double *x, int qp_status);

#endif

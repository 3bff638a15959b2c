/* The OCP solver's plain data (runtime/ocp/tg_ocp_solve.h), independent of
 * the spec's sizes, so that a host loading any OCP runtime (trajgen solve,
 * generator/host/ocp_runtime_library.hpp) shares them. C99. */
#ifndef TG_OCP_TYPES_H
#define TG_OCP_TYPES_H

#ifdef __cplusplus
extern "C" {
#endif

/* Status words (tg_ocp_status_name). */
enum {
  TG_OCP_STATUS_FEASIBLE = 0,        /* every constraint of the final check holds at the returned nodes */
  TG_OCP_STATUS_INFEASIBLE = 1,      /* the loop stopped (no more progress) with a violation */
  TG_OCP_STATUS_ITERATION_LIMIT = 2, /* max_iterations reached without a point that passes the check */
  TG_OCP_STATUS_QP_FAILURE = 3,      /* the QP solver failed even with a tiny trust region */
  TG_OCP_STATUS_BAD_INPUT = 4,       /* NULL, a workspace too small, a scenario or start outside the rules */
  TG_OCP_STATUS_BUDGET_SPENT = 5,    /* the caller's QP-iteration budget ran out first */
  TG_OCP_STATUS_ENTERS_BETWEEN = 6   /* with clear_between: the nodes hold (the point passed the final
                                        check), but the collocation polynomial between them enters a body */
};

typedef struct {
  int max_iterations;      /* SCP iterations, clipped to [1, TG_OCP_MAX_ITERATIONS_BOUND] */
  int qp_budget;           /* interior-point iterations over the whole solve; 0: no budget */
  double trust_radius;     /* initial half-width of the box (states' units, s for t_f) */
  double trust_radius_min; /* below it the loop gives up */
  double penalty;          /* l1 penalty of the merit and of the QP's virtual controls and slacks */
  double tolerance;        /* stop when feasible and the predicted (or actual) merit decrease is
                              below tolerance (1 + |merit|) */
  double defect_tolerance; /* the final check's bound on every |collocation defect| */
  double feasibility_tolerance; /* the final check's bound on every other row (formats.md: 1e-6) */
  int qp_max_iterations;   /* per QP, clipped by the solver to its bound */
  int warm_controls;       /* TG_OCP_WARM_CONTROLS_* of tg_ocp_start.h */
  int clear_between;       /* 0 (the default, the paper's problem): "feasible" is the nodes' claim;
                              1: it also needs the collocation polynomial between the nodes outside
                              every body (between_min_h >= 0), else TG_OCP_STATUS_ENTERS_BETWEEN */
} tg_ocp_settings;

/* What a solve reports beside its nodes. */
typedef struct {
  int status;           /* TG_OCP_STATUS_* */
  int iterations;       /* SCP iterations (QPs solved) */
  int qp_iterations;    /* interior-point iterations, summed */
  double final_time;    /* t_f */
  double cost;          /* Eq. 3 by LGL quadrature (tg_ocp_cost) */
  double defect_max;    /* max |collocation defect| */
  double max_violation; /* largest violation of every other row of the final check */
  /* a verified answer's (status feasible, or enters_between_nodes under
   * clear_between) collocation polynomial between its nodes: its
   * smallest clearance h (8 samples per interval, then a golden-section
   * search per obstacle around the smallest; < 0 inside a body) and the repair rounds
   * that raised obstacles' levels to keep it clear (docs/ocp.md, "Between
   * the nodes"); 0 otherwise; TG_NONFINITE_VIOLATION (1e20) for a
   * scenario without obstacles */
  double between_min_h;
  int between_repairs;
} tg_ocp_info;

#ifdef __cplusplus
}
#endif

#endif

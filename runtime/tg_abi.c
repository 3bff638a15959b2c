/* The layout of the public structs (tg_types.h, tg_runtime.h) as the C
 * compiler laid them out, for bindings from other languages: python/trajgen.py
 * declares the same structs with ctypes and refuses to run unless every size
 * and offset below agrees with its own. Spec-independent, compiled once per
 * program; flight code that does not call tg_abi_layout links none of it. */
#include "tg_finite.h" /* refuses -ffast-math, like every runtime source */
#include "tg_runtime.h"

#include <stddef.h>

#define TG_ABI_TYPE(T) {#T, NULL, 0, sizeof(T)}
#define TG_ABI_FIELD(T, f) {#T, #f, offsetof(T, f), sizeof(((T *)0)->f)}

static const tg_abi_field tg_abi_table[] = {
    TG_ABI_TYPE(tg_obstacle),
    TG_ABI_FIELD(tg_obstacle, center),
    TG_ABI_FIELD(tg_obstacle, semi_axes),
    TG_ABI_FIELD(tg_obstacle, exponents),
    TG_ABI_FIELD(tg_obstacle, velocity),

    TG_ABI_TYPE(tg_scenario),
    TG_ABI_FIELD(tg_scenario, start),
    TG_ABI_FIELD(tg_scenario, goal),
    TG_ABI_FIELD(tg_scenario, reference),
    TG_ABI_FIELD(tg_scenario, n_obstacles),
    TG_ABI_FIELD(tg_scenario, obstacles),

    TG_ABI_TYPE(tg_point),
    TG_ABI_FIELD(tg_point, t),
    TG_ABI_FIELD(tg_point, x),
    TG_ABI_FIELD(tg_point, y),
    TG_ABI_FIELD(tg_point, z),
    TG_ABI_FIELD(tg_point, v),
    TG_ABI_FIELD(tg_point, gamma),
    TG_ABI_FIELD(tg_point, psi),
    TG_ABI_FIELD(tg_point, a),
    TG_ABI_FIELD(tg_point, omega_gamma),
    TG_ABI_FIELD(tg_point, omega_psi),
    TG_ABI_FIELD(tg_point, thrust),
    TG_ABI_FIELD(tg_point, bank),
    TG_ABI_FIELD(tg_point, alpha),

    TG_ABI_TYPE(tg_solve_info),
    TG_ABI_FIELD(tg_solve_info, status),
    TG_ABI_FIELD(tg_solve_info, iterations),
    TG_ABI_FIELD(tg_solve_info, qp_iterations),
    TG_ABI_FIELD(tg_solve_info, cost),
    TG_ABI_FIELD(tg_solve_info, max_violation),
    TG_ABI_FIELD(tg_solve_info, flown_min_h),
    TG_ABI_FIELD(tg_solve_info, flown_status),
    TG_ABI_FIELD(tg_solve_info, flown_repairs),

    TG_ABI_TYPE(tg_scp_settings),
    TG_ABI_FIELD(tg_scp_settings, max_iterations),
    TG_ABI_FIELD(tg_scp_settings, trust_radius),
    TG_ABI_FIELD(tg_scp_settings, trust_radius_min),
    TG_ABI_FIELD(tg_scp_settings, trust_radius_max),
    TG_ABI_FIELD(tg_scp_settings, penalty),
    TG_ABI_FIELD(tg_scp_settings, feasibility_tolerance),
    TG_ABI_FIELD(tg_scp_settings, optimality_tolerance),
    TG_ABI_FIELD(tg_scp_settings, proximal),
    TG_ABI_FIELD(tg_scp_settings, clearance_margin),
    TG_ABI_FIELD(tg_scp_settings, second_order_correction),
    TG_ABI_FIELD(tg_scp_settings, qp_max_iterations),
    TG_ABI_FIELD(tg_scp_settings, cost_passes),
    TG_ABI_FIELD(tg_scp_settings, qp_iteration_budget),

    TG_ABI_TYPE(tg_abi_field),
    TG_ABI_FIELD(tg_abi_field, type),
    TG_ABI_FIELD(tg_abi_field, field),
    TG_ABI_FIELD(tg_abi_field, offset),
    TG_ABI_FIELD(tg_abi_field, size),
};

const tg_abi_field *tg_abi_layout(int *count) {
  if (count) *count = (int)(sizeof tg_abi_table / sizeof tg_abi_table[0]);
  return tg_abi_table;
}

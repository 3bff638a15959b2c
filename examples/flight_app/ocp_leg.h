/* The optimal-control leg of the flight app (ocp_leg.c): one OCP spec per
 * translation unit, since its names come from the spec's tg_names.h. */
#ifndef FLIGHT_APP_OCP_LEG_H
#define FLIGHT_APP_OCP_LEG_H

#include "tg_types.h"

/* Solves the scenario with the ocp_n30 spec's optimal-control problem from
 * the straight line (approach 1) and prints the outcome; returns 1 when it
 * is feasible. */
int flight_app_ocp_leg(const tg_scenario *sc);

#endif

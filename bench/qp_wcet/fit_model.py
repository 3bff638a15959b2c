#!/usr/bin/env python3
"""Calibrates the worst-case instruction model that `trajgen generate` writes
into tg_qp.h (TG_QP_WCET_*; generator/qp/wcet_model.cpp) on measured runs.

  fit_model.py OUT.json SPEC_NAME:M7_TABLE.json:HOST_TABLE.json:REPORT.json ...

M7_TABLE / HOST_TABLE: the `--json` output of `analyse.py table` of
bench/cortex_m7/run.sh (m7_table.json) and bench/callgrind_qp.sh (table.json)
for one spec; REPORT: its generated report.json (the pattern's sizes).

The model prices each part of the measured worst case (analyse.py, "table")
by one size of the pattern:
  factorisation F      ~ factor_flops (LDL' and G'WG assembly flops)
  solve L              ~ solve_flops (triangular solves and G products)
  residual K, base of an iteration, base of the initial point, final pass,
  one Ruiz pass        ~ S = nnz(P) + nnz(A) + nnz(G) + (n + p + m)
with, per part and target, the largest ratio measured over the specs given
rounded up to 4 decimals (so the model meets or exceeds every part on every
spec it was fitted on),
and composes them as analyse.py does:
  iteration(R) = base + 2 F + 2 (1 + R) L + (2 (1 + R) + 1) K + 16 m
  overhead(R)  = (ruiz + 1) Ruiz pass + initial base + F + 2 (1 + R) (L + K) + final + K
Then every emitted value is the model times SAFETY, rounded up; the script
checks that it bounds the measured worst case and the measured maxima of every
spec, and writes the coefficients (to copy into wcet_model.cpp) and the
per-spec comparison to OUT.json."""
import json
import math
import sys

SAFETY = 1.05
PARTS = ("factor", "solve", "residual", "base", "initial_base", "final_max", "ruiz_pass")


def sizes(report):
    s = report["P_nnz"] + report["A_nnz"] + report["G_nnz"] + report["kkt_dim"]
    return {"factor": report["factor_flops"], "solve": report["solve_flops"], "residual": s, "base": s,
            "initial_base": s, "final_max": s, "ruiz_pass": s}


def compose(c, x, m, refine, ruiz):
    part = {k: c[k] * x[k] for k in PARTS}
    n = 2 * (1 + refine)
    iteration = part["base"] + 2 * part["factor"] + n * part["solve"] + (n + 1) * part["residual"] + 16 * m
    overhead = ((ruiz + 1) * part["ruiz_pass"] + part["initial_base"] + part["factor"] + n * (part["solve"] + part["residual"])
                + part["final_max"] + part["residual"])
    step = 2 * (part["solve"] + part["residual"])
    return iteration, overhead, step, part["ruiz_pass"]


def main():
    out = sys.argv[1]
    specs = []
    for arg in sys.argv[2:]:
        name, m7, host, rep = arg.split(":")
        specs.append({"name": name, "m7": json.load(open(m7)), "host": json.load(open(host)),
                      "report": json.load(open(rep))})
    result = {"safety": SAFETY, "coefficients": {}, "specs": []}
    for target in ("m7", "host"):
        coef = {}
        for k in PARTS:
            # rounded up to 4 decimals: the constants of wcet_model.cpp, exactly
            coef[k] = math.ceil(1e4 * max(s[target][k] / sizes(s["report"])[k] for s in specs)) / 1e4
        result["coefficients"][target] = coef
    ok = True
    for s in specs:
        r = s["report"]
        row = {"name": s["name"], "m": r["m"]}
        for target in ("m7", "host"):
            t = s[target]
            it, ov, step, ruiz_pass = compose(result["coefficients"][target], sizes(r), r["m"], t["refine_default"], t["ruiz"])
            emitted = {"iteration": math.ceil(SAFETY * it), "overhead": math.ceil(SAFETY * ov),
                       "refine_step": math.ceil(SAFETY * step), "ruiz_pass": math.ceil(SAFETY * ruiz_pass)}
            measured = {"iteration_worst": t["pass_worst_default"], "overhead_worst": t["overhead_worst_default"],
                        "iteration_max": t["pass_max_measured"], "overhead_max": t["overhead_max_measured"],
                        "refine_step": 2 * (t["solve"] + t["residual"]), "ruiz_pass": t["ruiz_pass"],
                        "iteration_worst_refine_bound": t["pass_worst_bound"],
                        "overhead_worst_refine_bound": t["overhead_worst_bound"],
                        "solves": t["solves_measured"]}
            rb = t["refine_bound"] - t["refine_default"]
            checks = {
                "iteration >= measured worst case": emitted["iteration"] >= measured["iteration_worst"],
                "overhead >= measured worst case": emitted["overhead"] >= measured["overhead_worst"],
                "refine bound: iteration + steps >= measured worst case":
                    emitted["iteration"] + rb * emitted["refine_step"] >= measured["iteration_worst_refine_bound"],
                "refine bound: overhead + steps >= measured worst case":
                    emitted["overhead"] + rb * emitted["refine_step"] >= measured["overhead_worst_refine_bound"],
                "every measured solve <= overhead + iterations x iteration":
                    all(tot <= emitted["overhead"] + k * emitted["iteration"] for tot, k in measured["solves"]),
            }
            ok &= all(checks.values())
            worst_solve = max(tot / (emitted["overhead"] + k * emitted["iteration"]) for tot, k in measured["solves"])
            row[target] = {"emitted": emitted, "measured": {k: v for k, v in measured.items() if k != "solves"},
                           "solves": len(measured["solves"]), "worst_solve_over_bound": worst_solve,
                           "checks": checks,
                           "iteration_margin": emitted["iteration"] / measured["iteration_worst"] - 1,
                           "overhead_margin": emitted["overhead"] / measured["overhead_worst"] - 1}
        result["specs"].append(row)
    json.dump(result, open(out, "w"), indent=1)
    print(f"safety factor {SAFETY}; coefficients (instructions per unit of size):")
    for target, coef in result["coefficients"].items():
        print(f"  {target}: " + ", ".join(f"{k} {v:.4f}" for k, v in coef.items()))
    print("| spec | m | target | iteration: emitted / measured worst case (margin) | overhead: emitted / measured worst case (margin) | measured max iteration / overhead | all checks |")
    print("|---|---|---|---|---|---|---|")
    for row in result["specs"]:
        for target in ("m7", "host"):
            t = row[target]
            e, mm = t["emitted"], t["measured"]
            print(f"| {row['name']} | {row['m']} | {target} | {e['iteration']:,} / {mm['iteration_worst']:,.0f} "
                  f"({100 * t['iteration_margin']:+.1f} %) | {e['overhead']:,} / {mm['overhead_worst']:,.0f} "
                  f"({100 * t['overhead_margin']:+.1f} %) | {mm['iteration_max']:,} / {mm['overhead_max']:,} | "
                  f"{'yes' if all(t['checks'].values()) else 'NO'} |")
    if not ok:
        raise SystemExit("fit_model.py: a check failed")


if __name__ == "__main__":
    main()

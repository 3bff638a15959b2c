#!/usr/bin/env python3
"""Calibrates the runtime's worst-case instruction model (TG_RUNTIME_WCET_*
of tg_layout.h; generator/model/runtime_wcet.cpp) on measured runs.

  fit_runtime.py OUT.json SPEC.json:RUNTIME.json ...

RUNTIME.json: the summary bench/callgrind_runtime.sh writes (runtime.json in
its work folder) for the spec SPEC.json. Each part (start, before each
further QP, finish) is priced as a + b (N + 1)(C + 1), C the spec's obstacle
capacity: b the least-squares slope over the specs given (rounded up to one
decimal), a the smallest intercept that puts the line above every measured
point (rounded up); the emitted value is that times SAFETY, rounded up. Checks that
it bounds every measured part and every measured solve's runtime share."""
import json
import math
import sys

SAFETY = 1.25
PARTS = (("start", "start_max"), ("per_qp", "between_max"), ("finish", "finish_max"))


def main():
    out = sys.argv[1]
    specs = []
    for arg in sys.argv[2:]:
        spec_path, rt_path = arg.split(":")
        spec, rt = json.load(open(spec_path)), json.load(open(rt_path))
        specs.append({"name": spec["name"], "N": spec["points"], "C": spec["obstacle_capacity"], "rt": rt})
    size = lambda s: (s["N"] + 1.0) * (s["C"] + 1.0)
    coef = {}
    for k, m in PARTS:  # a + b x above every point: least-squares slope, then the largest intercept
        xs, ys = [size(s) for s in specs], [s["rt"][m] for s in specs]
        mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
        b = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs) if len(xs) > 1 else 0.0
        b = math.ceil(10 * max(b, 0.0)) / 10
        a = math.ceil(max(y - b * x for x, y in zip(xs, ys)))
        coef[k] = [a, b]
    result = {"safety": SAFETY, "coefficients": coef, "specs": []}
    ok = True
    print(f"safety {SAFETY}; a + b (N+1)(C+1): " + ", ".join(f"{k} {v[0]} + {v[1]}" for k, v in coef.items()))
    print("| spec | N | C | scenarios | start: emitted / measured max | before a QP: emitted / measured max | finish: emitted / measured max | worst solve's runtime share / its bound |")
    print("|---|---|---|---|---|---|---|---|")
    for s in specs:
        e = {k: math.ceil(SAFETY * (coef[k][0] + coef[k][1] * size(s))) for k, _ in PARTS}
        worst = max(r["runtime_total"] / (e["start"] + e["finish"] + max(r["qp_solves"] - 1, 0) * e["per_qp"])
                    for r in s["rt"]["scenarios"])
        checks = all(e[k] >= s["rt"][m] for k, m in PARTS) and worst <= 1.0
        ok &= checks
        result["specs"].append({"name": s["name"], "emitted": e, "measured": {m: s["rt"][m] for _, m in PARTS},
                                "scenarios": len(s["rt"]["scenarios"]), "worst_solve_over_bound": worst,
                                "checks": checks})
        print(f"| {s['name']} | {s['N']} | {s['C']} | {len(s['rt']['scenarios'])} | {e['start']:,} / {s['rt']['start_max']:,} | "
              f"{e['per_qp']:,} / {s['rt']['between_max']:,} | {e['finish']:,} / {s['rt']['finish_max']:,} | {worst:.3f} |")
    json.dump(result, open(out, "w"), indent=1)
    if not ok:
        raise SystemExit("fit_runtime.py: a check failed")


if __name__ == "__main__":
    main()

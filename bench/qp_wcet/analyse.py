#!/usr/bin/env python3
"""Instructions per phase of tg_qp_solve from a marker trace (bench_marks.h).

  analyse.py callgrind CALLGRIND.OUT RESULTS.txt --json OUT.json [--title T]
  analyse.py qemu PLUGIN_LOG MARKS RESULTS.txt --json OUT.json [--title T]
  analyse.py table DEFAULT.json STRESS.json [PLAIN.json] --bound B --refine R --refine-bound RB
             --ruiz PASSES [--slack S] [--mhz MHZ] [--title T]
  (--slack: instructions added to the worst iteration for branches no run took
  in full: every step-to-boundary test taking its division)

CALLGRIND.OUT: callgrind --dump-before='bench_mark_*' --combine-dumps=yes; each
part's summary is the instructions since the previous marker, and its call
edges count the calls of factor, ldl_solve, kkt_multiply, bench_call_*.
PLUGIN_LOG: insn_count_plugin's `mark INDEX COUNT` lines (cumulative); MARKS:
the marker names by index, comma separated; names not starting with
bench_mark_ (function entries: factor, ldl_solve, kkt_multiply; bench_call_*)
are counted as calls inside the current interval. RESULTS.txt: the driver's
`result INDEX STATUS ITERATIONS ...` lines.

A solve is begin, scaled, iter x (iterations + 1), unscale, end:
  scaling       = begin..scaled       data check, Ruiz passes, cost scale
  initial point = scaled..first iter  one factorisation, two solves
  pass i        = iter i..iter i+1    residuals and stopping tests, then one
                                      Newton step (factorisation(s), two solves
                                      with refinement, step)
  final         = last iter..end      residuals and tests of the last pass, unscaling
so a solve of k iterations is exactly scaling + initial point + pass_0 + ... +
pass_{k-1} + final (asserted). A plain (uninstrumented) run has begin and end
only: its totals are compared with the instrumented ones.

`table` prints the markdown table and the bound (see docs/benchmarks.md,
"Worst-case instruction counts")."""
import json
import re
import statistics
import sys

COUNTED = ("factor", "ldl_solve", "kkt_multiply", "bench_call_ruiz_pass")


def parse_callgrind(path):
    events, names, cur, callee, pending = [], {}, None, None, None
    per_call = {}
    with open(path) as f:
        for line in f:
            if line.startswith("desc: Trigger:"):
                m = re.search(r"--dump-before=(\S+)", line)
                cur = {"mark": m.group(1) if m else "exit", "ir": 0, "calls": {}}
                events.append(cur)
                continue
            if line.startswith("fn=") or line.startswith("cfn="):
                m = re.match(r"c?fn=\((\d+)\)(?: (.*))?", line.strip())
                if m.group(2):
                    names[m.group(1)] = m.group(2)
                if line.startswith("cfn="):
                    callee = names.get(m.group(1), "?")
                continue
            if cur is None:
                continue
            if line.startswith("summary:"):
                cur["ir"] = int(line.split()[1])
            elif line.startswith("calls="):
                n = int(line.split("=")[1].split()[0])
                pending = n if n > 0 else None
            elif pending:
                cost = int(line.split()[-1])
                if callee in COUNTED:
                    cur["calls"][callee] = cur["calls"].get(callee, 0) + pending
                    if callee == "factor":
                        per_call.setdefault("factor", []).append(cost / pending)
                pending = None
    return events, per_call


def parse_qemu(path, marks):
    names = marks.split(",")
    events, last, calls, factor_entry = [], None, {}, None
    per_call = {}
    with open(path) as f:
        for line in f:
            w = line.split()
            if not w or w[0] != "mark":
                continue
            name, count = names[int(w[1])], int(w[2])
            if name == "factor":
                factor_entry = count
            if name == "bench_call_factor_end" and factor_entry is not None:
                per_call.setdefault("factor", []).append(count - factor_entry)
                factor_entry = None
            if not name.startswith("bench_mark_"):
                calls[name] = calls.get(name, 0) + 1
                continue
            events.append({"mark": name, "ir": count - last if last is not None else count, "calls": calls})
            last, calls = count, {}
    return events, per_call


def solves_of(events):
    solves, cur = [], None
    for ev in events:
        if ev["mark"] == "bench_mark_begin":
            cur = []
        elif cur is not None:
            cur.append(ev)
            if ev["mark"] == "bench_mark_end":
                solves.append(cur)
                cur = None
    return solves


def analyse(events, results):
    out = []
    for k, evs in enumerate(solves_of(events)):
        s = {"index": k, "total": sum(e["ir"] for e in evs)}
        if k < len(results):
            s["status"], s["iterations"] = results[k]
        if any(e["mark"] == "bench_mark_iter" for e in evs):
            iters = [e for e in evs if e["mark"] == "bench_mark_iter"]
            scaled = next(e for e in evs if e["mark"] == "bench_mark_scaled")
            s["scaling"] = scaled["ir"]
            s["ruiz_passes"] = scaled["calls"].get("bench_call_ruiz_pass", 0)
            s["initial_point"] = iters[0]["ir"]
            s["initial_calls"] = {c: iters[0]["calls"].get(c, 0) for c in COUNTED[:3]}
            s["passes"] = [e["ir"] for e in iters[1:]]
            s["pass_calls"] = [{c: e["calls"].get(c, 0) for c in COUNTED[:3]} for e in iters[1:]]
            s["final"] = sum(e["ir"] for e in evs if e["mark"] in ("bench_mark_unscale", "bench_mark_end"))
            s["unscale"] = next(e for e in evs if e["mark"] == "bench_mark_end")["ir"]
            assert s["scaling"] + s["initial_point"] + sum(s["passes"]) + s["final"] == s["total"]
            if "iterations" in s and s["iterations"] != len(s["passes"]):
                raise SystemExit(f"solve {k}: {len(s['passes'])} passes but {s['iterations']} iterations")
        out.append(s)
    return out


def lstsq3(rows):
    """Least squares y = a + b l + c k for rows (l, k, y), normal equations (3x3)."""
    n = [[0.0] * 4 for _ in range(3)]
    for l, k, y in rows:
        v = (1.0, l, k)
        for i in range(3):
            for j in range(3):
                n[i][j] += v[i] * v[j]
            n[i][3] += v[i] * y
    for i in range(3):  # Gauss-Jordan
        p = max(range(i, 3), key=lambda r: abs(n[r][i]))
        if abs(n[p][i]) < 1e-9:
            return None
        n[i], n[p] = n[p], n[i]
        for r in range(3):
            if r != i:
                f = n[r][i] / n[i][i]
                n[r] = [a - f * b for a, b in zip(n[r], n[i])]
    return [n[i][3] / n[i][i] for i in range(3)]


def summarise(solves, per_call):
    r = {"solves": len(solves), "total_max": max(s["total"] for s in solves),
         "total_median": statistics.median(s["total"] for s in solves),
         "total_min": min(s["total"] for s in solves),
         "totals": [s["total"] for s in solves]}
    if "iterations" in solves[0]:
        r["iterations_median"] = statistics.median(s["iterations"] for s in solves)
        r["iterations_max"] = max(s["iterations"] for s in solves)
    if "passes" not in solves[0]:
        return r
    passes = [p for s in solves for p in s["passes"]]
    r.update({"passes": len(passes), "pass_max": max(passes), "pass_median": statistics.median(passes),
              "pass_min": min(passes)})
    for key in ("scaling", "initial_point", "final", "unscale"):
        r[key + "_max"] = max(s[key] for s in solves)
        r[key + "_min"] = min(s[key] for s in solves)
    r["ruiz_passes_max"] = max(s["ruiz_passes"] for s in solves)
    r["ruiz_passes_min"] = min(s["ruiz_passes"] for s in solves)
    pts = [(s["ruiz_passes"], s["scaling"]) for s in solves]
    if len({p for p, _ in pts}) >= 2:  # instructions per Ruiz pass: least-squares slope
        mp = sum(p for p, _ in pts) / len(pts)
        my = sum(y for _, y in pts) / len(pts)
        r["ruiz_pass_cost"] = sum((p - mp) * (y - my) for p, y in pts) / sum((p - mp) ** 2 for p, _ in pts)
    r["overhead_max"] = max(s["scaling"] + s["initial_point"] + s["final"] for s in solves)
    groups = {}
    for s in solves:
        for p, c in zip(s["passes"], s["pass_calls"]):
            groups.setdefault((c["factor"], c["ldl_solve"], c["kkt_multiply"]), []).append(p)
    r["pass_by_calls"] = [{"factor": f, "ldl_solve": l, "kkt_multiply": k, "count": len(v), "min": min(v),
                           "max": max(v)} for (f, l, k), v in sorted(groups.items())]
    if per_call.get("factor"):
        r["factor_min"], r["factor_max"] = min(per_call["factor"]), max(per_call["factor"])
    # Cost model of a pass: base + f F + l L + k K (L, K fitted when l and k vary).
    if "factor_max" in r and len(groups) >= 3:
        F = r["factor_max"]
        rows = [(c["ldl_solve"], c["kkt_multiply"], p - c["factor"] * F)
                for s in solves for p, c in zip(s["passes"], s["pass_calls"])]
        fit = lstsq3(rows)
        if fit:
            _, L, K = fit
            r["fit_L"], r["fit_K"] = L, K
            r["base_max"] = max(y - l * L - k * K for l, k, y in rows)
            r["fit_residual_max"] = max(abs(y - fit[0] - l * L - k * K) for l, k, y in rows)
            init = [(s["initial_calls"]["ldl_solve"], s["initial_calls"]["kkt_multiply"],
                     s["initial_point"] - s["initial_calls"]["factor"] * F) for s in solves]
            r["initial_base_max"] = max(y - l * L - k * K for l, k, y in init)
    return r


def fmt(v):
    return f"{v / 1e6:.3f} M" if v >= 1e5 else f"{v / 1e3:.1f} k"


def table(default, stress, plain, bound, refine_default, refine_bound, title, mhz, ruiz, slack):
    d, s = default["summary"], stress["summary"]
    # Ruiz scaling with all `ruiz` passes run in full: from a measured solve of
    # p passes (the last one stops after its norms), (ruiz - p + 1) more passes.
    Q = d.get("ruiz_pass_cost") or s.get("ruiz_pass_cost")
    solves_all = default["solves"] + stress["solves"]
    if not Q:  # every solve took the same number of passes: no slope to fit; charge all
        # of the measured scaling (data check and cost scale too) to its passes, an upper estimate
        Q = max(x["scaling"] / max(x["ruiz_passes"], 1) for x in solves_all)
    scaling_worst = max(x["scaling"] + (ruiz - x["ruiz_passes"] + 1) * Q for x in solves_all) if Q else None
    F, L, K = s["factor_max"], s["fit_L"], s["fit_K"]

    # the base of an iteration (and of the initial point): the largest remainder
    # after F, L, K over the iterations of both runs
    def remainder(x, c):
        return x - c["factor"] * F - c["ldl_solve"] * L - c["kkt_multiply"] * K

    base = max([s["base_max"]] + [remainder(p, c) for x in default["solves"] for p, c in zip(x["passes"], x["pass_calls"])])
    init_base = max([s["initial_base_max"]] + [remainder(x["initial_point"], x["initial_calls"]) for x in default["solves"]])

    def worst(refine):
        n = 2 * (1 + refine)  # solves per pass: two kkt_solve calls, each 1 + refine
        # a pass: two factorisations (the redo at full x regularisation), n solves,
        # n residual products and the dual-infeasibility product; base: the
        # largest measured remainder (residuals, tests, step, small loops)
        p = base + 2 * F + n * L + (n + 1) * K + slack
        init = init_base + F + n * L + n * K
        final = max(d["final_max"], s["final_max"]) + K
        over = (scaling_worst or max(d["scaling_max"], s["scaling_max"])) + init + final
        return p, over

    pw_d, ow_d = worst(refine_default)
    pw_b, ow_b = worst(refine_bound)
    om = d["overhead_max"]
    ok = all(x["total"] <= om + x["iterations"] * d["pass_max"] for x in default["solves"])
    def us(v):
        return f"{v / mhz / 1000:,.2f} ms" if mhz else ""

    def row(label, value, t=""):
        print(f"| {label} | {value} |" + (f" {t} |" if mhz else ""))

    print(f"### {title}\n" if title else "", end="")
    print("| quantity | instructions |" + (f" at 1 instruction/cycle, {mhz} MHz |" if mhz else ""))
    print("|---|---|" + ("---|" if mhz else ""))
    row("recorded SCP subproblems solved (default settings)",
        f"{d['solves']} (IPM iterations median {d['iterations_median']:g}, max {d['iterations_max']})")
    row("per solve, median / max", f"{fmt(d['total_median'])} / {fmt(d['total_max'])}",
        f"{us(d['total_median'])} / {us(d['total_max'])}")
    row(f"per IPM iteration, max / median / min ({d['passes']} iterations)",
        f"{d['pass_max']:,} / {d['pass_median']:,.0f} / {d['pass_min']:,}", us(d["pass_max"]))
    row("fixed overhead per solve, max (scaling + initial point + final pass)", f"{om:,}", us(om))
    row(f"— data check + Ruiz scaling ({d['ruiz_passes_min']}..{d['ruiz_passes_max']} passes"
        + (f"; {Q:,.0f} per pass" if Q else "") + ")", f"{d['scaling_min']:,} .. {d['scaling_max']:,}")
    row("— initial point (1 factorisation, 2 solves)", f"{d['initial_point_min']:,} .. {d['initial_point_max']:,}")
    row("— final pass (residuals, tests) + unscaling",
        f"{d['final_min']:,} .. {d['final_max']:,} (unscaling {d['unscale_max']:,})")
    row("measured: overhead max + iterations × iteration max ≥ every solve", "yes" if ok else "NO")
    row("one factorisation F (assembly of P + GᵀWG included)", f"{F:,.0f}")
    row("one solve L (condensation + triangular solves), fitted", f"{L:,.0f}")
    row(f"one refinement residual K (KKT product + norms), fitted (max fit error {s['fit_residual_max']:,.0f})",
        f"{K:,.0f}")
    row("base of an iteration: the largest measured remainder (residuals, tests, step) after F, L, K", f"{base:,.0f}")
    for R, pw, ow in ((refine_default, pw_d, ow_d), (refine_bound, pw_b, ow_b)):
        row(f"**refine_steps = {R}: per IPM iteration, worst case** (base + 2 F + {2 * (1 + R)} L + {2 * (1 + R) + 1} K + {slack:,} branch slack)",
            f"**{pw:,.0f}**", us(pw))
        row(f"**refine_steps = {R}: fixed overhead, worst case** ({ruiz} Ruiz passes, start with {R} refinement steps per solve)",
            f"**{ow:,.0f}**", us(ow))
        row(f"**refine_steps = {R}: one QP of {bound} iterations (TG_QP_MAX_ITERATIONS_BOUND)**",
            f"**{fmt(ow + bound * pw)}**", us(ow + bound * pw))
        row(f"refine_steps = {R}: one QP of 40 iterations (default max_iterations)", fmt(ow + 40 * pw),
            us(ow + 40 * pw))
    if plain:
        diffs = [a - b for a, b in zip(plain["summary"]["totals"], d["totals"])]
        row("plain tg_qp.c minus instrumented copy, per solve", f"{min(diffs):+,} .. {max(diffs):+,}")
    return {"scaling_worst": scaling_worst, "pass_worst_default": pw_d, "overhead_worst_default": ow_d, "pass_worst_bound": pw_b,
            "overhead_worst_bound": ow_b, "pass_max_measured": d["pass_max"], "overhead_max_measured": om,
            # the parts the worst cases are built from (bench/qp_wcet/fit_model.py fits the emitted model to them)
            "refine_default": refine_default, "refine_bound": refine_bound, "ruiz": ruiz, "slack": slack,
            "factor": F, "solve": L, "residual": K, "base": base, "initial_base": init_base,
            "final_max": max(d["final_max"], s["final_max"]), "ruiz_pass": Q,
            "solve_max_measured": d["total_max"],
            "solves_measured": [[x["total"], x["iterations"]] for x in default["solves"]]}


def main():
    args = sys.argv[1:]
    opts = {}
    for key in ("--json", "--title", "--bound", "--refine", "--refine-bound", "--mhz", "--ruiz", "--slack"):
        if key in args:
            i = args.index(key)
            opts[key] = args[i + 1]
            del args[i:i + 2]
    if args[0] == "table":
        load = lambda p: json.load(open(p))
        res = table(load(args[1]), load(args[2]), load(args[3]) if len(args) > 3 else None,
                    int(opts["--bound"]), int(opts["--refine"]), int(opts["--refine-bound"]), opts.get("--title"),
                    int(opts.get("--mhz", "0")), int(opts["--ruiz"]),
                    int(opts.get("--slack", "0")))
        if "--json" in opts:
            json.dump(res, open(opts["--json"], "w"), indent=1)
        return
    if args[0] == "callgrind":
        (events, per_call), res_path = parse_callgrind(args[1]), args[2]
    else:
        (events, per_call), res_path = parse_qemu(args[1], args[2]), args[3]
    results = []
    with open(res_path) as f:
        for line in f:
            w = line.split()
            if w and w[0] == "result":
                results.append((int(w[2]), int(w[3])))
    solves = analyse(events, results)
    if len(solves) != len(results):
        raise SystemExit(f"{len(solves)} solves in the trace, {len(results)} results")
    r = summarise(solves, per_call)
    if "--title" in opts:
        print(f"== {opts['--title']}")
    print(f"solves {r['solves']}, instructions per solve median {r['total_median']:.0f} max {r['total_max']}")
    if "pass_max" in r:
        print(f"per IPM iteration ({r['passes']}): max {r['pass_max']}, median {r['pass_median']:.0f}, "
              f"min {r['pass_min']}; overhead max {r['overhead_max']}")
        for g in r["pass_by_calls"]:
            print(f"  passes with factor={g['factor']} ldl_solve={g['ldl_solve']} kkt_multiply={g['kkt_multiply']}:"
                  f" {g['count']}, {g['min']}..{g['max']}")
        if "fit_L" in r:
            print(f"  factor {r['factor_max']:.0f}, fit L {r['fit_L']:.0f} K {r['fit_K']:.0f}, base max "
                  f"{r['base_max']:.0f}, fit error max {r['fit_residual_max']:.0f}")
    if "--json" in opts:
        with open(opts["--json"], "w") as f:
            json.dump({"summary": r, "solves": solves}, f, indent=1)


if __name__ == "__main__":
    main()

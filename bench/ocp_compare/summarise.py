#!/usr/bin/env python3
"""Summary of bench/ocp_compare/run.sh: the paper's three approaches and the
Ipopt peer per scenario and overall, the issue's targets marked met/unmet,
and SVG pictures like the paper's Figs. 2-9. Standard library only.

Reads WORK/out/<approach>_<seed>.json (the solvers' files), WORK/check/
<approach>_<seed>.json (`trajgen check --json`) and WORK/out/eq3_<seed>.json
(trajgen_ocp_ipopt --eq3-of: approach 2's Eq. 3 cost on the LGL nodes).
Feasible means the checker's verdict; a missing or unreadable file, or a
check that is not "feasible", counts as not feasible.

  summarise.py WORK --seed S --count K [--txt FILE] [--json FILE] [--svg-dir DIR] [--settings TEXT]
               [--set monte_carlo|adversarial|hard]
"""
import argparse
import json
import math
import os
import statistics
import sys

APPROACHES = ["a1", "a2", "a3", "ipopt_cold", "ipopt_warm"]
LABEL = {
    "a1": "approach 1 (OCP, straight-line start)",
    "a2": "approach 2 (geometric)",
    "a3": "approach 3 (OCP warm from 2)",
    "ipopt_cold": "Ipopt OCP cold",
    "ipopt_warm": "Ipopt OCP warm",
}
SHORT = {"a1": "1", "a2": "2", "a3": "3", "ipopt_cold": "Ipopt cold", "ipopt_warm": "Ipopt warm"}
COLOUR = {"a1": "#d62728", "a2": "#1f77b4", "a3": "#2ca02c", "ipopt_cold": "#9467bd", "ipopt_warm": "#ff7f0e"}
AD_TARGET = 0.8  # m, mean deviation of approach 3
TIME_TARGET = 0.020  # s, median time of approach 3
SHARE_TARGET = 0.95
COST_TARGET = 1.01


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def finite(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def one_run(work, name, seed):
    """What a solver's file and its check say about one scenario."""
    out = read_json(os.path.join(work, "out", f"{name}_{seed}.json"))
    chk = read_json(os.path.join(work, "check", f"{name}_{seed}.json"))
    r = {"present": isinstance(out, dict), "checked": isinstance(chk, dict)}
    if not r["present"]:
        r.update(status="missing", feasible=False, claimed=False)
        return r
    r["status"] = out.get("status", "?")
    r["claimed"] = r["status"] == "feasible"
    r["time"] = out.get("solve_time_s") if finite(out.get("solve_time_s")) else None
    r["iterations"] = out.get("iterations") if finite(out.get("iterations")) else None
    r["qp_iterations"] = out.get("qp_iterations") if finite(out.get("qp_iterations")) else None
    r["feasible"] = bool(r["checked"] and (chk.get("feasible") is True or chk.get("verdict") == "feasible"))
    r["verdict"] = chk.get("verdict") if r["checked"] else None
    fly = (chk or {}).get("flyability") or {}
    r["ad_mean"] = fly.get("mean_deviation") if finite(fly.get("mean_deviation")) else None
    r["ad_max"] = fly.get("max_deviation") if finite(fly.get("max_deviation")) else None
    flown = (chk or {}).get("flown") or {}
    r["flown_min_h"] = flown.get("min_h") if finite(flown.get("min_h")) else None
    if name == "a2":
        eq3 = read_json(os.path.join(work, "out", f"eq3_{seed}.json")) or {}
        r["cost"] = eq3.get("cost_eq3") if finite(eq3.get("cost_eq3")) else None
        r["cost_piecewise"] = eq3.get("cost_eq3_piecewise") if finite(eq3.get("cost_eq3_piecewise")) else None
        r["cost_geometric"] = out.get("cost") if finite(out.get("cost")) else None  # J_G
    else:
        c = (chk or {}).get("recomputed_cost_eq3")
        r["cost"] = c if finite(c) else (out.get("cost_eq3") if finite(out.get("cost_eq3")) else None)
        r["defect_max"] = out.get("defect_max") if finite(out.get("defect_max")) else None
    pts = out.get("points") if isinstance(out.get("points"), list) else []
    r["path"] = [(p.get("x"), p.get("y"), p.get("z")) for p in pts
                 if all(finite(p.get(k)) for k in ("x", "y", "z"))]
    return r


def med(xs):
    xs = [x for x in xs if finite(x)]
    return statistics.median(xs) if xs else None


def pct(xs, q):
    xs = sorted(x for x in xs if finite(x))
    if not xs:
        return None
    return xs[min(len(xs) - 1, max(0, int(math.ceil(q * len(xs))) - 1))]


def fmt(x, spec=".4g"):
    return "-" if x is None else format(x, spec)


def summarise(work, seeds):
    rows = []
    for s in seeds:
        row = {"seed": s}
        for a in APPROACHES:
            row[a] = one_run(work, a, s)
        rows.append(row)
    per = {}
    for a in APPROACHES:
        runs = [r[a] for r in rows]
        feas = [x for x in runs if x["feasible"]]
        per[a] = {
            "present": sum(x["present"] for x in runs),
            "claimed_feasible": sum(x.get("claimed", False) for x in runs),
            "checker_feasible": len(feas),
            # a claim the checker does not confirm (a missing check counts: nothing confirmed it)
            "refuted": sum(1 for x in runs if x.get("claimed") and not x["feasible"]),
            # feasible answers whose path, flown by the checker, goes inside a body (min h < 0)
            "flown_enters": sum(1 for x in feas if x.get("flown_min_h") is not None and x["flown_min_h"] < 0),
            "median_cost": med([x.get("cost") for x in feas]),
            "median_time_s": med([x.get("time") for x in feas]),
            "p90_time_s": pct([x.get("time") for x in feas], 0.9),
            "median_time_all_s": med([x.get("time") for x in runs if x["present"]]),
            "median_iterations": med([x.get("iterations") for x in feas]),
            "median_ad_mean": med([x.get("ad_mean") for x in feas]),
            "max_ad_mean": max([x["ad_mean"] for x in feas if x.get("ad_mean") is not None], default=None),
        }
    return rows, per, targets(rows, per)


def share(flags):
    return (sum(flags) / len(flags)) if flags else None


def same_work(a, b):
    """Two runs that did the same work to the same answer: equal SCP and QP
    iterations, costs within 1e-9 relative (starts a rounding apart)."""
    if not all(a.get(k) is not None and a.get(k) == b.get(k) for k in ("iterations", "qp_iterations")):
        return False
    ca, cb = a.get("cost"), b.get("cost")
    return finite(ca) and finite(cb) and abs(ca - cb) <= 1e-9 * max(abs(ca), abs(cb), 1e-300)


def targets(rows, per):
    t = []
    # approach 3 feasible wherever 2 is
    both = [r for r in rows if r["a2"]["feasible"]]
    missed = [r["seed"] for r in both if not r["a3"]["feasible"]]
    t.append({"target": "approach 3 feasible wherever approach 2 is",
              "value": f"{len(both) - len(missed)} / {len(both)}" + (f" (not on seeds {missed[:10]})" if missed else ""),
              "met": bool(both) and not missed})
    pair = [r for r in rows if r["a1"]["feasible"] and r["a3"]["feasible"]
            and r["a1"].get("time") is not None and r["a3"].get("time") is not None]
    s = share([r["a3"]["time"] < r["a1"]["time"] for r in pair])
    # Where the geometric answer is the straight line, the warm start is the
    # cold start up to rounding and (3) repeats (1)'s work: equal SCP and QP
    # iterations, the same cost. Their times differ by noise only, so they are
    # counted apart; the QP iterations (interior-point iterations, each one
    # factorisation) are the work without the noise.
    same = [r for r in pair if same_work(r["a1"], r["a3"])]
    rest = [r for r in pair if not same_work(r["a1"], r["a3"])]
    s_rest = share([r["a3"]["time"] < r["a1"]["time"] for r in rest])
    qp = [r for r in rest if r["a1"].get("qp_iterations") is not None and r["a3"].get("qp_iterations") is not None]
    s_qp = share([r["a3"]["qp_iterations"] < r["a1"]["qp_iterations"] for r in qp])
    t.append({"target": "Ct3 < Ct1 on >= 95 % (scenarios where 1 and 3 are feasible)",
              "value": f"{fmt(None if s is None else 100 * s, '.1f')} % of {len(pair)}",
              "met": s is not None and s >= SHARE_TARGET,
              "detail": f"the same work both ways (equal SCP and QP iterations, the same cost) on "
                        f"{len(same)}{' (seeds ' + ', '.join(str(r['seed']) for r in same[:10]) + ')' if same else ''}; "
                        f"of the other {len(rest)}, Ct3 < Ct1 on {fmt(None if s_rest is None else 100 * s_rest, '.1f')} %, "
                        f"fewer QP iterations on {fmt(None if s_qp is None else 100 * s_qp, '.1f')} %"})
    pair_it = [r for r in pair if r["a1"].get("iterations") is not None and r["a3"].get("iterations") is not None]
    s = share([r["a3"]["iterations"] <= r["a1"]["iterations"] for r in pair_it])
    t.append({"target": "It3 <= It1 on >= 95 % (scenarios where 1 and 3 are feasible)",
              "value": f"{fmt(None if s is None else 100 * s, '.1f')} % of {len(pair_it)}",
              "met": s is not None and s >= SHARE_TARGET})
    ratios = []
    for r in rows:
        if not (r["a3"]["feasible"] and r["a3"].get("cost") is not None):
            continue
        refs = [r[a]["cost"] for a in ("a1", "ipopt_cold", "ipopt_warm")
                if r[a]["feasible"] and r[a].get("cost") is not None]
        if refs and min(refs) > 0:
            ratios.append(r["a3"]["cost"] / min(refs))
    m = med(ratios)
    t.append({"target": "C3 within 1 % of the better of C1 and Ipopt's (median of C3 / min(C1, C_ipopt))",
              "value": f"median ratio {fmt(m, '.4f')} over {len(ratios)}", "met": m is not None and m <= COST_TARGET})
    feas3 = [r["a3"] for r in rows if r["a3"]["feasible"] and r["a3"].get("ad_mean") is not None]
    s = share([x["ad_mean"] <= AD_TARGET for x in feas3])
    t.append({"target": "Ad3 mean <= 0.8 m on >= 95 % (feasible approach-3 answers)",
              "value": f"{fmt(None if s is None else 100 * s, '.1f')} % of {len(feas3)}",
              "met": s is not None and s >= SHARE_TARGET})
    mt = per["a3"]["median_time_s"]
    t.append({"target": "approach 3 median time <= 20 ms (feasible answers)",
              "value": f"{fmt(None if mt is None else 1e3 * mt, '.3f')} ms", "met": mt is not None and mt <= TIME_TARGET})
    return t


SETS = {"monte_carlo": ("Monte Carlo", ""), "adversarial": ("adversarial", " --adversarial"), "hard": ("hard", " --hard")}


def text_report(rows, per, tg, seeds, settings, scenario_set="monte_carlo"):
    name, flag = SETS[scenario_set]
    out = []
    out.append(f"The paper's three approaches (issue 11), {name} seeds {seeds[0]}..{seeds[-1]} "
               f"({len(seeds)} scenarios of `trajgen bench problems/ascent_n30.json{flag}`), {settings}")
    out.append("feasible = `trajgen check` verdict; costs: Eq. 3 with Table 5 weights by LGL quadrature "
               "(approach 2: its points' states carried onto the LGL nodes by PCHIP)")
    out.append("refuted = claimed feasible, not confirmed by the checker; enters = feasible answers whose path, "
               "flown by the checker, goes inside a body")
    out.append("")
    out.append(f"{'approach':38} {'files':>5} {'claimed':>7} {'checked':>7} {'refuted':>7} {'enters':>6} {'med C':>10} "
               f"{'med Ct ms':>10} {'p90 Ct ms':>10} {'med It':>7} {'med Ad':>7} {'max Ad':>7}")
    for a in APPROACHES:
        p = per[a]
        out.append(f"{LABEL[a]:38} {p['present']:5d} {p['claimed_feasible']:7d} {p['checker_feasible']:7d} "
                   f"{p['refuted']:7d} {p['flown_enters']:6d} {fmt(p['median_cost']):>10} {fmt(None if p['median_time_s'] is None else 1e3 * p['median_time_s'], '.3f'):>10} "
                   f"{fmt(None if p['p90_time_s'] is None else 1e3 * p['p90_time_s'], '.3f'):>10} "
                   f"{fmt(p['median_iterations'], '.0f'):>7} {fmt(p['median_ad_mean'], '.3f'):>7} {fmt(p['max_ad_mean'], '.3f'):>7}")
    out.append("")
    out.append("targets (issue 11):")
    for t in tg:
        out.append(f"  [{'met' if t['met'] else 'unmet'}] {t['target']}: {t['value']}")
        if t.get("detail"):
            out.append(f"        ({t['detail']})")
    out.append("")
    out.append("per scenario (C: Eq. 3 cost, Ct: solve time ms, It: iterations, Ad: mean deviation m; "
               "* = not feasible by the checker, - = no file)")
    head = f"{'seed':>5} | {'C1':>9} {'C2':>9} {'C3':>9} {'Cic':>9} {'Ciw':>9} | {'Ct1':>8} {'Ct2':>8} {'Ct3':>8} " \
           f"{'Ctic':>8} {'Ctiw':>8} | {'It1':>4} {'It3':>4} {'Itic':>4} {'Itiw':>4} | {'Ad1':>6} {'Ad2':>6} {'Ad3':>6}"
    out.append(head)

    def cell(r, key, spec, width, scale=1.0):
        if not r["present"]:
            return f"{'-':>{width}}"
        v = r.get(key)
        txt = "?" if v is None else format(v * scale, spec)
        return f"{txt + ('' if r['feasible'] else '*'):>{width}}"

    for row in rows:
        line = f"{row['seed']:>5} | " + " ".join(cell(row[a], "cost", ".5g", 9) for a in APPROACHES) + " | "
        line += " ".join(cell(row[a], "time", ".2f", 8, 1e3) for a in APPROACHES) + " | "
        line += " ".join(cell(row[a], "iterations", ".0f", 4) for a in ("a1", "a3", "ipopt_cold", "ipopt_warm")) + " | "
        line += " ".join(cell(row[a], "ad_mean", ".3f", 6) for a in ("a1", "a2", "a3"))
        out.append(line)
    return "\n".join(out) + "\n"


# ---------------------------------------------------------------- SVG by hand

def svg_doc(width, height, body, title):
    return (f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
            f'viewBox="0 0 {width} {height}" font-family="sans-serif" font-size="11">\n'
            f'<rect width="{width}" height="{height}" fill="white"/>\n'
            f'<text x="{width / 2}" y="16" text-anchor="middle" font-size="13">{title}</text>\n' + body + "</svg>\n")


def nice_ticks(lo, hi, n=5):
    span = hi - lo if hi > lo else 1.0
    step = 10 ** math.floor(math.log10(span / n))
    for m in (1, 2, 5, 10):
        if span / (m * step) <= n:
            step *= m
            break
    t = math.ceil(lo / step) * step
    ticks = []
    while t <= hi + 1e-12 * span:
        ticks.append(t)
        t += step
    return ticks


def scatter_chart(series, seeds, title, ylabel, log, hline=None):
    """series: {approach: [value or None per seed]}; markers per scenario."""
    W, H, L, R, T, B = 760, 360, 70, 150, 30, 45
    vals = [v for s in series.values() for v in s if v is not None and (v > 0 or not log)]
    if not vals:
        return svg_doc(W, H, f'<text x="{W / 2}" y="{H / 2}" text-anchor="middle">no data</text>\n', title)
    lo, hi = min(vals), max(vals)
    if hline is not None:
        lo, hi = min(lo, hline), max(hi, hline)
    if log:
        lo, hi = math.floor(math.log10(lo)), math.ceil(math.log10(hi))
        if hi == lo:
            hi += 1
    else:
        lo, hi = min(0.0, lo), hi * 1.05 if hi > 0 else 1.0

    def y_of(v):
        u = math.log10(v) if log else v
        return T + (H - T - B) * (1 - (u - lo) / (hi - lo))

    def x_of(k):
        return L + (W - L - R) * ((k + 0.5) / max(1, len(seeds)))

    body = [f'<line x1="{L}" y1="{H - B}" x2="{W - R}" y2="{H - B}" stroke="black"/>',
            f'<line x1="{L}" y1="{T}" x2="{L}" y2="{H - B}" stroke="black"/>']
    ticks = range(int(lo), int(hi) + 1) if log else nice_ticks(lo, hi)
    for t in ticks:
        v = 10 ** t if log else t
        y = y_of(v)
        body.append(f'<line x1="{L}" y1="{y:.1f}" x2="{W - R}" y2="{y:.1f}" stroke="#ddd"/>')
        label = f"1e{t}" if log else format(t, ".3g")
        body.append(f'<text x="{L - 5}" y="{y + 4:.1f}" text-anchor="end">{label}</text>')
    step = max(1, len(seeds) // 10)
    for k, s in enumerate(seeds):
        if k % step == 0:
            body.append(f'<text x="{x_of(k):.1f}" y="{H - B + 14}" text-anchor="middle">{s}</text>')
    body.append(f'<text x="{(L + W - R) / 2}" y="{H - 8}" text-anchor="middle">scenario (seed)</text>')
    body.append(f'<text x="14" y="{(T + H - B) / 2}" text-anchor="middle" '
                f'transform="rotate(-90 14 {(T + H - B) / 2})">{ylabel}</text>')
    if hline is not None:
        y = y_of(hline)
        body.append(f'<line x1="{L}" y1="{y:.1f}" x2="{W - R}" y2="{y:.1f}" stroke="black" stroke-dasharray="4 3"/>')
        body.append(f'<text x="{W - R + 6}" y="{y + 4:.1f}">target {hline:g}</text>')
    for n, (a, vs) in enumerate(series.items()):
        for k, v in enumerate(vs):
            if v is None or (log and v <= 0):
                continue
            body.append(f'<circle cx="{x_of(k):.1f}" cy="{y_of(v):.1f}" r="2.6" fill="{COLOUR[a]}"/>')
        ly = T + 14 + 16 * n
        body.append(f'<circle cx="{W - R + 12}" cy="{ly - 4}" r="4" fill="{COLOUR[a]}"/>')
        body.append(f'<text x="{W - R + 20}" y="{ly}">{SHORT[a]}</text>')
    return svg_doc(W, H, "\n".join(body) + "\n", title)


def path_chart(example, scenario, view, title):
    """Top (x, y) or side (x, z) view of every approach's path in one scenario."""
    W, H, L, R, T, B = 760, 380, 60, 170, 30, 40
    ia, ib = (0, 1) if view == "top" else (0, 2)
    pts = [p for a in APPROACHES for p in example[a].get("path", []) if example[a]["present"]]
    obstacles = (scenario or {}).get("obstacles", [])
    xs = [p[ia] for p in pts] + [o["center"][ia] + s * o["semi_axes"][ia] for o in obstacles for s in (-1, 1)]
    ys = [p[ib] for p in pts] + [o["center"][ib] + s * o["semi_axes"][ib] for o in obstacles for s in (-1, 1)]
    if not xs:
        return svg_doc(W, H, f'<text x="{W / 2}" y="{H / 2}" text-anchor="middle">no paths</text>\n', title)
    x0, x1, y0, y1 = min(xs), max(xs), min(ys), max(ys)
    scale = min((W - L - R) / max(1e-9, x1 - x0), (H - T - B) / max(1e-9, y1 - y0))

    def px(x):
        return L + (x - x0) * scale

    def py(y):
        return H - B - (y - y0) * scale

    body = []
    for t in nice_ticks(x0, x1):
        body.append(f'<line x1="{px(t):.1f}" y1="{H - B}" x2="{px(t):.1f}" y2="{H - B + 4}" stroke="black"/>')
        body.append(f'<text x="{px(t):.1f}" y="{H - B + 15}" text-anchor="middle">{t:.3g}</text>')
    for t in nice_ticks(y0, y1):
        body.append(f'<line x1="{L - 4}" y1="{py(t):.1f}" x2="{L}" y2="{py(t):.1f}" stroke="black"/>')
        body.append(f'<text x="{L - 6}" y="{py(t) + 4:.1f}" text-anchor="end">{t:.3g}</text>')
    body.append(f'<line x1="{L}" y1="{H - B}" x2="{px(x1):.1f}" y2="{H - B}" stroke="black"/>')
    body.append(f'<line x1="{L}" y1="{py(y1):.1f}" x2="{L}" y2="{H - B}" stroke="black"/>')
    for o in obstacles:
        dash = ' stroke-dasharray="3 2"' if "velocity" in o else ""
        body.append(f'<ellipse cx="{px(o["center"][ia]):.1f}" cy="{py(o["center"][ib]):.1f}" '
                    f'rx="{o["semi_axes"][ia] * scale:.1f}" ry="{o["semi_axes"][ib] * scale:.1f}" '
                    f'fill="#eee" stroke="#888"{dash}/>')
    for n, a in enumerate(APPROACHES):
        path = example[a].get("path", [])
        if len(path) >= 2:
            d = " ".join(f"{px(p[ia]):.1f},{py(p[ib]):.1f}" for p in path)
            body.append(f'<polyline points="{d}" fill="none" stroke="{COLOUR[a]}" stroke-width="1.6"/>')
        ly = T + 14 + 16 * n
        body.append(f'<line x1="{W - R + 6}" y1="{ly - 4}" x2="{W - R + 22}" y2="{ly - 4}" stroke="{COLOUR[a]}" stroke-width="2"/>')
        status = "" if example[a]["feasible"] else (" (no file)" if not example[a]["present"] else " (infeasible)")
        body.append(f'<text x="{W - R + 26}" y="{ly}">{SHORT[a]}{status}</text>')
    body.append(f'<text x="{(L + W - R) / 2}" y="{H - 8}" text-anchor="middle">x [m]</text>')
    body.append(f'<text x="14" y="{(T + H - B) / 2}" text-anchor="middle" transform="rotate(-90 14 {(T + H - B) / 2})">'
                f'{"y" if view == "top" else "z"} [m]</text>')
    body.append(f'<text x="{W - R + 6}" y="{H - B - 16}">obstacles at t = 0</text>')
    body.append(f'<text x="{W - R + 6}" y="{H - B - 2}">(dashed: moving)</text>')
    return svg_doc(W, H, "\n".join(body) + "\n", title)


def write_svgs(work, rows, seeds, svg_dir):
    os.makedirs(svg_dir, exist_ok=True)

    def series(key, names, scale=1.0):
        return {a: [(r[a].get(key) * scale if r[a]["feasible"] and r[a].get(key) is not None else None) for r in rows]
                for a in names}

    files = {
        "ocp_compare_costs.svg": scatter_chart(series("cost", APPROACHES), seeds,
                                               "Eq. 3 cost per scenario (feasible answers)", "cost", True),
        "ocp_compare_times.svg": scatter_chart(series("time", APPROACHES, 1e3), seeds,
                                               "solve time per scenario (feasible answers)", "time [ms]", True,
                                               hline=TIME_TARGET * 1e3),
        "ocp_compare_ad.svg": scatter_chart(series("ad_mean", ["a1", "a2", "a3"]), seeds,
                                            "flyability: mean deviation Ad per scenario", "Ad [m]", False,
                                            hline=AD_TARGET),
    }
    # The example: the first scenario every approach solved, else the first one.
    example = next((r for r in rows if all(r[a]["feasible"] for a in APPROACHES)), rows[0] if rows else None)
    if example is not None:
        scen = read_json(os.path.join(work, "scenarios", f"seed_{example['seed']}.json"))
        for view in ("top", "side"):
            files[f"ocp_compare_paths_{view}.svg"] = path_chart(
                example, scen, view, f"seed {example['seed']}: paths, {view} view")
    for name, text in files.items():
        tmp = os.path.join(svg_dir, "." + name + ".tmp")
        with open(tmp, "w") as f:
            f.write(text)
        os.replace(tmp, os.path.join(svg_dir, name))
    return sorted(files)


def write_atomically(path, text):
    tmp = os.path.join(os.path.dirname(path) or ".", "." + os.path.basename(path) + ".tmp")
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("work")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--count", type=int, default=100)
    ap.add_argument("--txt")
    ap.add_argument("--json")
    ap.add_argument("--svg-dir")
    ap.add_argument("--settings", default="")
    ap.add_argument("--set", choices=sorted(SETS), default="monte_carlo", help="the scenarios' draw (title only)")
    a = ap.parse_args(argv)
    if a.count < 1:
        ap.error("--count must be at least 1")
    if not os.path.isdir(a.work):
        ap.error(f"{a.work}: not a folder")
    seeds = list(range(a.seed, a.seed + a.count))
    rows, per, tg = summarise(a.work, seeds)
    text = text_report(rows, per, tg, seeds, a.settings, a.set)
    sys.stdout.write(text)
    if a.txt:
        write_atomically(a.txt, text)
    if a.json:
        clean = [{"seed": r["seed"], **{k: {kk: vv for kk, vv in r[k].items() if kk != "path"} for k in APPROACHES}}
                 for r in rows]
        write_atomically(a.json, json.dumps({"seeds": [seeds[0], seeds[-1]], "count": len(seeds), "set": a.set,
                                             "settings": a.settings, "approaches": LABEL, "summary": per,
                                             "targets": tg, "scenarios": clean}, indent=1) + "\n")
    if a.svg_dir:
        write_svgs(a.work, rows, seeds, a.svg_dir)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

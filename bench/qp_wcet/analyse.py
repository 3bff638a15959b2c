#!/usr/bin/env python3
"""Instructions per phase of tg_qp_solve from a marker trace (bench_marks.h).

  analyse.py callgrind CALLGRIND.OUT RESULTS.txt [--json OUT.json] [--title T]
  analyse.py qemu PLUGIN_LOG MARKS RESULTS.txt [--json OUT.json] [--title T]

CALLGRIND.OUT: callgrind --dump-before='bench_mark_*' --combine-dumps=yes; each
part's summary is the instructions since the previous marker. PLUGIN_LOG:
insn_count_plugin's `mark INDEX COUNT` lines (cumulative); MARKS: the marker
names by index, comma separated (names not starting with bench_mark_ are
function entries that are only counted as calls inside the current interval).
RESULTS.txt: the driver's `result INDEX STATUS ITERATIONS OBJECTIVE` lines.

A solve is begin, [scaled, iter x (iterations + 1), unscale,] end:
  setup    = begin..first iter  (data check, Ruiz scaling, initial point)
  pass i   = iter i..iter i+1   (residuals and stopping tests, then one Newton
                                 step: factorisation(s), two solves, step)
  final    = last iter..end     (residuals and tests of the last pass, unscaling)
so a solve of k iterations is exactly setup + pass_0 + ... + pass_{k-1} + final."""
import json
import re
import statistics
import sys

CALLEES = ("factor", "ldl_solve", "kkt_multiply", "kkt_solve")


def parse_callgrind(path):
    """[(marker, instructions, {callee: (calls, inclusive)})] per part."""
    events, names, cur = [], {}, None
    callee = None
    expect_cost = False
    with open(path) as f:
        for line in f:
            if line.startswith("desc: Trigger:"):
                m = re.search(r"--dump-before=(\S+)", line)
                cur = {"mark": m.group(1) if m else "exit", "ir": 0, "calls": {}}
                events.append(cur)
                continue
            if cur is None:
                continue
            if line.startswith("summary:"):
                cur["ir"] = int(line.split()[1])
            elif line.startswith("cfn="):
                m = re.match(r"cfn=\((\d+)\)(?: (.*))?", line.strip())
                if m.group(2):
                    names[m.group(1)] = m.group(2)
                callee = names.get(m.group(1), "?")
            elif line.startswith("calls="):
                n = int(line.split("=")[1].split()[0])
                expect_cost = n if n > 0 else None
            elif expect_cost:
                cost = int(line.split()[-1])
                if callee in CALLEES:
                    c, incl = cur["calls"].get(callee, (0, 0))
                    cur["calls"][callee] = (c + expect_cost, incl + cost)
                expect_cost = None
    return events


def parse_qemu(path, marks):
    names = marks.split(",")
    events, last, cur = [], None, None
    with open(path) as f:
        for line in f:
            w = line.split()
            if not w or w[0] != "mark":
                continue
            name, count = names[int(w[1])], int(w[2])
            if not name.startswith("bench_mark_"):
                if cur is not None:
                    c, _ = cur["calls"].get(name, (0, 0))
                    cur["calls"][name] = (c + 1, 0)
                continue
            # the interval that ends at this marker; calls seen so far belong to it
            ev = {"mark": name, "ir": count - last if last is not None else count,
                  "calls": cur["calls"] if cur else {}}
            events.append(ev)
            last = count
            cur = {"calls": {}}
    return events


def solves_of(events):
    solves, cur = [], None
    for ev in events:
        m = ev["mark"]
        if m == "bench_mark_begin":
            cur = []
        elif cur is not None:
            cur.append(ev)
            if m == "bench_mark_end":
                solves.append(cur)
                cur = None
    return solves


def analyse(events, results):
    out = []
    for k, evs in enumerate(solves_of(events)):
        total = sum(e["ir"] for e in evs)
        s = {"index": k, "total": total}
        if k < len(results):
            s["status"], s["iterations"] = results[k]
        marks = [e["mark"] for e in evs]
        if "bench_mark_iter" in marks:
            iters = [e for e in evs if e["mark"] == "bench_mark_iter"]
            scaled = next(e for e in evs if e["mark"] == "bench_mark_scaled")
            final = sum(e["ir"] for e in evs if e["mark"] in ("bench_mark_unscale", "bench_mark_end"))
            s["scaling"] = scaled["ir"]
            s["initial_point"] = iters[0]["ir"]
            s["setup"] = scaled["ir"] + iters[0]["ir"]
            s["passes"] = [e["ir"] for e in iters[1:]]
            s["pass_calls"] = [{c: e["calls"].get(c, (0, 0))[0] for c in CALLEES} for e in iters[1:]]
            s["final"] = final
            s["unscale"] = next(e for e in evs if e["mark"] == "bench_mark_end")["ir"]
            assert s["setup"] + sum(s["passes"]) + s["final"] == total
            if "iterations" in s and s["iterations"] != len(s["passes"]):
                raise SystemExit(f"solve {k}: {len(s['passes'])} passes but {s['iterations']} iterations")
        out.append(s)
    return out


def summary(solves):
    r = {"solves": len(solves), "total_max": max(s["total"] for s in solves),
         "total_median": statistics.median(s["total"] for s in solves),
         "total_min": min(s["total"] for s in solves),
         "iterations_median": statistics.median(s["iterations"] for s in solves),
         "iterations_max": max(s["iterations"] for s in solves)}
    if "passes" in solves[0]:
        passes = [p for s in solves for p in s["passes"]]
        r.update({"passes": len(passes), "pass_max": max(passes), "pass_median": statistics.median(passes),
                  "pass_min": min(passes),
                  "setup_max": max(s["setup"] for s in solves), "setup_min": min(s["setup"] for s in solves),
                  "scaling_max": max(s["scaling"] for s in solves), "scaling_min": min(s["scaling"] for s in solves),
                  "initial_point_max": max(s["initial_point"] for s in solves),
                  "initial_point_min": min(s["initial_point"] for s in solves),
                  "final_max": max(s["final"] for s in solves), "final_min": min(s["final"] for s in solves),
                  "unscale_max": max(s["unscale"] for s in solves)})
        r["overhead_max"] = max(s["setup"] + s["final"] for s in solves)
        # the variation of a pass by what it called (factorisations, solves, KKT products)
        groups = {}
        for s in solves:
            for p, c in zip(s["passes"], s["pass_calls"]):
                key = ",".join(f"{n}={c[n]}" for n in CALLEES if n in c)
                g = groups.setdefault(key, [])
                g.append(p)
        r["pass_by_calls"] = {k: {"count": len(v), "min": min(v), "max": max(v)} for k, v in sorted(groups.items())}
    return r


def per_call(events):
    """Inclusive instructions per call of the callees (callgrind only): min, max."""
    r = {}
    for ev in events:
        for name, (c, incl) in ev["calls"].items():
            if c == 1 and incl:
                lo, hi = r.get(name, (incl, incl))
                r[name] = (min(lo, incl), max(hi, incl))
    return r


def main():
    args = sys.argv[1:]
    js = title = None
    if "--json" in args:
        i = args.index("--json"); js = args[i + 1]; del args[i:i + 2]
    if "--title" in args:
        i = args.index("--title"); title = args[i + 1]; del args[i:i + 2]
    if args[0] == "callgrind":
        events, res_path = parse_callgrind(args[1]), args[2]
    else:
        events, res_path = parse_qemu(args[1], args[2]), args[3]
    results = []
    with open(res_path) as f:
        for line in f:
            w = line.split()
            if w and w[0] == "result":
                results.append((int(w[2]), int(w[3])))
    solves = analyse(events, results)
    if len(solves) != len(results):
        raise SystemExit(f"{len(solves)} solves in the trace, {len(results)} results")
    r = summary(solves)
    calls = per_call(events)
    if calls:
        r["per_call"] = {k: {"min": v[0], "max": v[1]} for k, v in calls.items()}
    if title:
        print(f"== {title}")
    print(f"solves {r['solves']}, IPM iterations median {r['iterations_median']} max {r['iterations_max']}")
    print(f"instructions per solve: median {r['total_median']:.0f}, max {r['total_max']}, min {r['total_min']}")
    if "pass_max" in r:
        print(f"per IPM iteration ({r['passes']} iterations): max {r['pass_max']}, median {r['pass_median']:.0f}, "
              f"min {r['pass_min']} (spread {100.0 * (r['pass_max'] - r['pass_min']) / r['pass_max']:.2f} %)")
        print(f"setup (check + Ruiz scaling + initial point): max {r['setup_max']} "
              f"(scaling {r['scaling_min']}..{r['scaling_max']}, initial point {r['initial_point_min']}..{r['initial_point_max']})")
        print(f"final (last residual/test pass + unscaling): max {r['final_max']} (unscaling {r['unscale_max']})")
        print(f"overhead per solve (setup + final): max {r['overhead_max']}")
        for k, v in r["pass_by_calls"].items():
            print(f"  iterations calling {k}: {v['count']}, {v['min']}..{v['max']}")
    for k, v in r.get("per_call", {}).items():
        print(f"  one call of {k}: {v['min']}..{v['max']} (inclusive)")
    if js:
        with open(js, "w") as f:
            json.dump({"summary": r, "solves": solves}, f, indent=1)


if __name__ == "__main__":
    main()

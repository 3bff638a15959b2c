#!/usr/bin/env python3
"""The runtime workspace in closed form for the ascent family of specs
(docs/qp_solver.md, "Issue 12, item 2 (runtime)"), checked against the
generated reports:  runtime_workspace_formula.py DIR  (DIR/*/report.json, e.g.
generated; specs with 0 point or segment slots have another factor pattern
and are skipped)."""
import glob
import json
import sys


def r8(x):
    return (x + 7) // 8 * 8


def qp_bytes(n, p, m, l_nnz, h_nnz, f):
    d = n + p + m
    return r8(8 * (n + p + 2 * m) + 24 + 8 * m + 8 * l_nnz + 8 * f + 8 * m + 8 * d + 8 * max(3 * d, h_nnz + 2 * f)
              + 8 * m + 16 + (1 if m <= 256 else 2 if m <= 65536 else 4) * m + d)  # four ints, active rows


def runtime(N, C, K, Ks):
    n, p, m = 8 * N + 1, N, N * K + (N + 1) * Ks + 21 * N + 9
    P, A, G = 14 * N - 2, 10 * N - 5, 127 * N - 27 + 5 * N * K + (9 * N + 1) * Ks
    L, H, F = 83 * N - 63, 89 * N - 60, 9 * N + 1
    qp = qp_bytes(n, p, m, L, H, F)
    data = 8 * (P + n + A + p + G + m)
    rest = r8(64 + 144 * (N + 2) + 88 + 16 * N + 4 * N * K + 4 * (N + 1) * Ks) + 57 * C
    rest = (rest + 3) // 4 * 4 + 12
    return r8(qp + data + rest), {"n": n, "p": p, "m": m, "P_nnz": P, "A_nnz": A, "G_nnz": G, "l_nnz": L,
                                  "kkt_nnz": H, "workspace_bytes": qp}


bad = 0
for path in sorted(glob.glob(sys.argv[1] + "/*/report.json")):
    r = json.load(open(path))
    if r["obstacle_slots"] == 0 or r["segment_slots"] == 0:
        print(f"{r['name']}: skipped (no slots of one kind: another pattern)")
        continue
    total, parts = runtime(r["points"], r["obstacle_capacity"], r["obstacle_slots"], r["segment_slots"])
    diff = {k: (v, r[k]) for k, v in parts.items() if v != r[k]}
    ok = total == r["runtime_workspace_bytes"] and not diff
    bad |= not ok
    print(f"{r['name']}: N {r['points']} K {r['obstacle_slots']} K_s {r['segment_slots']} C {r['obstacle_capacity']}: "
          f"formula {total}, report {r['runtime_workspace_bytes']} {'ok' if ok else 'MISMATCH ' + str(diff)}")
sys.exit(1 if bad else 0)

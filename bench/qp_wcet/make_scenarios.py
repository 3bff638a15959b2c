#!/usr/bin/env python3
"""Writes COUNT seeded scenarios (1-6 ellipsoidal obstacles, some moving) like
problems/scenarios/*.json into DIR, to record more SCP subproblems for the
worst-case instruction benchmark.  Usage: make_scenarios.py DIR COUNT [SEED [OBSTACLES]]
(OBSTACLES: that many in every scenario instead of 1-6, files full_NN.json)."""
import json
import math
import random
import sys

out, count = sys.argv[1], int(sys.argv[2])
rng = random.Random(int(sys.argv[3]) if len(sys.argv) > 3 else 12)
fixed = int(sys.argv[4]) if len(sys.argv) > 4 else 0
for k in range(count):
    obstacles = []
    for _ in range(fixed if fixed else rng.randint(1, 6)):
        o = {"center": [round(rng.uniform(20, 80), 2), round(rng.uniform(-12, 12), 2), 10],
             "semi_axes": [round(rng.uniform(3, 9), 2), round(rng.uniform(3, 9), 2), round(rng.uniform(6, 14), 2)],
             "exponents": [rng.choice([2, 4, 8])] * 2 + [2]}
        if rng.random() < 0.3:
            o["velocity"] = {"speed": round(rng.uniform(0.5, 4), 2), "heading": round(rng.uniform(-math.pi, math.pi), 4),
                             "path_angle": 0}
        obstacles.append(o)
    scenario = {"start": {"x": 0, "y": 0, "z": 10, "v": 8, "gamma": 0, "psi": 0},
                "goal": {"x": 100, "y": 0, "z": 10}, "reference": {"y": 0, "z": 10}, "obstacles": obstacles}
    with open(f"{out}/{'full' if fixed else 'random'}_{k:02d}.json", "w") as f:
        json.dump(scenario, f, indent=1)

#!/usr/bin/env python3
"""Writes scenario files (formats.md) as a C header for tests/m7/solve_driver.c
(-DTG_SCENARIOS_HEADER): TG_SCENARIO_COUNT, TG_SCENARIO_MAX_OBSTACLES and
tg_bench_scenario(k, sc, obstacles), which fills scenario k; moving obstacles'
velocities come from speed, heading and path angle through
tg_obstacle_velocity, as a flight caller gets them. Numbers are written with
repr (the shortest text that reads back to the same double).

  scenarios_to_c.py OUT.h SCENARIO.json ..."""
import json
import sys


def num(x):
    return repr(float(x))


def main():
    out, files = sys.argv[1], sys.argv[2:]
    if not files:
        sys.exit("scenarios_to_c.py: no scenario files")
    scenarios = [json.load(open(f)) for f in files]
    most = max(1, max(len(s.get("obstacles", [])) for s in scenarios))
    lines = ["/* Written by bench/cortex_m7/scenarios_to_c.py from:"]
    lines += [f" *   {f}" for f in files]
    lines += [" */", "#include <string.h>", "",
              f"#define TG_SCENARIO_COUNT {len(scenarios)}", f"#define TG_SCENARIO_MAX_OBSTACLES {most}", "",
              "static void tg_bench_scenario(int k, tg_scenario *sc, tg_obstacle *obstacles) {",
              "  memset(sc, 0, sizeof *sc);",
              "  memset(obstacles, 0, TG_SCENARIO_MAX_OBSTACLES * sizeof obstacles[0]);",
              "  switch (k) {"]
    for k, s in enumerate(scenarios):
        st, g, r = s["start"], s["goal"], s["reference"]
        lines.append(f"    case {k}: {{ /* {files[k]} */")
        start = [st["x"], st["y"], st["z"], st["v"], st["gamma"], st["psi"]]
        for i, v in enumerate(start):
            lines.append(f"      sc->start[{i}] = {num(v)};")
        for i, key in enumerate("xyz"):
            lines.append(f"      sc->goal[{i}] = {num(g[key])};")
        lines.append(f"      sc->reference[0] = {num(r['y'])};")
        lines.append(f"      sc->reference[1] = {num(r['z'])};")
        obs = s.get("obstacles", [])
        for j, o in enumerate(obs):
            for i in range(3):
                lines.append(f"      obstacles[{j}].center[{i}] = {num(o['center'][i])};")
                lines.append(f"      obstacles[{j}].semi_axes[{i}] = {num(o['semi_axes'][i])};")
                lines.append(f"      obstacles[{j}].exponents[{i}] = {num(o['exponents'][i])};")
            vel = o.get("velocity")
            if vel:
                lines.append(f"      tg_obstacle_velocity({num(vel['speed'])}, {num(vel['heading'])}, "
                             f"{num(vel.get('path_angle', 0))}, obstacles[{j}].velocity);")
        lines.append(f"      sc->n_obstacles = {len(obs)};")
        lines.append("      break;")
        lines.append("    }")
    lines += ["    default: break;", "  }", "  sc->obstacles = obstacles;", "}", ""]
    with open(out, "w") as f:
        f.write("\n".join(lines))


main()

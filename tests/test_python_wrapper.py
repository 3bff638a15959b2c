#!/usr/bin/env python3
"""python/trajgen.py end to end (issue 10, item 5).

    python3 tests/test_python_wrapper.py TRAJGEN SOURCE_DIR

Builds the runtime of problems/ascent_n30.json through `trajgen library`,
solves problems/scenarios/example.json through the ctypes binding and checks
that the dict is what `trajgen solve` writes (same fields; same status,
counts and every number to the bit), that `trajgen check` accepts it written
as a trajectory file, and that bad input raises the error naming the field
the CLI names. Standard library only; a private cache folder. Exit 0 pass,
1 fail (77, skip, comes from the ctest wrapper when python3 is absent).
"""
import ctypes
import json
import os
import shutil
import subprocess
import sys
import tempfile

TRAJGEN, SOURCE = sys.argv[1], sys.argv[2]
sys.dont_write_bytecode = True  # nothing written into the source tree
sys.path.insert(0, os.path.join(SOURCE, "python"))
import trajgen  # noqa: E402

SPEC = os.path.join(SOURCE, "problems", "ascent_n30.json")
SCENARIO = os.path.join(SOURCE, "problems", "scenarios", "example.json")
WORK = tempfile.mkdtemp(prefix="trajgen-python-test-")
os.environ["TRAJGEN_CACHE_DIR"] = os.path.join(WORK, "cache")

failures = []


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        failures.append(what)


def run(*args):
    return subprocess.run([TRAJGEN, *args], capture_output=True, text=True, stdin=subprocess.DEVNULL)


def load(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def same_bits(a, b):
    if isinstance(a, float) or isinstance(b, float):
        return isinstance(a, (int, float)) and isinstance(b, (int, float)) and float(a).hex() == float(b).hex()
    return a == b


def compare_with_cli(py, cli, label):
    """Every field but solve_time_s (a wall time) equal, numbers to the bit."""
    check(sorted(py) == sorted(cli), f"{label}: same fields {sorted(py)}")
    check(py["status"] == cli["status"], f"{label}: same status ({py['status']}, {cli['status']})")
    for key in ("iterations", "qp_iterations", "cost", "max_violation"):
        check(same_bits(py[key], cli[key]), f"{label}: same {key} ({py[key]!r}, {cli[key]!r})")
    check(len(py["points"]) == len(cli["points"]) == 32, f"{label}: 32 points")
    differing = [(i, k) for i, (p, c) in enumerate(zip(py["points"], cli["points"]))
                 for k in trajgen.POINT_FIELDS if sorted(p) != sorted(c) or not same_bits(p[k], c[k])]
    check(not differing, f"{label}: every point field the same bits (differ: {differing[:5]})")
    check(isinstance(py["solve_time_s"], float) and py["solve_time_s"] > 0, f"{label}: solve_time_s > 0")


def expect_error(solver, scenario, cls, field, words, cli=True, **settings):
    """solve() raises cls naming field (and words); the CLI names the same field."""
    try:
        solver.solve(scenario, **settings)
        check(False, f"{field}: expected {cls.__name__}, got a trajectory")
        return
    except trajgen.TrajgenError as e:
        check(isinstance(e, cls) and e.field == field and words in str(e),
              f"{field}: {type(e).__name__}: {e}")
    if cli:
        path = os.path.join(WORK, "bad.json")
        with open(path, "w", encoding="utf-8") as f:
            json.dump(scenario, f)
        r = run("solve", SPEC, path)
        check(r.returncode == 2 and f": {field}:" in r.stderr,
              f"{field}: trajgen solve also refuses it naming the field (exit {r.returncode}: {r.stderr.strip()})")


def main():
    scenario = load(SCENARIO)

    # The library, through trajgen.
    r = run("library", SPEC, "--json")
    check(r.returncode == 0, f"trajgen library --json exits 0 ({r.stderr.strip()})")
    info = json.loads(r.stdout)
    check(info["name"] == "ascent_n30" and info["points"] == 30 and os.path.isfile(info["library"]),
          f"trajgen library --json: {info}")
    copy = os.path.join(WORK, "libascent_n30.so")
    r = run("library", SPEC, "-o", copy)
    with open(copy, "rb") as a, open(info["library"], "rb") as b:
        check(r.returncode == 0 and r.stdout.strip() == copy and a.read() == b.read(),
              "trajgen library -o FILE copies the cached library and prints FILE")

    r = run("library")
    check(r.returncode == 2 and "expected SPEC" in r.stderr, f"trajgen library without SPEC: exit 2 ({r.stderr.strip()})")
    bad_spec = os.path.join(WORK, "bad_spec.json")
    with open(SPEC, encoding="utf-8") as f:
        spec = json.load(f)
    spec["vehicle"]["mass"] = -1
    with open(bad_spec, "w", encoding="utf-8") as f:
        json.dump(spec, f)
    try:
        trajgen.Solver(bad_spec, trajgen=TRAJGEN)
        check(False, "a bad spec is refused")
    except trajgen.SpecError as e:
        check(e.field == "vehicle.mass" and e.reason.startswith("must be > 0"),
              f"a bad spec is refused naming the field: SpecError: {e}")

    solver = trajgen.Solver(SPEC, trajgen=TRAJGEN)
    check(solver.library_path == info["library"] and solver.workspace_bytes == info["workspace_bytes"],
          f"Solver loads {solver.library_path}, workspace {solver.workspace_bytes} B")
    check(solver.default_settings()["cost_passes"] == 8, "default cost_passes 8, as the CLI's")

    # The example scenario: Python against trajgen solve, then trajgen check.
    py = solver.solve(scenario)
    cli_path = os.path.join(WORK, "cli.json")
    r = run("solve", SPEC, SCENARIO, "-o", cli_path)
    check(r.returncode == 0, f"trajgen solve exits 0 ({r.stderr.strip()})")
    compare_with_cli(py, load(cli_path), "example")
    check(py["status"] == "feasible", "example: feasible")
    py_path = os.path.join(WORK, "python.json")
    trajgen.write_trajectory(py, py_path)
    check(load(py_path) == py, "write_trajectory writes the dict")
    r = run("check", SPEC, SCENARIO, py_path)
    check(r.returncode == 0 and "verdict: FEASIBLE" in r.stdout,
          f"trajgen check accepts the Python trajectory (exit {r.returncode})")

    # A setting, both ways.
    py0 = solver.solve(scenario, cost_passes=0)
    r = run("solve", SPEC, SCENARIO, "-o", cli_path, "--cost-passes", "0")
    compare_with_cli(py0, load(cli_path), "cost_passes=0")
    check(py0["cost"] >= py["cost"], "cost_passes=0 costs no less than the default")

    # Bad input: the field the CLI names, and why.
    def edited(change):
        s = json.loads(json.dumps(scenario))
        change(s)
        return s

    expect_error(solver, edited(lambda s: s["start"].update(v=13)), trajgen.ScenarioError, "start.v",
                 "outside the spec's state_bounds.v [8, 12]")
    expect_error(solver, edited(lambda s: s["obstacles"][1].update(centre=s["obstacles"][1].pop("center"))),
                 trajgen.ScenarioError, "obstacles[1].centre", 'unknown field (did you mean "center"?)')
    expect_error(solver, edited(lambda s: s["goal"].pop("z")), trajgen.ScenarioError, "goal.z",
                 "missing (required field)")
    expect_error(solver, edited(lambda s: s["obstacles"][0]["semi_axes"].__setitem__(1, -2)),
                 trajgen.ScenarioError, "obstacles[0].semi_axes[1]", "must be within")
    expect_error(solver, edited(lambda s: s["obstacles"][2]["velocity"].update(speed="fast")),
                 trajgen.ScenarioError, "obstacles[2].velocity.speed", "must be a number, not a string")
    expect_error(solver, edited(lambda s: s["obstacles"].extend([s["obstacles"][0]] * 17)),
                 trajgen.ScenarioError, "obstacles", "more than the obstacle_capacity 20")
    # Only the runtime's check knows clearances: an obstacle on the start.
    expect_error(solver, edited(lambda s: s["obstacles"].insert(0, {"center": [0, 0, 10], "semi_axes": [3, 3, 3],
                                                                     "exponents": [2, 2, 2]})),
                 trajgen.ScenarioError, "obstacles[0]", "ascent_n30_check_input")
    expect_error(solver, scenario, trajgen.SettingsError, "cost_passes", "from 0 to 8", cli=False, cost_passes=9)
    expect_error(solver, scenario, trajgen.SettingsError, "qp_budget", "whole number", cli=False, qp_budget=1.5)
    expect_error(solver, [], trajgen.ScenarioError, "(top level)", "must be an object", cli=False)

    # Declarations that disagree with the library are refused, loudly.
    class ShortPoint(ctypes.Structure):
        _fields_ = [(name, ctypes.c_double) for name in trajgen.POINT_FIELDS[:-1]]
    saved = trajgen.C_STRUCTS["tg_point"]
    trajgen.C_STRUCTS["tg_point"] = ShortPoint
    try:
        trajgen.Solver(SPEC, trajgen=TRAJGEN)
        check(False, "a wrong tg_point declaration is refused")
    except trajgen.LibraryError as e:
        check("sizeof(tg_point) is 104 in C, 96 here" in str(e), f"a wrong tg_point is refused: {str(e)[:160]}...")
    finally:
        trajgen.C_STRUCTS["tg_point"] = saved
    try:
        trajgen.find_trajgen(os.path.join(WORK, "no-such-trajgen"))
        check(False, "a missing trajgen is refused")
    except trajgen.LibraryError as e:
        check("trajgen not found" in str(e), f"a missing trajgen is refused: {e}")

    print(f"{len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    finally:
        shutil.rmtree(WORK, ignore_errors=True)
